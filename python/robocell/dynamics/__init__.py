"""Dynamics of serial robots (textbook lecture 9).

The methods live on :class:`robocell.Robot` (mixin :class:`DynamicsMethods`):
``rne``, ``inertia``, ``coriolis``, ``gravload``, ``energy``, ``accel``, ``fdyn``,
``drive_forces`` and ``lagrange``. This package adds the typed results and the
motion-file reader.
"""

from robocell.dynamics.api import DynamicsMethods
from robocell.dynamics.motion_file import SampledMotion, quintic, read_motion
from robocell.dynamics.results import DriveForces, FdynResult, LimitEvent, Payload, Violation

__all__ = [
    "DriveForces",
    "DynamicsMethods",
    "FdynResult",
    "LimitEvent",
    "Payload",
    "SampledMotion",
    "Violation",
    "quintic",
    "read_motion",
]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
