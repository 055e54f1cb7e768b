"""Object pose from the tactile contour, and the end-effector correction (paper Sec. III-C).

Quaternions are w-x-y-z (:mod:`skilltransfer.frames`). Frames: the *sensor* frame has x along the
image's +x, y along the image's +y (down) and z = x cross y, pointing from the gel into the
object. ``q1`` is the object in the sensor frame, ``q2`` the sensor in the end-effector frame,
``q3`` the end effector in the world; then ``q_w = q3 * q2 * q1`` and ``q_e = q_t * q_w^-1``.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

from skilltransfer.frames import Quat, quat, quat_inverse, quat_multiply


def in_plane_rotation(angle_deg: float, reference_deg: float = 0.0) -> np.ndarray:
    """q1: the rotation about the sensor z axis taking the reference line direction to the seen one.

    Line directions are defined modulo 180 degrees; the smallest rotation is returned.
    """
    delta = (angle_deg - reference_deg + 90.0) % 180.0 - 90.0
    return quat(Rotation.from_rotvec([0.0, 0.0, math.radians(delta)]))


def object_in_world(q1: Quat, q2: Quat, q3: Quat) -> np.ndarray:
    """q_w = q3 * q2 * q1."""
    return quat_multiply(q3, quat_multiply(q2, q1))


def correction(q_target: Quat, q_world: Quat) -> np.ndarray:
    """q_e = q_t * q_w^-1: the world-frame rotation that brings the object to its target."""
    return quat_multiply(q_target, quat_inverse(q_world))
