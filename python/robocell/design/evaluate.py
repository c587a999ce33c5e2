"""One candidate evaluated by the real pipeline — the function each worker runs.

:class:`Context` is what every task shares (the validated cell as JSON, its file name,
field positions and directory); it pickles, so it travels to Dask workers and process
pools, and each worker rebuilds the :class:`LoadedCell` once per context (cached by the
context's digest). :func:`evaluate` screens the candidate with the cheap tests
(robocell.design.bounds; each robot of a several-robot cell on its station), then
plans, verifies and times it with :func:`robocell.cell.plan_cell` and measures the
objective (robocell.design.objective).
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robocell.cell.description import Cell, LoadedCell
from robocell.design.bounds import ArmBounds, RobotScreen, Screening, arm_bounds, screen, screen_robots
from robocell.design.candidate import candidate_cell, candidate_loaded
from robocell.design.objective import Evaluation, footprint_area, plan_metrics
from robocell.design.space import Design, candidate_key
from robocell.errors import RobocellError


@dataclass(frozen=True)
class Context:
    """What every evaluation of one search shares (picklable)."""

    cell_json: str
    file: str
    marks: dict[str, tuple[int, int]]
    base_dir: str

    @property
    def digest(self) -> str:
        return hashlib.sha256(self.cell_json.encode()).hexdigest()[:16]

    @staticmethod
    def of(lc: LoadedCell) -> Context:
        return Context(lc.cell.model_dump_json(), lc.file, dict(lc.marks), str(lc.base_dir))


_LOADED: dict[str, LoadedCell] = {}
_ARMS: dict[tuple[str, str, str], ArmBounds] = {}


def context_cell(ctx: Context) -> LoadedCell:
    """The context's cell on this worker (validated once per worker)."""
    d = ctx.digest
    if d not in _LOADED:
        _LOADED[d] = LoadedCell(
            Cell.model_validate_json(ctx.cell_json), ctx.file, ctx.marks, Path(ctx.base_dir)
        )
    return _LOADED[d]


def design_regions(design: Design) -> dict[str, list[tuple[float, float]]]:
    """The polygon regions of a ``design:`` block: ``"base"`` (a one-robot cell's) and
    equipment ids (each robot's of a several-robot cell: :func:`base_regions`)."""
    out = {e.id: e.polygon for e in design.equipment if e.polygon is not None}
    if design.base is not None and design.base.polygon is not None:
        out["base"] = design.base.polygon
    return out


def base_regions(design: Design) -> dict[str, list[tuple[float, float]]]:
    """Robot id → the polygon its base must stand in (``design.bases[].polygon``)."""
    return {b.id: b.polygon for b in design.bases if b.polygon is not None}


def _arm(ctx: Context, lc: LoadedCell) -> ArmBounds:
    """The arm bounds of a one-robot cell's robot, once per worker, context and robot."""
    r = lc.cell.the_robot
    key = (ctx.digest, r.id, r.model)
    if key not in _ARMS:
        _ARMS[key] = arm_bounds(lc)
    return _ARMS[key]


def screen_candidate(ctx: Context, lc: LoadedCell, design: Design) -> Screening:
    """The cheap tests of a candidate cell (robocell.design.bounds): its robot, or each
    robot of a several-robot cell on its own station."""
    sides = {e.id: e.operator_side for e in design.equipment if e.operator_side is not None}
    regions = design_regions(design)
    if lc.cell.robots is None:
        return screen(lc, _arm(ctx, lc), sides, lc.cell.scene, regions)
    from robocell.cell.stations import split_stations

    own = base_regions(design)
    robots = [
        RobotScreen(
            st.loaded,
            _arm(ctx, st.loaded),
            st.cell.scene,
            own.get(st.robot_id),
            {e: s for e, s in sides.items() if any(x.id == e for x in st.cell.equipment)},
            st.robot_id,
        )
        for st in split_stations(lc)
    ]
    return screen_robots(lc, robots, regions)


def evaluate(ctx: Context, values: dict[str, Any], stage: str, best: float | None) -> dict[str, Any]:
    """Evaluate one candidate (``values`` in file units) at ``stage`` (``fast``: the first
    pass, ``full``: as the file says); ``best``: the best cycle time found before this
    candidate's batch (s) — a candidate whose lower bound is not below it is pruned.
    Returns :meth:`Evaluation.to_dict` (plain data, cheap to send back)."""
    t0, c0 = time.perf_counter(), time.process_time()
    lc0 = context_cell(ctx)
    design = lc0.cell.design
    assert design is not None
    key = candidate_key(values)
    fast = stage == "fast" and design.search.fast_first
    try:
        cell = candidate_cell(lc0.cell, design, values, fast=fast)
        lc = candidate_loaded(lc0, cell)
        lc.compare = not fast  # the first pass only ranks: no report reads the comparisons
        scr = screen_candidate(ctx, lc, design)
    except (RobocellError, ValueError) as err:
        return Evaluation(
            key, values, "failed", reasons=[str(err)], stage=stage, seconds=time.perf_counter() - t0
        ).to_dict()
    if not scr.feasible:
        ev = Evaluation(key, values, "infeasible", reasons=scr.reasons, stage=stage, violation=scr.violation)
    elif best is not None and stage == "fast" and scr.cycle_lower_bound >= best:
        ev = Evaluation(
            key,
            values,
            "pruned",
            reasons=[f"cycle time ≥ {scr.cycle_lower_bound:.2f} s ≥ the best {best:.2f} s"],
            lower_bound=scr.cycle_lower_bound,
            stage=stage,
        )
    else:
        ev = _plan(lc, key, values, stage, scr.cycle_lower_bound)
    ev.seconds = time.perf_counter() - t0
    ev.cpu_seconds = time.process_time() - c0
    return ev.to_dict()


def _plan(lc: LoadedCell, key: str, values: dict[str, Any], stage: str, bound: float) -> Evaluation:
    from robocell.cell import plan_cell

    try:
        r: Any = plan_cell(lc)
    except (RobocellError, ValueError) as err:
        return Evaluation(key, values, "failed", reasons=[str(err)], lower_bound=bound, stage=stage)
    metrics = {**plan_metrics(r), "footprint_area": footprint_area(lc)}
    ct = float(r.timing.cycle_time) if r.timing is not None else None
    if r.ok:
        return Evaluation(key, values, "ok", ct, metrics, [], bound, stage)
    return Evaluation(key, values, "failed", ct, metrics, failure_reasons(r), bound, stage)


def failure_reasons(r: Any) -> list[str]:
    """Why a planned cell (one robot or several) is not ok: the plan's failures (each
    robot's, named), the logic's first messages, the missing cycle time."""
    several = len(r.robots) > 1
    reasons = [
        f"{f'robot {rid}: ' if several else ''}{f.what} ({f.where}): {f.reason}"
        for rid, x in r.robots.items()
        for f in x.plan.failures
    ]
    if not getattr(r.verification, "ok", False):
        reasons += list(getattr(r.verification, "messages", []))[:3] or ["the cell logic does not verify"]
    if several and not all(r.exclusive_zones.values()):
        reasons.append("two robots may be inside a transfer position's zone at once")
    if r.timing is None:
        why = getattr(r, "timing_error", None)
        reasons.append(f"the cycle could not be timed: {why}" if why else "the cycle could not be timed")
    return reasons
