"""The command line: the library commands, their JSON, and one-line errors with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

CLI = [sys.executable, "-m", "skilltransfer.cli"]


def run(*args: str, ok: bool = True) -> subprocess.CompletedProcess[str]:
    out = subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=120)
    if ok:
        assert out.returncode == 0, out.stderr
    return out


@pytest.fixture(scope="module")
def db(tmp_path_factory: pytest.TempPathFactory, drawer_xml: Path, task_file: Path) -> Path:
    path = tmp_path_factory.mktemp("cli") / "lib"
    run("library", "import-scene", str(drawer_xml), "--db", str(path))
    run("library", "add-task", str(task_file), "--db", str(path))
    return path


def test_require_query_json(db: Path) -> None:
    out = run(
        "library",
        "query",
        "require",
        "--db",
        str(db),
        "--action",
        "grasp",
        "--actor",
        "gripper",
        "--target",
        "drawer_handle",
        "--json",
    )
    data = json.loads(out.stdout)
    assert data["joint"]["joint_type"] == "slide"
    assert data["target_part"]["name"] == "drawer_handle"


def test_export_json_has_the_documented_keys(db: Path) -> None:
    data = json.loads(run("library", "export", "--db", str(db), "--format", "json").stdout)
    scene = data["scenes"][0]
    assert {"name", "parts", "relations"} <= set(scene)
    part = scene["parts"][0]
    assert {"name", "category", "position", "orientation", "half_extents", "mass"} <= set(part)
    joint = next(r for r in scene["relations"] if r["type"] == "joint")
    assert {"parent", "child", "joint_type", "axis", "anchor", "range"} <= set(joint)
    assert data["tasks"][0]["name"] == "drawer_stack_cups"


def test_export_cypher_and_triples_and_reimport(db: Path, tmp_path: Path) -> None:
    script = tmp_path / "lib.cypher"
    run("library", "export", "--db", str(db), "--format", "cypher", "--out", str(script))
    run("library", "import-cypher", str(script), "--db", str(tmp_path / "copy"))
    again = run("library", "export", "--db", str(tmp_path / "copy"), "--format", "cypher")
    assert again.stdout == script.read_text()
    triples = run("library", "export", "--db", str(db), "--format", "triples").stdout
    assert "-> joint(type=slide" in triples and "drawer_handle(category=handle" in triples


def test_show_and_path(db: Path) -> None:
    assert "drawer_handle" in run("library", "show", "--db", str(db)).stdout
    assert "scenes:" in run("library", "path").stdout


def test_demo_builds_the_library_and_runs_the_door_transfer(tmp_path: Path) -> None:
    out = run("demo", "--db", str(tmp_path / "demo"), "--runs", str(tmp_path / "runs"))
    assert "drawer_stack_cups" in out.stdout and "door_cabinet" in out.stdout
    (run_dir,) = (tmp_path / "runs").iterdir()
    report = json.loads((run_dir / "report.json").read_text())
    assert report["success"] and report["plan_valid"] and report["cups_stacked"] == 3


def test_obtain_command_updates_the_stored_scene(db: Path, tmp_path: Path) -> None:
    copy = tmp_path / "lib.cypher"
    run("library", "export", "--db", str(db), "--format", "cypher", "--out", str(copy))
    lib = tmp_path / "lib"
    run("library", "import-cypher", str(copy), "--db", str(lib))
    run(
        "library",
        "obtain",
        "--db",
        str(lib),
        "--scene",
        "drawer_cabinet",
        "--state",
        "drawer joint_position open",
    )
    out = run(
        "library",
        "query",
        "require",
        "--db",
        str(lib),
        "--action",
        "release",
        "--actor",
        "gripper",
        "--target",
        "drawer_handle",
        "--json",
    )
    assert json.loads(out.stdout)["joint"]["open_fraction"] == pytest.approx(1.0)


HEADER = "name: t\nscene: drawer_cabinet\ntarget: cabinet\n"
BAD_PART = HEADER + "subtasks: [{action: pull, actor: gripper, target: knob}]\n"
BAD_ACTION = HEADER + "subtasks: [{action: fly, actor: gripper, target: drawer}]\n"


def _bad(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_bad_inputs_exit_2_with_one_line(db: Path, tmp_path: Path) -> None:
    before = run("library", "export", "--db", str(db), "--format", "cypher").stdout
    not_a_db = tmp_path / "not_a_db"
    not_a_db.mkdir()
    (not_a_db / "notes.txt").write_text("hello")
    lib = ["--db", str(db)]
    cases = [
        (
            ["library", "import-scene", _bad(tmp_path, "a.xml", "<mujoco><worldbody>"), *lib],
            "a.xml",
        ),
        (["library", "add-task", _bad(tmp_path, "t.yaml", BAD_PART), *lib], "no part 'knob'"),
        (
            ["library", "add-task", _bad(tmp_path, "u.yaml", BAD_ACTION), *lib],
            "unknown action 'fly'",
        ),
        (["library", "show", "--db", str(not_a_db)], "not a skill library"),
        (
            [
                "library",
                "query",
                "require",
                *lib,
                "--action",
                "grasp",
                "--actor",
                "gripper",
                "--target",
                "knob",
                "--json",
            ],
            "no scene in the library has a part",
        ),
        (["library", "export", *lib, "--format", "xml"], "--format"),
    ]
    for args, expected in cases:
        out = run(*args, ok=False)
        assert out.returncode == 2, (args, out.stderr)
        assert expected in out.stderr, (args, out.stderr)
        assert len(out.stderr.strip().splitlines()) == 1, out.stderr
        assert "Traceback" not in out.stderr
    after = run("library", "export", *lib, "--format", "cypher").stdout
    assert after == before


def test_plan_command_offline_json(
    tmp_path: Path, door_xml: Path, drawer_xml: Path, task_file: Path
) -> None:
    lib = tmp_path / "lib"
    run("library", "import-scene", str(drawer_xml), "--db", str(lib))
    run("library", "add-task", str(task_file), "--db", str(lib))
    args = [
        "plan",
        "--db",
        str(lib),
        "--reference",
        "drawer_stack_cups",
        "--scene",
        str(door_xml),
        "--task",
        "open the door, take the cups out and stack them",
    ]
    data = json.loads(run(*args, "--json").stdout)
    assert data["planner"] == "offline" and data["valid"] and data["llm_calls"] == 0
    assert data["violations"] == [] and data["scene"] == "door_cabinet"
    first = data["subtasks"][0]
    assert set(first) == {"order", "action", "actor", "target", "require", "obtain"}
    prompts = run(*args, "--print-prompts").stdout
    assert all(f"Stage {k} -" in prompts for k in (1, 2, 3, 4))
