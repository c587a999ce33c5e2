"""Helpers shared by the CLI subcommands (not a subcommand itself)."""

from __future__ import annotations

import json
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
