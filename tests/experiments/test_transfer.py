"""End to end: the door transfer executes in simulation; an invalid plan is never executed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from skilltransfer.experiments import transfer
from skilltransfer.library import open_library, shipped_scene
from skilltransfer.task.transfer import PlanReport

CLI = [sys.executable, "-m", "skilltransfer.cli"]


def test_door_transfer_episode_succeeds_for_a_fixed_seed(tmp_path: Path) -> None:
    out = subprocess.run(
        [
            *CLI,
            "run",
            "--scene",
            str(shipped_scene("door_cabinet")),
            "--seed",
            "0",
            "--json",
            "--out",
            str(tmp_path / "run"),
        ],
        capture_output=True,
        text=True,
        timeout=400,
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    result = json.loads(out.stdout)
    assert result["success"] and result["plan_valid"] and result["stacked"]
    assert result["cups"] == 3 and result["cups_stacked"] == 3
    assert result["opened"]["joint"] == "door_hinge" and result["opened"]["fraction"] >= 0.7
    assert [s["action"] for s in result["subtasks"]][:4] == ["approach", "grasp", "pull", "release"]
    assert all(s["ok"] for s in result["subtasks"])
    for name in ("report.json", "path3d.png", "joint.png"):
        assert (tmp_path / "run" / name).stat().st_size > 0


def test_a_plan_the_validator_rejects_is_never_executed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def invalid(lib, reference, scene, text, planner="offline", **kw):
        return PlanReport(
            planner=planner,
            task=text,
            scene=scene,
            target=None,
            subtasks=[],
            valid=False,
            violations=[(0, "the plan is empty")],
            llm_calls=0,
            planning_ms=0.0,
        )

    def must_not_run(*args, **kwargs):
        raise AssertionError("an invalid plan was executed")

    monkeypatch.setattr(transfer, "plan_transfer", invalid)
    monkeypatch.setattr("skilltransfer.sim.episode.run_episode", must_not_run)
    with open_library(tmp_path / "lib") as lib:
        result, recorder, env = transfer.transfer_and_run(
            lib, shipped_scene("door_cabinet"), "open the door", seed=0
        )
    assert not result.success and result.run is None and env is None and recorder is None
    assert result.summary()["plan_valid"] is False and result.summary()["subtasks"] == []


def test_wilson_intervals() -> None:
    lo, hi = transfer.wilson_interval(0, 10)
    assert lo == pytest.approx(0.0, abs=1e-9) and hi == pytest.approx(0.2775, abs=1e-3)
    lo, hi = transfer.wilson_interval(8, 10)
    assert lo == pytest.approx(0.4902, abs=1e-3) and hi == pytest.approx(0.9433, abs=1e-3)


def test_the_experiment_checkpoints_every_episode_and_resumes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[tuple[int, bool, bool]] = []

    class Stopped(Exception):
        pass

    class Fake:
        seconds = 0.0

        def __init__(self, seed: int, ok: bool):
            self.seed, self.ok = seed, ok

        def summary(self) -> dict:
            return {
                "success": self.ok,
                "seed": self.seed,
                "plan_valid": True,
                "subtasks": [],
                "opened": {"joint": "door_hinge", "displacement": 1.5, "fraction": 0.95},
                "stacked": self.ok,
                "cups_stacked": 2 if self.ok else 0,
                "cups": 2,
            }

    def fake_run(store, scene, task, seed, straight_line=False, tactile=True, env=None):
        calls.append((seed, straight_line, tactile))
        if calls == [
            (0, False, True),
            (1, False, True),
            (2, False, True),
            (0, False, False),
            (1, False, False),
        ]:
            raise Stopped  # stopped in the middle of the second method
        return Fake(seed, ok=not straight_line and seed != 1), None, None

    monkeypatch.setattr(transfer, "transfer_and_run", fake_run)
    scene = shipped_scene("door_cabinet")
    with open_library(tmp_path / "lib") as lib:
        with pytest.raises(Stopped):
            transfer.run_transfer_experiment(lib, scene, "the task", 3, tmp_path / "out")
        saved = json.loads((tmp_path / "out" / "transfer.json").read_text())
        assert [r["seed"] for r in saved["per_episode"]["ours"]] == [0, 1, 2]
        assert [r["seed"] for r in saved["per_episode"]["ours, no tactile"]] == [0]
        calls.clear()
        results, js, png = transfer.run_transfer_experiment(
            lib, scene, "the task", 3, tmp_path / "out", resume=True
        )
        # only what was missing ran: seeds 1 and 2 without tactile, then the straight-line runs
        assert calls == [
            (1, False, False),
            (2, False, False),
            (0, True, True),
            (1, True, True),
            (2, True, True),
        ]
        ours, _, straight = results["methods"]
        assert (ours["successes"], ours["episodes"], straight["successes"]) == (2, 3, 0)
        assert ours["mean_cups_stacked"] == pytest.approx(4 / 3) and png.stat().st_size > 0
        assert json.loads(js.read_text())["methods"] == results["methods"]
        with pytest.raises(ValueError, match="task"):
            transfer.run_transfer_experiment(
                lib, scene, "another task", 3, tmp_path / "out", resume=True
            )


def test_sac_rows_per_model_are_kept_on_resume(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from skilltransfer.experiments import sac_baseline

    evaluated: list[tuple[str, str]] = []

    def fake_evaluate(model, env_name, episodes, seed=0, progress=None):
        evaluated.append((Path(model).parent.name, env_name))
        ok = env_name == "drawer"
        rows = [{"seed": s, "success": ok, "opened_fraction": 0.8 * ok} for s in range(episodes)]
        return {"per_episode": rows, "mean_opened_fraction": 0.8 * ok}

    def fake_run(store, scene, task, seed, **kw):
        raise AssertionError("every episode of ours is in the checkpoint")

    monkeypatch.setattr(sac_baseline, "evaluate", fake_evaluate)
    out = tmp_path / "out"
    out.mkdir()
    scene = str(shipped_scene("door_cabinet"))
    row = {"success": True, "seed": 0, "opened": {"fraction": 1.0}, "cups_stacked": 3}
    per = {name: [row] for name, _, _ in transfer.VARIANTS}
    (out / "transfer.json").write_text(
        json.dumps({"scene": scene, "task": "t", "per_episode": per, "methods": []})
    )
    monkeypatch.setattr(transfer, "transfer_and_run", fake_run)
    models = (tmp_path / "plain" / "model.zip", tmp_path / "demos" / "model.zip")
    with open_library(tmp_path / "lib") as lib:
        results, _, _ = transfer.run_transfer_experiment(
            lib, scene, "t", 1, out, sac_models=models, resume=True
        )
        assert evaluated == [
            ("plain", "door"),
            ("plain", "drawer"),
            ("demos", "door"),
            ("demos", "drawer"),
        ]
        names = [m["method"] for m in results["methods"]]
        assert names[-2:] == ["SAC direct transfer (plain)", "SAC direct transfer (demos)"]
        assert results["methods"][-1]["successes"] == 0
        assert results["sac_on_drawer"]["demos"]["successes"] == 1
        evaluated.clear()
        transfer.run_transfer_experiment(lib, scene, "t", 1, out, sac_models=models, resume=True)
        assert evaluated == []


def test_resume_refuses_a_file_that_is_not_transfer_results(tmp_path: Path) -> None:
    (tmp_path / "transfer.json").write_text("[1, 2]")
    with (
        open_library(tmp_path / "lib") as lib,
        pytest.raises(ValueError, match="not a transfer results JSON"),
    ):
        transfer.run_transfer_experiment(
            lib, shipped_scene("door_cabinet"), "t", 1, tmp_path, resume=True
        )
    assert (tmp_path / "transfer.json").read_text() == "[1, 2]"  # left as it was
