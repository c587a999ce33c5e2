"""The design search: propose candidates, evaluate them by the real planner, keep the best.

Method (``design.search.method``):

* ``cma`` — CMA-ES (Hansen's `cma` library, ``CMAEvolutionStrategy`` ask/tell) over the
  unit cube of robocell.design.space, bounds [0, 1], seeded with ``design.search.seed``.
  Choices (orientations §12, robot models, scenes) are coordinates cut into equal
  intervals, so the strategy moves through them like through the continuous ones. The
  library's random draws use NumPy's global generator; the search keeps its own copy of
  that state around each ``ask`` so nothing a candidate's evaluation does changes the
  next proposals.
* ``grid`` — every combination of ``design.search.grid`` points per range and every choice,
  in a fixed order, in batches of ``population``.

Why CMA-ES: the cycle time over a layout is a non-smooth, multi-modal function of a few
(2–20) continuous coordinates, costly to evaluate, without gradients — the case CMA-ES is
made for (Hansen, *The CMA Evolution Strategy: A Tutorial*, 2016); Spensieri et al.
(*Optimal robot placement for tasks execution*, Procedia CIRP 44, 2016) likewise search
the base placement by a derivative-free global method over full cycle evaluations.

Every batch (a CMA generation, or a slice of the grid) is evaluated on the runner
(robocell.design.executor); results are stored as they arrive (robocell.design.store)
and reduced in proposal order, and the pruning bound of a batch is the best cycle time of
the batches before it — so the result is the same for any number of workers. The budget
counts distinct candidates (a repeated one is taken from the cache).

First pass and re-planning: with ``fast_first`` each candidate is planned on the IK
branch of the file's ``robot.posture`` with the file's motion family only; the ``top``
best are re-planned as the file says (every near IK branch in full, every motion variant)
and the best of those is the design. The cell as written is planned the same way, so the
two are compared on equal terms.
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Callable
from concurrent.futures import Executor
from dataclasses import dataclass, field
from os import PathLike
from typing import Any

import numpy as np

from robocell.cell.description import LoadedCell, load_cell
from robocell.design.candidate import candidate_cell, robot_places, the_design
from robocell.design.evaluate import Context, evaluate
from robocell.design.executor import Runner, make_runner
from robocell.design.objective import Evaluation, pareto_front
from robocell.design.space import Design, Variable, candidate_key, decode, grid_points, variables
from robocell.design.store import Store

#: progress(done, budget, best cycle time so far or None, seconds elapsed)
Progress = Callable[[int, int, float | None, float], None]


def _quiet(done: int, budget: int, best: float | None, elapsed: float) -> None:
    pass


@dataclass
class DesignResult:
    """The outcome of a design search.

    ``evaluations``: every distinct candidate of the first pass, in proposal order;
    ``top``: the best ones re-planned in full (stage ``full``), best first; ``best``: the
    best working re-planned candidate (None when none works); ``as_written``: the file's
    own layout planned in full; ``pareto``: the first pass's non-dominated working
    candidates over (cycle time, ``criteria``); ``stats``: counts and times."""

    loaded: LoadedCell
    design: Design
    variables: list[Variable]
    evaluations: list[Evaluation]
    top: list[Evaluation]
    best: Evaluation | None
    as_written: Evaluation
    pareto: list[Evaluation]
    criteria: list[str]
    stats: dict[str, Any] = field(default_factory=dict)

    @property
    def improvement(self) -> float | None:
        """(as written − best) / as written, when both have a cycle time (fraction)."""
        a, b = self.as_written, self.best
        if b is None or not a.ok or a.cycle_time is None or b.cycle_time is None:
            return None
        return (a.cycle_time - b.cycle_time) / a.cycle_time

    def message(self) -> str:
        """One sentence on the outcome (also for a design where nothing works)."""
        if self.best is not None:
            s = f"best layout: cycle time {self.best.cycle_time:.2f} s"
            if self.improvement is not None:
                pct = -100 * self.improvement + 0.0  # (no "-0.0 %")
                s += f" against {self.as_written.cycle_time:.2f} s as written ({pct:+.1f} %)"
                if self.improvement < 0:
                    s += "; no candidate beats the file as written"
            return s
        counts = self.stats.get("status", {})
        reasons: dict[str, int] = {}
        for e in self.evaluations:
            for r in e.reasons[:1]:
                reasons[r] = reasons.get(r, 0) + 1
        common = max(reasons.items(), key=lambda kv: (kv[1], kv[0]))[0] if reasons else "no candidate"
        words = ", ".join(f"{n} {k}" for k, n in sorted(counts.items()))
        return f"no candidate works ({words}); the most common reason: {common}"

    def robots(self) -> dict[str, list[dict[str, Any]]]:
        """Each robot's model and base (file units) as written and in the best layout
        (``best`` empty when nothing works)."""
        c = self.loaded.cell
        best = candidate_cell(c, self.design, self.best.values) if self.best is not None else None
        return {"as_written": robot_places(c), "best": robot_places(best) if best is not None else []}

    def to_dict(self) -> dict[str, Any]:
        return {
            "cell": self.loaded.cell.name,
            "file": self.loaded.file,
            "method": self.design.search.method,
            "seed": self.design.search.seed,
            "variables": [
                {
                    "path": v.path,
                    "target": v.target,
                    "range": None if v.choices else [v.lo, v.hi],
                    "choices": list(v.choices) if v.choices else None,
                }
                for v in self.variables
            ],
            "criteria": self.criteria,
            "message": self.message(),
            "best": self.best.to_dict() if self.best else None,
            "robots": self.robots(),
            "as_written": self.as_written.to_dict(),
            "improvement": self.improvement,
            "top": [e.to_dict() for e in self.top],
            "pareto": [e.key for e in self.pareto],
            "evaluations": [e.to_dict() for e in self.evaluations],
            "stats": self.stats,
        }


def fingerprint(lc: LoadedCell) -> str:
    """A digest of the validated cell (with its ``design:`` block)."""
    return hashlib.sha256(lc.cell.model_dump_json().encode()).hexdigest()


class _Search:
    def __init__(
        self,
        lc: LoadedCell,
        runner: Runner,
        store: Store | None,
        progress: Progress,
        budget: int,
        wall_time: float | None,
    ) -> None:
        self.lc, self.runner, self.store, self.progress = lc, runner, store, progress
        self.ctx = Context.of(lc)
        self.cache: dict[tuple[str, str], Evaluation] = {}
        self.order: list[str] = []
        self.best: float | None = None
        self.budget, self.wall_time = budget, wall_time
        self.t0 = time.perf_counter()
        self.planned = 0  # evaluations run here (not taken from the store)
        self.plan_seconds = 0.0
        self.cpu_seconds = 0.0
        #: Why the first pass stopped.
        self.stopped = "the budget"

    def out_of_time(self) -> bool:
        """The wall-time bound is reached (never before the first batch)."""
        if self.wall_time is None or not self.order or time.perf_counter() - self.t0 <= self.wall_time:
            return False
        self.stopped = "the wall-time bound"
        return True

    def batch(self, values: list[dict[str, Any]], stage: str) -> list[Evaluation]:
        """Evaluate a batch (cached and stored ones are not planned again), in order."""
        keys = [candidate_key(v) for v in values]
        todo: list[tuple[str, dict[str, Any]]] = []
        for k, v in zip(keys, values, strict=True):
            if (k, stage) in self.cache or any(k == t[0] for t in todo):
                continue
            stored = self.store.get(k, stage) if self.store else None
            if stored is not None:
                self.cache[(k, stage)] = stored
            else:
                todo.append((k, v))
        best = self.best
        tasks = [(v, stage, best) for _, v in todo]
        for i, res in self.runner.run(evaluate, self.ctx, tasks):
            ev = Evaluation.from_dict(res)
            self.cache[(todo[i][0], stage)] = ev
            self.planned += 1
            self.plan_seconds += ev.seconds
            self.cpu_seconds += ev.cpu_seconds
            if self.store:
                self.store.put(ev)
        out = [self.cache[(k, stage)] for k in keys]
        if stage == "fast":
            for k in keys:
                if k not in self.order:
                    self.order.append(k)
        for ev in out:  # ordered reduction
            if ev.ok and ev.cycle_time is not None and (self.best is None or ev.cycle_time < self.best):
                self.best = ev.cycle_time
        return out

    def report(self) -> None:
        self.progress(len(self.order), self.budget, self.best, time.perf_counter() - self.t0)


def _take(vals: list[dict[str, Any]], seen: list[str], room: int) -> list[dict[str, Any]]:
    """The first ``room`` candidates not seen yet (repeats are kept: they cost nothing)."""
    out: list[dict[str, Any]] = []
    new: set[str] = set()
    for v in vals:
        k = candidate_key(v)
        if k in seen or k in new:
            out.append(v)
        elif len(new) < room:
            new.add(k)
            out.append(v)
    return out


def _run_cma(s: _Search, vs: list[Variable], d: Design) -> None:
    import cma

    dim = max(2, len(vs))  # CMA-ES needs two coordinates at least; a spare one is ignored
    opts = {"bounds": [0.0, 1.0], "seed": d.search.seed + 1, "verbose": -9, "maxfevals": 50 * d.search.budget}
    if d.search.population:
        opts["popsize"] = d.search.population
    saved = np.random.get_state()
    es = cma.CMAEvolutionStrategy([0.5] * dim, 0.3, opts)
    rng_state = np.random.get_state()
    np.random.set_state(saved)
    idle = 0
    seen = s.order
    while len(seen) < s.budget and not es.stop() and not s.out_of_time() and idle < 30:
        saved = np.random.get_state()
        np.random.set_state(rng_state)
        X = es.ask()
        rng_state = np.random.get_state()
        np.random.set_state(saved)
        vals = [decode(vs, x[: len(vs)]) for x in X]
        room = s.budget - len(seen)
        before = len(seen)
        take = _take(vals, seen, room)
        evs = s.batch(take, "fast")
        fit = {candidate_key(v): e.fitness() for v, e in zip(take, evs, strict=True)}
        keys = [candidate_key(v) for v in vals]
        if any(k not in fit for k in keys):  # over budget: stop with what was evaluated
            break
        es.tell(X, [fit[k] for k in keys])
        idle = idle + 1 if len(seen) == before else 0
        s.report()
    if len(seen) < s.budget and s.stopped == "the budget":
        s.stopped = "CMA-ES converged" if es.stop() else "no new candidates in 30 generations"


def _run_grid(s: _Search, vs: list[Variable], d: Design) -> None:
    pts = grid_points(vs, d.search.grid)
    if len(pts) <= s.budget:
        s.stopped = "the end of the grid"
    pts = pts[: s.budget]
    size = d.search.population or 8
    for k in range(0, len(pts), size):
        if s.out_of_time():
            break
        s.batch([decode(vs, u) for u in pts[k : k + size]], "fast")
        s.report()


def design_search(
    cell: str | PathLike[str] | LoadedCell,
    *,
    budget: int | None = None,
    seed: int | None = None,
    method: str | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    client: Any = None,
    executor: Executor | None = None,
    store: str | PathLike[str] | None = None,
    wall_time: float | None = None,
    progress: Progress = _quiet,
) -> DesignResult:
    """Search the layouts the cell's ``design:`` block allows (module docstring).

    ``budget``, ``seed``, ``method``, ``wall_time`` (s) override ``design.search``; the
    runner: a Dask ``client``, a concurrent.futures ``executor``, a Dask ``scheduler``
    address, ``workers`` ≥ 1 (a LocalCluster here), else in-process; ``store``: an SQLite
    file to append results to and resume from. Raises ModelError (located) for a broken
    ``design:`` block; a design where nothing works is a result (``best`` None,
    :meth:`DesignResult.message` says why)."""
    lc = cell if isinstance(cell, LoadedCell) else load_cell(cell)
    d = the_design(lc)
    upd = {
        k: v
        for k, v in (("budget", budget), ("seed", seed), ("method", method), ("wall_time", wall_time))
        if v is not None
    }
    if upd:
        d = d.model_copy(update={"search": d.search.model_copy(update=upd)})
        lc = LoadedCell(lc.cell.model_copy(update={"design": d}), lc.file, lc.marks, lc.base_dir, lc.remap)
    vs = variables(d)
    runner = make_runner(workers, scheduler, client, executor)
    st = Store(store, fingerprint(lc)) if store is not None else None
    try:
        s = _Search(lc, runner, st, progress, d.search.budget, d.search.wall_time)
        (_run_grid if d.search.method == "grid" else _run_cma)(s, vs, d)
        first = [s.cache[(k, "fast")] for k in s.order]
        ranked = sorted((e for e in first if e.ok), key=lambda e: (e.fitness(), e.key))[: d.search.top]
        t_full = time.perf_counter()
        if d.search.fast_first:
            s.wall_time = None  # the re-planning of the top candidates is not cut
            top = s.batch([e.values for e in ranked], "full") if ranked else []
        else:
            top = ranked
        written = s.batch([{}], "full")[0]
        full_s = time.perf_counter() - t_full
        top = sorted(top, key=lambda e: (not e.ok, e.fitness(), e.key))
        best = next((e for e in top if e.ok), None)
        criteria: list[str] = list(d.objective.pareto)
        status: dict[str, int] = {}
        for e in first:
            status[e.status] = status.get(e.status, 0) + 1
        elapsed = time.perf_counter() - s.t0
        stats = {
            "candidates": len(first),
            "stopped_by": s.stopped,
            "status": status,
            "planned_here": s.planned,
            "from_store": len(first) + len(top) + 1 - s.planned,
            "workers": runner.workers,
            "runner": runner.name,
            "seconds": elapsed,
            "seconds_full_replan": full_s,
            "evaluation_seconds": s.plan_seconds,
            "evaluation_cpu_seconds": s.cpu_seconds,
            "candidates_per_second": len(first) / max(elapsed - full_s, 1e-9),
        }
        return DesignResult(
            lc, d, vs, first, top, best, written, pareto_front(first, criteria), criteria, stats
        )
    finally:
        if st is not None:
            st.close()
        runner.close()
