"""Why a compared motion variant was not chosen — in words, for the report's variants table.

The planner (:func:`robocell.cell.planner.choose`) orders the variants by (outside the
joint limits, the criterion's value, duration) and, with obstacles, checks them in that
order until one is inside the limits and clear. So a variant that is not the chosen one
was passed over for the first of these reasons that holds:

1. it leaves a joint limit — position (a spline wandering between its knots), velocity
   or acceleration (:func:`robocell.cell.planner.within_limits`, same tolerances); the
   words name the joint, the worst value against its limit and the time;
2. it comes too close to an obstacle (its :class:`robocell.cell.collision.Collision`);
3. it is worse by the cell's criterion than the chosen one (both values given), or equal
   by the criterion and slower (the tie-break).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robocell.robot import Robot

CRITERION_WORDS = {
    "duration": ("duration", 1.0, "s", 3),
    "path_length": ("tool path length", 1000.0, "mm", 1),
    "joint_travel": ("joint travel", 180.0 / math.pi, "deg", 1),
    "moving_joints": ("moving joints", 1.0, "", 0),
    "peak_force_ratio": ("peak drive force / limit", 1.0, "", 2),
}


def _unit(robot: Robot, j: int, order: int) -> tuple[float, str]:
    """Display scale and unit of joint j's position (order 0), velocity (1), acceleration (2)."""
    suffix = ["", "/s", "/s²"][order]
    return (1000.0, "mm" + suffix) if robot.prismatic[j] else (180.0 / math.pi, "°" + suffix)


def limit_words(v: Any, robot: Robot, vmax: np.ndarray, amax: np.ndarray) -> str | None:
    """The worst limit the variant ``v`` breaks, in words, or None inside every limit."""
    tol = 1 + 1e-6
    worst: tuple[float, str] | None = None
    names = robot.joint_names
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    for j in range(robot.n):
        q = v.q[:, j]
        for bound, side, bad in ((lo[j], "below", q < lo[j] - 1e-9), (hi[j], "above", q > hi[j] + 1e-9)):
            if np.isfinite(bound) and bad.any():
                k = int(np.argmax(np.abs(q - bound) * bad))
                s, u = _unit(robot, j, 0)
                words = (
                    f"{names[j]} position {q[k] * s:.1f} {u} {side} its limit {bound * s:.1f} {u} "
                    f"at t = {v.t[k]:.2f} s"
                )
                ratio = 1.0 + abs(q[k] - bound)
                worst = max(worst or (0.0, ""), (ratio, words))
        for name, x, lim, order in (
            ("velocity", v.qd[:, j], vmax[j], 1),
            ("acceleration", v.qdd[:, j], amax[j], 2),
        ):
            k = int(np.argmax(np.abs(x)))
            if abs(x[k]) > lim * tol:
                s, u = _unit(robot, j, order)
                words = f"{names[j]} {name} {abs(x[k]) * s:.0f} > {lim * s:.0f} {u} at t = {v.t[k]:.2f} s"
                worst = max(worst or (0.0, ""), (abs(x[k]) / lim, words))
    return None if worst is None else f"leaves a joint limit: {worst[1]}"


def rejection_reason(
    v: Any, chosen: Any, criterion: str, robot: Robot, vmax: np.ndarray, amax: np.ndarray
) -> str | None:
    """Why variant ``v`` was not chosen over ``chosen`` (module docstring); None for the
    chosen one (or when there is no chosen one)."""
    if chosen is None or v is chosen:
        return None
    lim = limit_words(v, robot, vmax, amax)
    if lim:
        return lim
    if getattr(v, "collision", None) is not None:
        return f"too close to an obstacle: {v.collision.words()}"
    key = "peak_force_ratio" if criterion == "peak_force" else criterion
    name, scale, unit, digits = CRITERION_WORDS.get(key, (key, 1.0, "", 3))
    a, b = v.metrics.get(key, float("nan")), chosen.metrics.get(key, float("nan"))
    u = f" {unit}" if unit else ""
    if np.isfinite(a) and np.isfinite(b) and a > b:
        mine, best = f"{a * scale:.{digits}f}{u}", f"{b * scale:.{digits}f}{u}"
        return f"worse by the criterion: {name} {mine} vs {best} for the chosen"
    da, db = v.metrics.get("duration", float("nan")), chosen.metrics.get("duration", float("nan"))
    if np.isfinite(a) and np.isfinite(b) and a == b and da > db:
        return f"equal by {name}, slower: {da:.3f} s vs {db:.3f} s for the chosen"
    if "collision_free" not in v.metrics and "collision_free" in chosen.metrics:
        return "not checked for obstacles: a better one by the criterion was clear"
    return f"not better by the criterion ({name})"


__all__ = ["limit_words", "rejection_reason"]
