"""The paper's four-stage prompt, built from the skill library as one multi-turn chat.

Stage 1: the planning task and what Require/Obtain mean. Stage 2: the skill library as Cypher
code (the reference scene and task and the new scene). Stage 3: the new scene as
``object(property) -> connection(property) -> object(property)`` triples. Stage 4: the reference
plan, the new task, and the notes that bound the answer. Each stage is a user turn; the assistant
turns between them are fixed acknowledgements, so the chat needs one model call per attempt.
"""

from __future__ import annotations

import json

from skilltransfer.library import cypher
from skilltransfer.library.records import Rows, scene_rows, task_rows
from skilltransfer.library.scene import GRIPPER, SceneGraph
from skilltransfer.library.task import Task
from skilltransfer.library.triples import relation_triples
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary

SYSTEM = (
    "You are a robot task planner. You transfer a known manipulation plan to a new scene "
    "using a skill library stored as a knowledge graph. You answer with JSON only."
)
ACK = "Understood."


def stage1(vocab: Vocabulary) -> str:
    actions = "\n".join(
        f"- {a.name} (aliases: {', '.join(a.aliases) or '-'}): {a.description} "
        f"Actor: {a.actor}; target: {a.target}."
        for a in vocab.actions.values()
    )
    return (
        "Stage 1 - the planning task.\n"
        "A long-horizon manipulation task is a sequence of subtasks S_i = {action, actor, "
        "target}. The actor is the object that performs the action (the robot's "
        f"'{GRIPPER}', or the object it holds when placing or stacking); the target is the object "
        "part the action is aimed at.\n"
        "The skill library has a task graph (Task -START-> Subtask -NEXT-> ... -END-> Task, "
        "Subtask -CONTAIN-> Primitive), a scene graph (Part nodes with category, position, "
        "orientation; JOINT, ATTACH, IN, ON, BESIDE edges) and a state graph linking them: "
        "Subtask -REQUIRE-> State lists the states that must hold before the subtask, "
        "Subtask -OBTAIN-> State the states it brings about. A state is (subject, relation, "
        "value); relations: state (gripper open/closed), holding (gripper: a part or none), "
        "around (gripper is at a part), joint_position (a jointed part: open/closed), in, on, "
        "beside.\nThe action vocabulary:\n" + actions
    )


def stage2(ref_graph: SceneGraph, reference: Task, graph: SceneGraph) -> str:
    rows = Rows()
    rows.extend(scene_rows(ref_graph))
    rows.extend(task_rows(reference, {p.name for p in ref_graph.parts}))
    if graph.name != ref_graph.name:
        rows.extend(scene_rows(graph))
    return (
        "Stage 2 - the skill library as Cypher code (reference scene "
        f"{ref_graph.name!r} with its task {reference.name!r}, and the new scene "
        f"{graph.name!r}):\n" + cypher.script(rows)
    )


def stage3(graph: SceneGraph) -> str:
    return (
        f"Stage 3 - the spatial and functional relations of the new scene {graph.name!r} as "
        "object(property) -> connection(property) -> object(property) triples:\n"
        + "\n".join(relation_triples(graph))
    )


def stage4(reference: Task, graph: SceneGraph, task_text: str, vocab: Vocabulary) -> str:
    ref_plan = [
        {
            "action": s.action,
            "actor": s.actor,
            "target": s.target,
            "require": [list(x) for x in s.require],
            "obtain": [list(x) for x in s.obtain],
        }
        for s in reference.subtasks
    ]
    parts = ", ".join(p.name for p in graph.parts)
    return (
        f"Stage 4 - the reference plan for the known task {reference.description!r}:\n"
        + json.dumps(ref_plan)
        + "\n\n"
        f"New task in scene {graph.name!r}: {task_text}\n\n"
        "Notes:\n"
        f"- Use only these actions: {', '.join(vocab.names())}.\n"
        f"- Use only parts of the new scene as actor and target: {parts} (or '{GRIPPER}').\n"
        "- Keep the reference plan's structure; adapt it to the new scene's parts, joint types "
        "and number of objects. Every Require must hold when its subtask starts.\n"
        '- Output only a JSON object: {"subtasks": [{"action": ..., "actor": ..., '
        '"target": ..., "require": [[s, r, v], ...], "obtain": [[s, r, v], ...]}]}; no '
        "prose."
    )


def build_messages(
    reference: Task,
    ref_graph: SceneGraph,
    graph: SceneGraph,
    task_text: str,
    vocab: Vocabulary | None = None,
) -> list[dict[str, str]]:
    vocab = vocab or default_vocabulary()
    stages = [
        stage1(vocab),
        stage2(ref_graph, reference, graph),
        stage3(graph),
        stage4(reference, graph, task_text, vocab),
    ]
    messages = [{"role": "system", "content": SYSTEM}]
    for k, text in enumerate(stages):
        messages.append({"role": "user", "content": text})
        if k < len(stages) - 1:
            messages.append({"role": "assistant", "content": ACK})
    return messages
