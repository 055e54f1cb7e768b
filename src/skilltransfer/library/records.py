"""The library's graph schema and the conversion of scene graphs and tasks to and from rows.

One function turns models into node and edge rows; the database writer and the Cypher exporter
both use it, so what is stored and what is exported cannot drift apart. Node keys (``name``) are
unique across the library: a part is ``<scene>/<body>``, a subtask ``<task>#<order>``.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, field
from typing import Any

from skilltransfer.library.scene import (
    AttachRelation,
    Box,
    JointRelation,
    Part,
    SceneGraph,
    SpatialRelation,
)
from skilltransfer.library.task import Subtask, Task

POSE = {"relative_position": "DOUBLE[3]", "relative_orientation": "DOUBLE[4]"}
NODE_TABLES: dict[str, dict[str, str]] = {
    "Scene": {"name": "STRING", "source": "STRING"},
    "Part": {
        "name": "STRING",
        "scene": "STRING",
        "body": "STRING",
        "category": "STRING",
        "object": "STRING",
        "position": "DOUBLE[3]",
        "orientation": "DOUBLE[4]",
        "half_extents": "DOUBLE[3]",
        "center": "DOUBLE[3]",
        "mass": "DOUBLE",
        "movable": "BOOLEAN",
        "geoms": "DOUBLE[]",
        "local_geoms": "DOUBLE[]",
    },
    "Fact": {
        "name": "STRING",
        "scene": "STRING",
        "subject": "STRING",
        "relation": "STRING",
        "value": "STRING",
    },
    "Task": {"name": "STRING", "description": "STRING", "scene": "STRING", "target": "STRING"},
    "Subtask": {
        "name": "STRING",
        "task": "STRING",
        "order": "INT64",
        "action": "STRING",
        "actor": "STRING",
        "target": "STRING",
        "parameters": "STRING",
    },
    "Primitive": {"name": "STRING", "order": "INT64", "action": "STRING"},
    "State": {
        "name": "STRING",
        "scene": "STRING",
        "subject": "STRING",
        "relation": "STRING",
        "value": "STRING",
    },
}
REL_TABLES: dict[str, tuple[list[tuple[str, str]], dict[str, str]]] = {
    "HAS_PART": ([("Scene", "Part")], {}),
    "HAS_FACT": ([("Scene", "Fact")], {}),
    "JOINT": (
        [("Part", "Part")],
        {
            "joint": "STRING",
            "joint_type": "STRING",
            "axis": "DOUBLE[3]",
            "anchor": "DOUBLE[3]",
            "range": "DOUBLE[2]",
            "damping": "DOUBLE",
            "position": "DOUBLE",
            "initial_position": "DOUBLE",
            **POSE,
        },
    ),
    "ATTACH": ([("Part", "Part")], dict(POSE)),
    "IN": ([("Part", "Part")], dict(POSE)),
    "ON": ([("Part", "Part")], dict(POSE)),
    "BESIDE": ([("Part", "Part")], dict(POSE)),
    "FOR_SCENE": ([("Task", "Scene")], {}),
    "START": ([("Task", "Subtask")], {}),
    "NEXT": ([("Subtask", "Subtask")], {}),
    "END": ([("Subtask", "Task")], {}),
    "CONTAIN": ([("Subtask", "Primitive")], {}),
    "REQUIRE": ([("Subtask", "State")], {"order": "INT64"}),
    "OBTAIN": ([("Subtask", "State")], {"order": "INT64"}),
    "REFERS": ([("State", "Part")], {}),
}
SCENE_REL_TYPES = ("JOINT", "ATTACH", "IN", "ON", "BESIDE")


@dataclass
class Rows:
    """Nodes as (label, properties) and edges as (type, src label, src key, dst label, dst key,
    properties), in an order that creates every node before the edges that use it."""

    nodes: list[tuple[str, dict[str, Any]]] = field(default_factory=list)
    edges: list[tuple[str, str, str, str, str, dict[str, Any]]] = field(default_factory=list)

    def extend(self, other: Rows) -> None:
        self.nodes.extend(other.nodes)
        self.edges.extend(other.edges)


def part_key(scene: str, body: str) -> str:
    return f"{scene}/{body}"


def fact_key(scene: str, subject: str, relation: str) -> str:
    return f"{scene}/{subject}|{relation}"


def state_key(scene: str, state: tuple[str, str, str]) -> str:
    return f"{scene}/" + "|".join(state)


def part_props(scene: str, p: Part) -> dict[str, Any]:
    geoms = [x for b in p.geoms for x in (*b.center, *b.half_extents)]
    local = [x for b in p.local_geoms for x in (*b.center, *b.half_extents)]
    return {
        "name": part_key(scene, p.name),
        "scene": scene,
        "body": p.name,
        "category": p.category,
        "object": p.object,
        "position": list(p.position),
        "orientation": list(p.orientation),
        "half_extents": list(p.half_extents),
        "center": list(p.center),
        "mass": float(p.mass),
        "movable": p.movable,
        "geoms": [float(x) for x in geoms],
        "local_geoms": [float(x) for x in local],
    }


def relation_props(r: JointRelation | AttachRelation | SpatialRelation) -> dict[str, Any]:
    props = r.model_dump(exclude={"type", "parent", "child"})
    return {k: ([float(x) for x in v] if isinstance(v, list) else v) for k, v in props.items()}


def scene_rows(g: SceneGraph) -> Rows:
    rows = Rows()
    rows.nodes.append(("Scene", {"name": g.name, "source": g.source}))
    for p in g.parts:
        rows.nodes.append(("Part", part_props(g.name, p)))
        rows.edges.append(("HAS_PART", "Scene", g.name, "Part", part_key(g.name, p.name), {}))
    rows.extend(fact_rows(g))
    rows.extend(relation_rows(g))
    return rows


def fact_rows(g: SceneGraph) -> Rows:
    rows = Rows()
    for key, value in sorted(g.facts.items()):
        subject, relation = key.split("|", 1)
        fk = fact_key(g.name, subject, relation)
        rows.nodes.append(
            (
                "Fact",
                {
                    "name": fk,
                    "scene": g.name,
                    "subject": subject,
                    "relation": relation,
                    "value": value,
                },
            )
        )
        rows.edges.append(("HAS_FACT", "Scene", g.name, "Fact", fk, {}))
    return rows


def relation_rows(g: SceneGraph) -> Rows:
    rows = Rows()
    for r in g.relations:
        rows.edges.append(
            (
                r.type.upper(),
                "Part",
                part_key(g.name, r.parent),
                "Part",
                part_key(g.name, r.child),
                relation_props(r),
            )
        )
    return rows


def task_rows(t: Task, part_names: set[str]) -> Rows:
    """Rows of a task; ``part_names`` are the scene's parts (for REFERS edges of states)."""
    rows = Rows()
    rows.nodes.append(
        (
            "Task",
            {"name": t.name, "description": t.description, "scene": t.scene, "target": t.target},
        )
    )
    rows.edges.append(("FOR_SCENE", "Task", t.name, "Scene", t.scene, {}))
    states: dict[str, tuple[str, str, str]] = {}
    for st in t.subtasks:
        for s in (*st.require, *st.obtain):
            states.setdefault(state_key(t.scene, s), s)
    for key, s in states.items():
        rows.nodes.append(
            (
                "State",
                {"name": key, "scene": t.scene, "subject": s[0], "relation": s[1], "value": s[2]},
            )
        )
        for name in dict.fromkeys((s[0], s[2])):
            if name in part_names:
                rows.edges.append(("REFERS", "State", key, "Part", part_key(t.scene, name), {}))
    keys = [f"{t.name}#{i}" for i in range(len(t.subtasks))]
    for i, (key, st) in enumerate(zip(keys, t.subtasks, strict=True)):
        rows.nodes.append(
            (
                "Subtask",
                {
                    "name": key,
                    "task": t.name,
                    "order": i,
                    "action": st.action,
                    "actor": st.actor,
                    "target": st.target,
                    "parameters": json.dumps(st.parameters, sort_keys=True),
                },
            )
        )
        for k, prim in enumerate(st.primitives):
            pk = f"{key}.{k}"
            rows.nodes.append(("Primitive", {"name": pk, "order": k, "action": prim}))
            rows.edges.append(("CONTAIN", "Subtask", key, "Primitive", pk, {}))
        for kind, group in (("REQUIRE", st.require), ("OBTAIN", st.obtain)):
            for k, s in enumerate(group):
                rows.edges.append(
                    (kind, "Subtask", key, "State", state_key(t.scene, s), {"order": k})
                )
    rows.edges.append(("START", "Task", t.name, "Subtask", keys[0], {}))
    rows.edges.extend(("NEXT", "Subtask", a, "Subtask", b, {}) for a, b in itertools.pairwise(keys))
    rows.edges.append(("END", "Subtask", keys[-1], "Task", t.name, {}))
    return rows


# ---- rows -> models -----------------------------------------------------------------------
def _boxes(flat: list[float] | None) -> list[Box]:
    flat = flat or []
    return [
        Box(center=flat[i : i + 3], half_extents=flat[i + 3 : i + 6])
        for i in range(0, len(flat), 6)
    ]


def part_from_props(props: dict[str, Any]) -> Part:
    boxes = _boxes(props["geoms"])
    return Part(
        name=props["body"],
        category=props["category"],
        object=props["object"],
        position=props["position"],
        orientation=props["orientation"],
        half_extents=props["half_extents"],
        center=props["center"],
        mass=props["mass"],
        movable=props["movable"],
        geoms=boxes,
        local_geoms=_boxes(props.get("local_geoms")),
    )


def relation_from_props(rtype: str, parent: str, child: str, props: dict[str, Any]):
    clean = {k: v for k, v in props.items() if not k.startswith("_")}
    kind = rtype.lower()
    if kind == "joint":
        return JointRelation(parent=parent, child=child, **clean)
    if kind == "attach":
        return AttachRelation(parent=parent, child=child, **clean)
    return SpatialRelation(type=kind, parent=parent, child=child, **clean)


def subtask_from_props(
    props: dict[str, Any], primitives: list[str], require: list, obtain: list
) -> Subtask:
    return Subtask(
        action=props["action"],
        actor=props["actor"],
        target=props["target"],
        require=require,
        obtain=obtain,
        primitives=primitives,
        parameters=json.loads(props["parameters"] or "{}"),
    )
