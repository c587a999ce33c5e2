"""n-pod inverse and direct kinematics from Python, side by side with plain numpy.

Run: ``.venv/bin/python bench/parallel_bench.py``. No robotics toolkit covers Gough–Stewart
platforms, so the peer is a straightforward numpy implementation of the same textbook
method (virtual rotations, eq. 10.1) vectorised over poses, and a numpy Newton–Raphson
for the direct problem. The script checks that both agree before timing. Timings are
medians of repeated runs in this one process (fair ratios on a noisy shared machine).
"""

from __future__ import annotations

import os
import platform
from collections.abc import Callable

import numpy as np
from robocell.parallel import NPod, Pose
from timing import median_seconds


def timeit(f: Callable[[], object], repeat: int = 7, number: int = 1) -> float:
    """Median seconds per call (bench/timing.py)."""
    return median_seconds(f, repeat, number)


def numpy_ik(base: np.ndarray, plat: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Textbook virtual rotations vectorised over N poses: rows (N, 6) → lengths (N, n)."""
    sy = np.cos(rows[:, 3])
    cy = np.sqrt(1 - sy**2)
    sx = -np.cos(rows[:, 4]) / cy
    sz = -np.cos(rows[:, 5]) / cy
    phx, phy, phz = np.arcsin(sx), np.arcsin(sy), np.arcsin(sz)
    cx, sx = np.cos(phx), np.sin(phx)
    cy, sy = np.cos(phy), np.sin(phy)
    cz, sz = np.cos(phz), np.sin(phz)
    r = np.empty((rows.shape[0], 3, 3))
    r[:, 0, 0] = cy * cz
    r[:, 0, 1] = -cy * sz
    r[:, 0, 2] = sy
    r[:, 1, 0] = cx * sz + cz * sx * sy
    r[:, 1, 1] = cx * cz - sx * sy * sz
    r[:, 1, 2] = -cy * sx
    r[:, 2, 0] = sx * sz - cx * cz * sy
    r[:, 2, 1] = cz * sx + cx * sy * sz
    r[:, 2, 2] = cx * cy
    b0 = rows[:, None, :3] + np.einsum("nij,kj->nki", r, plat)
    return np.linalg.norm(b0 - base[None], axis=2)


def numpy_fk(base, plat, q, p, r, tol=1e-12, iters=60):
    """Newton–Raphson on (p, R) with the analytic leg Jacobian, in numpy."""
    for _ in range(iters):
        rb = plat @ r.T
        d = p + rb - base
        length = np.linalg.norm(d, axis=1)
        e = length - q
        if np.abs(e).max() <= tol:
            return p, r
        u = d / length[:, None]
        a = np.hstack([u, np.cross(rb, u)])
        dx = np.linalg.solve(a, -e)
        p = p + dx[:3]
        w = dx[3:]
        th = np.linalg.norm(w)
        k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
        dr = np.eye(3) + (np.sin(th) / th) * k + ((1 - np.cos(th)) / th**2) * (k @ k) if th > 0 else np.eye(3)
        r = dr @ r
    return p, r


def main() -> None:
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} logical CPUs, "
        f"Python {platform.python_version()}, numpy {np.__version__}"
    )
    pod = NPod.gough_stewart(0.5, 0.3, 0.6, (0.45, 0.8))
    n = 100_000
    s = np.linspace(0, 1, n)
    a = np.pi / 2
    rows = np.column_stack(
        [
            0.05 * np.sin(7 * s),
            0.05 * np.cos(5 * s),
            0.6 + 0.03 * s,
            a - 0.1 * np.sin(3 * s),
            a + 0.1 * np.cos(2 * s),
            a + 0.05 * s,
        ]
    )
    ours = pod.ik(rows).lengths
    peer = numpy_ik(pod.base, pod.platform, rows)
    assert np.abs(ours - peer).max() < 1e-12, "robocell and numpy disagree"
    t_rc = timeit(lambda: pod.ik(rows))
    t_np = timeit(lambda: numpy_ik(pod.base, pod.platform, rows))
    print(
        f"IK batch of {n} poses: robocell {t_rc / n * 1e9:8.1f} ns/pose   numpy {t_np / n * 1e9:8.1f} ns/pose"
        f"   ratio {t_np / t_rc:5.1f}x"
    )
    one = rows[0]
    t1 = timeit(lambda: pod.ik(one), number=2000)
    t1np = timeit(lambda: numpy_ik(pod.base, pod.platform, one[None]), number=2000)
    print(
        f"IK one pose (Python call): robocell {t1 * 1e6:8.2f} µs   numpy {t1np * 1e6:8.2f} µs"
        f"   ratio {t1np / t1:5.1f}x"
    )

    pose = Pose(np.array([0.02, -0.01, 0.62]), np.eye(3))
    q = pod.ik(pose).lengths
    guess = Pose(pose.position + 1e-3, pose.rotation)
    sol = pod.fk(q, guess=guess).pose
    p2, _ = numpy_fk(pod.base, pod.platform, q, guess.position, guess.rotation)
    assert np.abs(sol.position - p2).max() < 1e-10
    tf = timeit(lambda: pod.fk(q, guess=guess), number=500)
    tfnp = timeit(lambda: numpy_fk(pod.base, pod.platform, q, guess.position, guess.rotation), number=500)
    print(
        f"FK from a nearby guess to 1e-12 m (Python call): robocell {tf * 1e6:8.2f} µs   "
        f"numpy {tfnp * 1e6:8.2f} µs"
        f"   ratio {tfnp / tf:5.1f}x"
    )
    tall = timeit(lambda: pod.fk(q), number=50)
    print(f"FK all assembly modes (33 starts): robocell {tall * 1e6:8.1f} µs")


if __name__ == "__main__":
    main()
