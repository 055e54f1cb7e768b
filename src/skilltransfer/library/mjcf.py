"""Build a scene graph from a MuJoCo MJCF file, parsed and compiled by MuJoCo itself.

The model is compiled at its initial pose (``qpos0``) and every non-world body becomes a
:class:`~skilltransfer.library.scene.Part`. Poses are world-frame, quaternions w-x-y-z.
"""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import numpy as np

from skilltransfer.frames import relative_pose
from skilltransfer.library.errors import SceneFileError
from skilltransfer.library.scene import (
    GRIPPER,
    AttachRelation,
    Box,
    JointRelation,
    Part,
    Relation,
    SceneGraph,
)
from skilltransfer.library.spatial import spatial_relations

CATEGORY_PREFIX = "category:"
_JOINT_TYPES = {mujoco.mjtJoint.mjJNT_SLIDE: "slide", mujoco.mjtJoint.mjJNT_HINGE: "hinge"}


def category_from_name(name: str) -> str:
    """The last underscore-separated word of a body name without digits: ``cup_2`` -> ``cup``."""
    words = [re.sub(r"\d", "", w) for w in name.split("_")]
    words = [w for w in words if w]
    return words[-1].lower() if words else name.lower()


def load_model(path: str | Path) -> mujoco.MjModel:
    """Compile an MJCF file with MuJoCo; errors name the file."""
    path = Path(path)
    if not path.is_file():
        raise SceneFileError(f"{path}: no such scene file")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:  # MuJoCo reports XML and model errors as ValueError
        msg = " ".join(str(exc).split())
        raise SceneFileError(f"{path}: MuJoCo rejected the MJCF: {msg}") from None


def scene_from_mjcf(path: str | Path, name: str | None = None) -> SceneGraph:
    """Parse ``path`` into a scene graph named ``name`` (default: the file's stem)."""
    path = Path(path)
    model = load_model(path)
    return scene_from_model(model, name or path.stem, source=str(path))


def scene_from_model(model: mujoco.MjModel, name: str, source: str = "") -> SceneGraph:
    """Scene graph of a compiled model at its initial pose."""
    where = source or name
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    categories = _category_overrides(model)

    parts: list[Part] = []
    relations: list[Relation] = []
    body_names = [model.body(i).name for i in range(model.nbody)]
    for b in range(1, model.nbody):
        bname = body_names[b]
        if not bname:
            raise SceneFileError(f"{where}: body #{b} has no name; every body needs one")
        if bname == GRIPPER:
            raise SceneFileError(f"{where}: body name {GRIPPER!r} is reserved for the robot")
        movable, joints = _joints_of(model, b, where)
        boxes, local_boxes = _geom_boxes(model, data, b)
        pos, q = data.xpos[b].copy(), data.xquat[b].copy()
        if boxes:
            lo = np.min([bx.lower for bx in boxes], axis=0)
            hi = np.max([bx.upper for bx in boxes], axis=0)
            center, half = (lo + hi) / 2, (hi - lo) / 2
        else:
            center, half = pos, np.zeros(3)
        parts.append(
            Part(
                name=bname,
                category=categories.get(bname, category_from_name(bname)),
                object=body_names[model.body_rootid[b]],
                position=_r(pos),
                orientation=_r(q),
                half_extents=_r(half),
                center=_r(center),
                mass=float(model.body_mass[b]),
                movable=movable,
                geoms=boxes,
                local_geoms=local_boxes,
            )
        )
        parent = int(model.body_parentid[b])
        if parent == 0 or movable:
            continue
        rel_pos, rel_q = relative_pose(data.xpos[parent], data.xquat[parent], pos, q)
        common = {
            "parent": body_names[parent],
            "child": bname,
            "relative_position": _r(rel_pos),
            "relative_orientation": _r(rel_q),
        }
        if not joints:
            relations.append(AttachRelation(**common))
        for j in joints:
            relations.append(_joint_relation(model, data, j, where, common))

    unknown = set(categories) - set(body_names)
    if unknown:
        raise SceneFileError(
            f"{where}: custom text {CATEGORY_PREFIX}{sorted(unknown)[0]} names no body"
        )
    graph = SceneGraph(name=name, source=source, parts=parts, relations=relations)
    graph.relations.extend(spatial_relations(graph))
    graph.set_fact(GRIPPER, "state", "open")
    graph.set_fact(GRIPPER, "holding", "none")
    return graph.canonical()


def _r(values: np.ndarray) -> list[float]:
    """Floats rounded to 1e-9 (nm, nrad): drops compiler noise such as 0.11599999999999999."""
    return [round(float(x), 9) + 0.0 for x in values]


def _category_overrides(model: mujoco.MjModel) -> dict[str, str]:
    out = {}
    for i in range(model.ntext):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_TEXT, i) or ""
        if name.startswith(CATEGORY_PREFIX):
            adr, size = int(model.text_adr[i]), int(model.text_size[i])
            data = bytes(model.text_data[adr : adr + size]).rstrip(b"\0").decode()
            out[name[len(CATEGORY_PREFIX) :]] = data.strip().lower()
    return out


def _joints_of(model: mujoco.MjModel, body: int, where: str) -> tuple[bool, list[int]]:
    """(is a free body, the body's slide/hinge joint ids)."""
    adr, num = int(model.body_jntadr[body]), int(model.body_jntnum[body])
    ids = list(range(adr, adr + num)) if num > 0 else []
    bname = model.body(body).name
    free = [j for j in ids if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    other = [j for j in ids if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE]
    for j in other:
        if model.jnt_type[j] not in _JOINT_TYPES:
            raise SceneFileError(
                f"{where}: body {bname!r}: joint {model.joint(j).name!r} is a ball joint; "
                "only slide and hinge joints (and freejoints) are supported"
            )
    if free and model.body_parentid[body] != 0:
        raise SceneFileError(f"{where}: body {bname!r}: a freejoint body must be top-level")
    return bool(free), other


def _joint_relation(
    model: mujoco.MjModel, data: mujoco.MjData, j: int, where: str, common: dict
) -> JointRelation:
    jname = model.joint(j).name or f"{common['child']}_joint{j}"
    if not model.jnt_limited[j]:
        raise SceneFileError(
            f"{where}: joint {jname!r} of body {common['child']!r} has no range; "
            'articulated parts need a limited joint (range="lo hi")'
        )
    adr = int(model.jnt_qposadr[j])
    return JointRelation(
        **common,
        joint=jname,
        joint_type=_JOINT_TYPES[model.jnt_type[j]],
        axis=_r(data.xaxis[j]),
        anchor=_r(data.xanchor[j]),
        range=model.jnt_range[j].tolist(),
        damping=float(model.dof_damping[model.jnt_dofadr[j]]),
        position=float(data.qpos[adr]),
        initial_position=float(model.qpos0[adr]),
    )


def _geom_boxes(
    model: mujoco.MjModel, data: mujoco.MjData, body: int
) -> tuple[list[Box], list[Box]]:
    """AABBs of each colliding, non-plane geom of a body (from MuJoCo's ``geom_aabb``): in the
    world frame, and in the body frame (purely visual geoms, contype = conaffinity = 0, are
    left out)."""
    boxes, local = [], []
    body_rot = data.xmat[body].reshape(3, 3)
    adr, num = int(model.body_geomadr[body]), int(model.body_geomnum[body])
    for g in range(adr, adr + max(num, 0)):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
            continue
        if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0:
            continue
        local_c, local_h = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
        rot = data.geom_xmat[g].reshape(3, 3)
        center = data.geom_xpos[g] + rot @ local_c
        half = np.abs(rot) @ local_h
        boxes.append(Box(center=_r(center), half_extents=_r(half)))
        in_body = body_rot.T @ rot
        local.append(
            Box(
                center=_r(body_rot.T @ (center - data.xpos[body])),
                half_extents=_r(np.abs(in_body) @ local_h),
            )
        )
    return boxes, local
