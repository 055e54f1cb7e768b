"""Errors of the tactile layer."""

from skilltransfer.errors import SkillTransferError


class TactileError(SkillTransferError):
    """Base class of tactile errors."""


class TactileImageError(TactileError):
    """A file or array that is not a usable GelSight frame (names the file and why)."""
