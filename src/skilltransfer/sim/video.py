"""Frames of a simulated episode (MuJoCo's offscreen renderer; headless with ``MUJOCO_GL=egl``).

MuJoCo renders images bottom row first; they are flipped here so row 0 is the top of the image.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from skilltransfer.sim.errors import SimError

CAMERA = "frontview"


def headless_gl() -> None:
    """Use EGL for offscreen rendering unless the user chose a backend."""
    os.environ.setdefault("MUJOCO_GL", "egl")


class FrameRecorder:
    """Keeps every ``every``-th control step's image of ``camera`` (RGB, uint8, H x W x 3)."""

    def __init__(self, env, every: int = 2, width: int = 640, height: int = 480, camera=CAMERA):
        self.env, self.every, self.size, self.camera = env, every, (width, height), camera
        self.frames: list[np.ndarray] = []
        self._count = 0

    def __call__(self) -> None:
        self._count += 1
        if self._count % self.every == 0:
            self.capture()

    def capture(self) -> None:
        w, h = self.size
        image = self.env.sim.render(width=w, height=h, camera_name=self.camera)
        self.frames.append(np.ascontiguousarray(image[::-1]))

    @property
    def fps(self) -> float:
        return 1.0 / (self.env.control_timestep * self.every)

    def write_mp4(self, path: str | Path) -> Path:
        import cv2

        path = Path(path)
        if not self.frames:
            raise SimError(f"{path}: no frames were recorded")
        path.parent.mkdir(parents=True, exist_ok=True)
        h, w = self.frames[0].shape[:2]
        writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, (w, h))
        if not writer.isOpened():
            raise SimError(f"{path}: cannot open an mp4 writer")
        for f in self.frames:
            writer.write(f[:, :, ::-1])  # OpenCV wants BGR
        writer.release()
        return path

    def write_frames(self, directory: str | Path) -> list[Path]:
        import cv2

        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        out = []
        for i, f in enumerate(self.frames):
            p = directory / f"frame_{i:05d}.png"
            cv2.imwrite(str(p), f[:, :, ::-1])
            out.append(p)
        return out
