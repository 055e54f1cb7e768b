"""State semantics: Require evaluation and Obtain application on scene graphs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from skilltransfer.library import (
    Measurement,
    Pose,
    StateError,
    UnknownPartError,
    apply_obtain,
    holds,
    scene_from_mjcf,
    unmet,
)


def test_initial_facts_and_joint_states(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    assert holds(g, ("gripper", "state", "open"))
    assert holds(g, ("gripper", "holding", "none"))
    assert holds(g, ("drawer", "joint_position", "closed"))
    assert holds(g, ("drawer_handle", "joint_position", "closed"))  # via the attach edge
    assert not holds(g, ("drawer", "joint_position", "open"))
    assert unmet(g, [("cup_1", "in", "drawer"), ("cup_1", "on", "table")]) == [
        ("cup_1", "on", "table")
    ]


def test_hinge_open_moves_the_handle_on_its_arc(door_xml: Path) -> None:
    g = scene_from_mjcf(door_xml)
    joint = g.joints()[0]
    anchor = np.asarray(joint.anchor)
    before = np.asarray(g.part("door_handle").position)
    g2 = apply_obtain(g, [("door_handle", "joint_position", "open")])
    after = np.asarray(g2.part("door_handle").position)
    r0, r1 = np.linalg.norm((before - anchor)[:2]), np.linalg.norm((after - anchor)[:2])
    assert r1 == pytest.approx(r0, abs=1e-9)  # constant radius about the hinge
    ang = math.atan2(*(after - anchor)[1::-1]) - math.atan2(*(before - anchor)[1::-1])
    assert math.remainder(ang, 2 * math.pi) == pytest.approx(-1.6)
    assert after[0] < before[0]  # swung toward the robot
    assert holds(g2, ("door", "joint_position", "open"))
    assert g.part("door_handle").position == before.tolist()  # the input graph is unchanged
    # the cups in the cabinet did not move with the door
    assert g2.part("cup_1").position == g.part("cup_1").position


def test_pick_then_place_on_table_moves_cup_and_updates_relations(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    g = apply_obtain(g, [("gripper", "holding", "cup_1"), ("gripper", "state", "closed")])
    assert not holds(g, ("cup_1", "in", "drawer"))  # a held object rests nowhere
    g = apply_obtain(
        g, [("cup_1", "on", "table"), ("gripper", "holding", "none")], at=[-0.15, -0.25]
    )
    cup = g.part("cup_1")
    assert cup.center[:2] == pytest.approx([-0.15, -0.25])
    assert cup.center[2] - cup.half_extents[2] == pytest.approx(0.0)
    assert holds(g, ("cup_1", "on", "table")) and not holds(g, ("cup_1", "in", "drawer"))
    g = apply_obtain(g, [("cup_2", "on", "cup_1")])
    assert holds(g, ("cup_2", "on", "cup_1"))


def test_measured_pose_overrides_the_symbolic_one(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    pose = Pose(position=[-0.2, 0.3, 0.04], orientation=[1, 0, 0, 0])
    g2 = apply_obtain(
        g, [("cup_1", "on", "table")], measured=Measurement(part_poses={"cup_1": pose})
    )
    assert g2.part("cup_1").position == pytest.approx([-0.2, 0.3, 0.04])
    assert holds(g2, ("cup_1", "on", "table"))


def test_bad_states(drawer_xml: Path) -> None:
    g = scene_from_mjcf(drawer_xml)
    with pytest.raises(StateError, match="unknown relation"):
        holds(g, ("cup_1", "under", "table"))
    with pytest.raises(UnknownPartError, match="no part 'mug'"):
        holds(g, ("gripper", "holding", "mug"))
    with pytest.raises(StateError, match="has no joint"):
        holds(g, ("cup_1", "joint_position", "open"))
    with pytest.raises(StateError, match="open, closed or a number"):
        apply_obtain(g, [("drawer", "joint_position", "wide")])
