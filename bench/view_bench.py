"""The 3D view (docs/view.md): size of the demo report and the page's own time from the
start of loading to its first 3D frame in headless Chromium with software WebGL
(SwiftShader), best of five loads in one browser (the browser's start-up is not the
page's). The browser is the tests' (tests/browser.py: Playwright driving the system
Chromium); each load is a fresh page, and the time is the page's own `ready_ms`, read
from its test hook.

Target: first frame ≤ 3 s. Prints the machine's load: a shared 2-core machine stretches
wall time by about load / cores."""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# The browser helper is test machinery kept beside the tests (its docstring says why).
sys.path.insert(0, str(ROOT / "tests"))

import browser  # noqa: E402


def main() -> int:
    why = browser.unavailable()
    if why is not None:
        print(f"view bench: skipped: {why}")
        return 0
    from robocell.cell import run_cell

    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        _, page = run_cell(
            ROOT / "examples/cells/two_machine_cell.yaml", tmp / "demo", progress=lambda _m: None
        )
        times = []
        with browser.Browser() as b:
            for _ in range(5):
                with b.open(page, "test=screen") as p:
                    times.append(float(p.test_result()["ready_ms"]))
        load = os.getloadavg()[0]
        print(f"demo report: {page.stat().st_size / 2**20:.2f} MiB")
        print(
            f"first 3D frame: best {min(times):.0f} ms, median {sorted(times)[2]:.0f} ms (target ≤ 3000 ms)"
        )
        print(f"machine load {load:.1f} on {os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
