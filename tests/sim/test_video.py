"""Frames and mp4 from the offscreen renderer (EGL, headless)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from skilltransfer.library import shipped_scene
from skilltransfer.sim.scene_env import make_scene_env
from skilltransfer.sim.video import FrameRecorder, headless_gl


def test_recorder_writes_upright_frames_and_an_mp4(tmp_path: Path) -> None:
    import cv2

    headless_gl()
    env = make_scene_env(shipped_scene("drawer_cabinet"), render=True)
    try:
        env.reset()
        rec = FrameRecorder(env, every=1, width=160, height=120)
        for _ in range(3):
            env.step(np.zeros(7))
            rec()
        raw = env.sim.render(width=160, height=120, camera_name=rec.camera)
    finally:
        env.close()
    assert len(rec.frames) == 3 and rec.frames[0].shape == (120, 160, 3)
    assert np.array_equal(rec.frames[-1], raw[::-1])  # flipped: row 0 is the top of the image
    video = rec.write_mp4(tmp_path / "episode.mp4")
    cap = cv2.VideoCapture(str(video))
    assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 3
    cap.release()
    assert len(rec.write_frames(tmp_path / "frames")) == 3
