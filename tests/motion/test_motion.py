"""Motion planning: clearance around obstacles, clear failures, joint-aware pull paths."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from skilltransfer.library import LadybugStore, scene_from_mjcf
from skilltransfer.motion import (
    NoPathError,
    build_voxel_map,
    joint_path,
    make_trajectory,
    plan_path,
    pregrasp_point,
)

TABLE = "<body name='table'><geom type='box' size='.4 .4 .025' pos='0 0 -.025'/></body>"


def scene(tmp_path: Path, bodies: str):
    xml = tmp_path / "s.xml"
    xml.write_text(f"<mujoco><worldbody>{TABLE}{bodies}</worldbody></mujoco>")
    return scene_from_mjcf(xml)


def test_path_around_a_wall_keeps_the_safety_distance(tmp_path: Path) -> None:
    g = scene(
        tmp_path, "<body name='wall'><geom type='box' size='.02 .25 .2' pos='0 0 .2'/></body>"
    )
    vmap = build_voxel_map(g, 0.01, gripper_radius=0.02)
    path = plan_path(vmap, [-0.2, 0.0, 0.1], [0.2, 0.0, 0.1], delta=0.05)
    assert path.min_clearance_m >= 0.05 - 1e-9
    assert path.collision_loss == 0.0
    assert path.length_m > 0.4 + 0.1  # it had to go round
    # the smoothed, timed trajectory keeps it too
    traj = make_trajectory(path.waypoints, vmap, required=0.05)
    assert float(vmap.clearance(traj.points).min()) >= 0.05 - 1e-6
    speeds = np.linalg.norm(np.diff(traj.points, axis=0), axis=1) / np.diff(traj.times)
    assert speeds.max() <= 0.15 + 1e-6 and traj.times[0] == 0.0


def test_collision_loss_is_zero_on_an_open_path(tmp_path: Path) -> None:
    g = scene(
        tmp_path, "<body name='box'><geom type='box' size='.05 .05 .05' pos='.3 .3 .05'/></body>"
    )
    vmap = build_voxel_map(g, 0.01)
    path = plan_path(vmap, [-0.2, -0.2, 0.2], [0.1, -0.1, 0.25], delta=0.05)
    assert path.collision_loss == 0.0
    assert path.length_m == pytest.approx(np.linalg.norm([0.3, 0.1, 0.05]), rel=0.1)


def test_a_tight_gap_has_a_positive_collision_loss(tmp_path: Path) -> None:
    walls = "".join(
        f"<body name='w{k}'><geom type='box' size='.2 .02 .3' pos='0 {y} .3'/></body>"
        for k, y in enumerate((0.08, -0.08))
    )
    g = scene(tmp_path, walls)
    vmap = build_voxel_map(
        g,
        0.01,
        gripper_radius=0.02,
        bounds=(np.array([-0.3, -0.1, 0.0]), np.array([0.3, 0.1, 0.2])),
    )
    path = plan_path(vmap, [-0.25, 0, 0.1], [0.25, 0, 0.1], delta=0.1)
    assert path.collision_loss > 0 and path.min_clearance_m < 0.1


def test_no_path_errors_name_the_part(tmp_path: Path) -> None:
    box = (
        "<body name='crate'><geom type='box' size='.1 .1 .01' pos='0 0 .01'/>"
        "<geom type='box' size='.1 .1 .01' pos='0 0 .3'/>"
        "<geom type='box' size='.01 .1 .15' pos='.1 0 .15'/>"
        "<geom type='box' size='.01 .1 .15' pos='-.1 0 .15'/>"
        "<geom type='box' size='.1 .01 .15' pos='0 .1 .15'/>"
        "<geom type='box' size='.1 .01 .15' pos='0 -.1 .15'/></body>"
    )
    g = scene(tmp_path, box)
    vmap = build_voxel_map(g, 0.01, gripper_radius=0.02)
    with pytest.raises(NoPathError, match=r"goal .* is inside part 'crate'"):
        plan_path(vmap, [-0.3, 0, 0.2], [0.1, 0.0, 0.2])
    with pytest.raises(NoPathError, match=r"enclosed .*'crate'"):
        plan_path(vmap, [0.0, 0.0, 0.15], [-0.3, 0.0, 0.2])


def test_hinge_pull_stays_on_its_arc(library: LadybugStore) -> None:
    req = library.require("door_cabinet", "pull", "gripper", "door_handle")
    path = joint_path(req)
    anchor, axis = np.asarray(req.joint.anchor), np.asarray(req.joint.axis)
    rel = path - anchor
    radial = np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)
    assert np.ptp(radial) < 0.005
    assert np.ptp(rel @ axis) < 1e-9  # no motion along the hinge axis
    swept = np.arctan2(rel[-1, 1], rel[-1, 0]) - np.arctan2(rel[0, 1], rel[0, 0])
    assert np.remainder(swept, 2 * np.pi) - 2 * np.pi == pytest.approx(-1.6, abs=1e-6)
    assert np.all(np.linalg.norm(np.diff(path, axis=0), axis=1) <= 0.0101)


def test_slide_pull_stays_on_its_axis(library: LadybugStore) -> None:
    req = library.require("drawer_cabinet", "pull", "gripper", "drawer_handle")
    path = joint_path(req)
    d = path - path[0]
    axis = np.asarray(req.joint.axis)
    off_axis = np.linalg.norm(d - np.outer(d @ axis, axis), axis=1)
    assert off_axis.max() < 1e-9
    assert d[-1] @ axis == pytest.approx(0.24)


def test_pregrasp_is_in_front_of_the_handle_and_reachable(library: LadybugStore) -> None:
    for scene_name, handle in (
        ("drawer_cabinet", "drawer_handle"),
        ("door_cabinet", "door_handle"),
    ):
        req = library.require(scene_name, "approach", "gripper", handle)
        pre = pregrasp_point(req, standoff=0.1)
        assert pre[0] < req.target_part.center[0] - 0.05  # on the robot's side
        graph = library.get_scene(scene_name)
        vmap = build_voxel_map(graph, 0.01, exclude=(handle,))
        path = plan_path(vmap, [-0.3, 0.0, 0.3], pre, delta=0.03)
        assert path.min_clearance_m >= vmap.gripper_radius


def test_motion_cli_json_and_error(library: LadybugStore) -> None:
    library.close()
    db = str(library.directory)
    cli = [
        sys.executable,
        "-m",
        "skilltransfer.cli",
        "motion",
        "plan",
        "--db",
        db,
        "--scene",
        "door_cabinet",
        "--start",
        "-0.3",
        "0",
        "0.3",
    ]
    out = subprocess.run(
        [*cli, "--goal", "-0.2", "0", "0.05", "--json"], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data) == {
        "waypoints",
        "length_m",
        "min_clearance_m",
        "collision_loss",
        "planning_ms",
        "voxels",
    }
    assert data["min_clearance_m"] >= 0.05 - 1e-6
    bad = subprocess.run(
        [*cli, "--goal", "0.12", "0", "0.01", "--json"], capture_output=True, text=True, timeout=120
    )
    assert bad.returncode == 2 and "inside part 'cabinet'" in bad.stderr
