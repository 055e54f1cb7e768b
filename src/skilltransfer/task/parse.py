"""Tolerant extraction of a plan from an LLM reply: it only accepts or reports, never crashes."""

from __future__ import annotations

import json
import re
from typing import Any

from pydantic import ValidationError

from skilltransfer.library.task import Subtask
from skilltransfer.task.errors import PlanParseError

_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.DOTALL)


def _candidates(text: str) -> list[str]:
    found = [m.group(1) for m in _FENCE.finditer(text)]
    for opener in "{[":
        start = text.find(opener)
        while start != -1:
            found.append(text[start:])
            start = text.find(opener, start + 1)
            if len(found) > 50:
                break
    return [text, *found]


def _decode(text: str) -> Any:
    for cand in _candidates(text):
        try:
            obj, _ = json.JSONDecoder().raw_decode(cand.strip())
        except (json.JSONDecodeError, ValueError, RecursionError):
            continue
        if isinstance(obj, dict | list):
            return obj
    raise PlanParseError("the reply holds no JSON object")


def parse_subtasks(text: str) -> list[Subtask]:
    """The subtasks of a reply: a JSON object with ``subtasks`` (or a bare list), prose allowed."""
    if not isinstance(text, str):
        raise PlanParseError("the reply is not text")
    obj = _decode(text)
    items = obj.get("subtasks") if isinstance(obj, dict) else obj
    if not isinstance(items, list) or not items:
        raise PlanParseError("the reply's JSON has no non-empty 'subtasks' list")
    out = []
    for i, item in enumerate(items):
        if not isinstance(item, dict):
            raise PlanParseError(f"subtasks[{i}] is not an object")
        try:
            out.append(
                Subtask.model_validate(
                    {
                        k: item[k]
                        for k in ("action", "actor", "target", "require", "obtain", "parameters")
                        if k in item
                    }
                )
            )
        except ValidationError as exc:
            err = exc.errors()[0]
            loc = ".".join(str(x) for x in err["loc"])
            raise PlanParseError(f"subtasks[{i}].{loc}: {err['msg']}") from None
        except (TypeError, RecursionError) as exc:
            raise PlanParseError(f"subtasks[{i}]: {exc}") from None
    return out
