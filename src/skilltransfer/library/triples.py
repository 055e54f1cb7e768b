"""The scene as ``object(property) -> connection(property) -> object(property)`` triples.

This is the paper's third prompt stage: one line per relation, positions in metres (world frame),
joint ranges in m (slide) or rad (hinge).
"""

from __future__ import annotations

from skilltransfer.library.scene import JointRelation, Part, SceneGraph


def _vec(v: list[float]) -> str:
    return "[" + ", ".join(f"{x:.3f}" for x in v) + "]"


def _obj(p: Part) -> str:
    kind = "movable" if p.movable else "fixed"
    return f"{p.name}(category={p.category}, {kind}, position={_vec(p.position)})"


def relation_triples(graph: SceneGraph) -> list[str]:
    lines = []
    for r in graph.relations:
        if isinstance(r, JointRelation):
            conn = (
                f"joint(type={r.joint_type}, axis={_vec(r.axis)}, anchor={_vec(r.anchor)}, "
                f"range={_vec(r.range)}, position={r.position:.3f}, "
                f"open={100 * r.open_fraction:.0f}%)"
            )
        else:
            conn = f"{r.type}(relative_position={_vec(r.relative_position)})"
        lines.append(f"{_obj(graph.part(r.parent))} -> {conn} -> {_obj(graph.part(r.child))}")
    for key, value in sorted(graph.facts.items()):
        subject, relation = key.split("|", 1)
        lines.append(f"{subject}(actor) -> {relation} -> {value}")
    return lines
