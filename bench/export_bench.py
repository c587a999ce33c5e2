"""Time robocell.export: every format of the bundled two-machine and two-robot cells.

Run: ``python bench/export_bench.py`` (from the repository root). Plans each cell once,
then generates every export format in memory (nothing written) 5 times and prints the
median time in ms and the output size; joint targets at 100 Hz. No peers: the programs
are robocell's own model of the cycle.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

from robocell.cell.report import _jsonable
from robocell.cell.run import plan_cell
from robocell.export import FORMATS, program_texts

ROOT = Path(__file__).resolve().parent.parent
CELLS = {"two-machine demo": "two_machine_cell.yaml", "two robots + transfer": "two_robot_cell.yaml"}


def main(reps: int = 5, rate: float = 100.0) -> None:
    print(f"{'cell':22} {'format':9} {'median ms':>10} {'size kB':>9}")
    for label, name in CELLS.items():
        result = _jsonable(plan_cell(ROOT / "examples" / "cells" / name).to_dict())
        for fmt in FORMATS:
            program_texts(result, fmt, rate)  # warm-up
            runs, size = [], 0
            for _ in range(reps):
                t = time.perf_counter()
                texts = program_texts(result, fmt, rate)
                runs.append(time.perf_counter() - t)
                size = sum(len(x.encode("utf-8")) for x in texts.values())
            print(f"{label:22} {fmt:9} {1e3 * statistics.median(runs):10.1f} {size / 1e3:9.1f}")


if __name__ == "__main__":
    main()
