"""Success checks measured in the simulator (scene frame, m; angles degrees).

- opened: the joint moved at least :data:`OPENED_FRACTION` of its range in the opening direction;
- stacked: after settling, the upper object rests on the lower one: centres within
  :data:`STACK_XY_TOLERANCE` in xy, upright within :data:`UPRIGHT_TOLERANCE_DEG`, touching the
  lower object and nothing else.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel
from scipy.spatial.transform import Rotation

from skilltransfer.sim.contacts import body_of, contact_pairs

OPENED_FRACTION = 0.7
STACK_XY_TOLERANCE = 0.015
UPRIGHT_TOLERANCE_DEG = 10.0
SETTLE_SECONDS = 1.0


class Opened(BaseModel):
    joint: str
    displacement: float
    """m (slide) or rad (hinge), from the closed end towards the open end."""
    fraction: float
    ok: bool


class Stacked(BaseModel):
    upper: str
    lower: str
    xy_offset: float
    tilt_deg: float
    supports: list[str]
    """What the upper object touches (only the lower one when stacked)."""
    ok: bool


def opened(env, joint: str) -> Opened:
    j = next(j for j in env.initial_graph.joints() if j.joint == joint)
    span = j.open_position - j.closed_position
    displacement = (env.joint_position(joint) - j.closed_position) * np.sign(span)
    fraction = float(displacement / abs(span))
    return Opened(
        joint=joint,
        displacement=float(displacement),
        fraction=fraction,
        ok=bool(fraction >= OPENED_FRACTION),
    )


def touching_parts(env, part: str) -> list[str]:
    """Names of what ``part`` touches: scene parts, ``table`` or ``robot``."""
    names = {b: n for n, b in env.body_ids.items()}
    body = env.body_ids[part]
    found = set()
    for mine, other in contact_pairs(env):
        if body_of(env, mine) != body:
            continue
        if body_of(env, other) in names:
            found.add(names[body_of(env, other)])
        elif "table" in (env.sim.model._model.geom(other).name or ""):
            found.add("table")
        else:
            found.add("robot")
    return sorted(found)


def stacked(env, upper: str, lower: str) -> Stacked:
    (pu, qu), (pl, _) = env.part_pose(upper), env.part_pose(lower)
    axis = Rotation.from_quat(qu, scalar_first=True).apply([0.0, 0.0, 1.0])
    tilt = float(np.degrees(np.arccos(np.clip(abs(axis[2]), -1.0, 1.0))))
    offset = float(np.linalg.norm(pu[:2] - pl[:2]))
    supports = [  # what it touches, less what rests on top of it
        t
        for t in touching_parts(env, upper)
        if t not in env.body_ids or env.part_pose(t)[0][2] <= pu[2]
    ]
    ok = bool(
        offset < STACK_XY_TOLERANCE
        and tilt <= UPRIGHT_TOLERANCE_DEG
        and supports == [lower]
        and pu[2] > pl[2]
    )
    return Stacked(
        upper=upper, lower=lower, xy_offset=offset, tilt_deg=tilt, supports=supports, ok=ok
    )


def settle(env, seconds: float = SETTLE_SECONDS, on_step=None) -> None:
    """Let the world come to rest with the arm holding still and the gripper open."""
    action = np.zeros(7)
    action[6] = -1.0
    for _ in range(round(seconds / env.control_timestep)):
        env.step(action)
        if on_step is not None:
            on_step()
