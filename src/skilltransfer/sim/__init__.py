"""The simulated world: robosuite scenes from MJCF and action primitives (issue 3).

Not built yet: this layer is planned, see the issue named above.
"""
