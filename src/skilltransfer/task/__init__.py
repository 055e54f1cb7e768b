"""Task-level transfer: plans, validation against the state graph, LLM and offline planners.

Public API::

    from skilltransfer.task import OfflinePlanner, LLMPlanner, validate_plan, build_messages
"""

from skilltransfer.task.errors import LLMError, PlanningFailed, PlanParseError, TaskTransferError
from skilltransfer.task.llm import LLMPlanner, ReplyCache
from skilltransfer.task.offline import OfflinePlanner
from skilltransfer.task.parse import parse_subtasks
from skilltransfer.task.plan import Plan, complete_subtask
from skilltransfer.task.prompts import build_messages
from skilltransfer.task.transfer import PlanReport, plan_transfer
from skilltransfer.task.validate import Validation, Violation, validate_plan

__all__ = [
    "LLMError",
    "LLMPlanner",
    "OfflinePlanner",
    "Plan",
    "PlanParseError",
    "PlanReport",
    "PlanningFailed",
    "ReplyCache",
    "TaskTransferError",
    "Validation",
    "Violation",
    "build_messages",
    "complete_subtask",
    "parse_subtasks",
    "plan_transfer",
    "validate_plan",
]
