"""Loading and checking GelSight frames.

Frames are RGB, ``uint8``, 320 x 240 (width x height) as in the paper's Algorithm 1. Other 4:3
sizes are resized (with ``cv2.INTER_AREA``) and the result says so; other aspect ratios, tiny,
grayscale, blank and saturated images are refused with a clear error.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from skilltransfer.tactile.errors import TactileImageError

WIDTH, HEIGHT = 320, 240
MIN_STD = 1.0
"""Intensity standard deviation (0-255) under which a frame is blank."""
MAX_SATURATED = 0.5
"""Largest share of pixels at 255 in every channel before a frame counts as saturated."""


def load_frame(path: str | Path) -> tuple[np.ndarray, bool]:
    """(RGB uint8 320x240 frame, whether it was resized) from an image file."""
    path = Path(path)
    if not path.is_file():
        raise TactileImageError(f"{path}: no such image file")
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if raw is None:
        raise TactileImageError(f"{path}: not an image OpenCV can read")
    if raw.ndim == 2 or (raw.ndim == 3 and raw.shape[2] == 1):
        raise TactileImageError(f"{path}: grayscale image; a GelSight frame is RGB")
    if raw.dtype != np.uint8:
        raw = cv2.convertScaleAbs(raw, alpha=255.0 / max(float(raw.max()), 1.0))
    rgb = cv2.cvtColor(raw[:, :, :3], cv2.COLOR_BGR2RGB)
    return check_frame(rgb, str(path))


def check_frame(frame: np.ndarray, where: str = "frame") -> tuple[np.ndarray, bool]:
    """Validate an RGB array and bring it to 320x240; returns (frame, resized)."""
    frame = np.asarray(frame)
    if frame.ndim != 3 or frame.shape[2] != 3:
        raise TactileImageError(f"{where}: expected an RGB image (H x W x 3), got {frame.shape}")
    if frame.dtype != np.uint8:
        if frame.dtype.kind == "f" and frame.max() <= 1.0:
            frame = (np.clip(frame, 0, 1) * 255).round()
        frame = np.clip(frame, 0, 255).astype(np.uint8)
    h, w = frame.shape[:2]
    if w < 80 or h < 60:
        raise TactileImageError(f"{where}: {w}x{h} is too small (at least 80x60)")
    if abs(w * 3 - h * 4) > max(w, h) * 0.02:
        raise TactileImageError(
            f"{where}: wrong size {w}x{h}; expected a 4:3 frame such as {WIDTH}x{HEIGHT}"
        )
    if float(np.all(frame == 255, axis=2).mean()) > MAX_SATURATED:
        raise TactileImageError(f"{where}: saturated image (over half the pixels are white)")
    if float(frame.std()) < MIN_STD:
        raise TactileImageError(f"{where}: blank image (no intensity variation)")
    resized = (w, h) != (WIDTH, HEIGHT)
    if resized:
        frame = cv2.resize(frame, (WIDTH, HEIGHT), interpolation=cv2.INTER_AREA)
    return frame, resized
