"""Dimensions of robosuite's Robotiq 140 gripper (IIWA's default) used for planning, m.

The end-effector site sits at the fingertips' lower end; the hand and wrist rise above it.
"""

FINGER_OFFSET = 0.075
"""From the grasp centre to each open fingertip, along the closing direction."""
HAND_RADIUS = 0.045
"""Radius of the capsule that stands for the hand in path planning."""
HAND_HEIGHT = 0.15
"""Height of that capsule above the end-effector site."""

FOOTPRINT = [
    # fingertips and pads, open and along their closing sweep towards a 3 cm object
    *[(s * u, 0.0, -0.006, 0.065) for s in (1, -1) for u in (0.045, 0.06, 0.07)],
    *[(s * 0.095, 0.0, 0.03, 0.165) for s in (1, -1)],  # inner and outer fingers
    *[(s * 0.03, t * 0.035, 0.117, 0.21) for s in (1, -1) for t in (1, -1)],  # the hand
]
"""The open gripper pointing down, as (u along the closing direction, v across it, z_lo, z_hi)
above the end-effector site, m (measured on the model's collision geoms)."""
