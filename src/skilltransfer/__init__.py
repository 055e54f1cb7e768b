"""skilltransfer: carry a known manipulation skill into a new scene.

Layers (one subpackage each):

- ``library``: the skill library as a knowledge graph (task, scene and state graphs).
- ``task``: task-level transfer (plans, validation, LLM and offline planners).
- ``motion``: motion-level transfer (voxel maps, A*, trajectories).
- ``tactile``: physical-level transfer (tactile contours, pose correction).
- ``sim``: the simulated world (robosuite scenes and action primitives).
- ``experiments``: the paper's experiments as commands.

Conventions, written once (see :mod:`skilltransfer.frames`): lengths in metres, angles in radians
unless a name ends in ``_deg``, quaternions in **w-x-y-z** order (MuJoCo's), poses in the world
frame whose origin is the centre of the table top with +z up and the robot at -x facing +x.
"""

from skilltransfer.errors import SkillTransferError

__all__ = ["SkillTransferError"]
__version__ = "0.1.0"
