"""Gymnasium environments "open the drawer" and "open the door" (same spaces, paper's reward).

Observation (float32, 15): end-effector position (3, scene frame, m) and orientation (4,
w-x-y-z), gripper opening (1, 0 open to 1 closed), handle position (3), handle minus
end-effector (3), joint opening fraction (1). Action (7, in [-1, 1]): OSC_POSE deltas (3
position, 3 axis-angle) and the gripper command. Reward: 2 on success (the joint opened at least
70% of its range), else ``0.25 * (1 - tanh(10 d))`` with d the gripper-to-handle distance (m).
Success terminates the episode; the time limit truncates it.
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import gymnasium as gym
import numpy as np

from skilltransfer.library.paths import shipped_scene
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.scene_env import make_scene_env

OPENED_FRACTION = 0.7


def find_handle(graph) -> tuple[str, str]:
    """(handle part, joint name): the unique ``handle`` part moved by a joint of the scene."""
    found = []
    for p in graph.parts:
        joint = graph.joint_for(p.name)
        if p.category == "handle" and joint is not None:
            found.append((p.name, joint.joint))
    if len(found) != 1:
        raise SimError(
            f"scene {graph.name!r}: expected one handle fixed to a jointed body, "
            f"found {len(found)} ({', '.join(n for n, _ in found) or 'none'})"
        )
    return found[0]


class OpenArticulatedEnv(gym.Env):
    """Open the articulated part of a scene by its handle."""

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, scene: str | Path, max_steps: int = 500, control_freq: int = 20):
        self.sim = make_scene_env(scene, control_freq=control_freq, horizon=max_steps)
        self.handle, self.joint = find_handle(self.sim.initial_graph)
        self.max_steps = max_steps
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (15,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (7,), np.float32)
        self._steps = 0

    def _obs(self) -> np.ndarray:
        eef, q = self.sim.eef_pose()
        handle, _ = self.sim.part_pose(self.handle)
        grip = self.sim.robots[0].gripper["right"]
        qpos = self.sim.sim.data.qpos[self.sim.robots[0]._ref_gripper_joint_pos_indexes["right"]]
        closed = float(np.clip(np.mean(np.abs(qpos)) / max(abs(grip.init_qpos).max(), 0.8), 0, 1))
        frac = self.sim.opened_fraction(self.joint)
        return np.concatenate([eef, q, [closed], handle, handle - eef, [frac]]).astype(np.float32)

    def _distance(self) -> float:
        eef, _ = self.sim.eef_pose()
        return float(np.linalg.norm(self.sim.part_pose(self.handle)[0] - eef))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.sim.reseed(0 if seed is None else int(seed))
        self.sim.reset()
        self._steps = 0
        return self._obs(), {"opened_fraction": self.sim.opened_fraction(self.joint)}

    def step(self, action):
        action = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        self.sim.step(action)
        self._steps += 1
        frac = self.sim.opened_fraction(self.joint)
        success = frac >= OPENED_FRACTION
        reward = 2.0 if success else 0.25 * (1.0 - np.tanh(10.0 * self._distance()))
        truncated = self._steps >= self.max_steps and not success
        return (
            self._obs(),
            float(reward),
            bool(success),
            bool(truncated),
            {"opened_fraction": frac, "success": success},
        )

    def close(self) -> None:
        self.sim.close()


def open_drawer_env(max_steps: int = 500) -> OpenArticulatedEnv:
    return OpenArticulatedEnv(shipped_scene("drawer_cabinet"), max_steps=max_steps)


def open_door_env(max_steps: int = 500) -> OpenArticulatedEnv:
    return OpenArticulatedEnv(shipped_scene("door_cabinet"), max_steps=max_steps)


def register() -> None:
    """Register ``skilltransfer/OpenDrawer-v0`` and ``skilltransfer/OpenDoor-v0``."""
    for name, entry in (("OpenDrawer-v0", open_drawer_env), ("OpenDoor-v0", open_door_env)):
        env_id = f"skilltransfer/{name}"
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry)
