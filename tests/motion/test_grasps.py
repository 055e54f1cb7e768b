"""Top-down grasps: the fingers close along a nearby wall, ample room goes to the preferred
direction, and a cup with no room names the part in the way."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from skilltransfer.library import scene_from_mjcf
from skilltransfer.motion.errors import MotionError
from skilltransfer.motion.grasps import top_down_grasp

TABLE = "<body name='table'><geom type='box' size='.4 .4 .025' pos='0 0 -.025'/></body>"
CUP = (
    "<body name='cup' pos='0 0 .0405'><freejoint/>"
    "<geom type='cylinder' size='.03 .04' mass='.1'/></body>"
)


def scene(tmp_path: Path, bodies: str):
    xml = tmp_path / "s.xml"
    xml.write_text(f"<mujoco><worldbody>{TABLE}{CUP}{bodies}</worldbody></mujoco>")
    return scene_from_mjcf(xml)


def wall(name: str, x: float) -> str:
    """A wall across x (it runs along y), ``x`` m from the cup's centre."""
    return f"<body name='{name}'><geom type='box' size='.01 .2 .1' pos='{x} 0 .1'/></body>"


def test_fingers_close_along_a_wall_beside_the_cup(tmp_path: Path) -> None:
    grasp = top_down_grasp(scene(tmp_path, wall("wall", 0.05)), "cup")
    assert abs(grasp.closing[1]) > 0.95  # along y, parallel to the wall
    assert grasp.clearance >= 0.015


def test_ample_room_goes_to_the_preferred_direction(tmp_path: Path) -> None:
    g = scene(tmp_path, "")
    for preferred in ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]):
        grasp = top_down_grasp(g, "cup", preferred=np.array(preferred))
        assert abs(float(np.dot(grasp.closing, preferred))) == pytest.approx(1.0)


@pytest.mark.parametrize(("ample", "degrees"), [(0.03, 45), (0.02, 30), (0.016, 15)])
def test_below_ample_room_the_clearance_decides_not_the_preference(
    tmp_path: Path, ample: float, degrees: float
) -> None:
    # walls 9 cm from the cup's centre on both sides in x: closing at 0, 15, 30 and 45 degrees
    # from x leaves the fingers about 1.5, 1.8, 2.5 and 3.7 cm (on 1 cm voxels); the grasp
    # nearest the preferred x among those with ample room
    g = scene(tmp_path, wall("left", 0.1) + wall("right", -0.1))
    grasp = top_down_grasp(g, "cup", preferred=np.array([1.0, 0.0, 0.0]), ample=ample)
    assert abs(grasp.closing[0]) == pytest.approx(np.cos(np.deg2rad(degrees)))
    assert grasp.clearance >= ample


def test_no_room_names_the_part_in_the_way(tmp_path: Path) -> None:
    box = "<body name='crate'><geom type='box' size='.07 .07 .06' pos='0 0 .06'/></body>"
    with pytest.raises(MotionError, match="'crate'"):
        top_down_grasp(scene(tmp_path, box), "cup")
