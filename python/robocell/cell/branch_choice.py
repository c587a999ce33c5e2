"""The IK branch a service cycle is planned on, chosen by its planned cycle time.

The closed-form branches (shoulder / elbow / wrist bits, docs/ik.md) are first ranked around
the cycle by an estimate (robocell.cell.branches). An estimate only ranks, so every
branch within :data:`BRANCH_MARGIN` of the best estimate is a candidate, and the kept
branch is the one whose *planned* cycle is the shortest. Planning a cycle in full
(every move's spline variants, drive forces, collisions) is the planner's most
expensive step, so the candidates are evaluated lazily, branch and bound style:

1. the best-estimate branch is planned in full;
2. every other candidate gets a lower bound of its planned cycle time — each move's
   shortest variant before the collision, limit and drive-force checks
   (:func:`robocell.cell.planner.move_bounds`), timed by max-plus, which is monotone in
   the step durations for a fixed service order;
3. candidates are planned in full in the order of their bounds while a bound is below
   the best planned cycle time; the rest cannot win and are reported with their bound.

A twin branch (the wrist flip q4 + π, −q5, q6 + π reaches the same tool poses with
the same joint travel) has the bound of its twin's plan and is never planned twice.
When the first plan has failures, or the cell net has choices (the simulated period
is not monotone in the durations), every candidate is planned in full.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robocell.cell import timing
from robocell.cell.branches import best_key
from robocell.cell.description import LoadedCell
from robocell.cell.planner import CellPlan, move_bounds, operation_durations, plan_cycle, step_durations
from robocell.cell.scenes import ServiceCycle, with_durations
from robocell.errors import RobocellError

#: Branches whose cycle estimate is within this fraction of the best one are candidates.
BRANCH_MARGIN = 0.10
#: A bound this close (relative) to the best planned cycle time counts as not below it.
BOUND_TOLERANCE = 1e-9


@dataclass(frozen=True)
class _Planned:
    failed: bool
    cycle_time: float
    branch: int
    plan: CellPlan
    cycle: ServiceCycle

    @property
    def rank(self) -> tuple[bool, float]:
        return self.failed, self.cycle_time


def plan_best_branch(
    lc: LoadedCell, cycle: ServiceCycle, full: bool = True, first: CellPlan | None = None
) -> tuple[CellPlan, ServiceCycle]:
    """The cycle planned on its IK branch, and the cycle with the planned durations. With
    ``robot.branch: best`` the branch with the shortest planned cycle (without failures)
    among those within :data:`BRANCH_MARGIN` of the best estimate is kept (module
    docstring); each planned branch's cycle time is its ``planned_cycle_time`` metric, each
    branch skipped by its bound has ``cycle_time_bound``. ``full=False`` keeps the
    best-estimate plan (a scene planned only for the comparison); ``first`` is that plan
    when already made."""
    plan = first if first is not None else plan_cycle(lc, cycle)
    timed = with_durations(cycle, step_durations(lc, plan))
    if lc.cell.the_robot.branch != "best" or not full:
        return plan, timed
    near = _candidates(lc, plan)
    chosen_now = next((b.branch for b in plan.branches if b.chosen), None)
    if len(near) < 2 or chosen_now is None:
        return plan, timed
    planned = [_rank(lc, chosen_now, plan, timed)]
    bounds = {b: _bound(lc, cycle, b, plan) for b in near if b != chosen_now}
    skipped: dict[int, float] = {}
    for b in sorted(bounds, key=lambda x: _order(bounds[x])):
        best = min(planned, key=lambda p: p.rank)
        bound = bounds[b]
        if bound is not None and not best.failed and bound >= best.cycle_time * (1 - BOUND_TOLERANCE):
            skipped[b] = bound
            continue
        p = plan_cycle(lc, cycle, b, branches=plan.branches)
        planned.append(_rank(lc, b, p, with_durations(cycle, step_durations(lc, p))))
    kept = min(planned, key=lambda p: p.rank)
    _record(kept, planned, skipped, len(near))
    return kept.plan, kept.cycle


def _order(bound: float | None) -> float:
    """Candidates without a bound are planned first (nothing can rule them out)."""
    return -np.inf if bound is None else bound


def _candidates(lc: LoadedCell, plan: CellPlan) -> list[int]:
    """Reachable branches within the margin of the best estimate."""
    key = best_key(lc.cell.criterion)
    ok = [b for b in plan.branches if b.reachable]
    if len(ok) < 2:
        return []
    bound = (1 + BRANCH_MARGIN) * min(b.metrics[key] for b in ok)
    return [b.branch for b in ok if b.metrics[key] <= bound]


def _rank(lc: LoadedCell, branch: int, plan: CellPlan, cycle: ServiceCycle) -> _Planned:
    """A planned cycle ranked by (has failures, planned cycle time); inf when it cannot be timed."""
    try:
        t = timing.time_cycle(lc.cell, cycle, initial=cycle.initial).cycle_time
    except (RobocellError, ValueError):
        t = float("inf")
    return _Planned(bool(plan.failures), float(t), branch, plan, cycle)


def _bound(lc: LoadedCell, cycle: ServiceCycle, branch: int, plan: CellPlan) -> float | None:
    """A lower bound of the planned cycle time on ``branch``; None when there is none
    (a point unreachable on it, or a cell net whose period is not monotone)."""
    moves = move_bounds(lc, cycle, branch, plan.branches)
    if moves is None or not all(np.isfinite(v) for v in moves.values()):
        return None
    durations = {**operation_durations(lc, cycle), **moves}
    try:
        t, monotone = timing.cycle_time(lc.cell, with_durations(cycle, durations), cycle.initial)
    except (RobocellError, ValueError):
        return None
    return t if monotone else None


def _record(kept: _Planned, planned: list[_Planned], skipped: dict[int, float], candidates: int) -> None:
    """The branch metrics and the info line of the choice, on the kept plan."""
    times = {p.branch: p.cycle_time for p in planned}
    for bv in kept.plan.branches:
        bv.chosen = bv.branch == kept.branch
        if bv.branch in times and np.isfinite(times[bv.branch]):
            bv.metrics["planned_cycle_time"] = times[bv.branch]
        if bv.branch in skipped:
            bv.metrics["cycle_time_bound"] = skipped[bv.branch]
    words = ", ".join(f"{b}: {t:.2f} s" for b, t in sorted(times.items()) if np.isfinite(t))
    line = (
        f"IK branches: {candidates} branches within {BRANCH_MARGIN:.0%} of the best estimate; "
        f"planned in full: {words}"
    )
    if skipped:
        line += "; not planned, their lower bound is no shorter: " + ", ".join(
            f"{b}: ≥ {t:.2f} s" for b, t in sorted(skipped.items())
        )
    kept.plan.info.append(line + f"; branch {kept.branch} is kept")


__all__ = ["BRANCH_MARGIN", "plan_best_branch"]
