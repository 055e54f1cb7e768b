"""The plan validator: symbolic execution on the state graph catches unexecutable plans."""

from __future__ import annotations

from pathlib import Path

import pytest

from skilltransfer.library import Subtask, load_task_file, scene_from_mjcf
from skilltransfer.task import Plan, validate_plan


@pytest.fixture
def drawer(drawer_xml: Path):
    return scene_from_mjcf(drawer_xml)


def S(action: str, actor: str, target: str, **kw) -> Subtask:
    return Subtask(action=action, actor=actor, target=target, **kw)


def plan(*subtasks: Subtask, target: str | None = "cabinet") -> Plan:
    return Plan(task="t", scene="drawer_cabinet", target=target, subtasks=list(subtasks))


OPEN = [
    S("approach", "gripper", "drawer_handle"),
    S("grasp", "gripper", "drawer_handle"),
    S("pull", "gripper", "drawer_handle"),
    S("release", "gripper", "drawer_handle"),
]


def test_accepts_the_shipped_reference_plan(drawer, task_file: Path) -> None:
    ref = load_task_file(task_file)
    result = validate_plan(plan(*ref.subtasks), drawer)
    assert result.valid, result.violations
    assert result.final_scene.joints()[0].open_fraction == pytest.approx(1.0)


def test_rejects_a_hallucinated_part(drawer) -> None:
    result = validate_plan(plan(S("approach", "gripper", "drawer_knob")), drawer)
    assert not result.valid
    assert result.violations[0].order == 0
    assert "unknown part 'drawer_knob'" in result.violations[0].reason


def test_rejects_a_pull_before_a_grasp(drawer) -> None:
    result = validate_plan(
        plan(S("approach", "gripper", "drawer_handle"), S("pull", "gripper", "drawer_handle")),
        drawer,
    )
    assert [v.order for v in result.violations] == [1]
    assert "Require not met" in result.violations[0].reason
    assert "holding" in result.violations[0].reason


def test_rejects_a_pull_on_a_cup(drawer) -> None:
    result = validate_plan(
        plan(S("approach", "gripper", "cup_1"), S("pull", "gripper", "cup_1")), drawer
    )
    assert result.violations[0].order == 1
    assert "no joint and is not attached to a jointed body" in result.violations[0].reason


def test_rejects_holding_two_things(drawer) -> None:
    take = [
        *OPEN,
        S("approach", "gripper", "cup_1"),
        S("pick", "gripper", "cup_1"),
        S("approach", "gripper", "cup_2"),
        S("pick", "gripper", "cup_2"),
    ]
    result = validate_plan(plan(*take), drawer)
    assert [v.order for v in result.violations] == [7]
    assert "(gripper, holding, none)" in result.violations[0].reason
    assert "cup_1" in result.violations[0].reason


def test_rejects_unknown_action_and_part_of_another_object(drawer) -> None:
    result = validate_plan(plan(S("teleport", "gripper", "cup_1")), drawer)
    assert "unknown action 'teleport'" in result.violations[0].reason
    result = validate_plan(plan(*OPEN, target="cup_1"), drawer)
    assert "not of the target object 'cup_1'" in result.violations[0].reason


def test_require_of_the_plan_itself_is_checked(drawer) -> None:
    early = S("approach", "gripper", "cup_1", require=[("drawer", "joint_position", "open")])
    result = validate_plan(plan(early), drawer)
    assert "(drawer, joint_position, open)" in result.violations[0].reason
