"""A robot description from DH rows written in code (``Robot.from_dh``).

Rows are ``(theta, d, a, alpha)`` as in Robotics Toolbox's ``RevoluteDH`` /
``PrismaticDH`` (Corke, *Robotics, Vision and Control*, 3rd ed., §7.5): the string
``"q"`` marks the joint variable. The result is a dict of the robot-file schema
(docs/robot-file.md), so a robot built in code and the same robot written as a file are
one model: robocell's ``s`` is the DH ``d``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robocell.errors import InputError

_LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_ANGLE = ("rad", "deg")
VARIABLE = "q"


def _units(units: dict[str, str] | None) -> dict[str, str]:
    u = {"length": "m", "angle": "rad", **(units or {})}
    if set(u) != {"length", "angle"}:
        raise InputError(
            f"units has fields {sorted(u)}; use {{'length': 'm'|'cm'|'mm', 'angle': 'rad'|'deg'}}"
        )
    if u["length"] not in _LENGTH:
        raise InputError(f"units length = {u['length']!r}; use m, cm or mm")
    if u["angle"] not in _ANGLE:
        raise InputError(f"units angle = {u['angle']!r}; use rad or deg")
    return u


def _number(v: Any, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise InputError(f"{where} = {v!r} must be a number or {VARIABLE!r} (the joint variable)")
    x = float(v)
    if not math.isfinite(x):
        raise InputError(f"{where} = {v!r} is not finite")
    return x


def _row(row: Any, i: int) -> dict[str, Any]:
    if isinstance(row, (str, bytes)) or not hasattr(row, "__len__") or len(row) != 4:
        raise InputError(f"rows[{i}] must be (theta, d, a, alpha), got {row!r}")
    theta, d, a, alpha = row
    if (theta == VARIABLE) == (d == VARIABLE):
        raise InputError(
            f"rows[{i}] = {tuple(row)!r}: exactly one of theta (revolute) and d (prismatic) "
            f"must be {VARIABLE!r}"
        )
    return {
        "theta": VARIABLE if theta == VARIABLE else _number(theta, f"rows[{i}] theta"),
        "s": VARIABLE if d == VARIABLE else _number(d, f"rows[{i}] d"),
        "a": _number(a, f"rows[{i}] a"),
        "alpha": _number(alpha, f"rows[{i}] alpha"),
    }


def length_scale(units: dict[str, str]) -> float:
    """Metres per file length unit."""
    return _LENGTH[units.get("length", "m")]


def transform_field(m: np.ndarray, units: dict[str, str]) -> dict[str, Any]:
    """A fixed transform (4, 4, SI) as the robot file's ``{matrix}`` in file length units."""
    scale = _LENGTH[units.get("length", "m")]
    out = np.array(m, dtype=float)
    out[:3, 3] /= scale
    return {"matrix": out.tolist()}


def description_from_dh(
    rows: Any,
    convention: str = "standard",
    *,
    qlim: ArrayLike | None = None,
    offset: ArrayLike | None = None,
    units: dict[str, str] | None = None,
    base: np.ndarray | None = None,
    tool: np.ndarray | None = None,
    name: str = "dh",
    joint_names: list[str] | None = None,
    configs: dict[str, ArrayLike] | None = None,
) -> dict[str, Any]:
    """The robot-file dict of DH ``rows`` (see ``Robot.from_dh``)."""
    if convention not in ("standard", "modified"):
        raise InputError(f"convention = {convention!r}; use 'standard' or 'modified'")
    if isinstance(rows, np.ndarray) and rows.dtype.kind != "O":
        raise InputError(
            "rows must mark the joint variable with 'q'; give a list of (theta, d, a, alpha) tuples"
        )
    try:
        row_list = list(rows)
    except TypeError:
        raise InputError(f"rows must be a list of (theta, d, a, alpha), got {type(rows).__name__}") from None
    if not row_list:
        raise InputError("rows is empty: a robot needs at least one joint")
    u = _units(units)
    joints = [_row(r, i) for i, r in enumerate(row_list)]
    n = len(joints)
    if qlim is not None:
        lim = np.asarray(qlim, dtype=float)
        if lim.shape != (n, 2):
            raise InputError(f"qlim must have shape ({n}, 2), got {lim.shape}")
        for j, (lo, hi) in zip(joints, lim, strict=True):
            j["limits"] = [float(lo), float(hi)]
    if offset is not None:
        off = np.asarray(offset, dtype=float).ravel()
        if off.shape != (n,):
            raise InputError(f"offset must have {n} values, got {off.shape[0]}")
        for j, o in zip(joints, off, strict=True):
            if o != 0.0:
                j["offset"] = float(o)
    if joint_names is not None:
        if len(joint_names) != n or not all(isinstance(s, str) for s in joint_names):
            raise InputError(f"joint_names must be {n} strings")
        for j, s in zip(joints, joint_names, strict=True):
            j["name"] = s
    d: dict[str, Any] = {"name": str(name), "convention": convention, "units": u, "joints": joints}
    for field, m in (("base", base), ("tool", tool)):
        if m is not None:
            if np.shape(m) != (4, 4):
                raise InputError(f"{field} must be one (4, 4) transform, got shape {np.shape(m)}")
            d[field] = transform_field(m, u)
    if configs is not None:
        if not isinstance(configs, dict):
            raise InputError(f"configs must be a dict of name → joint vector, got {type(configs).__name__}")
        d["configs"] = {str(k): np.asarray(v, dtype=float).ravel().tolist() for k, v in configs.items()}
    return d


__all__ = ["description_from_dh", "transform_field"]
