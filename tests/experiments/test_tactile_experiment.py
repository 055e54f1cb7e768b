"""Parts of the tactile experiment that run fast: real ball presses and missing real data."""

from __future__ import annotations

from pathlib import Path

from skilltransfer.experiments.tactile import ball_presses, real_contact


def test_ball_presses_are_scored_against_their_labels() -> None:
    result = ball_presses()
    for method in ("adaptive", "fixed"):
        r = result[method]
        assert r["frames"] == 24 and r["missed"] < 24
        assert 0 <= r["median_centre_error_px"] < 50 and 0 <= r["median_radius_error_px"] < 50


def test_missing_real_folder_is_reported(tmp_path: Path) -> None:
    assert real_contact(tmp_path / "nowhere").startswith("missing:")


def test_real_contact_frames_when_the_shared_folder_exists() -> None:
    folder = Path(__file__).resolve().parents[3] / "shared" / "tactile-real"
    if not folder.is_dir():
        import pytest

        pytest.skip(f"{folder} is missing")
    result = real_contact(folder)
    assert result["gelsight-mini-gs_sdk"]["fixed"]["frames"] == 3
