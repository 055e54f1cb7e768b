"""The simulated world: robosuite scenes from MJCF (issue 3, in progress).

Built: :func:`make_scene_env` (robosuite IIWA + OSC_POSE on the table with any scene that follows
the convention, seeded object placement, the scene graph refreshed from the simulator) and the
gymnasium envs ``skilltransfer/OpenDrawer-v0`` / ``OpenDoor-v0`` with the paper's reward.
Not built yet: the action primitives and the reference-task executor.
"""

from skilltransfer.sim.errors import SimError
from skilltransfer.sim.gym_envs import OpenArticulatedEnv, find_handle, register
from skilltransfer.sim.scene_env import make_scene_env

__all__ = ["OpenArticulatedEnv", "SimError", "find_handle", "make_scene_env", "register"]
