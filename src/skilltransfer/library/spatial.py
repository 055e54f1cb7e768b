"""Spatial relations (IN, ON, BESIDE) of the movable parts, computed from geometry.

All boxes are world-axis-aligned (m). ``child`` IN ``parent``: the child's AABB centre lies in the
parent's AABB and the parent is the smallest such part. ``child`` ON ``parent``: the child's
bottom is within :data:`ON_TOLERANCE` of the top of one of the parent's geoms and its centre is
over that geom. ``a`` BESIDE ``b``: two movable parts at overlapping heights whose horizontal gap
is under :data:`BESIDE_GAP`.
"""

from __future__ import annotations

import numpy as np

from skilltransfer.frames import relative_pose
from skilltransfer.library.scene import GRIPPER, Box, Part, SceneGraph, SpatialRelation

ON_TOLERANCE = 0.01
"""m: how far a resting part's bottom may be from its support's top."""
BESIDE_GAP = 0.05
"""m: the largest horizontal gap between two parts that are BESIDE each other."""


def _contains(box: Box, point: np.ndarray) -> bool:
    return bool(np.all(point >= box.lower) and np.all(point <= box.upper))


def _volume(box: Box) -> float:
    return float(np.prod(2 * np.asarray(box.half_extents)))


def _relation(kind: str, parent: Part, child: Part) -> SpatialRelation:
    rel_pos, rel_q = relative_pose(
        parent.position, parent.orientation, child.position, child.orientation
    )
    return SpatialRelation(
        type=kind,
        parent=parent.name,
        child=child.name,
        relative_position=rel_pos.tolist(),
        relative_orientation=rel_q.tolist(),
    )


def container_of(graph: SceneGraph, part: Part) -> Part | None:
    """The smallest part of another object whose AABB holds ``part``'s centre."""
    center = np.asarray(part.center)
    candidates = [
        b
        for b in graph.parts
        if b.object != part.object
        and _contains(b.box, center)
        and _volume(b.box) > _volume(part.box)
    ]
    return min(candidates, key=lambda b: _volume(b.box)) if candidates else None


def support_of(graph: SceneGraph, part: Part) -> Part | None:
    """The part whose geom top the part rests on (the highest such top), if any."""
    bottom = part.center[2] - part.half_extents[2]
    xy = np.asarray(part.center[:2])
    best, best_top = None, -np.inf
    for b in graph.parts:
        if b.object == part.object:
            continue
        for g in b.geoms:
            top = g.upper[2]
            over = np.all(xy >= g.lower[:2]) and np.all(xy <= g.upper[:2])
            if over and abs(bottom - top) <= ON_TOLERANCE and top > best_top:
                best, best_top = b, top
    return best


def _beside(a: Part, b: Part) -> bool:
    gap = np.maximum(0.0, np.maximum(a.box.lower - b.box.upper, b.box.lower - a.box.upper))
    return bool(gap[2] == 0.0 and np.hypot(gap[0], gap[1]) < BESIDE_GAP)


def spatial_relations(graph: SceneGraph) -> list[SpatialRelation]:
    """IN, ON and BESIDE relations of every movable part that the gripper is not holding."""
    held = graph.fact(GRIPPER, "holding")
    movable = [p for p in graph.parts if p.movable and p.name != held]
    out: list[SpatialRelation] = []
    for a in movable:
        if (box := container_of(graph, a)) is not None:
            out.append(_relation("in", box, a))
        if (support := support_of(graph, a)) is not None:
            out.append(_relation("on", support, a))
    for i, a in enumerate(movable):
        for b in movable[i + 1 :]:
            if _beside(a, b):
                out.append(_relation("beside", b, a))
    return out
