"""SAC trains for 1k steps on the drawer, saves, loads and runs on the door env."""

from __future__ import annotations

import json
from pathlib import Path

from skilltransfer.experiments.sac_baseline import evaluate, train_sac


def test_sac_trains_saves_loads_and_runs_on_the_door(tmp_path: Path) -> None:
    curve = train_sac(1000, tmp_path, episode_steps=100, seed=0, progress=False)
    assert (tmp_path / "model.zip").is_file() and (tmp_path / "curve.png").is_file()
    assert len(curve["episode_rewards"]) == 10
    assert json.loads((tmp_path / "curve.json").read_text())["steps"] == 1000
    result = evaluate(tmp_path / "model.zip", "door", episodes=1, episode_steps=50)
    assert result["env"] == "door" and result["episodes"] == 1
    assert 0 <= result["successes"] <= 1
    assert 0.0 <= result["mean_opened_fraction"] <= 1.0


def test_demonstrations_open_the_drawer_and_go_into_the_replay_buffer(tmp_path: Path) -> None:
    curve = train_sac(300, tmp_path, episode_steps=220, seed=0, progress=False, demos=1)
    assert curve["demos"] == 1 and curve["demos_opened"] == 1
    assert len(curve["episode_rewards"]) == 1  # demo episodes are not training episodes
