"""Top-down grasps of free objects, chosen on the voxel map (scene frame, m; angles rad).

A parallel gripper pointing down closes along a horizontal direction c(theta) = (cos theta,
sin theta, 0). Its shape is a *footprint*: points (u, v, z_lo, z_hi), u along the closing
direction and v across it (m from the grasp centre), each a vertical segment from z_lo to z_hi
above the end-effector site. On the way down from ``sweep_height`` above the grasp, every
segment sweeps down to its grasp height. The grasp keeps the closing direction whose footprint
stays farthest from every other part (the target itself is not an obstacle), so a neighbouring
cup or a drawer wall is not hit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from skilltransfer.library.scene import SceneGraph
from skilltransfer.motion.errors import MotionError
from skilltransfer.motion.voxels import build_voxel_map


@dataclass
class TopDownGrasp:
    center: np.ndarray
    """Grasp point (the target's centre), m."""
    closing: np.ndarray
    """Unit horizontal closing direction of the fingers."""
    clearance: float
    """Smallest distance from the swept finger segments to another part, m."""


Footprint = list[tuple[float, float, float, float]]
"""(u, v, z_lo, z_hi) in m: along the closing direction, across it, and a height range."""

FINGERS_ONLY: Footprint = [(0.075, 0.0, 0.0, 0.1), (-0.075, 0.0, 0.0, 0.1)]


def top_down_grasp(
    graph: SceneGraph,
    target: str,
    footprint: Footprint = FINGERS_ONLY,
    min_clearance: float = 0.015,
    sweep_height: float = 0.25,
    candidates: int = 12,
    resolution: float = 0.01,
    preferred: np.ndarray | None = None,
    ample: float = 0.03,
) -> TopDownGrasp:
    """The closing direction with the most clearance, where clearance beyond ``ample`` (m)
    counts as ``ample`` and ties go to the direction nearest ``preferred``; raises
    :class:`MotionError` naming the nearest part when even that one keeps less than
    ``min_clearance`` (m) between the footprint's points and another part."""
    part = graph.part(target)
    center = np.asarray(part.center, float)
    vmap = build_voxel_map(graph, resolution=resolution, gripper_radius=0.0, exclude=(target,))
    shape = np.array(
        [
            (u, v, z)
            for u, v, lo, hi in footprint
            for z in np.arange(lo, hi + sweep_height + 1e-9, resolution)
        ]
    )
    best: TopDownGrasp | None = None
    best_key = (-np.inf, -np.inf)
    worst_part = None
    for theta in np.arange(candidates) * np.pi / candidates:  # the fingers are symmetric
        closing = np.array([np.cos(theta), np.sin(theta), 0.0])
        across = np.array([-closing[1], closing[0], 0.0])
        fingers = (
            center + np.outer(shape[:, 0], closing) + np.outer(shape[:, 1], across)
        ) + np.outer(shape[:, 2], [0.0, 0.0, 1.0])
        clear = vmap.clearance(fingers)
        clearance = float(clear.min())
        align = abs(float(np.dot(closing, preferred))) if preferred is not None else 0.0
        key = (min(clearance, ample), align)
        if key > best_key:
            best_key, best = key, TopDownGrasp(center, closing, clearance)
            worst_part = vmap.nearest_part(fingers[int(np.argmin(clear))])
    assert best is not None
    if best.clearance < min_clearance:
        raise MotionError(
            f"no collision-free top-down grasp of {target!r}: the fingers come within "
            f"{best.clearance:.3f} m of {worst_part!r}"
        )
    return best
