"""Errors of the simulation layer."""

from skilltransfer.errors import SkillTransferError


class SimError(SkillTransferError):
    """A scene that cannot be simulated, or a simulated action that failed."""
