"""Spatial values: :class:`Pose` (SE(3), spatialmath-style), :func:`pose_array` (the
one conversion of Pose / SE3 / sequences to (4, 4) or (N, 4, 4) arrays), :func:`poses`."""

from __future__ import annotations

from robocell.spatial.pose import Pose, pose_array, poses

__all__ = ["Pose", "pose_array", "poses"]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
