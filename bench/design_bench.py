"""The layout design search (docs/design.md): candidates per second in-process and on a
Dask LocalCluster of 1 and 2 workers (measured in one run, so their ratio is on the same
machine load), Dask's per-task overhead, and on every bundled example cell its designed
cycle time against the file as written.

    python bench/design_bench.py [--budget N] [--skip-examples] [--only-example NAME]

The first pass (robot.branch: posture, no motion variants) is what is timed per
candidate; the top candidates' full re-plan and the file as written are timed apart.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

from robocell.cell import load_cell
from robocell.cell.description import LoadedCell
from robocell.design import design_search
from robocell.design.executor import local_cluster
from robocell.design.space import Design

ROOT = Path(__file__).resolve().parent.parent
DEMO = ROOT / "examples" / "design" / "two_machine_design.yaml"


def _first_pass_rate(r) -> float:
    s = r.stats
    return s["candidates"] / max(s["seconds"] - s["seconds_full_replan"], 1e-9)


def _cpu(r) -> str:
    """Candidates per CPU-second of the first pass (what one idle core would do) and the
    machine's load average while it ran (this machine is shared)."""
    planned = [e for e in r.evaluations if e.cpu_seconds > 0]
    cpu = sum(e.cpu_seconds for e in planned)
    return f"{len(planned) / max(cpu, 1e-9):.2f} per CPU-second, load average {os.getloadavg()[0]:.1f}"


def _noop(shared, x):
    return x


def _ident(x):
    return x


def speed(budget: int) -> None:
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}"
    )
    print(f"demo design search (two_machine_design.yaml), first pass of {budget} candidates")
    r0 = design_search(DEMO, budget=budget, method="cma")
    per = statistics.median(e.seconds for e in r0.evaluations if e.status in ("ok", "failed"))
    print(
        f"  in-process      {_first_pass_rate(r0):6.2f} candidates/s wall  ({_cpu(r0)}; "
        f"median plan {per * 1e3:.0f} ms wall)"
    )
    try:
        import dask.distributed as dd
    except ImportError:
        print("  dask not installed: pip install 'robocell[design]'")
        return
    rates = {}
    for n in (1, 2):
        t = time.perf_counter()
        with local_cluster(n) as cluster, dd.Client(cluster) as client:
            start = time.perf_counter() - t
            r = design_search(DEMO, budget=budget, method="cma", client=client)
            rates[n] = _first_pass_rate(r)
            same = [e.key for e in r.evaluations] == [e.key for e in r0.evaluations]
            print(
                f"  dask {n} worker(s) {rates[n]:6.2f} candidates/s wall  ({_cpu(r)}; "
                f"cluster start {start:.1f} s; "
                f"same candidates and best as in-process: {same and r.best.key == r0.best.key})"
            )
            if n == 2:
                from robocell.design.executor import DaskRunner

                k = 400
                t = time.perf_counter()
                client.gather(client.map(_ident, range(k), pure=False))
                one = (time.perf_counter() - t) / k
                runner = DaskRunner(client)
                t = time.perf_counter()
                list(runner.run(_noop, "shared", [(i,) for i in range(k)]))
                chunked = (time.perf_counter() - t) / k
                print(
                    f"  dask overhead, 2 workers, no-op work: {one * 1e3:.2f} ms per task (one task each), "
                    f"{chunked * 1e3:.2f} ms per candidate as the search sends them (chunks), "
                    f"load average {os.getloadavg()[0]:.1f}"
                )
    print(f"  speed-up of 2 workers over 1: {rates[2] / rates[1]:.2f}x")


def _base_space(lc: LoadedCell) -> dict:
    """Every robot's base free within ±100 mm (10 cm, 0.1 m) of the file's: ``base`` of a
    one-robot cell, ``bases`` by robot id of a several-robot one."""
    u = lc.cell.units.length
    d = 100.0 if u == "mm" else (10.0 if u == "cm" else 0.1)

    def box(r) -> dict:
        x, y, _ = r.base.xyz
        return {"x": [x - d, x + d], "y": [y - d, y + d]}

    if lc.cell.robots is None:
        return {"base": box(lc.cell.the_robot)}
    return {"bases": [{"id": r.id, **box(r)} for r in lc.cell.robots]}


def examples(only: str | None = None) -> None:
    print(
        "bundled example cells: every robot's base free within ±100 mm of the file's "
        "(3 x 3 grid per robot), designed vs as written"
    )
    for path in sorted((ROOT / "examples" / "cells").glob("*.yaml")):
        if only is not None and path.stem != only:
            continue
        lc = load_cell(path)
        design = Design.model_validate({**_base_space(lc), "search": {"method": "grid", "grid": 3, "top": 2}})
        dl = LoadedCell(lc.cell.model_copy(update={"design": design}), lc.file, lc.marks, lc.base_dir)
        t = time.perf_counter()
        r = design_search(dl)
        w = r.as_written
        wt = f"{w.cycle_time:.2f} s" if w.ok else f"not ok ({w.status})"
        print(f"  {path.name:28} as written {wt:>18}; {r.message()}  [{time.perf_counter() - t:.0f} s]")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--budget", type=int, default=40)
    ap.add_argument("--skip-examples", action="store_true")
    ap.add_argument("--only-example", metavar="NAME", help="only this example cell (stem), no speed runs")
    a = ap.parse_args()
    if a.only_example:
        examples(a.only_example)
        return
    speed(a.budget)
    if not a.skip_examples:
        examples()


if __name__ == "__main__":
    main()
