"""Scene graphs from MJCF: the shipped scenes compile, step, and give the right relations."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from skilltransfer.library import SceneFileError, category_from_name, scene_from_mjcf
from skilltransfer.library.paths import scenes_dir


@pytest.mark.parametrize("xml", sorted(scenes_dir().glob("*.xml")), ids=lambda p: p.stem)
def test_shipped_scene_compiles_and_steps_one_second(xml: Path) -> None:
    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    steps = round(1.0 / model.opt.timestep)
    for _ in range(steps):
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos))
    assert data.time == pytest.approx(1.0)
    # free bodies settle, they do not fall through their support
    for b in range(model.nbody):
        if model.body_jntnum[b] and model.jnt_type[model.body_jntadr[b]] == 0:
            assert data.xpos[b][2] > 0.0, model.body(b).name


def test_drawer_scene_has_slide_joint_with_axis_and_range(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    (joint,) = g.joints()
    assert (joint.parent, joint.child, joint.joint_type) == ("cabinet", "drawer", "slide")
    assert joint.axis == pytest.approx([-1.0, 0.0, 0.0])  # opens toward the robot (-x)
    assert joint.range == pytest.approx([0.0, 0.24])
    assert joint.closed_position == 0.0 and joint.open_position == pytest.approx(0.24)
    attach = [r for r in g.relations if r.type == "attach"]
    assert [(r.parent, r.child) for r in attach] == [("drawer", "drawer_handle")]
    assert g.joint_for("drawer_handle") == joint
    assert g.part("drawer_handle").category == "handle"
    assert g.part("drawer_handle").object == "cabinet"


def test_door_scene_has_hinge_about_z(door_xml: Path) -> None:
    g = scene_from_mjcf(door_xml)
    (joint,) = g.joints()
    assert joint.joint_type == "hinge" and joint.child == "door"
    assert joint.axis == pytest.approx([0.0, 0.0, 1.0])
    assert joint.range == pytest.approx([-1.6, 0.0])
    assert joint.open_position == pytest.approx(-1.6)
    assert g.joint_for("door_handle") == joint


def test_cups_are_in_their_containers(drawer_xml: Path, door_xml: Path) -> None:
    drawer, door = scene_from_mjcf(drawer_xml), scene_from_mjcf(door_xml)
    assert {(r.parent, r.child) for r in drawer.spatial("in")} == {
        ("drawer", "cup_1"),
        ("drawer", "cup_2"),
    }
    cups = [p.name for p in door.parts if p.category == "cup"]
    assert len(cups) == 3
    assert {(r.parent, r.child) for r in door.spatial("in")} == {("cabinet", c) for c in cups}
    assert all(p.movable for p in door.parts if p.category == "cup")


def test_part_geometry_and_relative_pose(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    cup = g.part("cup_1")
    assert cup.position == pytest.approx([0.30, -0.08, 0.0715])
    assert cup.orientation == pytest.approx([1, 0, 0, 0])
    assert cup.half_extents[2] == pytest.approx(0.04)
    assert cup.mass == pytest.approx(0.12)
    rel = next(r for r in g.spatial("in") if r.child == "cup_1")
    assert rel.relative_position == pytest.approx(
        np.subtract(cup.position, g.part("drawer").position)
    )


def test_category_rule_and_override(tmp_path: Path) -> None:
    assert category_from_name("door_handle") == "handle"
    assert category_from_name("cup_2") == "cup"
    assert category_from_name("Shelf3") == "shelf"
    xml = tmp_path / "s.xml"
    xml.write_text("""<mujoco><custom><text name="category:box_1" data="Crate"/></custom>
      <worldbody><body name="box_1"><freejoint/><geom type="box" size=".05 .05 .05"/></body>
      <body name="lid_thing"><geom type="box" size=".05 .05 .01" pos="0 0 .3"/></body>
      </worldbody></mujoco>""")
    g = scene_from_mjcf(xml)
    assert g.part("box_1").category == "crate"
    assert g.part("lid_thing").category == "thing"


def test_rotated_hinge_axis_is_in_world_frame(tmp_path: Path) -> None:
    xml = tmp_path / "rot.xml"
    xml.write_text("""<mujoco><worldbody>
      <body name="base" euler="0 0 90"><geom type="box" size=".1 .1 .1"/>
        <body name="flap" pos="0 0 .2"><joint type="hinge" axis="1 0 0" range="0 1"/>
          <geom type="box" size=".1 .01 .1"/></body></body></worldbody></mujoco>""")
    (joint,) = scene_from_mjcf(xml).joints()
    assert joint.axis == pytest.approx([0.0, 1.0, 0.0], abs=1e-9)


BAD_SCENES = {
    "malformed": ("<mujoco><worldbody><body name='a'>", "MuJoCo rejected"),
    "rejected": ("<mujoco><worldbody><geom type='box'/></worldbody></mujoco>", "MuJoCo rejected"),
    "unnamed": (
        "<mujoco><worldbody><body><geom type='box' size='.1 .1 .1'/></body></worldbody></mujoco>",
        "has no name",
    ),
    "ball": (
        "<mujoco><worldbody><body name='b'><joint type='ball'/><geom size='.1'/></body>"
        "</worldbody></mujoco>",
        "ball joint",
    ),
    "no_range": (
        "<mujoco><worldbody><body name='b'><geom size='.1'/><body name='c'>"
        "<joint type='slide'/><geom size='.1'/></body></body></worldbody></mujoco>",
        "has no range",
    ),
    "gripper": (
        "<mujoco><worldbody><body name='gripper'><geom size='.1'/></body></worldbody></mujoco>",
        "reserved",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_SCENES))
def test_bad_scene_gives_clear_error(tmp_path: Path, case: str) -> None:
    text, expected = BAD_SCENES[case]
    xml = tmp_path / f"{case}.xml"
    xml.write_text(text)
    with pytest.raises(SceneFileError, match=expected) as info:
        scene_from_mjcf(xml)
    assert str(xml) in str(info.value) and "\n" not in str(info.value)


def test_missing_scene_file(tmp_path: Path) -> None:
    with pytest.raises(SceneFileError, match="no such scene file"):
        scene_from_mjcf(tmp_path / "nope.xml")
