"""The task graph's source: task files (YAML or JSON) of known tasks, with a pydantic schema.

A task is an ordered list of subtasks ``{action, actor, target, require, obtain}``; a state is a
triple ``(subject, relation, object-or-value)`` such as ``(gripper, holding, drawer_handle)``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from skilltransfer.library.errors import TaskFileError, UnknownActionError
from skilltransfer.library.scene import GRIPPER, SceneGraph
from skilltransfer.library.state import RELATIONS, state_subjects
from skilltransfer.library.vocabulary import ActionSpec, Vocabulary, default_vocabulary
from skilltransfer.library.yamlio import load_yaml


def _scalar_to_str(v: Any) -> Any:
    if isinstance(v, bool):
        raise ValueError("a state element must be a name or a number, not a boolean")
    return str(v) if isinstance(v, int | float) else v


Name = Annotated[str, BeforeValidator(_scalar_to_str), Field(min_length=1)]
State = tuple[Name, Name, Name]


class Subtask(BaseModel):
    """One subtask: action, actor object, target object, Require and Obtain states."""

    model_config = ConfigDict(extra="forbid")
    action: Name
    actor: Name
    target: Name
    require: list[State] = Field(default_factory=list)
    obtain: list[State] = Field(default_factory=list)
    primitives: list[str] = Field(default_factory=list)
    parameters: dict[str, float | list[float] | str] = Field(default_factory=dict)


class Task(BaseModel):
    """A known task of the library, bound to one scene."""

    model_config = ConfigDict(extra="forbid")
    name: Name
    description: str = ""
    scene: Name
    target: Name = Field(description="the object the task manipulates, e.g. the cabinet")
    subtasks: list[Subtask] = Field(min_length=1)


def load_task_file(path: str | Path) -> Task:
    """Read and validate a task file; errors name the file and the field."""
    path = Path(path)
    if not path.is_file():
        raise TaskFileError(f"{path}: no such task file")
    try:
        text = path.read_text()
        raw = json.loads(text) if path.suffix == ".json" else load_yaml(text)
    except (yaml.YAMLError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        first = str(exc).splitlines()[0]
        raise TaskFileError(
            f"{path}: not valid {'JSON' if path.suffix == '.json' else 'YAML'}: {first}"
        ) from None
    if not isinstance(raw, dict):
        raise TaskFileError(f"{path}: expected a mapping with name, scene, target, subtasks")
    try:
        return Task.model_validate(raw)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err["loc"])
        raise TaskFileError(f"{path}: field {loc}: {err['msg']}") from None


def normalise_task(task: Task, graph: SceneGraph, vocabulary: Vocabulary | None = None) -> Task:
    """Replace action aliases by canonical names and fill primitives from the vocabulary."""
    vocab = vocabulary or default_vocabulary()
    subtasks = []
    for st in task.subtasks:
        spec = vocab.resolve(st.action)
        joint = graph.joint_for(st.target) if graph.has_part(st.target) else None
        prims = st.primitives or spec.primitives_for(joint.joint_type if joint else None)
        subtasks.append(st.model_copy(update={"action": spec.name, "primitives": prims}))
    return task.model_copy(update={"subtasks": subtasks})


def check_task(
    task: Task, graph: SceneGraph, vocabulary: Vocabulary | None = None, where: str = ""
) -> Task:
    """Check a task against its scene: actions exist, every named part exists, relations known.

    Returns the normalised task; raises :class:`TaskFileError` naming the subtask and field.
    """
    vocab = vocabulary or default_vocabulary()
    where = where or f"task {task.name!r}"
    if graph.name != task.scene:
        raise TaskFileError(f"{where}: field scene: task is for {task.scene!r}, not {graph.name!r}")
    if task.target not in graph.objects():
        raise TaskFileError(
            f"{where}: field target: {task.target!r} is not an object of scene {graph.name!r} "
            f"(objects: {', '.join(graph.objects())})"
        )
    for i, st in enumerate(task.subtasks):
        at = f"{where}: subtasks.{i}"
        try:
            spec = vocab.resolve(st.action)
        except UnknownActionError as exc:
            raise TaskFileError(f"{at}.action: {exc}") from None
        for field in ("actor", "target"):
            name = getattr(st, field)
            if name != GRIPPER and not graph.has_part(name):
                raise TaskFileError(f"{at}.{field}: scene {graph.name!r} has no part {name!r}")
        problem = role_problem(graph, spec, st.actor, st.target)
        if problem:
            raise TaskFileError(f"{at}: {problem}")
        for field in ("require", "obtain"):
            for k, state in enumerate(getattr(st, field)):
                if state[1] not in RELATIONS:
                    raise TaskFileError(
                        f"{at}.{field}.{k}: unknown relation {state[1]!r} "
                        f"(known: {', '.join(sorted(RELATIONS))})"
                    )
                for name in state_subjects(state):
                    if not graph.has_part(name):
                        raise TaskFileError(
                            f"{at}.{field}.{k}: scene {graph.name!r} has no part {name!r}"
                        )
    return normalise_task(task, graph, vocab)


def role_problem(graph: SceneGraph, spec: ActionSpec, actor: str, target: str) -> str | None:
    """Why ``actor`` and ``target`` cannot play the roles ``spec`` needs, or None."""
    if spec.actor == "gripper" and actor != GRIPPER:
        return f"{spec.name} is done by the {GRIPPER}, not {actor!r}"
    if spec.actor == "held" and (actor == GRIPPER or not graph.part(actor).movable):
        return f"{spec.name} needs a movable object as actor, {actor!r} is not one"
    if target == GRIPPER:
        return f"{spec.name} cannot target the {GRIPPER}"
    part = graph.part(target)
    if spec.target == "jointed" and graph.joint_for(target) is None:
        return (
            f"{spec.name} needs a part moved by a joint; {target!r} has no joint and is not "
            "attached to a jointed body"
        )
    if spec.target == "movable" and not part.movable:
        return f"{spec.name} needs a movable object as target, {target!r} is fixed"
    if spec.target == "support" and part.movable and spec.actor == "held" and part.name == actor:
        return f"{spec.name}: {actor!r} cannot be placed on itself"
    if spec.actor == "held" and actor == target:
        return f"{spec.name}: {actor!r} cannot be placed on itself"
    return None
