"""The Python benches' one timer (each bench script imports it from its own folder)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def median_seconds(f: Callable[[], object], repeat: int = 7, number: int = 1) -> float:
    """Median over ``repeat`` runs of the mean time of ``number`` calls of ``f`` (s),
    after one call to warm it up (first-call costs — imports, caches — are not the call's)."""
    f()
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        runs.append((time.perf_counter() - t0) / number)
    return statistics.median(runs)
