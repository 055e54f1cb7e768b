"""The executor: Require checked before each subtask, Obtain applied with measured state, and
the simulator's success checks (stacked, opened). Runs on a scene written for the tests only."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from skilltransfer.library import open_library, shipped_scene, shipped_task
from skilltransfer.library.task import Subtask
from skilltransfer.sim.checks import stacked
from skilltransfer.sim.episode import run_episode

TWO_CUPS = Path(__file__).parent / "data" / "two_cups.xml"
CLI = [sys.executable, "-m", "skilltransfer.cli"]


def _st(action: str, actor: str, target: str) -> Subtask:
    return Subtask(action=action, actor=actor, target=target)


def test_a_cup_is_stacked_on_another_in_a_new_scene(tmp_path: Path) -> None:
    with open_library(tmp_path / "lib") as lib:
        plan = [
            _st("approach", "gripper", "mug_a"),
            _st("pick", "gripper", "mug_a"),
            _st("stack", "mug_a", "mug_b"),
        ]
        report, _, env = run_episode(lib, TWO_CUPS, plan, seed=0)
        try:
            assert [r.ok for r in report.subtasks] == [True, True, True], report.subtasks
            check = report.stacks[0]
            assert check.ok and check.supports == ["mug_b"] and check.xy_offset < 0.015
            assert report.stacked and report.success and report.cups_stacked == 2
            # Obtain was applied with the measured pose: the library has mug_a on mug_b
            graph = lib.get_scene("two_cups")
            on = {(r.child, r.parent) for r in graph.spatial("on")}
            assert ("mug_a", "mug_b") in on
            assert graph.part("mug_a").position == pytest.approx(
                env.part_pose("mug_a")[0].tolist(), abs=0.01
            )
            # the check really looks at the simulator: lift the upper cup away and it fails
            adr = env.free_qpos["mug_a"]
            env.sim.data.qpos[adr : adr + 2] += 0.2
            env.sim.forward()
            assert not stacked(env, "mug_a", "mug_b").ok
        finally:
            env.close()


def test_a_subtask_whose_require_does_not_hold_is_not_run(tmp_path: Path) -> None:
    with open_library(tmp_path / "lib") as lib:
        plan = [_st("stack", "mug_a", "mug_b"), _st("approach", "gripper", "mug_a")]
        report, _, env = run_episode(lib, TWO_CUPS, plan, seed=1)
        env.close()
    first, second = report.subtasks
    assert not first.ok and first.reason.startswith("require not met: gripper holding mug_a")
    assert first.steps == 0
    assert not second.ok and second.reason == "not run: subtask 0 failed"
    assert not report.success


def test_reference_task_succeeds_for_a_fixed_seed(tmp_path: Path) -> None:
    out = subprocess.run(
        [
            *CLI,
            "sim",
            "run-reference",
            "--scene",
            str(shipped_scene("drawer_cabinet")),
            "--task",
            str(shipped_task("drawer_stack_cups")),
            "--seed",
            "0",
            "--db",
            str(tmp_path / "lib"),
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    result = json.loads(out.stdout)
    assert set(result) >= {"success", "seed", "subtasks", "opened", "stacked"}
    assert result["success"] and result["stacked"] and result["seed"] == 0
    assert [s["action"] for s in result["subtasks"]][:3] == ["approach", "grasp", "pull"]
    assert all(
        set(s) == {"order", "action", "actor", "target", "ok", "reason"} for s in result["subtasks"]
    )
    assert result["opened"]["joint"] == "drawer_slide" and result["opened"]["fraction"] >= 0.7


def test_task_naming_a_part_the_scene_lacks_is_a_clear_error(tmp_path: Path) -> None:
    no_handle = tmp_path / "drawer_cabinet.xml"
    text = shipped_scene("drawer_cabinet").read_text()
    start = text.index('<body name="drawer_handle"')
    end = text.index("</body>", start) + len("</body>")
    no_handle.write_text(text[:start] + text[end:])
    out = subprocess.run(
        [
            *CLI,
            "sim",
            "run-reference",
            "--scene",
            str(no_handle),
            "--task",
            str(shipped_task("drawer_stack_cups")),
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2
    assert "drawer_handle" in out.stderr and "Traceback" not in out.stderr
