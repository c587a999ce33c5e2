"""``robocell describe``, ``robocell fk`` and ``robocell convert``: the pair table and
structure (textbook lectures 1–5), forward kinematics, DH convention conversion."""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from robocell.cli._common import (
    add_robot_argument,
    joint_values,
    load_robot,
    matrix_text,
    parse_floats,
    print_json,
    unit_slip,
    warn,
)
from robocell.errors import InputError
from robocell.robot import ANGLE_CONVENTIONS, Robot


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    d = sub.add_parser("describe", help="kinematic pair table and structure analysis of a robot")
    add_robot_argument(d)
    d.add_argument("--json", action="store_true", help="machine-readable output")
    d.add_argument("--plot", metavar="OUT", help="draw the arm with its DH frames (SVG/PNG)")
    d.add_argument("--q", help="joint values for the plot (default zeros)")
    d.add_argument("--deg", action="store_true", help="revolute values in --q are degrees")
    d.add_argument("--mm", action="store_true", help="prismatic values in --q are millimetres")
    d.set_defaults(func=describe)

    f = sub.add_parser("fk", help="forward kinematics: T_0n, position and orientation angles")
    add_robot_argument(f)
    g = f.add_mutually_exclusive_group(required=True)
    g.add_argument("--q", help="joint values, e.g. 0,30,-45")
    g.add_argument("--q-file", metavar="CSV", help="one configuration per row (header optional)")
    f.add_argument("--deg", action="store_true", help="revolute values are degrees")
    f.add_argument("--mm", action="store_true", help="prismatic values are millimetres")
    f.add_argument(
        "--angles", choices=[*ANGLE_CONVENTIONS, "all"], default="all", help="orientation read-out"
    )
    f.add_argument("--all", action="store_true", help="show every T_0i and the super-diagonal elements")
    f.add_argument("--json", action="store_true")
    f.set_defaults(func=fk)

    c = sub.add_parser("convert", help="write the robot in the other DH convention or as URDF")
    add_robot_argument(c)
    c.add_argument("--to", required=True, choices=["standard", "modified", "urdf", "json"])
    c.add_argument("-o", "--out", help="output file (refuses to overwrite an existing file)")
    c.set_defaults(func=convert)


# ---- describe -------------------------------------------------------------------------
def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if v == "q":
        return "q"
    return f"{v:g}" if isinstance(v, (int, float)) else str(v)


def pair_table(robot: Robot) -> str:
    """The kinematic pair table in the textbook's layout (§5.1), in file units."""
    d = robot.to_dict()
    units = d.get("units", {})
    lu, au = units.get("length", "m"), units.get("angle", "rad")
    rows = []
    conv = d.get("convention", "standard")
    for i, (j, kind) in enumerate(zip(d["joints"], robot.prismatic, strict=False)):
        typ = "prismatic" if kind else "revolute"
        lim = j.get("limits")
        lim_s = f"[{lim[0]:g}, {lim[1]:g}]" if lim else "-"
        if conv == "general":
            rows.append(
                [
                    str(i),
                    typ,
                    str(i + 1),
                    str(j.get("xyz", "-")),
                    str(j.get("rpy", "-")),
                    str(j.get("axis", [0, 0, 1])),
                    lim_s,
                ]
            )
        else:
            rows.append(
                [
                    str(i),
                    typ,
                    str(i + 1),
                    _fmt(j.get("theta")),
                    _fmt(j.get("s")),
                    _fmt(j.get("a")),
                    _fmt(j.get("alpha")),
                    lim_s,
                ]
            )
    if conv == "general":
        head = ["pair", "type", "link", f"xyz [{lu}]", f"rpy [{au}]", "axis", "limits"]
    elif conv == "modified":
        head = [
            "pair",
            "type",
            "link",
            f"θ_i [{au}]",
            f"S_i [{lu}]",
            f"a_(i-1) [{lu}]",
            f"α_(i-1) [{au}]",
            "limits",
        ]
    else:
        head = ["pair", "type", "link", f"θ [{au}]", f"S [{lu}]", f"a [{lu}]", f"α [{au}]", "limits"]
    widths = [max(len(r[k]) for r in [head, *rows]) for k in range(len(head))]
    line = lambda r: "| " + " | ".join(c.ljust(w) for c, w in zip(r, widths, strict=False)) + " |"  # noqa: E731
    sep = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    return "\n".join([line(head), sep, *[line(r) for r in rows]])


def describe(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    s = robot.structure()
    if args.plot:
        q = (
            joint_values(robot, parse_floats(args.q, "--q"), args.deg, args.mm)
            if args.q
            else np.zeros(robot.n)
        )
        robot.plot(q, out=args.plot)
    if args.json:
        print_json(
            {
                "name": robot.name,
                "description": robot.description,
                "source": robot.source,
                "convention": robot.convention,
                "n": robot.n,
                "table": robot.to_dict()["joints"],
                "structure": s,
            }
        )
        return 0
    print(f"{robot.name}: {robot.description}")
    if robot.source:
        print(f"source: {robot.source}")
    conv_note = {
        "standard": "standard (distal) DH: T_(i-1,i) = Rz(θ) Tz(S) Tx(a) Rx(α)",
        "modified": "modified (proximal, Craig) DH: T_(i-1,i) = Rx(α_(i-1)) Tx(a_(i-1)) Rz(θ_i) Tz(S_i)",
        "general": "general joints: origin xyz + rpy, then motion about/along the axis",
    }[robot.convention]
    print(f"convention: {conv_note}\n")
    print(pair_table(robot))
    print(f"\nDOF (Somov–Malyshev): W = 6·{s['moving_links']} − 5·{s['class_v_pairs']} = {s['dof']}")
    print(f"scheme: {s['scheme']} (transfer joints {s['transfer_scheme']})")
    print(f"coordinate system: {s['coordinate_system']} — {s['coordinate_system_reason']}")
    print(f"wrist: {s['wrist']}")
    print("consecutive joint axes (§4.1):")
    for p in s["pairs"]:
        print(
            f"  z{p['joints'][0] - 1}–z{p['joints'][1] - 1}: {p['relation']:<12} "
            f"angle {math.degrees(p['angle']):6.1f}°, "
            f"common normal {p['distance']:.4f} m"
        )
    print("spatial motion of the gripper (§2.4):", "yes" if s["spatial_motion"] else "no")
    for c in s["spatial_conditions"]:
        print(f"  [{'x' if c['satisfied'] else ' '}] {c['condition']}")
    if args.plot:
        print(f"\nplot written to {args.plot}")
    return 0


# ---- fk -------------------------------------------------------------------------------
def _angles(T: np.ndarray, which: str) -> dict[str, Any]:
    names = {"zxz": ("psi", "theta", "phi"), "zyz": ("phi", "theta", "psi"), "rpy": ("roll", "pitch", "yaw")}
    out: dict[str, Any] = {}
    for conv in ANGLE_CONVENTIONS if which == "all" else (which,):
        a, singular = Robot.orientation(T, conv)
        degrees = {k: math.degrees(v) for k, v in zip(names[conv], a, strict=True)}
        out[conv] = {**degrees, "singular": singular}
    return out


def _fk_record(robot: Robot, q: np.ndarray, which: str, every: bool) -> dict[str, Any]:
    T = robot.fkine(q)
    rec: dict[str, Any] = {
        "q": q.tolist(),
        "T": T.tolist(),
        "position_m": T[:3, 3].tolist(),
        "angles_deg": _angles(T, which),
        "direction_angles_deg": np.degrees(Robot.direction_angles(T)).tolist(),
    }
    if every:
        frames = robot.fkine_all(q)
        rec["frames"] = [f.tolist() for f in frames]
        rec["super_diagonal"] = Robot.super_diagonal(T).tolist()
    return rec


def _read_q_file(robot: Robot, path: str, deg: bool, mm: bool) -> list[np.ndarray]:
    rows: list[np.ndarray] = []
    slip: str | None = None
    with open(path, newline="") as fh:
        for lineno, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells or cells[0].startswith("#"):
                continue
            try:
                values = [float(c) for c in cells]
            except ValueError:
                if lineno == 1:
                    continue  # header
                raise InputError(f"{path}:{lineno}: not a row of numbers: {','.join(cells)}") from None
            slip = slip or unit_slip(robot, values, deg, mm, what=f"{path}:{lineno}")
            rows.append(joint_values(robot, values, deg, mm, what=f"{path}:{lineno}"))
    if slip:
        warn(slip + " (first such row)")
    if not rows:
        raise InputError(f"{path}: no configurations found")
    return rows


def fk(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    if args.q_file:
        qs = _read_q_file(robot, args.q_file, args.deg, args.mm)
    else:
        values = parse_floats(args.q, "--q")
        slip = unit_slip(robot, values, args.deg, args.mm)
        if slip:
            warn(slip)
        qs = [joint_values(robot, values, args.deg, args.mm)]
    records = [_fk_record(robot, q, args.angles, args.all) for q in qs]
    if args.json:
        print_json(records if args.q_file else records[0])
        return 0
    for rec in records:
        q = np.array(rec["q"])
        print(f"q (rad/m) = {np.array2string(q, precision=6)}")
        if args.all:
            for i, f in enumerate(rec["frames"]):
                print(f"T_0{i} =\n{matrix_text(np.array(f))}")
            sd = rec["super_diagonal"]
            print("super-diagonal elements a12 a13 a14 a23 a24 a34 =", " ".join(f"{v:.6f}" for v in sd))
        print(f"T_0n (tool, world frame) =\n{matrix_text(np.array(rec['T']))}")
        x, y, z = rec["position_m"]
        print(f"position: x = {x * 1000:.3f} mm, y = {y * 1000:.3f} mm, z = {z * 1000:.3f} mm")
        for conv, a in rec["angles_deg"].items():
            vals = ", ".join(f"{k} = {v:.4f}°" for k, v in a.items() if k != "singular")
            print(
                f"{conv}: {vals}"
                + (
                    "  (singular: only the sum/difference of the outer angles is defined)"
                    if a["singular"]
                    else ""
                )
            )
        xz, yz, xy = rec["direction_angles_deg"]
        print(f"direction angles: x^z = {xz:.4f}°, y^z = {yz:.4f}°, x^y = {xy:.4f}°")
        if len(records) > 1:
            print()
    return 0


# ---- convert --------------------------------------------------------------------------
def convert(args: argparse.Namespace) -> int:
    from robocell.yaml_out import dump_yaml

    robot = load_robot(args)
    if args.to == "urdf":
        from robocell.urdf import export_urdf

        text = export_urdf(robot)
    elif args.to == "json":
        text = json.dumps(robot.to_dict(), indent=2) + "\n"
    else:
        text = dump_yaml(robot.convert(args.to).to_dict())
    if args.out:
        out = Path(args.out)
        if out.exists():
            raise InputError(f"{out} exists; robocell never overwrites a file — choose another name")
        out.write_text(text)
        print(f"written {out}")
    else:
        print(text, end="")
    return 0
