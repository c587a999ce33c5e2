"""Small rigid-body helpers on 4x4 homogeneous matrices (SI), as URDF writes poses.

URDF ``<origin xyz rpy>``: T = Trans(xyz) · Rz(yaw) Ry(pitch) Rx(roll) (ROS REP 103 fixed
axes roll-pitch-yaw); ``<axis>`` is a direction in the joint frame.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def rot_x(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rot_z(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def pose(r: Array | None = None, p: Any = (0.0, 0.0, 0.0)) -> Array:
    t = np.eye(4)
    if r is not None:
        t[:3, :3] = r
    t[:3, 3] = p
    return t


def rpy_matrix(rpy: Any) -> Array:
    """URDF/robot-file roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    return rot_z(y) @ rot_y(p) @ rot_x(r)


def origin(xyz: Any, rpy: Any) -> Array:
    return pose(rpy_matrix(rpy), xyz)


def matrix_rpy(r: Array) -> tuple[float, float, float]:
    """(roll, pitch, yaw) of a rotation, exact to rounding also near pitch = ±90°.

    Yaw and pitch come from the first column; roll is then read from the remaining
    rotation Ry(−p) Rz(−y) R = Rx(roll), so any ill-conditioning of yaw near the singular
    pitch is absorbed by roll and the product stays exact.
    """
    yaw = math.atan2(r[1, 0], r[0, 0]) if math.hypot(r[1, 0], r[0, 0]) > 1e-300 else 0.0
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    m = rot_y(-pitch) @ rot_z(-yaw) @ r
    roll = math.atan2(m[2, 1], m[1, 1])
    return roll, pitch, yaw


def clean(v: float) -> float:
    """Drop rounding noise so written files read well (|v| < 1e-15 → 0)."""
    return 0.0 if abs(v) < 1e-15 else float(v)


def vec(v: Any) -> list[float]:
    return [clean(x) for x in v]


def xyz_rpy(t: Array) -> tuple[list[float], list[float]]:
    return vec(t[:3, 3]), vec(matrix_rpy(t[:3, :3]))
