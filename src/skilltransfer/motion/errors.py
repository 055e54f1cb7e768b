"""Errors of the motion layer."""

from skilltransfer.errors import SkillTransferError


class MotionError(SkillTransferError):
    """Base class of motion-planning errors."""


class NoPathError(MotionError):
    """No collision-free path exists; the message names the part that blocks it."""
