"""``robocell cell run``, ``check``, ``optimize`` and ``export``."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from robocell.cli._common import print_json

if TYPE_CHECKING:
    from robocell.cell.linked import LinkedResult
    from robocell.cell.run import CellResult


SCENE_CHOICES = ["one_gripper", "one_gripper_storage", "two_grippers", "auto", "optimal"]


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("cell", help="plan, verify and time a robotic cell; write its report")
    cs = p.add_subparsers(dest="cell_command", metavar="ACTION")
    cs.required = True
    r = cs.add_parser(
        "run", help="plan + verify + time the cell and write DIR/index.html and DIR/result.json"
    )
    r.add_argument("cell", help="cell file (.yaml/.json)")
    r.add_argument("--out", required=True, metavar="DIR", help="report directory (must be empty or new)")
    r.add_argument("--force", action="store_true", help="allow writing into a non-empty DIR")
    r.add_argument("--scene", choices=SCENE_CHOICES)
    r.add_argument("--quiet", action="store_true", help="no progress messages")
    r.set_defaults(func=run)
    c = cs.add_parser("check", help="validate, plan and verify the cell without writing a report")
    c.add_argument("cell")
    c.add_argument("--scene", choices=SCENE_CHOICES)
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=check)
    o = cs.add_parser(
        "optimize",
        help="the best service orders of the layout (robotic-cell scheduling on its travel times) "
        "and the gap of the cell as written",
    )
    o.add_argument("cell")
    o.add_argument("--top", type=int, default=5, metavar="N", help="orders to list (default 5)")
    o.add_argument("--max-seconds", type=float, default=10.0, help="bound of the search (default 10 s)")
    o.add_argument("--json", action="store_true")
    o.set_defaults(func=optimize)
    e = cs.add_parser(
        "export",
        help="the planned cycle as joint targets (csv, json), ROS trajectories or robot programs "
        "(urscript, rapid, krl) from a `cell run` result directory",
    )
    e.add_argument("result", metavar="RESULT_DIR", help="the --out directory of `robocell cell run`")
    e.add_argument("--format", required=True, metavar="FORMAT", help="csv, json, ros, urscript, rapid or krl")
    e.add_argument("--out", metavar="DIR", help="where to write (default RESULT_DIR/export-FORMAT)")
    e.add_argument("--rate", type=float, default=100.0, metavar="HZ", help="sampling rate (csv, json, ros)")
    e.add_argument("--force", action="store_true", help="replace existing files")
    e.set_defaults(func=export)
    from robocell.cli.design import register_cell_action

    register_cell_action(cs)  # `cell design`: the layout design search (robocell.design)


def _summary(res: CellResult | LinkedResult) -> list[str]:
    from robocell.cell.summary import summary_lines

    return summary_lines(res.to_dict())


def run(args: argparse.Namespace) -> int:
    from robocell.cell.run import _quiet, run_cell, stderr_progress

    res, index = run_cell(
        args.cell,
        args.out,
        force=args.force,
        scene=args.scene,
        progress=_quiet if args.quiet else stderr_progress,
    )
    for line in _summary(res):
        print(line)
    print(f"report: {Path(index).resolve()}")
    return 0 if res.ok else 1


def check(args: argparse.Namespace) -> int:
    from robocell.cell.run import plan_cell

    res = plan_cell(args.cell, args.scene)
    if args.json:
        d = res.to_dict()
        print_json(
            {k: d[k] for k in ("cell", "fitness", "petri", "timing", "warnings", "failures", "phases_ms")}
        )
    else:
        for line in _summary(res):
            print(line)
    return 0 if res.ok else 1


def optimize(args: argparse.Namespace) -> int:
    from robocell.cell.run import plan_cell, stderr_progress
    from robocell.cell.service_order import optimize_lines

    res = plan_cell(args.cell, progress=stderr_progress, service_order=True, max_seconds=args.max_seconds)
    so = getattr(res, "service_order", None)
    if args.json:
        print_json(so.to_dict() if so is not None else {"error": "no service order for this cell"})
        return 0 if so is not None and so.cycle_time is not None else 1
    for line in optimize_lines(res, args.top):
        print(line)
    return 0 if so is not None and so.cycle_time is not None else 1


def export(args: argparse.Namespace) -> int:
    from robocell.export import export_cell

    out = Path(args.out) if args.out else Path(args.result) / f"export-{args.format}"
    for p in export_cell(args.result, args.format, out, rate=args.rate, force=args.force):
        print(p)
    return 0


__all__ = ["register"]
