"""Helpers shared by the CLI subcommands (not a subcommand itself)."""

from __future__ import annotations

import json
import math
import sys
from typing import Any

import numpy as np

from robocell.errors import InputError

ROBOT_HELP = "robot file (.yaml/.json), URDF (.urdf/.xacro) or zoo name (e.g. puma560)"


def add_robot_argument(parser: Any, name: str = "robot", help: str = ROBOT_HELP) -> None:
    """The robot positional argument and the options that say how to load it:
    ``--tip``/``--base`` (the URDF chain's end links) and ``--inertia-check``."""
    parser.add_argument(name, help=help)
    parser.add_argument(
        "--tip", help="URDF: the link the chain ends at (default: the end of the longest actuated chain)"
    )
    parser.add_argument("--base", help="URDF: the link the chain starts from (default: the root link)")
    parser.add_argument(
        "--inertia-check",
        choices=["warn", "strict"],
        help="link inertias breaking I1 + I2 ≥ I3: warn (default) or refuse (strict)",
    )


def load_robot(args: Any, name: str = "robot") -> Any:
    """The robot the arguments of :func:`add_robot_argument` name."""
    from robocell.robot import Robot

    return Robot.load(getattr(args, name), tip=args.tip, base=args.base, inertia_check=args.inertia_check)


def parse_floats(text: str, what: str) -> list[float]:
    """Parse ``"0,30,-45"`` (commas or spaces) into floats with a clear error."""
    parts = [p for p in text.replace(",", " ").split() if p]
    try:
        return [float(p) for p in parts]
    except ValueError:
        raise InputError(f"{what}: `{text}` is not a list of numbers like 0,30,-45") from None


def joint_values(robot: Any, values: list[float], deg: bool, mm: bool, what: str = "--q") -> np.ndarray:
    """File-unit joint values → SI: degrees for revolute joints with ``deg``, mm for
    prismatic joints with ``mm``."""
    if len(values) != robot.n:
        raise InputError(f"{what} has {len(values)} values, {robot.name} has {robot.n} joints")
    q = np.array(values, dtype=float)
    for i, p in enumerate(robot.prismatic):
        if p and mm:
            q[i] /= 1000.0
        if not p and deg:
            q[i] = np.radians(q[i])
    if not np.all(np.isfinite(q)):
        raise InputError(f"{what} has non-finite values")
    return q


def print_json(data: Any) -> None:
    json.dump(data, sys.stdout, indent=2, default=_default)
    sys.stdout.write("\n")


def _default(o: Any) -> Any:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o)}")


def matrix_text(m: np.ndarray, fmt: str = "{:>11.6f}") -> str:
    return "\n".join("  [" + " ".join(fmt.format(v) for v in row) + " ]" for row in np.asarray(m))


# ---- unit slips: one warning line on stderr, the command still runs -------------------
def warn(message: str) -> None:
    """One ``robocell: warning: …`` line on stderr."""
    print(f"robocell: warning: {message}", file=sys.stderr)


def unit_slip(robot: Any, values: list[float], deg: bool, mm: bool, what: str = "--q") -> str | None:
    """Why ``values`` (as typed, file units of the flags) look like degrees given as
    radians — a revolute value with |q| > 2π or beyond the joint's limits without
    ``--deg`` — or millimetres given as metres (a prismatic value beyond its limits
    that /1000 is inside, without ``--mm``); None when they look right."""
    if len(values) != robot.n:
        return None
    qlim = robot.qlim
    for i, (v, prismatic) in enumerate(zip(values, robot.prismatic, strict=True)):
        lo, hi = float(qlim[i, 0]), float(qlim[i, 1])
        if prismatic:
            if not mm and not (lo <= v <= hi) and lo <= v / 1000.0 <= hi:
                return (
                    f"{what}: joint {i + 1} = {v:g} m is outside its limits [{lo:g}, {hi:g}] m "
                    f"but {v / 1000.0:g} m is inside; were the lengths millimetres? add --mm"
                )
        elif not deg and (abs(v) > 2.0 * math.pi or not (lo <= v <= hi)):
            why = "beyond ±2π" if abs(v) > 2.0 * math.pi else f"outside its limits [{lo:.4g}, {hi:.4g}] rad"
            return (
                f"{what}: joint {i + 1} = {v:g} rad is {why}; "
                f"were the angles degrees ({v:g}° = {math.radians(v):.4g} rad)? add --deg"
            )
    return None


def warn_unit_slip(robot: Any, values: list[float], deg: bool, mm: bool, what: str = "--q") -> None:
    """:func:`unit_slip` as a warning line."""
    msg = unit_slip(robot, values, deg, mm, what)
    if msg:
        warn(msg)


def warn_out_of_reach(robot: Any, T: np.ndarray, mm: bool) -> None:
    """A warning when the target lies beyond the robot's reach (``Robot.reach``, an upper
    bound) from its base origin, and would be inside it had its lengths been millimetres."""
    if mm:
        return
    distance = float(np.linalg.norm(np.asarray(T)[:3, 3] - robot.base[:3, 3]))
    reach = float(robot.reach)
    if distance > reach and distance / 1000.0 <= reach:
        warn(
            f"the target is {distance:.4g} m from the base, beyond {robot.name}'s reach of {reach:.4g} m; "
            f"were the lengths millimetres ({distance / 1000.0:.4g} m)? add --mm"
        )
