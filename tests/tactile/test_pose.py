"""Pose composition and correction: q_w = q3 q2 q1, q_e = q_t q_w^-1 (w-x-y-z)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from skilltransfer.frames import quat_multiply, rotation
from skilltransfer.tactile import correction, in_plane_rotation, object_in_world


def _random_quat(seed: int) -> np.ndarray:
    return Rotation.random(random_state=seed).as_quat(scalar_first=True)


def test_correction_applied_to_world_pose_gives_target() -> None:
    for seed in range(20):
        q1, q2, q3, qt = (_random_quat(seed * 4 + k) for k in range(4))
        qw = object_in_world(q1, q2, q3)
        qe = correction(qt, qw)
        assert rotation(quat_multiply(qe, qw)).approx_equal(rotation(qt), atol=1e-9)


def test_world_pose_is_the_composition_of_matrices() -> None:
    q1, q2, q3 = _random_quat(1), _random_quat(2), _random_quat(3)
    m = rotation(q3).as_matrix() @ rotation(q2).as_matrix() @ rotation(q1).as_matrix()
    assert np.allclose(rotation(object_in_world(q1, q2, q3)).as_matrix(), m)


def test_in_plane_rotation_is_about_sensor_z_and_modulo_180() -> None:
    q = in_plane_rotation(90.0, 10.0)
    assert rotation(q).as_rotvec() == pytest.approx([0, 0, np.radians(80)])
    # a line at 170 deg is the same line as at -10 deg: the smallest rotation is taken
    assert rotation(in_plane_rotation(170.0, 0.0)).as_rotvec() == pytest.approx(
        [0, 0, np.radians(-10)]
    )
    assert q[0] >= 0  # w first, non-negative
