"""Start and goal points from the library's Require answers (scene frame, m).

- approach: a pre-grasp point in front of the handle's bar, along its outward direction (from
  the jointed body towards the handle);
- pull: the handle moved by the joint to its open end: along the axis for a slide, along the arc
  about the axis through the anchor for a hinge (constant radius, not a chord).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from skilltransfer.library.require import RequireResult
from skilltransfer.motion.errors import MotionError


def grasp_point(req: RequireResult) -> np.ndarray:
    """The centre of the target part's geom that sticks out most (the handle's bar)."""
    part = req.target_part
    if not part.geoms:
        return np.asarray(part.center, float)
    outward = outward_direction(req)
    return np.asarray(max(part.geoms, key=lambda g: float(np.dot(g.center, outward))).center)


def outward_direction(req: RequireResult) -> np.ndarray:
    """Horizontal unit vector from the jointed body towards the handle (or -x, the robot side)."""
    if req.joint is None:
        return np.array([-1.0, 0.0, 0.0])
    rel = np.asarray(req.target_part.center) - np.asarray(req.joint.anchor)
    if req.joint.joint_type == "hinge":  # radial direction off the hinge is along the door,
        axis = np.asarray(req.joint.axis)  # the outward normal is perpendicular to it
        radial = rel - axis * np.dot(rel, axis)
        normal = np.cross(axis, radial)
        sign = np.sign(np.dot(normal, [-1.0, 0.0, 0.0])) or 1.0  # the robot stands at -x
        out = normal * sign
    else:  # a slide opens towards the outside
        out = np.asarray(req.joint.axis) * np.sign(
            req.joint.open_position - req.joint.closed_position
        )
    out = np.asarray(out, float)
    out[2] = 0.0
    norm = np.linalg.norm(out)
    return out / norm if norm > 0 else np.array([-1.0, 0.0, 0.0])


def pregrasp_point(req: RequireResult, standoff: float = 0.1) -> np.ndarray:
    return grasp_point(req) + standoff * outward_direction(req)


def joint_path(
    req: RequireResult, start: np.ndarray | None = None, step: float = 0.01
) -> np.ndarray:
    """Waypoints of the handle from its current position to the joint's open end."""
    if req.joint is None:
        raise MotionError(f"{req.target!r} has no joint and is not attached to a jointed body")
    j = req.joint
    p0 = grasp_point(req) if start is None else np.asarray(start, float)
    axis = np.asarray(j.axis, float) / np.linalg.norm(j.axis)
    travel = j.open_position - j.position
    if j.joint_type == "slide":
        n = max(int(np.ceil(abs(travel) / step)), 1)
        return np.array([p0 + axis * travel * t for t in np.linspace(0, 1, n + 1)])
    anchor = np.asarray(j.anchor, float)
    radius = np.linalg.norm((p0 - anchor) - axis * np.dot(p0 - anchor, axis))
    n = max(int(np.ceil(abs(travel) * max(radius, 1e-6) / step)), 1)
    return np.array(
        [
            Rotation.from_rotvec(axis * travel * t).apply(p0 - anchor) + anchor
            for t in np.linspace(0, 1, n + 1)
        ]
    )
