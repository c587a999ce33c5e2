"""The design objective of one planned candidate (SI).

The first objective is the cycle time (s) of the planned, verified cell — the periodic
regime of its timed Petri net (docs/cell.md, "Timing"). The secondary criteria of the
Pareto front (§12.2 asks for the variants to be compared by several criteria):

* ``energy`` — J per cycle, Σ_moves Σ_j ∫ |τ_j · q̇_j| dt by the trapezoidal rule over the
  chosen motion's samples: the work of drives that do not recover energy when braking;
  the net ∫ τ·q̇ dt of a closed cycle is only the change of potential energy, about zero.
* ``peak_force`` — the largest drive force over its effort limit (NaN without limits).
* ``joint_travel`` — Σ_moves Σ_j |Δq_j| along the chosen motions (rad, m for prismatic).
* ``footprint_area`` — m², the convex hull (seen from above) of the robot base (every
  robot's), every part point and every corner of the equipment bodies.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocell.cell.collision import equipment_boxes
from robocell.cell.description import LoadedCell
from robocell.cell.geometry import frame_pose, length_scale
from robocell.design.bounds import _polygon

#: Failed plans rank after every working one, infeasible candidates after those.
FAILED_PENALTY = 1e6
INFEASIBLE_PENALTY = 1e7


@dataclass
class Evaluation:
    """The outcome of one candidate: ``status`` ``ok`` (planned without failures, verified,
    timed), ``failed`` (planned but with failures, or its logic does not verify),
    ``infeasible`` (rejected by a cheap test before planning, robocell.design.bounds) or
    ``pruned`` (its cycle-time lower bound is not below the best found before it).
    ``values`` are the candidate's values in the file's units; ``metrics`` the objective
    values (SI); ``seconds`` the time its evaluation took (wall, on its worker)."""

    key: str
    values: dict[str, Any]
    status: str
    cycle_time: float | None = None
    metrics: dict[str, float] = field(default_factory=dict)
    reasons: list[str] = field(default_factory=list)
    lower_bound: float | None = None
    stage: str = "fast"
    seconds: float = 0.0
    #: How far outside the cheap tests the candidate is (m), for ranking infeasible ones.
    violation: float = 0.0
    #: CPU time of the evaluation (s, its worker process) — unlike ``seconds``, it does
    #: not grow when other processes share the core.
    cpu_seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def fitness(self) -> float:
        """The value the optimiser minimises: the cycle time when ok; the lower bound when
        pruned (not below the best, so never chosen); failed and infeasible candidates
        after every working one, ranked by how badly they fail."""
        if self.status == "ok" and self.cycle_time is not None:
            return float(self.cycle_time)
        if self.status == "pruned" and self.lower_bound is not None:
            return float(self.lower_bound)
        if self.status == "failed":
            return FAILED_PENALTY + len(self.reasons)
        return INFEASIBLE_PENALTY + 1e3 * self.violation + len(self.reasons)

    def to_dict(self) -> dict[str, Any]:
        return {
            "key": self.key,
            "values": self.values,
            "status": self.status,
            "cycle_time": self.cycle_time,
            "metrics": {k: (None if not math.isfinite(v) else v) for k, v in self.metrics.items()},
            "reasons": self.reasons,
            "lower_bound": self.lower_bound,
            "stage": self.stage,
            "seconds": self.seconds,
            "violation": self.violation,
            "cpu_seconds": self.cpu_seconds,
        }

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Evaluation:
        m = {k: (float("nan") if v is None else float(v)) for k, v in d.get("metrics", {}).items()}
        return Evaluation(
            d["key"],
            d["values"],
            d["status"],
            d.get("cycle_time"),
            m,
            list(d.get("reasons", [])),
            d.get("lower_bound"),
            d.get("stage", "fast"),
            float(d.get("seconds", 0.0)),
            float(d.get("violation", 0.0)),
            float(d.get("cpu_seconds", 0.0)),
        )


def plan_metrics(result: Any) -> dict[str, float]:
    """Energy, peak force ratio and joint travel of a planned cell (SI): summed over
    every robot's moves, the peak over every robot's drives."""
    energy = travel = 0.0
    peak = float("nan")
    for pm in result.moves:
        v = pm.chosen
        if v is None:
            continue
        power = np.abs(np.asarray(v.tau) * np.asarray(v.qd)).sum(axis=1)
        t = np.asarray(v.t)
        energy += float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(t)))
        travel += float(np.abs(np.diff(np.asarray(v.q), axis=0)).sum())
        r = v.metrics.get("peak_force_ratio", float("nan"))
        if math.isfinite(r):
            peak = r if not math.isfinite(peak) else max(peak, r)
    return {"energy": energy, "peak_force": peak, "joint_travel": travel}


def footprint_area(lc: LoadedCell) -> float:
    """The convex hull area (m²) of the layout seen from above (module docstring), every
    robot's base included."""
    c = lc.cell
    ls = length_scale(c.units)
    robots = c.robots if c.robots is not None else [c.the_robot]
    pts = [frame_pose(r.base, c.units)[:2, 3] for r in robots]
    for e in c.equipment:
        E = frame_pose(e.frame, c.units)
        pts.append((E @ np.append(np.asarray(e.point) * ls, 1.0))[:2])
    for b in equipment_boxes(c, c.equipment):
        ring, _ = _polygon(b)
        pts.extend(list(ring))
    return _hull_area(np.array(pts))


def _hull_area(p: np.ndarray) -> float:
    """Area of the convex hull of 2-D points (Andrew's monotone chain, shoelace formula)."""
    pts = sorted({(round(float(x), 9), round(float(y), 9)) for x, y in p})
    if len(pts) < 3:
        return 0.0

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    upper: list[tuple[float, float]] = []
    for q in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    hull = lower[:-1] + upper[:-1]
    return 0.5 * abs(sum(hull[k][0] * hull[k - 1][1] - hull[k - 1][0] * hull[k][1] for k in range(len(hull))))


def pareto_front(evals: list[Evaluation], criteria: list[str]) -> list[Evaluation]:
    """The working candidates no other working candidate dominates on (cycle time,
    *criteria*) — all minimised; NaN criteria are left out of the comparison. Order: by
    cycle time, then key."""
    ok = [e for e in evals if e.ok and e.cycle_time is not None]

    keep = [k for k in criteria if all(math.isfinite(e.metrics.get(k, float("nan"))) for e in ok)]
    vs = {e.key: [float(e.cycle_time or 0.0)] + [e.metrics[k] for k in keep] for e in ok}
    front = []
    for e in ok:
        a = vs[e.key]
        dominated = any(
            all(x <= y for x, y in zip(vs[f.key], a, strict=True))
            and any(x < y for x, y in zip(vs[f.key], a, strict=True))
            for f in ok
            if f.key != e.key
        )
        if not dominated:
            front.append(e)
    return sorted(front, key=lambda e: (float(e.cycle_time or 0.0), e.key))
