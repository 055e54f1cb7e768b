"""Tactile correction in the loop (paper Sec. III-C): before a held object is stacked, a
simulated GelSight Mini on the left finger sees the object's vertical stripes, and the end
effector turns so that the object stands upright.

Frames (quaternions w-x-y-z):
- sensor: z along the pad normal into the object (the left finger's closing direction), x along
  the finger towards its tip (the gripper's pointing axis), y = z cross x; image x and y are the
  sensor's x and y (see :mod:`skilltransfer.tactile.pose`);
- object ("stripe frame"): x along the object's axis pointing down, z along the pad normal. An
  upright object held by a gripper pointing down has q1 = identity;
- q2 is the sensor in the end-effector frame (constant), q3 the end effector in the world.

The frame is rendered by taxim from a height map of the object's side at the stripe angle seen
from the simulated relative pose; the angle is then *measured* from the frame with the adaptive
contour extraction, never taken from the simulator.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import BaseModel
from scipy.spatial.transform import Rotation

from skilltransfer.frames import quat, rotation
from skilltransfer.tactile.contour import extract
from skilltransfer.tactile.pose import correction, in_plane_rotation, object_in_world
from skilltransfer.tactile.render import background, render
from skilltransfer.tactile.shapes import cup_contact

CUP = "cup"
MAX_CORRECTION_DEG = 30.0
"""Larger measured corrections are not applied (the frame is more likely wrong than the grasp)."""


class TactileReading(BaseModel):
    true_angle_deg: float
    """Stripe direction in the image from the simulated relative pose (ground truth)."""
    measured_angle_deg: float | None
    """Stripe direction found by the contour extraction."""
    correction_deg: float
    """Angle of the applied end-effector rotation q_e (0 when none was applied)."""
    applied: bool
    q_e: list[float]


def sensor_in_eef(down: Rotation, closing_world: np.ndarray) -> Rotation:
    """q2 from the start pose: gripper pointing down (world -z), left finger closing along
    ``-closing_world`` (towards the grasp centre)."""
    x_w = np.array([0.0, 0.0, -1.0])
    z_w = -np.asarray(closing_world, float)
    y_w = np.cross(z_w, x_w)
    sensor_world = Rotation.from_matrix(np.column_stack([x_w, y_w, z_w]))
    return down.inv() * sensor_world


def stripe_angle_in_image(axis_world: np.ndarray, sensor_world: Rotation) -> float:
    """Line direction (deg, [0, 180)) of an object axis seen in the sensor image."""
    a = sensor_world.inv().apply(axis_world)
    return math.degrees(math.atan2(a[1], a[0])) % 180.0


class TactileCorrector:
    """Measures the held object's in-hand rotation from a rendered frame and corrects the eef."""

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)
        self.reference = background()
        self.readings: list[TactileReading] = []

    def correct(self, prims) -> TactileReading | None:
        """Turn the gripper of ``prims`` so that the cup it holds is upright (None when it holds
        no part of category ``cup``: the rendered contact is a striped cup's side)."""
        if prims.held is None or prims.graph().part(prims.held).category != CUP:
            return None
        env = prims.env
        q2 = sensor_in_eef(prims.down, prims.closing_at_start)
        _, q_eef = env.eef_pose()
        q3 = rotation(q_eef)
        sensor_world = q3 * q2
        _, q_obj = env.part_pose(prims.held)
        axis = rotation(q_obj).apply([0.0, 0.0, -1.0])  # the object's axis, pointing down
        true_angle = stripe_angle_in_image(axis, sensor_world)
        shape = cup_contact(true_angle, self.rng)
        frame = render(shape.height_map, press_depth_mm=1.0, noise_std=2.0, rng=self.rng)
        contour = extract(frame, self.reference)
        measured = contour.dominant_angle_deg
        reading = TactileReading(
            true_angle_deg=true_angle,
            measured_angle_deg=measured,
            correction_deg=0.0,
            applied=False,
            q_e=[1.0, 0.0, 0.0, 0.0],
        )
        if measured is not None:
            q1 = in_plane_rotation(measured, reference_deg=0.0)
            q_w = object_in_world(q1, quat(q2), quat(q3))
            x_o = rotation(q_w).apply([1.0, 0.0, 0.0])  # the axis as the sensor sees it
            down = np.array([0.0, 0.0, -1.0])
            axis_turn = np.cross(x_o, down)
            s, c = np.linalg.norm(axis_turn), float(np.dot(x_o, down))
            upright = (
                Rotation.from_rotvec(axis_turn / s * math.atan2(s, c))
                if s > 1e-9
                else Rotation.identity()
            )
            q_t = quat(upright * rotation(q_w))
            q_e = correction(q_t, q_w)
            angle = math.degrees(rotation(q_e).magnitude())
            reading.correction_deg, reading.q_e = angle, list(map(float, q_e))
            if angle <= MAX_CORRECTION_DEG:
                prims.rotate_held(rotation(q_e))
                reading.applied = True
        self.readings.append(reading)
        return reading
