"""Errors of task-level transfer."""

from skilltransfer.errors import SkillTransferError


class TaskTransferError(SkillTransferError):
    """Base class of task-level transfer errors."""


class PlanParseError(TaskTransferError):
    """An LLM reply holds no plan that matches the schema."""


class PlanningFailed(TaskTransferError):
    """No valid plan was found (the last violations are in the message)."""


class LLMError(TaskTransferError):
    """The chat endpoint could not be reached or answered with an error."""
