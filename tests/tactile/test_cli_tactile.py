"""`skilltransfer tactile extract` keys, overlay, and errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np

CLI = [sys.executable, "-m", "skilltransfer.cli", "tactile", "extract"]


def test_extract_json_and_overlay(tmp_path: Path) -> None:
    frame = np.full((240, 320, 3), 80, np.uint8)
    frame[60:180, 100:240] = (200, 90, 160)
    frame = cv2.GaussianBlur(frame, (5, 5), 1.0)
    img, fig = tmp_path / "f.png", tmp_path / "overlay.png"
    cv2.imwrite(str(img), frame)
    out = subprocess.run(
        [*CLI, str(img), "--overlay", str(fig), "--json"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data) == {
        "contour_points",
        "lines",
        "dominant_angle_deg",
        "T_texture",
        "thresholds",
        "contact",
    }
    assert data["contact"] and len(data["contour_points"]) > 100
    assert set(data["lines"][0]) == {"x1", "y1", "x2", "y2", "angle_deg"}
    assert data["dominant_angle_deg"] is not None and 0 <= data["dominant_angle_deg"] < 180
    assert cv2.imread(str(fig)).shape == (240, 320, 3)


def test_bad_image_exits_2_with_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "notes.png"
    bad.write_text("not an image")
    out = subprocess.run([*CLI, str(bad), "--json"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    assert "notes.png: not an image" in out.stderr and len(out.stderr.strip().splitlines()) == 1
