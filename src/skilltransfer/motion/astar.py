"""A* on the voxel map (26-connected), minimising path length plus the paper's collision loss.

Cost of a path through voxel centres p_i: sum of segment lengths (m) + ``weight`` * sum_i
max(0, delta - d(p_i))^2, with d the distance to the nearest obstacle (m) and delta the safety
distance (m). The heuristic is the straight-line distance to the goal (admissible).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import numpy as np

from skilltransfer.motion._astar_core import astar_core
from skilltransfer.motion.errors import NoPathError
from skilltransfer.motion.voxels import VoxelMap


@dataclass
class Path:
    waypoints: np.ndarray
    """N x 3 points, scene frame, m (start and goal exact, voxel centres between)."""
    length_m: float
    min_clearance_m: float
    collision_loss: float
    planning_ms: float
    expanded: int


def collision_loss(vmap: VoxelMap, points: np.ndarray, delta: float) -> float:
    """L = sum_i max(0, delta - d(p_i))^2 over the points (m^2)."""
    d = vmap.clearance(points)
    return float(np.sum(np.maximum(0.0, delta - d) ** 2))


def path_metrics(vmap: VoxelMap, points: np.ndarray, delta: float) -> tuple[float, float, float]:
    """(length m, min clearance m, collision loss) of a path, both over its waypoints p_i."""
    length = float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))
    return length, float(vmap.clearance(points).min()), collision_loss(vmap, points, delta)


def shortcut(vmap: VoxelMap, points: np.ndarray, required: float) -> np.ndarray:
    """Replace runs of waypoints by straight segments that keep ``required`` clearance (m) at
    every half-voxel sample; the samples checked become the new waypoints."""
    out, i = [points[0]], 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1:
            seg = densify(points[[i, j]], vmap.resolution / 2)
            if float(vmap.clearance(seg).min()) >= required:
                out.extend(seg[1:])
                break
            j -= 1
        else:
            out.append(points[i + 1])  # no shortcut: keep the next voxel centre
            j = i + 1
        i = j
    return np.asarray(out)


def densify(points: np.ndarray, step: float) -> np.ndarray:
    out = [points[0]]
    for a, b in itertools.pairwise(points):
        n = max(int(np.ceil(np.linalg.norm(b - a) / step)), 1)
        out.extend(a + (b - a) * t for t in np.linspace(0, 1, n + 1)[1:])
    return np.asarray(out)


def plan_path(
    vmap: VoxelMap,
    start,
    goal,
    delta: float = 0.05,
    weight: float = 1000.0,
    max_expansions: int = 2_000_000,
) -> Path:
    """The A* path from ``start`` to ``goal`` (m, scene frame); raises :class:`NoPathError`."""
    t0 = time.perf_counter()
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    for what, p in (("start", start), ("goal", goal)):
        if not vmap.inside(p):
            raise NoPathError(f"{what} {np.round(p, 3).tolist()} is outside the voxel map")
        part = vmap.blocking_part(p)
        if part is not None:
            raise NoPathError(
                f"{what} {np.round(p, 3).tolist()} is inside part {part!r} "
                f"(with the gripper radius {vmap.gripper_radius} m)"
            )
    shape = np.asarray(vmap.shape)
    strides = np.array([shape[1] * shape[2], shape[2], 1])
    passable = np.ascontiguousarray((vmap.distance >= vmap.gripper_radius).ravel())
    penalty = np.ascontiguousarray((weight * np.maximum(0.0, delta - vmap.distance) ** 2).ravel())
    s_id = int(np.asarray(vmap.index(start)) @ strides)
    g_id = int(np.asarray(vmap.index(goal)) @ strides)
    parent, expanded, reached = astar_core(
        passable,
        penalty,
        int(shape[0]),
        int(shape[1]),
        int(shape[2]),
        s_id,
        g_id,
        vmap.resolution,
        max_expansions,
    )
    if not reached:
        if expanded > max_expansions:
            raise NoPathError(f"search gave up after {max_expansions} expansions")
        near = vmap.nearest_part(start)
        raise NoPathError(
            f"no collision-free path from {np.round(start, 3).tolist()} to "
            f"{np.round(goal, 3).tolist()}: enclosed"
            + (f" (nearest part {near!r})" if near else "")
        )
    res = vmap.resolution
    chain = []
    node = g_id
    while node != -1:
        chain.append(node)
        node = parent[node]
    chain.reverse()
    cells = np.array([[n // strides[0], (n // strides[1]) % shape[1], n % shape[2]] for n in chain])
    pts = vmap.origin + cells * res
    pts[0], pts[-1] = start, goal
    raw_clearance = float(vmap.clearance(pts).min())
    pts = shortcut(vmap, pts, min(delta, raw_clearance))
    length, clearance, loss = path_metrics(vmap, pts, delta)
    return Path(pts, length, clearance, loss, 1000 * (time.perf_counter() - t0), expanded)
