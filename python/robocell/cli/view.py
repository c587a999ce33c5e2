"""``robocell view ROBOT|CELL``: the interactive 3D view as a self-contained page (docs/view.md).

A robot (zoo name or robot file) is shown standing at ``--q``; a cell file is planned
(as ``robocell cell check`` does) and its whole cycle is played back, every robot at
once. The page is written to ``--out`` (default ``NAME-view.html``) and opened in the
browser unless ``--no-open``.
"""

from __future__ import annotations

import argparse
import re
import sys
import webbrowser
from pathlib import Path

from robocell.cli._common import add_robot_argument, joint_values, load_robot, parse_floats
from robocell.errors import InputError


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    v = sub.add_parser("view", help="interactive 3D view of a robot or a planned cell (one HTML file)")
    add_robot_argument(v, "target", "cell file (.yaml/.json with `equipment`), robot file, URDF or zoo name")
    v.add_argument("--q", help="robot: joint values to show, e.g. 0,-30,30,0,45,0 (default zeros)")
    v.add_argument("--deg", action="store_true", help="revolute values in --q are degrees")
    v.add_argument("--mm", action="store_true", help="prismatic values in --q are millimetres")
    v.add_argument("--scene", help="cell: plan this service scene (default: the file's)")
    v.add_argument("-o", "--out", help="page to write (default NAME-view.html in the current folder)")
    v.add_argument("--force", action="store_true", help="replace an existing page")
    v.add_argument("--no-open", action="store_true", help="write the page without opening a browser")
    v.set_defaults(func=view)


_CELL_KEY = re.compile(r"^(equipment|robots|route)\s*:|\"(equipment|robots|route)\"\s*:", re.M)


def is_cell_file(target: str) -> bool:
    """A cell file is a YAML/JSON file with a top-level ``equipment``, ``robots`` or
    ``route`` key (robot files have none of them)."""
    p = Path(target)
    if not p.is_file() or p.suffix.lower() not in (".yaml", ".yml", ".json"):
        return False
    try:
        return bool(_CELL_KEY.search(p.read_text(encoding="utf-8", errors="replace")))
    except OSError:
        return False


def view(args: argparse.Namespace) -> int:
    from robocell.view import cell_scene, robot_scene, write_view

    if is_cell_file(args.target):
        if args.q:
            raise InputError("--q is for a robot; a cell's joint values come from its plan")
        from robocell.cell import plan_cell

        result = plan_cell(args.target, scene=args.scene)
        scene = cell_scene(result.to_dict())
        name = Path(args.target).stem
    else:
        from robocell.robot import URDF_SUFFIXES

        robot = load_robot(args, "target")
        q = joint_values(robot, parse_floats(args.q, "--q"), args.deg, args.mm) if args.q else None
        urdf = Path(args.target) if args.target.lower().endswith(URDF_SUFFIXES) else None
        scene = robot_scene(robot, q, urdf=urdf)
        for what in scene.get("skipped", []):
            print(f"robocell: warning: not drawn: {what}", file=sys.stderr)
        name = Path(args.target).stem if Path(args.target).suffix else args.target
    out = Path(args.out) if args.out else Path(f"{name}-view.html")
    if out.exists() and not args.force:
        raise InputError(f"{out} exists; robocell does not overwrite it without --force")
    page = write_view(scene, out)
    print(page)
    if not args.no_open:
        try:
            webbrowser.open(page.resolve().as_uri())
        except webbrowser.Error as err:  # no browser on this machine: the page is written
            print(f"robocell: could not open a browser ({err}); open {page} yourself", file=sys.stderr)
    return 0
