"""``robocell ik``: inverse kinematics of one pose (textbook lecture 8)."""

from __future__ import annotations

import argparse
import math
from typing import Any

import numpy as np

from robocell import _native
from robocell.cli._common import (
    add_robot_argument,
    joint_values,
    load_robot,
    parse_floats,
    print_json,
    warn_out_of_reach,
    warn_unit_slip,
)
from robocell.errors import InputError

CONVENTIONS = ("rpy", "zxz", "zyz")


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("ik", help="inverse kinematics of a gripper pose (LM, closed forms, textbook method)")
    add_robot_argument(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--pose", help="x,y,z[,a,b,c]: position and three angles in --angles")
    g.add_argument("--matrix", help="16 values of the 4x4 world_from_tool matrix, row by row")
    p.add_argument(
        "--angles", choices=CONVENTIONS, default="rpy", help="convention of the three angles (default rpy)"
    )
    p.add_argument("--deg", action="store_true", help="angles (pose, q0, output) in degrees")
    p.add_argument("--mm", action="store_true", help="lengths (pose, q0, output) in millimetres")
    p.add_argument(
        "--method",
        choices=["lm", "analytic", "penalty", "all"],
        default="lm",
        help="lm = default numerical solver, analytic = every closed-form solution, penalty = §8.3",
    )
    p.add_argument("--q0", help="start configuration (file units with --deg/--mm)")
    p.add_argument("--mask", help="auto, full, position, position+approach (LM)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=run)


def pose_matrix(args: argparse.Namespace) -> np.ndarray:
    if args.matrix is not None:
        v = parse_floats(args.matrix, "--matrix")
        if len(v) != 16:
            raise InputError(f"--matrix needs 16 values, got {len(v)}")
        T = np.array(v, dtype=float).reshape(4, 4)
        if args.mm:
            T[:3, 3] /= 1000.0
        return T
    v = parse_floats(args.pose, "--pose")
    if len(v) not in (3, 6):
        raise InputError(f"--pose needs x,y,z or x,y,z,a,b,c, got {len(v)} values")
    T = np.eye(4)
    T[:3, 3] = np.array(v[:3]) / (1000.0 if args.mm else 1.0)
    if len(v) == 6:
        a = [math.radians(x) if args.deg else x for x in v[3:]]
        T[:3, :3] = _native.euler_to_matrix(a, args.angles)
    return T


def out_q(robot: Any, q: np.ndarray, args: argparse.Namespace) -> list[float]:
    res = []
    for v, pr in zip(np.asarray(q, dtype=float), robot.prismatic, strict=True):
        if pr:
            res.append(float(v * 1000.0) if args.mm else float(v))
        else:
            res.append(float(math.degrees(v)) if args.deg else float(v))
    return res


def run(args: argparse.Namespace) -> int:

    robot = load_robot(args)
    T = pose_matrix(args)
    warn_out_of_reach(robot, T, args.mm)
    q0 = None
    if args.q0 is not None:
        values = parse_floats(args.q0, "--q0")
        warn_unit_slip(robot, values, args.deg, args.mm, "--q0")
        q0 = joint_values(robot, values, args.deg, args.mm, "--q0")
    record: dict[str, Any] = {"robot": robot.name, "target": T.tolist()}
    ok = False
    if args.method in ("lm", "all"):
        s = robot.ikine_LM(T, q0, mask=args.mask, seed=args.seed)
        record["lm"] = {
            "q": out_q(robot, s.q, args),
            "success": s.success,
            "reason": s.reason,
            "iterations": s.iterations,
            "searches": s.searches,
            "residual_m": s.residual[0],
            "residual_rad": s.residual[1],
        }
        ok = ok or bool(s.success)
    if args.method in ("analytic", "all"):
        a = robot.ikine_a(T)
        record["analytic"] = {
            "method": a.method,
            "position_only": a.position_only,
            "solutions": [out_q(robot, q, args) for q in a.solutions],
            "branches": a.branches,
            "branch_names": a.names,
            "dropped": [{"q": out_q(robot, d.q, args), "joints": d.joints} for d in a.dropped],
        }
        ok = ok or len(a) > 0
    if args.method in ("penalty", "all"):
        start = q0 if q0 is not None else np.zeros(robot.n)
        r = robot.ikine_penalty(T, start)
        record["penalty"] = {
            "q": out_q(robot, r.q, args),
            "iterations": r.iterations,
            "criterion": r.criterion,
            "position_residual_m": r.position_residual,
            "converged": r.converged,
            "reason": r.reason,
        }
        ok = ok or bool(r.converged)
    if args.json:
        print_json(record)
    else:
        unit = "deg" if args.deg else "rad"
        lu = "mm" if args.mm else "m"
        print(f"{robot.name}: inverse kinematics (angles in {unit}, lengths in {lu})")
        if "lm" in record:
            r = record["lm"]
            print(
                f"ikine_LM: {r['reason']}, q = {_fmt(r['q'])}, residual {r['residual_m']:.1e} m / "
                f"{r['residual_rad']:.1e} rad, {r['iterations']} iterations, {r['searches']} searches"
            )
        if "analytic" in record:
            a = record["analytic"]
            print(f"ikine_a ({a['method']}): {len(a['solutions'])} solutions inside the limits")
            for b, name, q in zip(a["branches"], a["branch_names"], a["solutions"], strict=True):
                print(f"  branch {b} ({name}): {_fmt(q)}")
            for d in a["dropped"]:
                print(
                    f"  dropped (joints {', '.join(str(j + 1) for j in d['joints'])} out of limits): "
                    f"{_fmt(d['q'])}"
                )
        if "penalty" in record:
            r = record["penalty"]
            state = "converged" if r["converged"] else "not converged"
            print(
                f"ikine_penalty (§8.3): {state} ({r['reason']}) after {r['iterations']} iterations, "
                f"R = {r['criterion']:.3e}, position residual {r['position_residual_m']:.1e} m, "
                f"q = {_fmt(r['q'])}"
            )
    return 0 if ok else 1


def _fmt(q: list[float]) -> str:
    return "[" + ", ".join(f"{v:.6f}" for v in q) + "]"
