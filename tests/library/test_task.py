"""Task files: schema, aliases, and clear errors for bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

from skilltransfer.library import (
    LadybugStore,
    TaskFileError,
    check_task,
    default_vocabulary,
    load_task_file,
    scene_from_mjcf,
)


def test_reference_task_loads_with_yaml_on_as_a_relation(task_file: Path) -> None:
    task = load_task_file(task_file)
    assert task.scene == "drawer_cabinet" and len(task.subtasks) == 10
    assert ("cup_1", "on", "table") in task.subtasks[6].obtain
    assert task.subtasks[6].parameters == {"at": [-0.15, -0.25]}


def test_aliases_resolve_to_the_vocabulary() -> None:
    vocab = default_vocabulary()
    assert vocab.resolve("move").name == "approach"
    assert vocab.resolve("Drop").name == "release"
    assert vocab.resolve("stack_on").name == "stack"
    assert {"approach", "grasp", "pull", "release", "pick", "place", "stack"} <= set(vocab.names())


def _write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "task.yaml"
    path.write_text("name: t\nscene: drawer_cabinet\ntarget: cabinet\n" + body)
    return path


CASES = {
    "wrong_type": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle, require: 5}]",
        "field subtasks.0.require",
    ),
    "short_state": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle, "
        "require: [[gripper, holding]]}]",
        "field subtasks.0.require.0",
    ),
    "extra_field": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle, speed: 3}]",
        "subtasks.0.speed",
    ),
    "no_subtasks": ("subtasks: []", "field subtasks"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_schema_errors_name_the_file_and_field(tmp_path: Path, case: str) -> None:
    body, expected = CASES[case]
    path = _write(tmp_path, body)
    with pytest.raises(TaskFileError, match=expected) as info:
        load_task_file(path)
    assert str(path) in str(info.value)


def test_not_yaml(tmp_path: Path) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("name: [unclosed\n")
    with pytest.raises(TaskFileError, match="not valid YAML"):
        load_task_file(path)


SCENE_CASES = {
    "unknown_part": (
        "subtasks: [{action: grasp, actor: gripper, target: knob}]",
        "subtasks.0.target: scene 'drawer_cabinet' has no part 'knob'",
    ),
    "unknown_action": (
        "subtasks: [{action: teleport, actor: gripper, target: drawer}]",
        "subtasks.0.action: unknown action 'teleport'",
    ),
    "unknown_relation": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle, "
        "require: [[gripper, likes, drawer]]}]",
        "unknown relation 'likes'",
    ),
    "state_part": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle, "
        "obtain: [[mug, on, table]]}]",
        "obtain.0: scene 'drawer_cabinet' has no part",
    ),
    "pull_a_cup": (
        "subtasks: [{action: pull, actor: gripper, target: cup_1}]",
        "has no joint and is not attached to a jointed body",
    ),
    "bad_target": (
        "subtasks: [{action: pull, actor: gripper, target: drawer_handle}]\ntarget_x: 1",
        "target_x",
    ),
}


@pytest.mark.parametrize("case", sorted(SCENE_CASES))
def test_task_checked_against_scene(tmp_path: Path, drawer_xml: Path, case: str) -> None:
    body, expected = SCENE_CASES[case]
    path = _write(tmp_path, body)
    with pytest.raises(TaskFileError, match=expected):
        check_task(load_task_file(path), scene_from_mjcf(drawer_xml), where=str(path))


def test_bad_task_leaves_library_unchanged(library: LadybugStore, tmp_path: Path) -> None:
    before = library.export_cypher()
    path = _write(tmp_path, "subtasks: [{action: grasp, actor: gripper, target: knob}]")
    with pytest.raises(TaskFileError):
        library.put_task(load_task_file(path), where=str(path))
    assert library.export_cypher() == before
