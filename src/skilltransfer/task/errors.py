"""Errors of task-level transfer."""

from skilltransfer.errors import SkillTransferError


class TaskTransferError(SkillTransferError):
    """Base class of task-level transfer errors."""


class PlanParseError(TaskTransferError):
    """An LLM reply holds no plan that matches the schema."""


class PlanningFailed(TaskTransferError):
    """No valid plan was found; ``violations`` holds the last (order, reason) pairs."""

    def __init__(
        self,
        message: str,
        violations: list[tuple[int, str]] | None = None,
        subtasks: list | None = None,
    ):
        super().__init__(message)
        self.violations = violations or []
        self.subtasks = subtasks or []


class LLMError(TaskTransferError):
    """The chat endpoint could not be reached or answered with an error."""
