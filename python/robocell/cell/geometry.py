"""Frames and characteristic points of the cell (textbook §12 and §15).

Every equipment frame has Z up, X toward its front face and Y along the process. The
part's point P is given in the equipment frame; the removal direction d (equipment
frame) is the way the part leaves its fixture. For a move between two pieces of
equipment the four characteristic points are

- A_H: the part point at the start, A_Y = A_H + s·d (departure, "perpendicular to the
  support surface to a safe distance" s),
- A_П = A_K + s·d at the target, A_K: the part point at the target,

first in the equipment frames, then in the cell frame and — through the robot's base —
in the robot frame. The gripper's orientation at a point: an **end** gripper takes the
part along its own axis, so the tool z axis points against the removal direction
(z_tool = −d); a **side** gripper grips across it, entering the zone from the entry
side e, so z_tool = −e (⊥ d). The tool x axis is the equipment's X (its front) made
orthogonal to z_tool (or its Z when X is parallel to z_tool).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robocell.cell.description import Direction, Equipment, Frame, Gripper, Units

Array = NDArray[np.float64]

_AXES: dict[str, Array] = {
    "+X": np.array([1.0, 0, 0]),
    "-X": np.array([-1.0, 0, 0]),
    "+Y": np.array([0, 1.0, 0]),
    "-Y": np.array([0, -1.0, 0]),
    "+Z": np.array([0, 0, 1.0]),
    "-Z": np.array([0, 0, -1.0]),
}


def length_scale(units: Units) -> float:
    return {"mm": 1e-3, "cm": 1e-2, "m": 1.0}[units.length]


def angle_scale(units: Units) -> float:
    return np.pi / 180 if units.angle == "deg" else 1.0


def rot_z(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rpy_matrix(r: float, p: float, y: float) -> Array:
    cr, sr, cp, sp = np.cos(r), np.sin(r), np.cos(p), np.sin(p)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    return rot_z(y) @ ry @ rx


def frame_pose(f: Frame, units: Units) -> Array:
    """The 4x4 pose (SI) of a frame written in file units."""
    T = np.eye(4)
    T[:3, 3] = np.asarray(f.xyz) * length_scale(units)
    a = angle_scale(units)
    if f.rpy is not None:
        T[:3, :3] = rpy_matrix(*(np.asarray(f.rpy) * a))
    elif f.rotation is not None:
        T[:3, :3] = rot_z(f.rotation * a)
    return T


def direction(d: Direction) -> Array:
    return _AXES[d].copy()


@dataclass(frozen=True)
class StationPoints:
    """The part point and the departure/approach point of one piece of equipment, as
    cell-frame tool poses (4x4, m)."""

    equipment: str
    part: Array
    approach: Array
    removal_cell: Array


def tool_orientation(eq_pose: Array, removal: Array, entry: Array, gripper: Gripper) -> Array:
    """Rotation (cell frame) of the tool at the part, by gripper type (module docstring)."""
    R = eq_pose[:3, :3]
    d = R @ removal
    e = R @ entry
    if gripper.type == "end":
        z = -d
    else:
        if abs(float(np.dot(e, d))) > 1 - 1e-9:
            raise ValueError(
                "a side gripper cannot enter along the removal direction; choose another entry side"
            )
        z = -e
    ref = R[:, 0] if abs(float(np.dot(R[:, 0], z))) < 0.99 else R[:, 2]
    x = ref - np.dot(ref, z) * z
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def station_points(
    eq: Equipment, gripper: Gripper, units: Units, entry: Direction | None = None
) -> StationPoints:
    """Part pose and departure/approach pose of a piece of equipment (cell frame, SI)."""
    ls = length_scale(units)
    E = frame_pose(eq.frame, units)
    removal = direction(eq.removal_direction())
    ent = direction(entry or eq.entry or "+X")
    R = tool_orientation(E, removal, ent, gripper)
    part = np.eye(4)
    part[:3, :3] = R
    part[:3, 3] = (E @ np.append(np.asarray(eq.point) * ls, 1.0))[:3]
    approach = part.copy()
    d_cell = E[:3, :3] @ removal
    approach[:3, 3] = part[:3, 3] + eq.safe_distance * ls * d_cell
    return StationPoints(eq.id, part, approach, d_cell)
