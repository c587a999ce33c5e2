"""``robocell cell design`` — search the layouts a cell file's ``design:`` block allows
(docs/design.md). Registered under ``cell`` by robocell.cli.cell (this module has no
top-level ``register``)."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def register_cell_action(cs: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    d = cs.add_parser(
        "design", help="search the layouts the file's design: block allows; write the design report"
    )
    d.add_argument("cell", help="cell file with a design: block")
    d.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="report directory: new, empty, or a previous search of the same design (resumed)",
    )
    d.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="Dask LocalCluster with N worker processes; 0: in this process (default: 0)",
    )
    d.add_argument("--scheduler", metavar="ADDR", help="a running Dask scheduler, tcp://HOST:PORT")
    d.add_argument(
        "--budget", type=int, metavar="N", help="distinct candidates at most (default: design.search.budget)"
    )
    d.add_argument("--seed", type=int, help="seed of the search (default: design.search.seed)")
    d.add_argument("--method", choices=["cma", "grid"])
    d.add_argument("--wall-time", type=float, metavar="S", help="stop proposing candidates after S seconds")
    d.add_argument("--force", action="store_true", help="start afresh in a non-empty DIR")
    d.add_argument("--quiet", action="store_true", help="no progress bar")
    d.set_defaults(func=design)


def _bar(done: int, budget: int, best: float | None, elapsed: float) -> None:
    frac = done / max(budget, 1)
    eta = elapsed / frac - elapsed if frac > 0 else float("nan")
    bar = "#" * int(30 * frac)
    b = f"{best:.2f} s" if best is not None else "—"
    print(
        f"\rrobocell: [{bar:<30}] {done}/{budget} best {b} ETA {eta:.0f} s ",
        end="",
        file=sys.stderr,
        flush=True,
    )


def design(args: argparse.Namespace) -> int:
    from robocell.cell.description import load_cell
    from robocell.design.candidate import the_design
    from robocell.design.report import write_design
    from robocell.design.search import design_search
    from robocell.errors import InputError

    out = Path(args.out)
    store = out / "design.sqlite"
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a directory; choose another --out")
    if out.is_dir() and any(out.iterdir()) and not args.force and not store.exists():
        raise InputError(f"{out} is not empty and holds no design search; use another --out or --force")
    the_design(load_cell(args.cell))  # a bad cell file or design: block stops here, nothing written
    if args.force and store.exists():
        store.unlink()  # a fresh search; robocell writes over its own files, never removes others
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    res = design_search(
        args.cell,
        budget=args.budget,
        seed=args.seed,
        method=args.method,
        workers=args.workers if args.workers else None,
        scheduler=args.scheduler,
        store=store,
        wall_time=args.wall_time,
        progress=(lambda *a: None) if args.quiet else _bar,
    )
    if not args.quiet:
        print(file=sys.stderr)
    index = write_design(res, out)
    st = res.stats
    print(res.message())
    print(
        f"{st['candidates']} candidates ({', '.join(f'{n} {k}' for k, n in sorted(st['status'].items()))}), "
        f"{st['planned_here']} planned in this run, {st['from_store']} from the store; "
        f"{time.perf_counter() - t0:.1f} s on {st['workers']} worker(s); stopped by {st['stopped_by']}"
    )
    print(f"report: {index.resolve()}")
    return 0 if res.best is not None else 1
