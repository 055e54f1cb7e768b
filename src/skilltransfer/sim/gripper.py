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

GRASP_CLEARANCE = 0.015
"""m: the least clearance a top-down grasp may keep between the footprint's points and any
other part (the grasp keeps the most it can find)."""
PLACEMENT_GRASP_CLEARANCE = 0.02
"""m: objects are only placed where each has a top-down grasp keeping this much, a reserve for
objects nudged or turned in place during an episode. (It did not remove the open finger
touching a cabinet's back wall on 2 of 50 door seeds: that comes from the arm's tracking error
there, see the README's Table I notes.)"""
