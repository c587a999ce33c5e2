"""What the Robotics Toolbox habits cost (docs/rtb.md): loading a robot file with a
``configs:`` field (the located reader runs once more in Python) against the same file
without it, ``fkine_pose`` against ``fkine``, Pose composition against a numpy product,
and ``jtraj`` / ``ctraj`` at 1,000 samples. Median of 7 runs of the mean of many calls, µs.

Run: ``python bench/rtb_bench.py`` from the repository root.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
from robocell import Pose, Robot, models, motion
from timing import median_seconds


def median_us(fn: Callable[[], object], repeat: int = 7, number: int = 200) -> float:
    """Median over ``repeat`` runs of the mean time of ``number`` calls, µs (bench/timing.py)."""
    return median_seconds(fn, repeat, number) * 1e6


def main() -> None:
    text = models.path("puma560").read_text(encoding="utf-8")
    without = text[: text.index("# Named configurations")] + text[text.index("joints:") :]
    assert "configs" not in without
    with tempfile.TemporaryDirectory() as tmp:
        plain = Path(tmp) / "puma_plain.yaml"
        plain.write_text(without, encoding="utf-8")
        print(f"Robot.load puma560 with configs:    {median_us(lambda: Robot.load('puma560')):8.1f} µs")
        print(f"Robot.load puma560 without configs: {median_us(lambda: Robot.load(plain)):8.1f} µs")
    puma = Robot.load("puma560")
    q = puma.configs["qn"]
    print(f"fkine (array):                      {median_us(lambda: puma.fkine(q), number=2000):8.2f} µs")
    print(f"fkine_pose (Pose):                  {median_us(lambda: puma.fkine_pose(q), number=2000):8.2f} µs")
    a, b = Pose.RPY([0.1, 0.2, 0.3], t=[1, 2, 3]), Pose.Rz(0.4)
    A, B = a.A, b.A
    print(f"Pose @ Pose:                        {median_us(lambda: a @ b, number=2000):8.2f} µs")
    print(f"ndarray @ ndarray:                  {median_us(lambda: A @ B, number=2000):8.2f} µs")
    target = puma.fkine_pose(q)
    assert isinstance(target, Pose)
    print(f"ikine_LM(Pose):                     {median_us(lambda: puma.ikine_LM(target)):8.1f} µs")
    print(f"ikine_LM(array):                    {median_us(lambda: puma.ikine_LM(target.A)):8.1f} µs")
    t = np.linspace(0.0, 2.0, 1000)
    qz = puma.configs["qz"]
    print(f"jtraj 6 joints, 1000 samples:       {median_us(lambda: motion.jtraj(qz, q, t)):8.1f} µs")
    print(f"ctraj 1000 poses:                   {median_us(lambda: motion.ctraj(a, b, 1000)):8.1f} µs")


if __name__ == "__main__":
    main()
