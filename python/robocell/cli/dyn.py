"""``robocell dyn``: drive forces along a motion (textbook lecture 9, fig. 9.2).

``robocell dyn ROBOT MOTION [--payload-mass KG --payload-com X,Y,Z] [--plot out.svg] [--json]``

MOTION is a motion file (see ``robocell.dynamics.motion_file``): YAML/JSON with
``type: quintic`` (q0, q1, T) or ``type: samples`` (t, q[, qd, qdd]), or a CSV with
columns ``t,q1,...,qn``. Prints peak and RMS force per joint against the effort limits,
mechanical work, and every interval over a limit; exit status 1 when a limit is
exceeded (``--no-fail`` keeps 0).
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from robocell.cli._common import add_robot_argument, load_robot, parse_floats, print_json


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "dyn", help="drive forces along a motion: peak/RMS vs effort limits, power, energy, plot"
    )
    add_robot_argument(p)
    p.add_argument("motion", help="motion file (.yaml/.json: quintic or samples; .csv: t,q1..qn)")
    p.add_argument("--payload-mass", type=float, help="payload at the tool, kg (overrides the motion file's)")
    p.add_argument("--payload-com", help="payload centre of mass in the tool frame, m (x,y,z)")
    p.add_argument(
        "--payload-inertia", help="payload inertia about its COM, kg·m² (Ixx,Iyy,Izz[,Ixy,Iyz,Ixz])"
    )
    p.add_argument("--gravity", help="gravity in the base frame, m/s² (x,y,z); default the robot file's")
    p.add_argument("--no-friction", action="store_true", help="leave out joint friction")
    p.add_argument("--no-motor-inertia", action="store_true", help="leave out reflected motor inertia")
    p.add_argument("--samples", action="store_true", help="with --json: include the time series")
    p.add_argument("--plot", metavar="OUT", help="plot F_i(t) with the limits (SVG/PNG)")
    p.add_argument("--json", action="store_true", help="JSON on stdout")
    p.add_argument(
        "--max-samples",
        type=int,
        default=None,
        help="most samples of the motion (default 1000000; docs/limits.md)",
    )
    p.add_argument("--no-fail", action="store_true", help="exit 0 even when an effort limit is exceeded")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from robocell.dynamics.motion_file import MAX_SAMPLES, read_motion
    from robocell.dynamics.results import Payload

    robot = load_robot(args)
    motion = read_motion(args.motion, list(robot.prismatic), args.max_samples or MAX_SAMPLES)
    payload: Any = motion.payload
    if args.payload_mass is not None:
        com = parse_floats(args.payload_com, "--payload-com") if args.payload_com else [0.0, 0.0, 0.0]
        inertia = (
            parse_floats(args.payload_inertia, "--payload-inertia") if args.payload_inertia else [0.0] * 3
        )
        payload = Payload(args.payload_mass, np.asarray(com, dtype=float), np.asarray(inertia, dtype=float))
    gravity = parse_floats(args.gravity, "--gravity") if args.gravity else None
    d = robot.drive_forces(
        motion,
        payload=payload,
        gravity=gravity,
        friction=not args.no_friction,
        motor_inertia=not args.no_motor_inertia,
    )
    if args.plot:
        d.plot(args.plot, title=f"{robot.name}: drive forces F_i(t)")
    if args.json:
        out = d.to_dict(samples=args.samples)
        out["robot"] = robot.name
        if args.plot:
            out["plot"] = args.plot
        print_json(out)
    else:
        print(f"{robot.name}: {len(d.t)} samples over {d.t[-1] - d.t[0]:.4g} s", end="")
        print(f", payload {payload.mass:g} kg" if payload is not None else "")
        print(d.table())
        if args.plot:
            print(f"plot: {args.plot}")
    return 0 if d.ok or args.no_fail else 1
