"""Service-order scheduling (robocell.schedule) timed from Python: one 1-unit cycle of
m = 8 evaluated, the exact optimum for m = 8 and m = 10, a two-gripper and a storage
search, 2-unit cycles. There is no scheduling peer on PyPI; the baseline is a plain
Python simulation of the same cycle (200 periods, the last 100 averaged), which is how
one would estimate a cycle time without the max-plus evaluation. Prints seconds per
call, the machine and its load.

    python bench/schedule_bench.py
"""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from robocell.schedule import evaluate_cycle, optimal_cycle


def cell(seed: int, m: int, storage: int = 0) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    n = m + 2 + storage
    empty = rng.uniform(0.5, 4.0, (n, n))
    loaded = rng.uniform(0.8, 5.0, (n, n))
    np.fill_diagonal(empty, 0.0)
    np.fill_diagonal(loaded, 0.0)
    return dict(
        processing=rng.uniform(0.0, 25.0, m),
        travel_empty=empty,
        travel_loaded=loaded,
        pick=rng.uniform(0.1, 1.0, n),
        place=rng.uniform(0.1, 1.0, n),
    )


def simulate(c: dict[str, Any], order: tuple[int, ...], periods: int = 200) -> float:
    """Plain Python: run the 1-unit cycle and average the last half of the periods."""
    p, e, ld = c["processing"], c["travel_empty"], c["travel_loaded"]
    pick, place = c["pick"], c["place"]
    m = len(p)
    ready = [0.0] * (m + 2)
    t, starts, prev = 0.0, [], None
    for _ in range(periods):
        for a in order:
            if prev is not None:
                t += e[prev + 1][a]
            if a >= 1:
                t = max(t, ready[a])
            if a == 0:
                starts.append(t)
            t += pick[a] + ld[a][a + 1] + place[a + 1]
            if a + 1 <= m:
                ready[a + 1] = t + p[a]
            prev = a
    half = periods // 2
    return (starts[-1] - starts[half]) / (periods - 1 - half)


def timed(f: Callable[[], Any], repeat: int) -> tuple[float, Any]:
    best = float("inf")
    out = None
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(repeat):
            out = f()
        best = min(best, (time.perf_counter() - t0) / repeat)
    return best, out


def main() -> None:
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, load {os.getloadavg()}")
    c8 = cell(8, 8)
    order = (0, 8, 3, 6, 1, 7, 2, 5, 4)
    t_eval, ev = timed(lambda: evaluate_cycle(order, **c8), 2000)
    t_sim, sim = timed(lambda: simulate(c8, order), 20)
    print(f"evaluate one cycle m=8      {t_eval * 1e6:9.1f} µs  (T = {ev.cycle_time:.4f} s, with schedule)")
    print(
        f"plain Python simulation     {t_sim * 1e6:9.1f} µs  (T ≈ {sim:.4f} s)  ratio {t_sim / t_eval:.0f}×"
    )
    for m in (8, 10):
        t, r = timed(lambda m=m: optimal_cycle(**cell(m, m), top=1), 3)
        print(
            f"exact optimum m={m:<2}          {t:9.4f} s   exact={r.exact} nodes={r.nodes} "
            f"T={r.cycle_time:.4f}"
        )
    c3 = cell(3, 3)
    t, r = timed(lambda: optimal_cycle(**c3, grippers=2, swap=0.3, top=1), 1)
    print(f"two grippers m=3            {t:9.4f} s   exact={r.exact} nodes={r.nodes} T={r.cycle_time:.4f}")
    c3s = cell(4, 3, storage=1)
    t, r = timed(lambda: optimal_cycle(**c3s, storage=1, top=1), 1)
    print(f"one storage position m=3    {t:9.4f} s   exact={r.exact} nodes={r.nodes} T={r.cycle_time:.4f}")
    t, r = timed(lambda: optimal_cycle(**c3, k=2, top=1), 1)
    print(f"2-unit cycles m=3           {t:9.4f} s   exact={r.exact} nodes={r.nodes} T={r.cycle_time:.4f}")


if __name__ == "__main__":
    main()
