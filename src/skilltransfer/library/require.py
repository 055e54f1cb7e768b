"""The Require query's answer: what the motion layer needs to execute one subtask.

Positions are world-frame metres, quaternions w-x-y-z, joint values m (slide) or rad (hinge).
"""

from __future__ import annotations

from pydantic import BaseModel, Field

from skilltransfer.library.scene import JointRelation, Part
from skilltransfer.library.vocabulary import default_vocabulary


class JointInfo(BaseModel):
    """The joint that moves the target: the target's own, or that of the body it is attached to."""

    joint: str
    joint_type: str
    parent: str
    child: str = Field(description="the jointed body")
    axis: list[float]
    anchor: list[float]
    range: list[float]
    damping: float
    position: float
    closed_position: float
    open_position: float
    open_fraction: float


class RequireResult(BaseModel):
    scene: str
    action: str
    actor: str
    target: str
    target_part: Part
    joint: JointInfo | None = None
    attached_to: str | None = Field(None, description="the jointed body the target is fixed to")
    actor_state: dict[str, str] = Field(default_factory=dict)
    actor_part: Part | None = Field(None, description="the actor's pose when it is a scene part")
    require: list[tuple[str, str, str]] = Field(
        default_factory=list, description="the action's default Require states"
    )


def build_require(
    scene: str,
    action: str,
    actor: str,
    target: str,
    target_part: Part,
    joint: JointRelation | None,
    via: str | None,
    facts: dict[str, str],
    actor_part: Part | None,
) -> RequireResult:
    spec = default_vocabulary().resolve(action)
    info = None
    if joint is not None:
        info = JointInfo(
            joint=joint.joint,
            joint_type=joint.joint_type,
            parent=joint.parent,
            child=joint.child,
            axis=joint.axis,
            anchor=joint.anchor,
            range=joint.range,
            damping=joint.damping,
            position=joint.position,
            closed_position=joint.closed_position,
            open_position=joint.open_position,
            open_fraction=joint.open_fraction,
        )
    return RequireResult(
        scene=scene,
        action=spec.name,
        actor=actor,
        target=target,
        target_part=target_part,
        joint=info,
        attached_to=via,
        actor_state=facts,
        actor_part=actor_part,
        require=spec.expand(spec.require, actor, target),
    )
