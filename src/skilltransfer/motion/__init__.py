"""Motion-level transfer:
voxel maps from the scene graph, A* with the collision loss, trajectories (issue 5).

Not built yet: this layer is planned, see the issue named above.
"""
