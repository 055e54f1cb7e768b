"""The action vocabulary, loaded from ``data/actions.yaml``: names, aliases and defaults."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, Field, ValidationError

from skilltransfer.library.errors import LibraryError, UnknownActionError
from skilltransfer.library.yamlio import load_yaml

ActorKind = Literal["gripper", "held"]
TargetKind = Literal["part", "jointed", "movable", "support"]
Triple = tuple[str, str, str]


class ActionSpec(BaseModel):
    """One action of the vocabulary (see ``data/actions.yaml`` for the meaning of the kinds)."""

    name: str
    aliases: list[str] = Field(default_factory=list)
    description: str
    actor: ActorKind
    target: TargetKind
    require: list[Triple] = Field(default_factory=list)
    obtain: list[Triple] = Field(default_factory=list)
    primitives: list[str] = Field(default_factory=list)
    joint_primitives: dict[str, list[str]] = Field(default_factory=dict)

    def primitives_for(self, joint_type: str | None) -> list[str]:
        """The primitives of this action on a target moved by a joint of ``joint_type``."""
        return self.joint_primitives.get(joint_type or "", self.primitives)

    def expand(self, templates: list[Triple], actor: str, target: str) -> list[Triple]:
        """Substitute ``$actor`` and ``$target`` in state templates."""
        sub = {"$actor": actor, "$target": target}
        return [tuple(sub.get(x, x) for x in t) for t in templates]  # type: ignore[misc]


class Vocabulary(BaseModel):
    actions: dict[str, ActionSpec]

    def resolve(self, name: str) -> ActionSpec:
        """The action called ``name`` or one of its aliases (case-insensitive)."""
        key = name.strip().lower().replace(" ", "_")
        for spec in self.actions.values():
            if key == spec.name or key in spec.aliases:
                return spec
        raise UnknownActionError(
            f"unknown action {name!r}; known actions: {', '.join(sorted(self.actions))}"
        )

    def names(self) -> list[str]:
        return sorted(self.actions)


def load_vocabulary(path: str | Path | None = None) -> Vocabulary:
    """Load a vocabulary file (default: the shipped ``actions.yaml``)."""
    if path is None:
        return default_vocabulary()
    return _parse(Path(path).read_text(), str(path))


@lru_cache(maxsize=1)
def default_vocabulary() -> Vocabulary:
    text = resources.files("skilltransfer.library").joinpath("data/actions.yaml").read_text()
    return _parse(text, "actions.yaml")


def _parse(text: str, where: str) -> Vocabulary:
    raw = load_yaml(text) or {}
    try:
        actions = {k: ActionSpec(name=k, **v) for k, v in (raw.get("actions") or {}).items()}
        return Vocabulary(actions=actions)
    except (ValidationError, TypeError) as exc:
        raise LibraryError(f"{where}: invalid action vocabulary: {exc}") from None
