"""Loading frames: clear errors for files that are not usable GelSight frames."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from skilltransfer.tactile import TactileImageError, load_frame


def _write(tmp_path: Path, name: str, img: np.ndarray) -> Path:
    path = tmp_path / name
    assert cv2.imwrite(str(path), img)
    return path


def _textured(h: int, w: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    return rng.integers(0, 200, (h, w, 3), dtype=np.uint8)


def test_good_frame_and_resized_frame(tmp_path: Path) -> None:
    frame, resized = load_frame(_write(tmp_path, "a.png", _textured(240, 320)))
    assert frame.shape == (240, 320, 3) and not resized
    frame, resized = load_frame(_write(tmp_path, "b.png", _textured(480, 640)))
    assert frame.shape == (240, 320, 3) and resized


@pytest.mark.parametrize(
    "case,expected",
    [
        ("wrong_size", "wrong size 300x300"),
        ("blank", "blank image"),
        ("saturated", "saturated image"),
        ("grayscale", "grayscale image"),
        ("not_image", "not an image"),
        ("missing", "no such image file"),
        ("tiny", "too small"),
    ],
)
def test_bad_frames(tmp_path: Path, case: str, expected: str) -> None:
    if case == "wrong_size":
        path = _write(tmp_path, "x.png", _textured(300, 300))
    elif case == "blank":
        path = _write(tmp_path, "x.png", np.full((240, 320, 3), 90, np.uint8))
    elif case == "saturated":
        path = _write(tmp_path, "x.png", np.full((240, 320, 3), 255, np.uint8))
    elif case == "grayscale":
        path = _write(tmp_path, "x.png", _textured(240, 320)[:, :, 0])
    elif case == "not_image":
        path = tmp_path / "x.png"
        path.write_text("this is text, not a PNG")
    elif case == "tiny":
        path = _write(tmp_path, "x.png", _textured(30, 40))
    else:
        path = tmp_path / "none.png"
    with pytest.raises(TactileImageError, match=expected) as info:
        load_frame(path)
    assert str(path) in str(info.value)
