"""The scene graph: object parts and the joint, attach and spatial relations between them.

Positions are metres in the world frame (origin at the centre of the table top, +z up);
quaternions are w-x-y-z. One :class:`Part` per MJCF body. An *object* is a top-level body with
every body below it (a cabinet with its drawer and handle); ``Part.object`` names its root.
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from skilltransfer.library.errors import UnknownPartError

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Quat = Annotated[list[float], Field(min_length=4, max_length=4)]

GRIPPER = "gripper"
"""Name of the robot's end effector, the actor of most subtasks; it is not a scene part."""


class Box(BaseModel):
    """A world-axis-aligned box (m): centre and half extents."""

    model_config = ConfigDict(frozen=True)
    center: Vec3
    half_extents: Vec3

    @property
    def lower(self) -> np.ndarray:
        return np.asarray(self.center) - np.asarray(self.half_extents)

    @property
    def upper(self) -> np.ndarray:
        return np.asarray(self.center) + np.asarray(self.half_extents)


class Part(BaseModel):
    """One body of the scene."""

    name: str
    category: str
    object: str = Field(description="name of the top-level body this part belongs to")
    position: Vec3 = Field(description="body origin in the world frame, m")
    orientation: Quat = Field(description="body orientation in the world frame, w-x-y-z")
    half_extents: Vec3 = Field(description="half extents of the world AABB of its geoms, m")
    center: Vec3 = Field(description="centre of the world AABB of its geoms, m")
    mass: float = Field(description="body mass, kg")
    movable: bool = Field(description="a free body (freejoint): an object the robot can pick")
    geoms: list[Box] = Field(default_factory=list, description="world AABB of each collision geom")
    local_geoms: list[Box] = Field(
        default_factory=list,
        description="the same geoms' AABBs in the body frame (world AABBs are recomputed from "
        "them when the part moves, so rotations do not inflate them)",
    )

    @property
    def box(self) -> Box:
        return Box(center=self.center, half_extents=self.half_extents)


class JointRelation(BaseModel):
    """A slide or hinge joint: the child body moves relative to its parent. World frame."""

    type: Literal["joint"] = "joint"
    parent: str
    child: str
    joint: str = Field(description="MJCF joint name")
    joint_type: Literal["slide", "hinge"]
    axis: Vec3 = Field(description="unit joint axis in the world frame at the initial pose")
    anchor: Vec3 = Field(description="a point on the joint axis, world frame, m")
    range: Annotated[list[float], Field(min_length=2, max_length=2)] = Field(
        description="joint limits [low, high]: m for slide, rad for hinge"
    )
    damping: float = 0.0
    position: float = Field(description="current joint position, m or rad")
    initial_position: float = Field(0.0, description="joint position at import (MJCF qpos0)")
    relative_position: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    relative_orientation: Quat = Field(default_factory=lambda: [1.0, 0.0, 0.0, 0.0])

    @property
    def closed_position(self) -> float:
        """The range end nearest the initial position: the joint is closed there."""
        lo, hi = self.range
        return lo if abs(self.initial_position - lo) <= abs(self.initial_position - hi) else hi

    @property
    def open_position(self) -> float:
        """The range end opposite the closed end."""
        lo, hi = self.range
        return hi if self.closed_position == lo else lo

    @property
    def open_fraction(self) -> float:
        """Displacement from the closed end in the opening direction, as a fraction of the range."""
        span = self.open_position - self.closed_position
        return 0.0 if span == 0 else (self.position - self.closed_position) / span + 0.0


class AttachRelation(BaseModel):
    """A child body rigidly fixed to its parent (no joint between them)."""

    type: Literal["attach"] = "attach"
    parent: str
    child: str
    relative_position: Vec3
    relative_orientation: Quat


class SpatialRelation(BaseModel):
    """A spatial relation computed from geometry: ``child`` is IN / ON / BESIDE ``parent``."""

    type: Literal["in", "on", "beside"]
    parent: str
    child: str
    relative_position: Vec3 = Field(description="child position in the parent's frame, m")
    relative_orientation: Quat = Field(description="child orientation in the parent's frame")


Relation = Annotated[JointRelation | AttachRelation | SpatialRelation, Field(discriminator="type")]
SPATIAL_TYPES = ("in", "on", "beside")


class SceneGraph(BaseModel):
    """Parts, relations and the scene's symbolic facts (e.g. what the gripper holds)."""

    name: str
    source: str = Field("", description="the MJCF file the scene came from")
    parts: list[Part]
    relations: list[Relation] = Field(default_factory=list)
    facts: dict[str, str] = Field(
        default_factory=dict,
        description="'subject|relation' -> value, e.g. 'gripper|state': 'open'",
    )

    def canonical(self) -> SceneGraph:
        """The same graph with parts sorted by name and relations by (type, parent, child)."""
        kinds = ("joint", "attach", *SPATIAL_TYPES)
        return self.model_copy(
            update={
                "parts": sorted(self.parts, key=lambda p: p.name),
                "relations": sorted(
                    self.relations, key=lambda r: (kinds.index(r.type), r.parent, r.child)
                ),
                "facts": dict(sorted(self.facts.items())),
            }
        )

    # ---- lookups -------------------------------------------------------------------------
    def part(self, name: str) -> Part:
        for p in self.parts:
            if p.name == name:
                return p
        raise UnknownPartError(f"scene {self.name!r} has no part {name!r}")

    def has_part(self, name: str) -> bool:
        return any(p.name == name for p in self.parts)

    def joints(self) -> list[JointRelation]:
        return [r for r in self.relations if isinstance(r, JointRelation)]

    def spatial(self, kind: str | None = None) -> list[SpatialRelation]:
        return [
            r
            for r in self.relations
            if isinstance(r, SpatialRelation) and (kind is None or r.type == kind)
        ]

    def parent_of(self, name: str) -> str | None:
        """The kinematic parent (joint or attach edge) of a part, or None for a top-level body."""
        for r in self.relations:
            if isinstance(r, JointRelation | AttachRelation) and r.child == name:
                return r.parent
        return None

    def joint_for(self, name: str) -> JointRelation | None:
        """The joint that moves a part: its own, else that of the body it is attached to."""
        self.part(name)
        current: str | None = name
        while current is not None:
            for j in self.joints():
                if j.child == current:
                    return j
            current = self.parent_of(current) if self._attached(current) else None
        return None

    def _attached(self, name: str) -> bool:
        return any(isinstance(r, AttachRelation) and r.child == name for r in self.relations)

    def subtree(self, name: str) -> list[str]:
        """The part and every part below it along joint and attach edges."""
        out, stack = [], [name]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack.extend(
                r.child
                for r in self.relations
                if isinstance(r, JointRelation | AttachRelation) and r.parent == cur
            )
        return out

    def object_parts(self, obj: str) -> list[Part]:
        return [p for p in self.parts if p.object == obj]

    def objects(self) -> list[str]:
        return sorted({p.object for p in self.parts})

    def fact(self, subject: str, relation: str) -> str | None:
        return self.facts.get(f"{subject}|{relation}")

    def set_fact(self, subject: str, relation: str, value: str) -> None:
        self.facts[f"{subject}|{relation}"] = value
