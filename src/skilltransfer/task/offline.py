"""The offline planner: transfer a reference plan to a new scene by analogy over scene graphs.

Each part of the reference plan gets a *role* from the graph structure: the handle (the target
of a joint action, fixed to a jointed body), the jointed body, the support that the first object
is placed on, and the movable objects (cups) taken out. The new scene's parts are matched to the
roles by structure and category, never by name: the handle is a part of the handle's category
fixed to a jointed body (of the object that holds the cups, when several qualify), the cups are
the movable parts of the cups' category. The subtask structure is kept; the pull follows the new
joint's type (slide vs hinge, from the vocabulary); the cup subtasks repeat for every cup, each
one after the first stacked on the one before.
"""

from __future__ import annotations

import numpy as np

from skilltransfer.library.scene import GRIPPER, Part, SceneGraph
from skilltransfer.library.spatial import container_of
from skilltransfer.library.state import Triple, apply_obtain
from skilltransfer.library.task import Subtask, Task
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary
from skilltransfer.task.errors import PlanningFailed
from skilltransfer.task.plan import Plan, complete_subtask

SPOT_MARGIN = 0.02
"""m: free space kept around an object placed on the support."""


class _Roles:
    def __init__(self, handle: str, jointed: str, cups: list[str], support: str | None):
        self.handle, self.jointed, self.cups, self.support = handle, jointed, cups, support


def _reference_roles(task: Task, graph: SceneGraph, vocab: Vocabulary) -> _Roles:
    handle, cups, support = None, [], None
    for st in task.subtasks:
        spec = vocab.resolve(st.action)
        if spec.target == "jointed" and handle is None:
            handle = st.target
        if spec.target == "movable" and spec.actor == "gripper" and st.target not in cups:
            cups.append(st.target)
        if spec.actor == "held" and spec.target == "support" and support is None:
            support = st.target
    if handle is None:
        raise PlanningFailed(f"reference task {task.name!r} acts on no jointed part")
    joint = graph.joint_for(handle)
    if joint is None:
        raise PlanningFailed(f"reference part {handle!r} is not moved by a joint")
    return _Roles(handle, joint.child, cups, support)


def _new_roles(ref: _Roles, ref_graph: SceneGraph, graph: SceneGraph) -> _Roles:
    handle_cat = ref_graph.part(ref.handle).category
    cup_cats = {ref_graph.part(c).category for c in ref.cups}
    cups_all = sorted(p.name for p in graph.parts if p.movable and p.category in cup_cats)
    candidates = []
    for j in graph.joints():
        for name in graph.subtree(j.child):
            if graph.part(name).category == handle_cat and graph.joint_for(name) == j:
                candidates.append((name, j.child))
    if not candidates:
        raise PlanningFailed(
            f"scene {graph.name!r} has no {handle_cat!r} part fixed to a jointed body "
            f"(the role of {ref.handle!r} in the reference)"
        )

    def holds_cups(c: tuple[str, str]) -> int:
        obj = graph.part(c[1]).object
        return sum(
            1 for r in graph.spatial() if r.child in cups_all and graph.part(r.parent).object == obj
        )

    handle, jointed = max(candidates, key=holds_cups)
    obj = graph.part(jointed).object
    inside = [
        c
        for c in cups_all
        if any(r.child == c and graph.part(r.parent).object == obj for r in graph.spatial())
    ]
    cups = inside or cups_all
    if ref.cups and not cups:
        raise PlanningFailed(
            f"scene {graph.name!r} has no movable part of category {', '.join(sorted(cup_cats))}"
        )
    support = None
    if ref.support is not None:
        cat = ref_graph.part(ref.support).category
        found = [p.name for p in graph.parts if p.category == cat and not p.movable]
        if not found:
            raise PlanningFailed(f"scene {graph.name!r} has no fixed {cat!r} to place objects on")
        support = found[0]
    return _Roles(handle, jointed, cups, support)


def _blocks(
    task: Task, ref: _Roles, vocab: Vocabulary
) -> tuple[list[Subtask], list[list[Subtask]]]:
    """The subtasks before the first cup, and one block of subtasks per reference cup."""
    head: list[Subtask] = []
    blocks: dict[str, list[Subtask]] = {c: [] for c in ref.cups}
    for st in task.subtasks:
        spec = vocab.resolve(st.action)
        moved = st.actor if spec.actor == "held" else st.target
        if moved in blocks:
            blocks[moved].append(st)
        elif not any(blocks.values()):
            head.append(st)
        else:
            raise PlanningFailed(
                f"reference subtask {st.action} {st.target} follows the cup "
                "subtasks but concerns no cup; cannot transfer it"
            )
    return head, [blocks[c] for c in ref.cups]


class OfflinePlanner:
    """Deterministic transfer of a reference task to a new scene (no network)."""

    name = "offline"

    def __init__(self, vocabulary: Vocabulary | None = None):
        self.vocab = vocabulary or default_vocabulary()

    def plan(
        self, reference: Task, ref_graph: SceneGraph, graph: SceneGraph, task_text: str
    ) -> Plan:
        ref = _reference_roles(reference, ref_graph, self.vocab)
        new = _new_roles(ref, ref_graph, graph)
        head, blocks = _blocks(reference, ref, self.vocab)
        state = graph
        out: list[Subtask] = []
        base = {ref.handle: new.handle, ref.jointed: new.jointed, GRIPPER: GRIPPER}
        if ref.support and new.support:
            base[ref.support] = new.support

        def emit(st: Subtask, names: dict[str, str]) -> None:
            nonlocal state
            mapped = self._map(st, names, state, ref_graph)
            if mapped.parameters.get("at") is not None and new.support:
                mapped.parameters["at"] = self._free_spot(
                    state,
                    state.part(new.support),
                    state.part(mapped.actor),
                    list(mapped.parameters["at"]),
                )
            full = complete_subtask(mapped, state, self.vocab)
            at = full.parameters.get("at")
            state = apply_obtain(state, full.obtain, at=at if isinstance(at, list) else None)
            out.append(mapped)

        for st in head:
            emit(st, base)
        for k, cup in enumerate(new.cups):
            if not blocks:
                break
            if k == 0 or len(blocks) == 1:
                template, names = blocks[0], {**base, ref.cups[0]: cup}
            else:
                template = blocks[-1]
                names = {**base, ref.cups[-1]: cup, ref.cups[-2]: new.cups[k - 1]}
            for st in template:
                emit(st, names)
        target = graph.part(new.jointed).object
        return Plan(task=task_text, scene=graph.name, target=target, subtasks=out)

    def _map(
        self, st: Subtask, names: dict[str, str], state: SceneGraph, ref_graph: SceneGraph
    ) -> Subtask:
        def part(name: str) -> str:
            if name in names:
                return names[name]
            if ref_graph.has_part(name):
                raise PlanningFailed(
                    f"reference part {name!r} has no counterpart in scene {state.name!r}"
                )
            return name  # a literal value: open, none, a number

        def state_map(s: Triple, is_require: bool) -> Triple | None:
            subject, relation, value = s
            new_subject = part(subject)
            if relation == "in":
                box = container_of(state, state.part(new_subject))
                return (new_subject, "in", box.name) if box is not None else None
            if relation == "on" and is_require:  # where that object rests now
                rests = [r.parent for r in state.spatial("on") if r.child == new_subject]
                return (new_subject, "on", rests[0]) if rests else None
            return (new_subject, relation, part(value))

        require = [m for s in st.require if (m := state_map(s, True)) is not None]
        obtain = [m for s in st.obtain if (m := state_map(s, False)) is not None]
        return st.model_copy(
            update={
                "actor": part(st.actor),
                "target": part(st.target),
                "require": require,
                "obtain": obtain,
                "primitives": [],
                "parameters": dict(st.parameters),
            }
        )

    @staticmethod
    def _free_spot(state: SceneGraph, support: Part, obj: Part, near: list[float]) -> list[float]:
        """The free xy on the support nearest ``near`` where ``obj`` fits with a margin."""
        top = support.box.upper[2]
        half = np.asarray(obj.half_extents[:2]) + SPOT_MARGIN
        blockers = [
            g
            for p in state.parts
            if p.name not in (support.name, obj.name)
            for g in p.geoms
            if g.lower[2] < top + 2 * obj.half_extents[2]
        ]
        lo, hi = support.box.lower[:2] + half, support.box.upper[:2] - half
        xs, ys = np.arange(lo[0], hi[0] + 1e-9, 0.01), np.arange(lo[1], hi[1] + 1e-9, 0.01)
        grid = np.array([(x, y) for x in xs for y in ys] or [near[:2]])
        grid = grid[np.argsort(np.linalg.norm(grid - np.asarray(near[:2]), axis=1))]
        for xy in [np.asarray(near[:2]), *grid]:
            if all(
                np.any(xy + half <= g.lower[:2]) or np.any(xy - half >= g.upper[:2])
                for g in blockers
            ):
                return [round(float(xy[0]), 3), round(float(xy[1]), 3)]
        raise PlanningFailed(f"no free spot on {support.name!r} for {obj.name!r}")
