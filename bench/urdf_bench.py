"""Loading vendor URDFs: robocell's import (tree, chain, lumping, checks) beside Pinocchio's
URDF parser on the same files.

Run: ``make bench`` (or ``.venv/bin/python bench/urdf_bench.py``). Needs the
``example-robot-data`` collection (requirements-dev.txt); Pinocchio is optional. Timings
are medians of repeated loads in this one process. robocell builds the one chain it is
asked for and lumps the rest; Pinocchio builds the whole tree — the work differs, the
numbers say what a user waits for.
"""

from __future__ import annotations

import importlib.metadata
import platform
import warnings
from collections.abc import Callable
from pathlib import Path

import robocell
from robocell.errors import ModelWarning
from timing import median_seconds

FILES = [
    ("ur_description/urdf/ur5_robot.urdf", None),
    ("panda_description/urdf/panda.urdf", None),
    ("tiago_description/robots/tiago_dual.urdf", "arm_left_7_link"),
    ("talos_data/robots/talos_full_v2.urdf", "arm_left_7_link"),
]


def timeit(f: Callable[[], object], repeat: int = 5, number: int = 10) -> float:
    """Median seconds per call (bench/timing.py)."""
    return median_seconds(f, repeat, number)


def main() -> None:
    print(f"machine: {platform.machine()}, python {platform.python_version()}")
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        print("example-robot-data: not installed (pip install example-robot-data)")
        return
    root = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
    try:
        import pinocchio as pin
    except ImportError:
        pin = None
        print("pinocchio: not installed")
    warnings.simplefilter("ignore", ModelWarning)
    print(f"{'file':45s} {'links':>6s} {'robocell ms':>12s} {'pinocchio ms':>13s}")
    for name, tip in FILES:
        path = root / name
        links = path.read_text().count("<link ")
        ours = timeit(lambda p=path, t=tip: robocell.Robot.load(p, tip=t))
        theirs = timeit(lambda p=path: pin.buildModelFromUrdf(str(p))) if pin else float("nan")
        print(f"{name:45s} {links:6d} {ours * 1e3:12.2f} {theirs * 1e3:13.2f}")


if __name__ == "__main__":
    main()
