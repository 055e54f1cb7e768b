"""Rotations and poses, in the project's one convention.

Quaternions are **w-x-y-z** (scalar first, as in MuJoCo), unit norm, as numpy arrays or lists of
four floats. Positions are metres in the world frame unless a name says otherwise. Conversions go
through :class:`scipy.spatial.transform.Rotation` with ``scalar_first=True``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

Quat = Sequence[float]
Vec3 = Sequence[float]


def rotation(quat_wxyz: Quat) -> Rotation:
    """The scipy rotation of a w-x-y-z quaternion."""
    return Rotation.from_quat(np.asarray(quat_wxyz, dtype=float), scalar_first=True)


def quat(rot: Rotation) -> np.ndarray:
    """The w-x-y-z quaternion of a rotation, with w >= 0."""
    q = rot.as_quat(scalar_first=True)
    return -q if q[0] < 0 else q


def quat_multiply(a: Quat, b: Quat) -> np.ndarray:
    """Hamilton product a * b (apply b first, then a), w-x-y-z."""
    return quat(rotation(a) * rotation(b))


def quat_inverse(q: Quat) -> np.ndarray:
    """Inverse (conjugate) of a unit w-x-y-z quaternion."""
    return quat(rotation(q).inv())


def relative_pose(
    parent_pos: Vec3, parent_quat: Quat, child_pos: Vec3, child_quat: Quat
) -> tuple[np.ndarray, np.ndarray]:
    """Pose of the child expressed in the parent's frame: (position m, w-x-y-z quaternion)."""
    r_parent = rotation(parent_quat)
    rel_pos = r_parent.inv().apply(np.asarray(child_pos, float) - np.asarray(parent_pos, float))
    rel_quat = quat(r_parent.inv() * rotation(child_quat))
    return rel_pos, rel_quat


def rotate_about_axis(points: np.ndarray, axis: Vec3, anchor: Vec3, angle: float) -> np.ndarray:
    """Rotate world points (N x 3, m) by ``angle`` rad about the line through anchor along axis."""
    rot = Rotation.from_rotvec(np.asarray(axis, float) / np.linalg.norm(axis) * angle)
    anchor = np.asarray(anchor, float)
    return rot.apply(np.atleast_2d(points) - anchor) + anchor
