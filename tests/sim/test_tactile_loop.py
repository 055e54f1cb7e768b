"""The tactile correction in the loop: a rendered GelSight frame of the held cup measures its
in-hand rotation, and the end effector turns the cup back upright."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from skilltransfer.frames import quat, rotation
from skilltransfer.library import open_library, scene_from_mjcf
from skilltransfer.sim.primitives import Primitives
from skilltransfer.sim.scene_env import TABLE_TOP, make_scene_env
from skilltransfer.sim.tactile_loop import (
    TactileCorrector,
    sensor_in_eef,
    stripe_angle_in_image,
)

ONE_CUP = Path(__file__).parent / "data" / "one_cup.xml"


def _tilt_about(env, part: str, closing: np.ndarray) -> float:
    """Tilt (deg) of the part's axis about the fingers' closing axis: what the pad's image shows
    (a tilt towards a pad moves the stripes out of the image plane and is not seen)."""
    axis = rotation(env.part_pose(part)[1]).apply([0.0, 0.0, 1.0])
    across = np.cross(closing, [0.0, 0.0, 1.0])
    return float(np.degrees(np.arctan2(abs(axis @ across), axis[2])))


def test_an_upright_cup_under_a_downward_gripper_shows_stripes_along_the_image_x() -> None:
    down = Rotation.from_euler("x", 180, degrees=True)
    closing = np.array([0.0, 1.0, 0.0])
    sensor = down * sensor_in_eef(down, closing)
    assert stripe_angle_in_image(np.array([0.0, 0.0, -1.0]), sensor) == pytest.approx(0.0, abs=1e-9)
    tilted = Rotation.from_rotvec(np.radians(10) * closing).apply([0.0, 0.0, -1.0])
    angle = stripe_angle_in_image(tilted, sensor)
    assert min(angle, 180 - angle) == pytest.approx(10.0, abs=1e-6)


def test_tactile_correction_turns_a_tilted_cup_upright(tmp_path: Path) -> None:
    with open_library(tmp_path / "lib") as lib:
        lib.put_scene(scene_from_mjcf(ONE_CUP))
        env = make_scene_env(ONE_CUP, seed=0)
        try:
            env.reset()
            prims = Primitives(env)
            assert prims.home().ok
            assert prims.approach(lib.require("one_cup", "approach", "gripper", "cup_1")).ok
            assert prims.pick(lib.require("one_cup", "pick", "gripper", "cup_1")).ok
            # an in-hand rotation: the cup turned 8 degrees about the closing axis through the
            # pads' centre, the gripper still pointing down
            eef, q = env.eef_pose()
            closing = rotation(q).apply(prims.down.inv().apply(prims.closing_at_start))
            turn = Rotation.from_rotvec(np.radians(8.0) * closing)
            pivot = eef + np.array([0.0, 0.0, 0.03])
            pos, q_cup = env.part_pose("cup_1")
            adr = env.free_qpos["cup_1"]
            env.sim.data.qpos[adr : adr + 3] = turn.apply(pos - pivot) + pivot + TABLE_TOP
            env.sim.data.qpos[adr + 3 : adr + 7] = quat(turn * rotation(q_cup))
            env.sim.forward()
            prims.rotate_held(Rotation.identity(), steps=20)  # hold still
            before = _tilt_about(env, "cup_1", closing)
            assert before > 6.0 and prims.touching("cup_1")
            reading = TactileCorrector(seed=0).correct(prims)
            assert reading is not None and reading.applied
            seen, truth = reading.measured_angle_deg, reading.true_angle_deg
            assert abs((seen - truth + 90) % 180 - 90) < 1.0  # measured from the frame
            assert abs(reading.correction_deg - before) < 2.0  # frame error + wrist tracking
            assert _tilt_about(env, "cup_1", closing) < 1.5 < before
            assert prims.touching("cup_1")
        finally:
            env.close()
