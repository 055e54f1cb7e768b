"""Physical-level transfer: tactile contour extraction, object pose and pose correction.

Public API::

    from skilltransfer.tactile import extract, load_frame, in_plane_rotation, correction

Image coordinates: x right, y down, pixels; line angles in [0, 180) degrees from +x towards +y.
Quaternions w-x-y-z.
"""

from skilltransfer.tactile.contour import Contour, Line, extract, overlay
from skilltransfer.tactile.errors import TactileError, TactileImageError
from skilltransfer.tactile.image import check_frame, load_frame
from skilltransfer.tactile.pose import correction, in_plane_rotation, object_in_world

__all__ = [
    "Contour",
    "Line",
    "TactileError",
    "TactileImageError",
    "check_frame",
    "correction",
    "extract",
    "in_plane_rotation",
    "load_frame",
    "object_in_world",
    "overlay",
]
