"""Errors of the skill library. Each message names the file, field or part at fault."""

from skilltransfer.errors import SkillTransferError


class LibraryError(SkillTransferError):
    """Base class of skill-library errors."""


class SceneFileError(LibraryError):
    """An MJCF scene file is missing, malformed, rejected by MuJoCo or breaks the convention."""


class TaskFileError(LibraryError):
    """A task file is malformed or names an action, part or relation that does not exist."""


class UnknownPartError(LibraryError):
    """A name that is not a part of the scene."""


class UnknownActionError(LibraryError):
    """An action that is not in the action vocabulary."""


class StateError(LibraryError):
    """A state triple that cannot be evaluated or applied (unknown relation, bad value)."""


class StoreError(LibraryError):
    """The library database cannot be opened, is not a library, or a write failed."""


class NotFoundError(StoreError):
    """A scene or task that is not in the library."""
