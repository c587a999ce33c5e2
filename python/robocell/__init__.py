"""robocell — design and verify robotic work cells.

Serial manipulators from their kinematic pair (DH) table (:class:`Robot`), poses
(:class:`Pose`, SE(3) in the habits of spatialmath's ``SE3``), motion
laws and joint splines (:mod:`robocell.motion`), parallel n-pods
(:mod:`robocell.parallel`), Petri nets of the cell logic (:mod:`robocell.petri`)
and the cell planner. Internal units are SI (m, rad, s, kg, N, N·m).
"""

from __future__ import annotations

from robocell import models
from robocell._native import __version__
from robocell.errors import (
    ArgumentTypeError,
    ConvergenceError,
    InputError,
    LimitError,
    ModelError,
    ModelWarning,
    RobocellError,
    RobocellWarning,
)
from robocell.robot import Robot
from robocell.spatial import Pose

_SUBPACKAGES = ("cell", "dynamics", "ik", "motion", "parallel", "petri", "schedule", "spatial", "urdf")


def __getattr__(name: str) -> object:
    """Subpackages load on first use (``robocell.petri``, ``robocell.cell`` …), so
    ``import robocell`` stays fast; ``NPod`` and ``Net`` are re-exported the same way."""
    import importlib

    if name in _SUBPACKAGES:
        return importlib.import_module(f"robocell.{name}")
    if name == "NPod":
        return importlib.import_module("robocell.parallel").NPod
    if name == "Net":
        return importlib.import_module("robocell.petri").Net
    raise AttributeError(f"module 'robocell' has no attribute {name!r}")


__all__ = [
    "__version__",
    "Robot",
    "Pose",
    "models",
    "RobocellError",
    "ModelError",
    "InputError",
    "ArgumentTypeError",
    "ConvergenceError",
    "LimitError",
    "RobocellWarning",
    "ModelWarning",
]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
