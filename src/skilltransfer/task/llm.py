"""The LLM planner: the four-stage prompt sent to any OpenAI-compatible chat endpoint.

The key comes from ``OPENAI_API_KEY`` and is never printed or logged. Replies are cached on disk
keyed by a hash of (model, messages), so a run can be replayed exactly without the network.
Each reply is parsed and validated; the violations are sent back and the model asked again, up
to ``max_retries`` times.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.task import Task
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary
from skilltransfer.task.errors import LLMError, PlanningFailed, PlanParseError
from skilltransfer.task.parse import parse_subtasks
from skilltransfer.task.plan import Plan
from skilltransfer.task.prompts import build_messages
from skilltransfer.task.validate import Validation, validate_plan

STATE = {"type": "array", "items": {"type": "string"}, "minItems": 3, "maxItems": 3}
PLAN_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "subtasks": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "action": {"type": "string"},
                    "actor": {"type": "string"},
                    "target": {"type": "string"},
                    "require": {"type": "array", "items": STATE},
                    "obtain": {"type": "array", "items": STATE},
                },
                "required": ["action", "actor", "target", "require", "obtain"],
                "additionalProperties": False,
            },
        }
    },
    "required": ["subtasks"],
    "additionalProperties": False,
}


class ReplyCache:
    """Replies on disk, one JSON file per hash of (model, messages)."""

    def __init__(self, directory: str | Path):
        self.directory = Path(directory)

    @staticmethod
    def key(model: str, messages: list[dict[str, str]]) -> str:
        blob = json.dumps({"model": model, "messages": messages}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()

    def get(self, model: str, messages: list[dict[str, str]]) -> str | None:
        path = self.directory / f"{self.key(model, messages)}.json"
        if not path.is_file():
            return None
        try:
            return json.loads(path.read_text())["reply"]
        except (json.JSONDecodeError, KeyError, OSError):
            return None  # a damaged entry is ignored and rewritten

    def put(self, model: str, messages: list[dict[str, str]], reply: str) -> None:
        self.directory.mkdir(parents=True, exist_ok=True)
        path = self.directory / f"{self.key(model, messages)}.json"
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps({"model": model, "messages": messages, "reply": reply}))
        tmp.replace(path)


class LLMPlanner:
    """Plans with a chat model; ``calls`` counts the requests actually sent."""

    name = "llm"

    def __init__(
        self,
        model: str = "gpt-4o",
        base_url: str | None = None,
        max_retries: int = 2,
        cache_dir: str | Path | None = None,
        vocabulary: Vocabulary | None = None,
        timeout_s: float = 120.0,
    ):
        self.model, self.base_url, self.max_retries = model, base_url, max_retries
        self.cache = ReplyCache(cache_dir) if cache_dir else None
        self.vocab = vocabulary or default_vocabulary()
        self.timeout_s = timeout_s
        self.calls = 0
        self._client = None
        self._structured = True

    def _chat(self, messages: list[dict[str, str]]) -> str:
        if self.cache is not None and (hit := self.cache.get(self.model, messages)) is not None:
            return hit
        import openai

        if self._client is None:
            self._client = openai.OpenAI(
                base_url=self.base_url,
                api_key=os.environ.get("OPENAI_API_KEY") or "none",
                timeout=self.timeout_s,
                max_retries=1,
            )
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": 0}
        if self._structured:
            kwargs["response_format"] = {
                "type": "json_schema",
                "json_schema": {"name": "plan", "schema": PLAN_SCHEMA, "strict": True},
            }
        try:
            self.calls += 1
            reply = self._client.chat.completions.create(**kwargs)
        except openai.BadRequestError:
            if not self._structured:
                raise
            self._structured = False  # the server has no structured output: ask plainly
            return self._chat(messages)
        except openai.APIError as exc:
            raise LLMError(
                f"chat endpoint {self.base_url or 'OpenAI'}: "
                f"{type(exc).__name__}: {getattr(exc, 'message', exc)}"
            ) from None
        text = reply.choices[0].message.content or ""
        if self.cache is not None:
            self.cache.put(self.model, messages, text)
        return text

    def plan(
        self,
        reference: Task,
        ref_graph: SceneGraph,
        graph: SceneGraph,
        task_text: str,
        target: str | None = None,
    ) -> tuple[Plan, Validation]:
        messages = build_messages(reference, ref_graph, graph, task_text, self.vocab)
        problems: list[str] = []
        last: list[tuple[int, str]] = []
        subtasks: list = []
        for _ in range(self.max_retries + 1):
            text = self._chat(messages)
            try:
                plan = Plan(
                    task=task_text, scene=graph.name, target=target, subtasks=parse_subtasks(text)
                )
            except PlanParseError as exc:
                problems = [f"unreadable reply: {exc}"]
                last, subtasks = [(-1, problems[0])], []
            else:
                result = validate_plan(plan, graph, self.vocab)
                if result.valid:
                    return result.plan, result
                problems = [f"subtask {v.order}: {v.reason}" for v in result.violations]
                last = [(v.order, v.reason) for v in result.violations]
                subtasks = result.plan.subtasks
            messages = [
                *messages,
                {"role": "assistant", "content": text},
                {
                    "role": "user",
                    "content": "Your plan cannot be executed:\n- "
                    + "\n- ".join(problems)
                    + "\nReturn the corrected plan as JSON only, in the same format.",
                },
            ]
        raise PlanningFailed(
            f"no valid plan after {self.max_retries + 1} replies from "
            f"{self.model}; last problems: " + "; ".join(problems),
            violations=last,
            subtasks=subtasks,
        )
