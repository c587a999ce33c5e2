"""IK branches as variants of the whole cycle (textbook §12.2: "consider different
variants of the local trajectories" and choose the best by a criterion).

A branch must hold around the whole cycle — a change of branch between two points is a
reconfiguration through a singularity, not a move — so branches are compared as
variants of the cycle, not of one move. For every closed-form branch (bit 0 shoulder /
first root, bit 1 elbow, bit 2 wrist flip; :class:`robocell.ik.AnalyticSolutions`) on
which every characteristic point has a solution inside the joint limits, the points are
solved in cycle order (each seeded by the previous one) and the cycle is measured
without planning its splines:

- ``duration_estimate`` — Σ over moves and their three segments A_H→A_Y→A_П→A_K of the
  slowest joint's least rest-to-rest time under its velocity and acceleration limits
  (trapezoidal law: 2·√(Δq/a) when Δq < v²/a, else Δq/v + v/a). It ranks branches; the
  planned spline of the chosen branch does not stop at the knots and is faster;
- ``joint_travel`` — Σ |Δq| over all moves (rad and m as they come);
- ``moving_joints`` — Σ over moves of the joints that move.

``robot.branch: posture`` (default) keeps the branch of ``robot.posture`` and shows the
comparison; ``robot.branch: best`` takes the best branch by the cell's criterion
(``duration``, ``joint_travel`` or ``moving_joints``; ``path_length`` and
``peak_force`` need planned motions and rank by ``duration_estimate``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell.cell.geometry import StationPoints
from robocell.cell.scenes import ServiceCycle
from robocell.cell.turns import JointLimits, choose_turns, cycle_visits
from robocell.errors import RobocellError
from robocell.robot import Robot

Array = NDArray[np.float64]


@dataclass
class BranchVariant:
    """One closed-form branch kept around the cycle: ``reachable`` on every point (else
    ``reason`` names the first point without a solution on it), its cycle ``metrics``
    and whether it is the ``chosen`` one / the ``preferred`` (posture's) one."""

    branch: int
    reachable: bool
    reason: str | None = None
    metrics: dict[str, float] = field(default_factory=dict)
    chosen: bool = False
    preferred: bool = False

    @property
    def label(self) -> str:
        b = self.branch
        return f"branch {b} (shoulder {b & 1}, elbow {(b >> 1) & 1}, wrist {(b >> 2) & 1})"

    def to_dict(self) -> dict[str, Any]:
        return {
            "branch": self.branch,
            "label": self.label,
            "reachable": self.reachable,
            "reason": self.reason,
            **self.metrics,
            "chosen": self.chosen,
            "preferred": self.preferred,
        }


def rest_to_rest_time(dq: Array, vmax: Array, amax: Array) -> float:
    """The least time (s) of a rest-to-rest motion by ``dq`` under per-joint velocity and
    acceleration limits: the slowest joint's trapezoidal (or triangular) profile."""
    d = np.abs(dq)
    tri = d < vmax**2 / amax
    t = np.where(tri, 2.0 * np.sqrt(d / amax), d / vmax + vmax / amax)
    return float(t.max()) if t.size else 0.0


def _points_in_order(cycle: ServiceCycle, stations: dict[str, StationPoints]) -> list[tuple[str, str, Array]]:
    """(equipment, "approach"/"part", pose) in the order the cycle first visits them."""
    out: list[tuple[str, str, Array]] = []
    for op in cycle.operations:
        st = stations.get(op.equipment)
        if st is None or any(e == op.equipment for e, _, _ in out):
            continue
        out += [(op.equipment, "approach", st.approach), (op.equipment, "part", st.part)]
    return out


def solve_on_branch(
    robot: Robot, points: list[tuple[str, str, Array]], branch: int, q0: Array
) -> tuple[dict[tuple[str, str], Array] | None, str | None]:
    """Joint values of every point on ``branch`` (each seeded by the previous), or None
    and the first point without a solution on that branch inside the limits."""
    q_ref, out = q0, {}
    for eq, kind, pose in points:
        if robot.ikine_a(pose).branch(branch) is None:
            return None, f"{eq} {kind} point has no solution on this branch inside the joint limits"
        sol = robot.ikine(pose, q_ref, branch=branch)
        if not sol.success:
            return None, f"{eq} {kind} point: IK on this branch did not converge"
        out[(eq, kind)] = q_ref = sol.q
    return out, None


def cycle_metrics(
    cycle: ServiceCycle, q: dict[tuple[str, str], Array], lim: JointLimits, criterion: str = "duration"
) -> dict[str, float]:
    """The branch-comparison metrics of a cycle whose points have joint values ``q``, with
    the joint turns chosen around the closed cycle by ``criterion`` (robocell.cell.turns)."""
    duration = travel = moving = 0.0
    moves = cycle.moves
    visits = cycle_visits([m.source for m in moves], q, lim)
    turns = choose_turns(visits, lim, criterion)
    for k in range(len(moves)):
        a0, p0 = turns.visit_q(visits, k)
        a1, p1 = turns.visit_q(visits, (k + 1) % len(moves))
        dq = np.diff(np.array([p0, a0, a1, p1]), axis=0)
        duration += sum(rest_to_rest_time(d, lim.vmax, lim.amax) for d in dq)
        per_joint = np.abs(dq).sum(axis=0)
        travel += float(per_joint.sum())
        moving += float((per_joint > 1e-3).sum())
    return {"duration_estimate": duration, "joint_travel": travel, "moving_joints": moving}


def compare_branches(
    robot: Robot,
    cycle: ServiceCycle,
    stations: dict[str, StationPoints],
    q0: Array,
    vmax: Array,
    amax: Array,
    preferred: int | None,
    criterion: str = "duration",
) -> list[BranchVariant]:
    """Every closed-form branch of the robot measured around the cycle (empty when the
    robot has no closed form), each with its joint turns chosen around the cycle."""
    points = _points_in_order(cycle, stations)
    if not points:
        return []
    try:
        found = {b for _, _, pose in points for b in robot.ikine_a(pose).branches}
    except RobocellError:
        return []
    out = []
    for b in sorted(found):
        q, why = solve_on_branch(robot, points, b, q0)
        v = BranchVariant(b, q is not None, why, preferred=b == preferred)
        if q is not None:
            lim = JointLimits(robot.qlim, ~np.asarray(robot.prismatic, dtype=bool), vmax, amax)
            v.metrics = cycle_metrics(cycle, q, lim, criterion)
        out.append(v)
    return out


def best_key(criterion: str) -> str:
    """The branch metric that stands for the cell's criterion."""
    return criterion if criterion in ("joint_travel", "moving_joints") else "duration_estimate"


def best_branch(variants: list[BranchVariant], criterion: str) -> BranchVariant | None:
    """The reachable branch best by ``criterion`` (ties by the duration estimate)."""
    key = best_key(criterion)
    ok = [v for v in variants if v.reachable]
    if not ok:
        return None
    return min(ok, key=lambda v: (v.metrics[key], v.metrics["duration_estimate"]))


__all__ = [
    "BranchVariant",
    "best_branch",
    "best_key",
    "compare_branches",
    "cycle_metrics",
    "rest_to_rest_time",
]
