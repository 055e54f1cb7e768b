"""Plans: the output of task-level transfer, an ordered list of subtasks for one scene."""

from __future__ import annotations

from pydantic import BaseModel, Field

from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.task import Subtask
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary


class Plan(BaseModel):
    """A subtask sequence {action, actor, target, require, obtain} for ``scene``."""

    task: str = Field(description="the new task, in words")
    scene: str
    target: str | None = Field(None, description="the object the task manipulates")
    subtasks: list[Subtask]


def complete_subtask(st: Subtask, graph: SceneGraph, vocab: Vocabulary | None = None) -> Subtask:
    """Canonical action name, and the vocabulary's default Require/Obtain and primitives added.

    Only call on a subtask whose action, actor and target exist (the validator checks that).
    """
    vocab = vocab or default_vocabulary()
    spec = vocab.resolve(st.action)
    joint = graph.joint_for(st.target) if graph.has_part(st.target) else None
    require = list(dict.fromkeys([*spec.expand(spec.require, st.actor, st.target), *st.require]))
    obtain = list(dict.fromkeys([*spec.expand(spec.obtain, st.actor, st.target), *st.obtain]))
    return st.model_copy(
        update={
            "action": spec.name,
            "require": require,
            "obtain": obtain,
            "primitives": st.primitives or spec.primitives_for(joint.joint_type if joint else None),
        }
    )
