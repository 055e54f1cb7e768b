"""Active contacts of the simulation, read from MuJoCo's contact list."""

from __future__ import annotations

from collections.abc import Iterator

GRIPPER_PREFIX = "gripper0"
"""robosuite's name prefix of the gripper's geoms."""


def contact_pairs(env) -> Iterator[tuple[int, int]]:
    """Each active contact both ways round, as (geom, other geom) ids."""
    d = env.sim.data._data
    for i in range(d.ncon):
        c = d.contact[i]
        yield int(c.geom1), int(c.geom2)
        yield int(c.geom2), int(c.geom1)


def is_gripper_geom(env, geom: int) -> bool:
    return GRIPPER_PREFIX in (env.sim.model._model.geom(geom).name or "")


def body_of(env, geom: int) -> int:
    return int(env.sim.model._model.geom_bodyid[geom])
