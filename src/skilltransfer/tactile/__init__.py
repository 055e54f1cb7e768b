"""Physical-level transfer: tactile contour extraction, pose estimation and correction (issue 6).

Not built yet: this layer is planned, see the issue named above.
"""
