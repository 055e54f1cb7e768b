"""The ladybug store: Require queries, Obtain updates, Cypher round trip, transactions."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from skilltransfer.library import (
    LadybugStore,
    Measurement,
    NotFoundError,
    StoreError,
    open_library,
    scene_from_mjcf,
)
from skilltransfer.library import store as store_module


def test_require_returns_handle_pose_and_joint(library: LadybugStore) -> None:
    r = library.require("drawer_cabinet", "grasp", "gripper", "drawer_handle")
    assert r.target_part.name == "drawer_handle"
    assert r.target_part.position == pytest.approx([0.09, 0.0, 0.176])
    assert r.target_part.half_extents[1] > 0.05  # a bar along y
    assert r.joint is not None and r.joint.joint == "drawer_slide"
    assert r.joint.joint_type == "slide" and r.attached_to == "drawer"
    assert r.joint.axis == pytest.approx([-1, 0, 0])
    assert r.joint.range == pytest.approx([0.0, 0.24])
    assert r.actor_state == {"state": "open", "holding": "none"}
    assert ("gripper", "holding", "none") in r.require


def test_require_of_free_object_has_no_joint(library: LadybugStore) -> None:
    r = library.require("door_cabinet", "pick", "gripper", "cup_2")
    assert r.joint is None and r.target_part.movable


def test_require_unknown_part_and_scene(library: LadybugStore) -> None:
    with pytest.raises(NotFoundError, match="no part 'knob'"):
        library.require("drawer_cabinet", "grasp", "gripper", "knob")
    with pytest.raises(NotFoundError, match="no scene 'attic'"):
        library.require("attic", "grasp", "gripper", "knob")


def test_obtain_changes_what_the_next_require_sees(library: LadybugStore) -> None:
    before = library.require("drawer_cabinet", "pull", "gripper", "drawer_handle")
    library.obtain(
        "drawer_cabinet", [("gripper", "state", "closed"), ("gripper", "holding", "drawer_handle")]
    )
    library.obtain("drawer_cabinet", [("drawer", "joint_position", "open")])
    after = library.require("drawer_cabinet", "release", "gripper", "drawer_handle")
    assert before.joint.open_fraction == 0.0 and after.joint.open_fraction == pytest.approx(1.0)
    # the handle moved 0.24 m along the slide axis (-x); the cups in the drawer moved with it
    dx = after.target_part.position[0] - before.target_part.position[0]
    assert dx == pytest.approx(-0.24)
    assert after.actor_state["holding"] == "drawer_handle"
    cup = library.require("drawer_cabinet", "approach", "gripper", "cup_1").target_part
    assert cup.position[0] == pytest.approx(0.30 - 0.24)


def test_obtain_with_measurement_uses_the_measured_state(library: LadybugStore) -> None:
    meas = Measurement(joint_positions={"drawer_slide": 0.2})
    library.obtain("drawer_cabinet", [("drawer", "joint_position", "open")], measured=meas)
    r = library.require("drawer_cabinet", "release", "gripper", "drawer_handle")
    assert r.joint.position == pytest.approx(0.2)


def test_cypher_export_round_trips(library: LadybugStore, tmp_path: Path) -> None:
    text = library.export_cypher()
    assert "CREATE (:`Part`" in text and "`JOINT`" in text and "`REQUIRE`" in text
    with open_library(tmp_path / "copy") as copy:
        copy.import_cypher(text)
        assert copy.export_cypher() == text
        for name in library.scene_names():
            assert copy.get_scene(name) == library.get_scene(name)
        assert copy.get_task("drawer_stack_cups") == library.get_task("drawer_stack_cups")
        assert copy.export_json() == library.export_json()


def test_task_graph_edges(library: LadybugStore) -> None:
    run = library._run
    assert run("MATCH (:`Task`)-[:`START`]->(s:`Subtask`) RETURN s.`order`") == [[0]]
    assert run("MATCH (s:`Subtask`)-[:`END`]->(:`Task`) RETURN s.`order`") == [[9]]
    assert run("MATCH (:`Subtask`)-[:`NEXT`]->(:`Subtask`) RETURN count(*)") == [[9]]
    prims = run(
        "MATCH (s:`Subtask` {`order`: 6})-[:`CONTAIN`]->(p:`Primitive`) "
        "RETURN p.`action` ORDER BY p.`order`"
    )
    assert [p[0] for p in prims] == ["move_above_target", "lower", "open_gripper", "retreat"]
    refers = run(
        "MATCH (st:`State`)-[:`REFERS`]->(p:`Part`) WHERE st.`relation` = 'joint_position'"
        " RETURN DISTINCT p.`body`"
    )
    assert refers == [["drawer"]]


def test_crash_mid_import_leaves_library_unchanged(
    library: LadybugStore, drawer_xml: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    before = library.export_cypher()
    real = store_module.LadybugStore._write

    def crash_after_nodes(self, rows):
        real(self, store_module.Rows(nodes=rows.nodes))  # nodes are written, then we crash
        raise RuntimeError("simulated crash")

    monkeypatch.setattr(store_module.LadybugStore, "_write", crash_after_nodes)
    with pytest.raises(RuntimeError, match="simulated crash"):
        library.put_scene(scene_from_mjcf(drawer_xml, name="drawer_copy"))
    monkeypatch.undo()
    assert library.export_cypher() == before


def test_failed_statement_in_cypher_import_rolls_back(library: LadybugStore) -> None:
    before = library.export_cypher()
    bad = "CREATE (:`Scene` {`name`: 'x', `source`: ''});\nCREATE (:`Nope` {`name`: 'y'});\n"
    with pytest.raises(StoreError, match="statement 2"):
        library.import_cypher(bad, where="bad.cypher")
    assert library.export_cypher() == before


def test_duplicate_scene_rejected_and_replace_refused_when_tasks_use_it(
    library: LadybugStore, drawer_xml: Path, door_xml: Path
) -> None:
    with pytest.raises(StoreError, match="already in the library"):
        library.put_scene(scene_from_mjcf(drawer_xml))
    with pytest.raises(StoreError, match="used by task"):
        library.put_scene(scene_from_mjcf(drawer_xml), replace=True)
    library.put_scene(scene_from_mjcf(door_xml), replace=True)  # no task uses it
    assert library.scene_names() == ["door_cabinet", "drawer_cabinet"]


def test_directory_that_is_not_a_library(tmp_path: Path) -> None:
    (tmp_path / "notes.txt").write_text("hello")
    with pytest.raises(StoreError, match="not a skill library"):
        open_library(tmp_path)
    with pytest.raises(StoreError, match="no skill library here"):
        open_library(tmp_path / "empty", create=False)
    with pytest.raises(StoreError, match="is a file"):
        open_library(tmp_path / "notes.txt")


def test_second_writer_gets_a_clear_lock_error(library: LadybugStore) -> None:
    code = (
        "import sys\nfrom skilltransfer.library import open_library, StoreError\n"
        f"try:\n    open_library({str(library.directory)!r})\n"
        "except StoreError as e:\n    print(e); sys.exit(3)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 3, out.stderr
    assert "open for writing in another process" in out.stdout
