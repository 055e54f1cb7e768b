"""The simulated world: robosuite scenes from MJCF, action primitives that really move them, an
executor that runs subtask sequences against the skill library, and the success checks.

Public API::

    from skilltransfer.sim import make_scene_env, Primitives, execute, run_episode
"""

from skilltransfer.sim.checks import opened, stacked
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.executor import RunReport, SubtaskResult, execute
from skilltransfer.sim.gym_envs import OpenArticulatedEnv, find_handle, register
from skilltransfer.sim.primitives import Outcome, Primitives
from skilltransfer.sim.scene_env import make_scene_env

__all__ = [
    "OpenArticulatedEnv",
    "Outcome",
    "Primitives",
    "RunReport",
    "SimError",
    "SubtaskResult",
    "execute",
    "find_handle",
    "make_scene_env",
    "opened",
    "register",
    "stacked",
]
