"""Generated cabinet scenes (MJCF text) for the planning experiment, with their ground truth.

Kinds: a drawer (slide toward the robot, -x), a door hinged on the left or right front edge
(swinging toward the robot), a sliding door (slide along +y). Sizes in metres, world frame as in
the scene convention (origin at the table-top centre, robot at -x).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

TABLE = (
    '<body name="table"><geom name="table_top" type="box" size="0.4 0.4 0.025" '
    'pos="0 0 -0.025"/></body>'
)


VERTICAL_HANDLE = (
    '<geom type="capsule" size="0.008" fromto="0 0 -0.06 0 0 0.06"/>'
    '<geom type="box" size="0.0145 0.006 0.006" pos="0.0145 0 0.05"/>'
    '<geom type="box" size="0.0145 0.006 0.006" pos="0.0145 0 -0.05"/>'
)
"""A vertical bar handle with two posts toward the door (in the handle body's frame)."""


@dataclass
class Variant:
    name: str
    xml: str
    handle: str = field(metadata={"doc": "the handle a correct plan grasps"})
    cups: list[str] = field(default_factory=list)
    description: str = ""


def cup_xml(name: str, x: float, y: float, z_bottom: float) -> str:
    stripes = "".join(
        f'<geom type="box" size="0.0015 0.004 0.038" contype="0" conaffinity="0" density="0" '
        f'pos="{0.0305 * math.cos(a):.4f} {0.0305 * math.sin(a):.4f} 0" '
        f'euler="0 0 {math.degrees(a):.1f}"/>'
        for a in (k * math.pi / 3 for k in range(6))
    )
    return (
        f'<body name="{name}" pos="{x:.4f} {y:.4f} {z_bottom + 0.0405:.4f}"><freejoint/>'
        f'<geom type="cylinder" size="0.03 0.04" mass="0.12"/>{stripes}</body>'
    )


def cabinet_xml(
    prefix: str,
    kind: str,
    x: float = 0.12,
    y: float = 0.0,
    height: float = 0.22,
    depth: float = 0.32,
    width: float = 0.4,
    lift: float = 0.0,
    travel: float = 0.24,
    cups: int = 0,
    cup_prefix: str = "cup",
) -> tuple[str, str, list[str]]:
    """(body XML + cup XML, handle name, cup names) of one cabinet standing at (x, y, lift)."""
    hx, hy, hz = depth / 2, width / 2, height / 2
    wall = 0.01
    shell = [
        f'<geom type="box" size="{hx} {hy} {wall}" pos="0 0 {wall}"/>',
        f'<geom type="box" size="{hx} {wall} {hz - wall}" pos="0 {hy - wall} {hz}"/>',
        f'<geom type="box" size="{hx} {wall} {hz - wall}" pos="0 {-hy + wall} {hz}"/>',
        f'<geom type="box" size="{wall} {hy - 2 * wall} {hz - wall}" pos="{hx - wall} 0 {hz}"/>',
    ]
    cup_names = [f"{cup_prefix}_{k + 1}" for k in range(cups)]
    spread = [(-0.5 + (k + 0.5) / max(cups, 1)) * (width - 0.12) for k in range(cups)]
    if kind == "drawer":
        shell.append(f'<geom type="box" size="{hx} {hy} {wall}" pos="0 0 {height - wall}"/>')
        dz = 2 * wall + 0.006
        dhx, dhy, dh = hx - 0.025, hy - 0.025, min(0.09, height - dz - 0.03)
        inner = (
            f'<body name="{prefix}_drawer" pos="0 0 {dz}">'
            f'<joint name="{prefix}_slide" type="slide" axis="-1 0 0" range="0 {travel}" '
            'damping="8"/>'
            f'<geom type="box" size="{dhx} {dhy} 0.005"/>'
            f'<geom type="box" size="{dhx} 0.005 {dh / 2}" pos="0 {dhy - 0.005} {dh / 2}"/>'
            f'<geom type="box" size="{dhx} 0.005 {dh / 2}" pos="0 {-dhy + 0.005} {dh / 2}"/>'
            f'<geom type="box" size="0.005 {dhy} {dh / 2}" pos="{dhx - 0.005} 0 {dh / 2}"/>'
            f'<geom type="box" size="0.008 {hy - 0.02} {dh / 2 + 0.02}" '
            f'pos="{-dhx - 0.008} 0 {dh / 2 + 0.01}"/>'
            f'<body name="{prefix}_drawer_handle" pos="{-dhx - 0.045} 0 {dh / 2 + 0.02}">'
            '<geom type="capsule" size="0.008" fromto="0 -0.07 0 0 0.07 0"/>'
            '<geom type="box" size="0.0145 0.006 0.006" pos="0.0145 0.06 0"/>'
            '<geom type="box" size="0.0145 0.006 0.006" pos="0.0145 -0.06 0"/>'
            "</body></body>"
        )
        handle = f"{prefix}_drawer_handle"
        z0 = lift + dz + 0.005
        cup_xy = [(x - dhx / 3, y + s) for s in spread]
    elif kind in ("door_left", "door_right"):
        side = 1 if kind == "door_left" else -1
        rng = "-1.6 0" if side == 1 else "0 1.6"
        inner = (
            f'<body name="{prefix}_door" pos="{-hx - 0.008} {side * (hy - 0.01)} {hz}">'
            f'<joint name="{prefix}_hinge" type="hinge" axis="0 0 1" range="{rng}" '
            'damping="0.5"/>'
            f'<geom type="box" size="0.006 {hy - 0.012} {hz - 0.012}" '
            f'pos="0 {-side * (hy - 0.01)} 0"/>'
            f'<body name="{prefix}_door_handle" pos="-0.035 {-side * (2 * hy - 0.07)} 0">'
            f"{VERTICAL_HANDLE}</body></body>"
        )
        handle = f"{prefix}_door_handle"
        z0 = lift + 2 * wall
        cup_xy = [(x + 0.01, y + s) for s in spread]
    elif kind == "sliding":
        inner = (
            f'<body name="{prefix}_door" pos="{-hx - 0.008} 0 {hz}">'
            f'<joint name="{prefix}_slide" type="slide" axis="0 1 0" range="0 {width - 0.04}"'
            ' damping="5"/>'
            f'<geom type="box" size="0.006 {hy - 0.012} {hz - 0.012}"/>'
            f'<body name="{prefix}_door_handle" pos="-0.035 {-hy + 0.06} 0">'
            f"{VERTICAL_HANDLE}</body></body>"
        )
        handle = f"{prefix}_door_handle"
        z0 = lift + 2 * wall
        cup_xy = [(x + 0.01, y + s) for s in spread]
    else:
        raise ValueError(f"unknown cabinet kind {kind!r}")
    body = f'<body name="{prefix}" pos="{x} {y} {lift}">{"".join(shell)}{inner}</body>'
    if lift > 0:
        body += (
            f'<body name="{prefix}_stand" pos="{x} {y} {lift / 2}"><geom type="box" '
            f'size="{hx} {hy} {lift / 2}"/></body>'
        )
    cups_xml = "".join(
        cup_xml(n, cx, cy, z0) for n, (cx, cy) in zip(cup_names, cup_xy, strict=True)
    )
    return body + cups_xml, handle, cup_names


def _scene(name: str, bodies: str) -> str:
    return (
        f'<mujoco model="{name}"><compiler angle="degree"/><worldbody>{TABLE}{bodies}'
        "</worldbody></mujoco>"
    )


def distractor_block(name: str, x: float, y: float) -> str:
    return (
        f'<body name="{name}" pos="{x} {y} 0.03"><freejoint/>'
        '<geom type="box" size="0.03 0.03 0.03" mass="0.2"/></body>'
    )


def planning_variants() -> list[Variant]:
    """The scenes of ``skilltransfer experiment planning`` (12 variants)."""
    out: list[Variant] = []

    def add(name: str, desc: str, kind: str, extra: str = "", **kw) -> None:
        body, handle, cups = cabinet_xml("cabinet", kind, **kw)
        out.append(Variant(name, _scene(name, body + extra), handle, cups, desc))

    add("door_left_1cup", "door hinged left, 1 cup", "door_left", cups=1)
    add("door_right_2cups", "door hinged right, 2 cups", "door_right", cups=2)
    add(
        "door_left_3cups_block",
        "door hinged left, 3 cups, a block on the table",
        "door_left",
        distractor_block("block_1", -0.2, 0.3),
        cups=3,
    )
    add("sliding_2cups", "sliding door, 2 cups", "sliding", cups=2)
    add(
        "sliding_3cups_block",
        "sliding door, 3 cups, a block",
        "sliding",
        distractor_block("block_1", -0.25, -0.3),
        cups=3,
    )
    add(
        "drawer_low_1cup",
        "shallow low drawer, 1 cup",
        "drawer",
        height=0.16,
        depth=0.28,
        travel=0.2,
        cups=1,
    )
    add("drawer_raised_2cups", "drawer raised 0.1 m on a stand, 2 cups", "drawer", lift=0.1, cups=2)
    add("drawer_deep_3cups", "deep drawer, 3 cups", "drawer", depth=0.4, travel=0.32, cups=3)
    add(
        "door_right_1cup_block",
        "door hinged right, 1 cup, a block",
        "door_right",
        distractor_block("block_1", -0.2, -0.3),
        cups=1,
    )
    # a cup outside the cabinet is not one of the cups to take out
    body, handle, cups = cabinet_xml("cabinet", "door_left", cups=2)
    outside = cup_xml("cup_9", -0.25, 0.3, 0.0)
    out.append(
        Variant(
            "door_left_2cups_outside_cup",
            _scene("door_left_2cups_outside_cup", body + outside),
            handle,
            cups,
            "door hinged left, 2 cups inside, one cup outside on the table",
        )
    )
    # two cabinets: only the one with the cups is the target
    empty, _, _ = cabinet_xml(
        "side_cabinet",
        "drawer",
        x=0.12,
        y=0.0,
        height=0.16,
        depth=0.2,
        width=0.3,
        travel=0.15,
        cups=0,
    )
    empty = empty.replace('pos="0.12 0.0 0.0"', 'pos="0.2 0.25 0.0"', 1)
    body, handle, cups = cabinet_xml("cabinet", "door_right", y=-0.2, width=0.36, cups=2)
    out.append(
        Variant(
            "two_cabinets",
            _scene("two_cabinets", body + empty),
            handle,
            cups,
            "an empty drawer cabinet beside a door cabinet with 2 cups",
        )
    )
    add(
        "drawer_3cups_block",
        "drawer, 3 cups, a block",
        "drawer",
        distractor_block("block_1", -0.25, 0.3),
        cups=3,
    )
    return out
