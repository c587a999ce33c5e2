"""The cell planner end to end: compute time of planning + verification +
timing of the bundled cells by phase (median of repeated runs, Python start-up and the
report excluded), and the wall time of the whole ``robocell cell run`` of the demo.

Targets: two-machine demo ≤ 50 ms of compute, six-machine (group) cell ≤ 250 ms,
``robocell cell run`` of the demo ≤ 5 s wall.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from robocell.cell import plan_cell, planner

ROOT = Path(__file__).resolve().parent.parent
CELLS = {
    "two-machine demo": "two_machine_cell.yaml",
    "lathe": "lathe_cell.yaml",
    "group (5 machines)": "group_cell.yaml",
    "two robots + transfer": "two_robot_cell.yaml",
}


def main() -> None:
    print(f"{'cell':20} {'total ms':>9}  phases (median ms)")
    for label, name in CELLS.items():
        path = ROOT / "examples" / "cells" / name
        plan_cell(path)  # warm up (imports, zoo parsing)
        runs = []
        for _ in range(5):
            planner._SPLINES.clear()  # cold: nothing planned by an earlier run is reused
            planner._DURATIONS.clear()
            t = time.perf_counter()
            r = plan_cell(path)
            runs.append(((time.perf_counter() - t) * 1e3, r.phases_ms))
        total = float(np.median([x[0] for x in runs]))
        phases = {k: float(np.median([x[1][k] for x in runs])) for k in runs[0][1]}
        ph = ", ".join(f"{k} {v:.1f}" for k, v in phases.items())
        print(f"{label:20} {total:9.1f}  {ph}")
    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "robocell.cli",
                "cell",
                "run",
                str(ROOT / "examples/cells/two_machine_cell.yaml"),
                "--out",
                d,
                "--force",
                "--quiet",
            ],
            check=True,
            capture_output=True,
        )
        print(
            "robocell cell run (demo, whole command incl. start-up and report): "
            f"{time.perf_counter() - t:.2f} s wall"
        )


if __name__ == "__main__":
    main()
