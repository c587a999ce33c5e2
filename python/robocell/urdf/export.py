"""URDF export: any robocell robot as URDF XML text (SI units).

A URDF joint axis passes through the child link frame's origin (ROS ``urdf`` XML: the
joint ``<origin>`` is the child link frame, the ``<axis>`` is in that frame), which a
standard-DH frame in general does not (its origin sits on the *next* axis), so the
exported link frame of link i is the frame whose z axis is joint i's axis, moved by the
joint: for modified DH and general robots that is frame i itself; for standard DH it is
frame i−1 · Rz(q_i) (or · Tz(q_i)) and the fixed part Tz(s) Tx(a) Rx(α) moves into the
next joint's origin. Inertial data is transformed accordingly, ``base`` and ``tool``
become fixed joints (``world`` → ``base_link`` and last link → ``tool``). Forward
kinematics of the tool is preserved exactly. Not carried by URDF (dropped): acceleration
limits, motor inertia and gear ratio, gravity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

import numpy as np

from robocell.errors import ModelError
from robocell.urdf.rigid import Array, clean, origin, pose, rot_x, rot_z, xyz_rpy

if TYPE_CHECKING:
    from robocell.robot import Robot

_LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_ANGLE = {"rad": 1.0, "deg": math.pi / 180.0}


def _trans(x: float, y: float, z: float) -> Array:
    return pose(None, (x, y, z))


def _rx(a: float) -> Array:
    return pose(rot_x(a))


def _rz(a: float) -> Array:
    return pose(rot_z(a))


@dataclass
class _Row:
    """Joint i as frame_{i−1} · before · Motion(axis, q + offset) · after (SI)."""

    before: Array
    axis: Array
    after: Array


def _joint_rows(robot: Robot) -> list[_Row]:
    """Each joint of a robot in the `_Row` form, from its description (mirrors the core)."""
    d = robot.to_dict()
    conv = robot.convention
    rows: list[_Row] = []
    if conv == "general":
        units = d.get("units", {})
        lu = _LENGTH[units.get("length", "m")]
        au = _ANGLE[units.get("angle", "rad")]
        for r in d["joints"]:
            xyz = [v * lu for v in r.get("xyz", [0.0, 0.0, 0.0])]
            rpy = [v * au for v in r.get("rpy", [0.0, 0.0, 0.0])]
            axis = np.array(r.get("axis", [0.0, 0.0, 1.0]), dtype=float)
            rows.append(_Row(origin(xyz, rpy), axis / np.linalg.norm(axis), np.eye(4)))
        return rows
    z = np.array([0.0, 0.0, 1.0])
    for (theta, s, a, alpha), prismatic in zip(robot._native.dh_rows(), robot.prismatic, strict=True):
        if conv == "standard":
            after = (_rz(theta) if prismatic else _trans(0, 0, s)) @ _trans(a, 0, 0) @ _rx(alpha)
            rows.append(_Row(np.eye(4), z, after))
        else:
            # Modified DH: the fixed Rz(θ) or Tz(s) commutes with the motion about/along z,
            # so it joins the origin and URDF link i is frame i itself.
            fixed = _rz(theta) if prismatic else _trans(0, 0, s)
            rows.append(_Row(_rx(alpha) @ _trans(a, 0, 0) @ fixed, z, np.eye(4)))
    return rows


def _motion(axis: Array, v: float, prismatic: bool) -> Array:
    if prismatic:
        return pose(None, axis * v)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return pose(np.eye(3) + math.sin(v) * k + (1 - math.cos(v)) * (k @ k))


def _num(v: float) -> str:
    return repr(clean(v))


def _origin_xml(t: Array) -> str:
    xyz, rpy = xyz_rpy(t)
    return f'<origin xyz="{" ".join(map(_num, xyz))}" rpy="{" ".join(map(_num, rpy))}"/>'


def _inertial_xml(mass: float, com: Array, inertia: Array, indent: str) -> list[str]:
    i = inertia
    return [
        f"{indent}<inertial>",
        f'{indent}  <origin xyz="{" ".join(map(_num, com))}" rpy="0 0 0"/>',
        f'{indent}  <mass value="{_num(mass)}"/>',
        f'{indent}  <inertia ixx="{_num(i[0, 0])}" ixy="{_num(i[0, 1])}" ixz="{_num(i[0, 2])}" '
        f'iyy="{_num(i[1, 1])}" iyz="{_num(i[1, 2])}" izz="{_num(i[2, 2])}"/>',
        f"{indent}</inertial>",
    ]


def _link_inertials(robot: Robot) -> list[tuple[float, Array, Array] | None]:
    """(mass, com m, inertia about COM kg·m²) per link in its own frame i, from the file."""
    d = robot.to_dict()
    lu = _LENGTH[d.get("units", {}).get("length", "m")]
    out: list[tuple[float, Array, Array] | None] = []
    for r in d["joints"]:
        link = r.get("link")
        if not link:
            out.append(None)
            continue
        inertia = np.zeros((3, 3))
        raw = link.get("inertia")
        if raw is not None:
            a = np.asarray(raw, dtype=float)
            if a.shape == (3, 3):
                inertia = a
            else:
                ixx, iyy, izz, ixy, iyz, ixz = a
                inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        out.append(
            (float(link.get("mass", 0.0)), np.asarray(link.get("com", [0, 0, 0]), float) * lu, inertia)
        )
    return out


def _comment(text: str) -> str:
    """Text safe inside an XML comment: no `--` and no trailing `-` (XML 1.0 §2.5)."""
    out = "".join(c for c in text if c >= " " or c == "\t")
    while "--" in out:
        out = out.replace("--", "- -")
    return out + " " if out.endswith("-") else out


def export_urdf(robot: Robot) -> str:
    """The robot as URDF XML text (SI units).

    Links ``base_link``, ``link1`` … ``link<n>`` and ``tool``; joints keep the robot's
    joint names; ``base`` becomes a fixed joint from ``world`` (only when it is not the
    identity) and the tool a fixed joint ``tool_joint``. ``load_urdf(export)`` has the
    same tool forward kinematics for every q. Link frames are those described in the
    module docstring. Raises :class:`ModelError` for a prismatic joint without limits
    (URDF requires them).
    """
    rows = _joint_rows(robot)
    n = robot.n
    qlim = robot.qlim
    offsets = robot._native.offsets
    dl = robot._native.drive_limits
    friction = [r.get("friction") for r in robot.to_dict()["joints"]]
    inertials = _link_inertials(robot)
    names = robot.joint_names
    links = ["base_link"] + [f"link{i + 1}" for i in range(n)]

    out = ['<?xml version="1.0"?>']
    out.append(
        f"<!-- {_comment(robot.name)}: exported by robocell from a {robot.convention} robot description. -->"
    )
    out.append("<!-- Units m, rad, kg. Link i frame: joint i's axis is its z axis (URDF needs the axis -->")
    out.append(
        "<!-- through the child link origin); acceleration limits, motors and gravity are not in URDF. -->"
    )
    out.append(f"<robot name={quoteattr(robot.name)}>")
    base = robot.base
    if not np.array_equal(base, np.eye(4)):
        out.append('  <link name="world"/>')
        out.append('  <joint name="base_joint" type="fixed">')
        out.append('    <parent link="world"/>')
        out.append('    <child link="base_link"/>')
        out.append(f"    {_origin_xml(base)}")
        out.append("  </joint>")
    out.append('  <link name="base_link"/>')
    prev_after = np.eye(4)
    for i, row in enumerate(rows):
        prismatic = robot.prismatic[i]
        origin = prev_after @ row.before @ _motion(row.axis, offsets[i], prismatic)
        lo, hi = qlim[i]
        finite = math.isfinite(lo) and math.isfinite(hi)
        if prismatic and not finite:
            raise ModelError(
                f"{robot.name}: joint `{names[i]}` is prismatic without limits; "
                "URDF requires <limit lower upper>"
            )
        kind = "prismatic" if prismatic else ("revolute" if finite else "continuous")
        # Link i: the frame after the motion; the table's frame i is this · after.
        out.append(f"  <link name={quoteattr(links[i + 1])}>")
        body = inertials[i]
        if body is not None:
            mass, com, inertia = body
            r = row.after[:3, :3]
            out += _inertial_xml(mass, row.after[:3, :3] @ com + row.after[:3, 3], r @ inertia @ r.T, "    ")
        out.append("  </link>")
        out.append(f'  <joint name={quoteattr(names[i])} type="{kind}">')
        out.append(f"    <parent link={quoteattr(links[i])}/>")
        out.append(f"    <child link={quoteattr(links[i + 1])}/>")
        out.append(f"    {_origin_xml(origin)}")
        out.append(f'    <axis xyz="{" ".join(map(_num, row.axis))}"/>')
        vel, _acc, eff = dl[i]
        attrs = f'lower="{_num(lo)}" upper="{_num(hi)}" ' if finite else ""
        effort = _num(eff) if math.isfinite(eff) else "0"
        velocity = _num(vel) if math.isfinite(vel) else "0"
        attrs += f'effort="{effort}" velocity="{velocity}"'
        out.append(f"    <limit {attrs}/>")
        f = friction[i]
        if f:
            out.append(
                f'    <dynamics damping="{_num(f.get("viscous", 0.0))}" '
                f'friction="{_num(f.get("coulomb", 0.0))}"/>'
            )
        out.append("  </joint>")
        prev_after = row.after
    out.append('  <link name="tool"/>')
    out.append('  <joint name="tool_joint" type="fixed">')
    out.append(f"    <parent link={quoteattr(links[-1])}/>")
    out.append('    <child link="tool"/>')
    out.append(f"    {_origin_xml(prev_after @ robot.tool)}")
    out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"
