"""The 3D view (docs/view.md): size of the demo report and the page's own time from the
start of loading to its first 3D frame in headless Chromium with software WebGL
(SwiftShader), best of five loads (the browser's start-up is not the page's).

Target: first frame ≤ 3 s. Prints the machine's load: a shared 2-core machine stretches
wall time by about load / cores."""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _ready_ms(exe: str, page: Path, tmp: Path) -> float:
    cmd = [
        exe,
        "--headless",
        "--no-sandbox",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--disable-background-networking",
        "--no-first-run",
        "--disable-extensions",
        f"--user-data-dir={tmp / 'profile'}",
        "--dump-dom",
        page.as_uri() + "#test=screen",
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env={**os.environ, "HOME": str(tmp)})
    m = re.search(r'<pre id="robocell-test">(.*?)</pre>', r.stdout, flags=re.S)
    if not m:
        raise RuntimeError("the page's test hook gave no answer")
    return float(json.loads(html.unescape(m.group(1)))["ready_ms"])


def main() -> int:
    exe = next(
        (shutil.which(c) for c in ("chromium", "chromium-browser", "google-chrome") if shutil.which(c)), None
    )
    if exe is None:
        print("view bench: no Chromium on this machine; skipped")
        return 0
    from robocell.cell import run_cell

    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        _, page = run_cell(
            ROOT / "examples/cells/two_machine_cell.yaml", tmp / "demo", progress=lambda _m: None
        )
        times = [_ready_ms(exe, page, tmp) for _ in range(5)]
        load = os.getloadavg()[0]
        print(f"demo report: {page.stat().st_size / 2**20:.2f} MiB")
        print(
            f"first 3D frame: best {min(times):.0f} ms, median {sorted(times)[2]:.0f} ms (target ≤ 3000 ms)"
        )
        print(f"machine load {load:.1f} on {os.cpu_count()} cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
