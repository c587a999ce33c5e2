"""Inverse kinematics (textbook lecture 8).

The robot methods (``ikine_LM``, ``ikine_a``, ``ikine``, ``ikine_penalty``, ``track``,
``path_deviation``, ``joint_rates``, ``jacobian_inverse``, ``resolved_rate``) come with
:class:`robocell.Robot` through the :class:`~robocell.ik.api.IKMethods` mixin; the
functions here need no robot.
"""

from robocell.ik.api import IKMethods
from robocell.ik.branches import branch_bits, branch_name
from robocell.ik.functions import (
    arc,
    central_differences,
    lagrange,
    lagrange_polynomial,
    line,
    spline,
    zxz,
    zyz,
)
from robocell.ik.results import (
    AnalyticSolutions,
    Deviation,
    Dropped,
    IKSolution,
    IKSolutions,
    Jump,
    PenaltyResult,
    Rates,
    RateTrack,
    Track,
)

__all__ = [
    "IKMethods",
    "AnalyticSolutions",
    "Deviation",
    "Dropped",
    "IKSolution",
    "IKSolutions",
    "Jump",
    "PenaltyResult",
    "RateTrack",
    "Rates",
    "Track",
    "arc",
    "branch_bits",
    "branch_name",
    "central_differences",
    "lagrange",
    "lagrange_polynomial",
    "line",
    "spline",
    "zxz",
    "zyz",
]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
