"""The state graph's semantics: evaluating Require states and applying Obtain states.

A state is a triple ``(subject, relation, value)``. Relations:

- ``state`` (gripper: ``open``/``closed``), ``holding`` (gripper: a part or ``none``) and
  ``around`` (gripper: the part it is positioned at) are symbolic facts of the scene;
- ``joint_position`` (a jointed part, or a part attached to one: ``open``, ``closed`` or a number
  in m/rad) reads and moves the joint; ``open`` means at least :data:`OPEN_FRACTION` of the range
  from the closed end, ``closed`` at most :data:`CLOSED_FRACTION`;
- ``in``, ``on``, ``beside`` (a movable part: another part) are computed from geometry.

Applying an Obtain moves the geometry it implies (the joint's subtree and what rests in it, a
placed object onto its support), then overrides with measured joint positions and poses when the
caller has them, and recomputes the spatial relations.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import BaseModel, Field
from scipy.spatial.transform import Rotation

from skilltransfer.frames import quat, relative_pose, rotation
from skilltransfer.library.errors import StateError, UnknownPartError
from skilltransfer.library.scene import GRIPPER, Box, JointRelation, Part, SceneGraph
from skilltransfer.library.spatial import spatial_relations

FACT_RELATIONS = ("state", "holding", "around")
SPATIAL_RELATIONS = ("in", "on", "beside")
JOINT_POSITION = "joint_position"
RELATIONS = frozenset((*FACT_RELATIONS, JOINT_POSITION, *SPATIAL_RELATIONS))
OPEN_FRACTION = 0.7
CLOSED_FRACTION = 0.15
"""A joint less than this fraction of its range open counts as closed (a door left ajar by a
grasp is still closed)."""
NUMERIC_TOLERANCE = 0.01
"""m or rad: how close a joint must be to a numeric ``joint_position`` value."""
NONE = "none"

Triple = tuple[str, str, str]


class Pose(BaseModel):
    position: list[float] = Field(min_length=3, max_length=3, description="world, m")
    orientation: list[float] = Field(min_length=4, max_length=4, description="world, w-x-y-z")


class Measurement(BaseModel):
    """Measured state after a subtask (from the simulator or the robot)."""

    joint_positions: dict[str, float] = Field(
        default_factory=dict, description="jointed part (or joint name) -> position, m or rad"
    )
    part_poses: dict[str, Pose] = Field(default_factory=dict, description="movable part -> pose")


def state_subjects(state: Triple) -> list[str]:
    """The scene part names a state mentions (the gripper and literal values excluded)."""
    subject, relation, value = state
    names = [] if subject == GRIPPER else [subject]
    if relation in ("holding", "around", *SPATIAL_RELATIONS) and value not in (NONE, GRIPPER):
        names.append(value)
    return names


def joint_of(graph: SceneGraph, name: str) -> JointRelation:
    """The joint that moves ``name`` (a jointed body, a part attached to one, or a joint name)."""
    for j in graph.joints():
        if j.joint == name:
            return j
    joint = graph.joint_for(name)
    if joint is None:
        raise StateError(f"{name!r} has no joint and is not attached to a jointed body")
    return joint


def describe(graph: SceneGraph, subject: str, relation: str) -> str:
    """The current value of ``subject``'s ``relation``, for messages."""
    if relation in FACT_RELATIONS:
        return graph.fact(subject, relation) or "unknown"
    if relation == JOINT_POSITION:
        j = joint_of(graph, subject)
        return f"{j.position:.3f} ({100 * j.open_fraction:.0f}% open)"
    related = [r.parent for r in graph.spatial(relation) if r.child == subject]
    related += [
        r.child for r in graph.spatial(relation) if relation == "beside" and r.parent == subject
    ]
    return ", ".join(related) or "nothing"


def holds(graph: SceneGraph, state: Triple) -> bool:
    """Whether a state triple is true in the scene graph."""
    subject, relation, value = state
    _check_names(graph, state)
    if relation in FACT_RELATIONS:
        current = graph.fact(subject, relation)
        return (current or (NONE if relation == "holding" else None)) == value
    if relation == JOINT_POSITION:
        j = joint_of(graph, subject)
        if value == "open":
            return j.open_fraction >= OPEN_FRACTION
        if value == "closed":
            return j.open_fraction <= CLOSED_FRACTION
        return abs(j.position - _number(value, state)) <= NUMERIC_TOLERANCE
    for r in graph.spatial(relation):
        if (r.child, r.parent) == (subject, value):
            return True
        if relation == "beside" and (r.parent, r.child) == (subject, value):
            return True
    return False


def apply_obtain(
    graph: SceneGraph,
    states: list[Triple],
    measured: Measurement | None = None,
    at: list[float] | None = None,
) -> SceneGraph:
    """A new scene graph with ``states`` applied (``graph`` itself is not changed).

    ``at`` is the designated xy (m, world) for an object placed ``on``/``in`` a support.
    """
    g = graph.model_copy(deep=True)
    for state in states:
        _check_names(g, state)
    for subject, relation, value in states:
        if relation in FACT_RELATIONS:
            g.set_fact(subject, relation, value)
    for state in states:
        subject, relation, value = state
        if relation == JOINT_POSITION:
            j = joint_of(g, subject)
            target = {"open": j.open_position, "closed": j.closed_position}.get(value)
            set_joint_position(g, j, _number(value, state) if target is None else target)
        elif relation in ("on", "in"):
            _place(g, g.part(subject), g.part(value), relation, at)
    if measured is not None:
        for name, q in measured.joint_positions.items():
            set_joint_position(g, joint_of(g, name), q)
        for name, pose in measured.part_poses.items():
            set_part_pose(g, g.part(name), np.asarray(pose.position), pose.orientation)
    g.relations = [r for r in g.relations if r.type not in SPATIAL_RELATIONS]
    g.relations.extend(spatial_relations(g))
    return g.canonical()


def unmet(graph: SceneGraph, states: list[Triple]) -> list[Triple]:
    """The states of ``states`` that do not hold in ``graph``."""
    return [s for s in states if not holds(graph, s)]


# ---- geometry updates ------------------------------------------------------------------------
def set_joint_position(graph: SceneGraph, joint: JointRelation, q: float) -> None:
    """Move a joint to ``q`` (m or rad, clipped to its range), carrying its subtree and loads."""
    lo, hi = joint.range
    q = float(np.clip(q, lo, hi))
    delta = q - joint.position
    joint.position = q
    if delta == 0:
        return
    axis = np.asarray(joint.axis) / np.linalg.norm(joint.axis)
    if joint.joint_type == "slide":
        rot, shift = np.eye(3), axis * delta
    else:
        rot = rotation(np.r_[math.cos(delta / 2), math.sin(delta / 2) * axis]).as_matrix()
        anchor = np.asarray(joint.anchor)
        shift = anchor - rot @ anchor
    moved = _carried(graph, graph.subtree(joint.child))
    for name in moved:
        _transform_part(graph.part(name), rot, shift)
    for j in graph.joints():
        if j.child in moved and j is not joint:
            j.axis = (rot @ np.asarray(j.axis)).tolist()
            j.anchor = (rot @ np.asarray(j.anchor) + shift).tolist()
    # the moved joint's child pose relative to its parent changed
    p, c = graph.part(joint.parent), graph.part(joint.child)
    rel_p, rel_q = relative_pose(p.position, p.orientation, c.position, c.orientation)
    joint.relative_position, joint.relative_orientation = rel_p.tolist(), rel_q.tolist()


def set_part_pose(graph: SceneGraph, part: Part, position: np.ndarray, orientation) -> None:
    """Move a part to a world pose (m, w-x-y-z), keeping its geometry rigid."""
    r_new, r_old = rotation(orientation), rotation(part.orientation)
    rot = (r_new * r_old.inv()).as_matrix()
    shift = np.asarray(position) - rot @ np.asarray(part.position)
    _transform_part(part, rot, shift)


def _carried(graph: SceneGraph, names: list[str]) -> list[str]:
    """``names`` plus the movable parts resting in or on them, transitively."""
    out, frontier = list(names), list(names)
    while frontier:
        base = frontier.pop()
        for r in graph.spatial():
            if r.type in ("in", "on") and r.parent == base and r.child not in out:
                out.append(r.child)
                frontier.append(r.child)
    return out


def _transform_part(part: Part, rot: np.ndarray, shift: np.ndarray) -> None:
    part.position = (rot @ np.asarray(part.position) + shift).tolist()
    part.orientation = quat(Rotation.from_matrix(rot) * rotation(part.orientation)).tolist()
    if part.local_geoms and len(part.local_geoms) == len(part.geoms):  # rigid, from the body
        body = rotation(part.orientation).as_matrix()
        pos = np.asarray(part.position)
        part.geoms = [_transform_box(b, body, pos) for b in part.local_geoms]
        lo = np.min([g.lower for g in part.geoms], axis=0)
        hi = np.max([g.upper for g in part.geoms], axis=0)
        part.center, part.half_extents = ((lo + hi) / 2).tolist(), ((hi - lo) / 2).tolist()
        return
    part.geoms = [_transform_box(b, rot, shift) for b in part.geoms]
    box = _transform_box(part.box, rot, shift)
    part.center, part.half_extents = box.center, box.half_extents


def _transform_box(box: Box, rot: np.ndarray, shift: np.ndarray) -> Box:
    """The world AABB of a rigidly moved AABB (conservative under rotation)."""
    return Box(
        center=(rot @ np.asarray(box.center) + shift).tolist(),
        half_extents=(np.abs(rot) @ np.asarray(box.half_extents)).tolist(),
    )


def _place(graph: SceneGraph, obj: Part, support: Part, relation: str, at: list[float] | None):
    """Put ``obj`` upright-as-is on (or in) ``support``, over ``at`` (xy) or its centre."""
    xy = np.asarray(at[:2] if at else support.center[:2], float)
    if relation == "on":
        tops = [g.upper[2] for g in support.geoms if _covers(g, xy)] or [support.box.upper[2]]
        top = max(tops)
    else:
        mid = support.center[2]
        tops = [g.upper[2] for g in support.geoms if _covers(g, xy) and g.upper[2] <= mid]
        top = max(tops) if tops else support.box.lower[2]
    target_center = np.r_[xy, top + obj.half_extents[2]]
    shift = target_center - np.asarray(obj.center)
    _transform_part(obj, np.eye(3), shift)


def _covers(box: Box, xy: np.ndarray) -> bool:
    return bool(np.all(xy >= box.lower[:2]) and np.all(xy <= box.upper[:2]))


def _check_names(graph: SceneGraph, state: Triple) -> None:
    if state[1] not in RELATIONS:
        raise StateError(f"unknown relation {state[1]!r} in state {list(state)}")
    for name in state_subjects(state):
        if not graph.has_part(name):
            raise UnknownPartError(
                f"state {list(state)}: scene {graph.name!r} has no part {name!r}"
            )


def _number(value: str, state: Triple) -> float:
    try:
        return float(value)
    except ValueError:
        raise StateError(
            f"state {list(state)}: joint_position must be open, closed or a number"
        ) from None
