"""``robocell lagrange``: Lagrange's equations of the second kind shown term by term
(textbook lecture 9): K, Π, L, ∂L/∂q̇_i, d/dt(∂L/∂q̇_i), ∂L/∂q_i and F_i, for arms of up
to four joints. ``--latex`` prints LaTeX, ``--symbols`` uses symbols for every
parameter, ``--numbers`` numbers only (default: the textbook's symbols for a fig. 9.1
two-link arm, numbers otherwise)."""

from __future__ import annotations

import argparse

from robocell.cli._common import add_robot_argument, load_robot, print_json


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "lagrange", help="Lagrange's equations of a small arm, derived symbolically (text/LaTeX)"
    )
    add_robot_argument(p, help="robot file (.yaml/.json), URDF or zoo name (e.g. two_link_planar)")
    p.add_argument("--latex", action="store_true", help="LaTeX (align*) instead of text")
    group = p.add_mutually_exclusive_group()
    group.add_argument("--symbols", action="store_true", help="symbols for every parameter")
    group.add_argument("--numbers", action="store_true", help="the robot file's numbers only")
    p.add_argument("--json", action="store_true", help="every term as text and LaTeX, JSON on stdout")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:

    robot = load_robot(args)
    symbolic: bool | str = True if args.symbols else False if args.numbers else "auto"
    eq = robot.lagrange(latex=args.latex, symbolic=symbolic)
    if args.json:
        print_json(eq.to_dict())
    else:
        print(eq)
    return 0
