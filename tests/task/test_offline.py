"""The offline planner transfers the drawer plan to the door scene by analogy."""

from __future__ import annotations

from pathlib import Path

from skilltransfer.library import holds, load_task_file, scene_from_mjcf
from skilltransfer.task import OfflinePlanner, validate_plan


def test_drawer_reference_to_door_scene(drawer_xml: Path, door_xml: Path, task_file: Path) -> None:
    ref, door = scene_from_mjcf(drawer_xml), scene_from_mjcf(door_xml)
    plan = OfflinePlanner().plan(load_task_file(task_file), ref, door, "open the door ...")
    result = validate_plan(plan, door)
    assert result.valid, result.violations
    steps = [(s.action, s.actor, s.target) for s in result.plan.subtasks]
    assert steps[:4] == [
        ("approach", "gripper", "door_handle"),
        ("grasp", "gripper", "door_handle"),
        ("pull", "gripper", "door_handle"),
        ("release", "gripper", "door_handle"),
    ]
    pull = result.plan.subtasks[2]
    assert pull.primitives == ["swing_about_axis"]  # a hinge: swing, not a straight pull
    assert ("door", "joint_position", "open") in pull.obtain
    picked = [t for a, _, t in steps if a == "pick"]
    assert picked == ["cup_1", "cup_2", "cup_3"]  # every cup in the new scene
    assert steps[-1] == ("stack", "cup_3", "cup_2")
    final = result.final_scene
    assert holds(final, ("door", "joint_position", "open"))
    assert holds(final, ("cup_2", "on", "cup_1")) and holds(final, ("cup_3", "on", "cup_2"))
    assert plan.target == "cabinet"


def test_reference_scene_to_itself_reproduces_the_reference(
    drawer_xml: Path, task_file: Path
) -> None:
    ref = scene_from_mjcf(drawer_xml)
    task = load_task_file(task_file)
    plan = OfflinePlanner().plan(task, ref, ref, task.description)
    assert [(s.action, s.actor, s.target) for s in plan.subtasks] == [
        (s.action, s.actor, s.target) for s in task.subtasks
    ]
    assert plan.subtasks[2].primitives == []  # filled by the validator from the vocabulary
    assert validate_plan(plan, ref).plan.subtasks[2].primitives == ["pull_along_axis"]
