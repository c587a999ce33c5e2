"""The optimal service order of a one-robot cell: robotic-cell scheduling on real geometry.

The order of the robot's moves sets the cycle time of a robotic cell (Sethi,
Sriskandarajah, Sorger, Blazewicz & Kubiak 1992; Crama & van de Klundert 1997; Dawande,
Geismar, Sethi & Sriskandarajah, *Throughput Optimization in Robotic Cells*, 2007). The
scheduling core (:mod:`robocell.schedule`) searches the orders on numbers alone; this
module gives it the cell's numbers and turns its answer back into a planned cycle:

1. **Stations** are numbered as the scheduling literature does: 0 = the input, 1 … m = the
   route's machines in process order, m+1 = the output, m+2 … = the storage positions.
2. **Travel times from the geometry**: the least-time motion between every pair of
   stations is planned once (:func:`travel_times`) with the same characteristic points,
   IK branch, joint-turn choice (the cheaper equivalents of the two stations), spline
   families and drive limits as the cycle's moves — O(N²) moves, each a full
   :func:`robocell.cell.planner.plan_move` (collisions included). Pick and place are the
   gripper's close and open times; processing the machines' ``processing_time``.
3. The scheduler's best cycles are written as service orders (``take H1``, ``load TO1``
   …), planned, verified (the generated Petri net: deadlock-free, live, bounded) and
   timed (max-plus) exactly like any scene (:func:`optimize_order`); the machines hold
   parts at the start as the order implies (a machine unloaded before it is loaded in
   the cycle holds one: the steady state of a 1-unit cycle).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell import schedule
from robocell.cell.collision import cell_boxes
from robocell.cell.description import LoadedCell
from robocell.cell.logic import custom_cycle, verify
from robocell.cell.planner import (
    CellPlan,
    PlannedMove,
    PointSolution,
    cell_robot,
    drive_limits,
    plan_move,
    posture,
    preferred_branch,
    solve_stations,
)
from robocell.cell.scenes import Move, ServiceCycle
from robocell.cell.timing import SceneResult, time_cycle
from robocell.cell.turns import JointLimits, choose_turns, cycle_visits
from robocell.errors import RobocellError

Array = NDArray[np.float64]


# ---- stations ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Stations:
    """Equipment ids in the scheduling numbering: 0 = input, 1 … m machines in process
    order, m+1 = output, m+2 … storage positions."""

    ids: tuple[str, ...]
    m: int

    @classmethod
    def of(cls, lc: LoadedCell) -> Stations:
        c = lc.cell
        return cls((c.input, *c.route, c.output, *c.storage), len(c.route))

    def operation_words(self, action: str, station: int, gripper: str) -> str:
        """One scheduler operation as a service-order entry (``take H1``, ``load TO1 G2`` …)."""
        eid = self.ids[station]
        machine = 1 <= station <= self.m
        if action == "unload":
            verb = "unload" if machine else "take"
        else:
            verb = "load" if machine else "put"
        return f"{verb} {eid} {gripper}".rstrip()


def _covering_order(st: Stations) -> list[str]:
    """A service order that visits every station once (for solving their points)."""
    ids, m = st.ids, st.m
    order = [f"take {ids[0]}"]
    for s in ids[m + 2 :]:
        order += [f"put {s}", f"take {s}"]
    for k in range(1, m + 1):
        order += [f"load {ids[k]}", f"unload {ids[k]}"]
    return [*order, f"put {ids[m + 1]}"]


# ---- travel times --------------------------------------------------------------------------
@dataclass
class TravelTimes:
    """The cell's scheduling instance from its geometry (s): ``empty[i, j]`` the least
    time from station i to j without a part, ``loaded[i, j]`` carrying one (i → i+1 for
    one gripper, any pair for two), ``pick``/``place`` per station, ``processing`` per
    machine; ``moves[(i, j, loaded)]`` the planned motions."""

    stations: Stations
    empty: Array
    loaded: Array
    pick: Array
    place: Array
    processing: Array
    branch: int | None
    moves: dict[tuple[int, int, bool], PlannedMove] = field(default_factory=dict)
    phases_ms: dict[str, float] = field(default_factory=dict)

    def instance(self, any_loaded: bool = False) -> dict[str, Any]:
        """Keyword arguments of :func:`robocell.schedule.optimal_cycle` for this cell: a
        move that could not be planned costs :data:`UNPLANNED` s, so no cycle uses it."""
        m = self.stations.m
        empty = np.where(np.isfinite(self.empty), self.empty, UNPLANNED)
        loaded = np.where(np.isfinite(self.loaded), self.loaded, UNPLANNED)
        return {
            "processing": self.processing,
            "travel_empty": empty,
            "travel_loaded": loaded if any_loaded else np.array([loaded[i, i + 1] for i in range(m + 1)]),
            "pick": self.pick,
            "place": self.place,
        }

    @property
    def unplanned(self) -> list[tuple[str, str, bool]]:
        """(from, to, loaded) of every station pair whose move could not be planned."""
        ids, out = self.stations.ids, []
        for carry, a in ((False, self.empty), (True, self.loaded)):
            for i, j in zip(*np.where(~np.isfinite(a)), strict=True):
                out.append((ids[int(i)], ids[int(j)], carry))
        return out


#: Travel time (s) given to the scheduler for a move that could not be planned.
UNPLANNED = 1e6


def travel_times(lc: LoadedCell, branch: int | None = None, any_loaded: bool = False) -> TravelTimes:
    """Plan the least-time motion between every pair of stations (empty), and from each
    station to the next carrying the part, on ``branch`` (default: the posture's). With
    ``any_loaded`` (two grippers, storage) ``loaded`` covers every pair (the empty
    moves' times where no loaded move was planned: the payload does not set a move's
    time)."""
    t0 = time.perf_counter()
    c = lc.cell
    st = Stations.of(lc)
    robot = cell_robot(lc)
    vmax, amax, tau_max, _, _ = drive_limits(lc, robot)
    q0 = posture(lc, robot)
    chosen = branch if branch is not None else preferred_branch(robot, q0)
    cover = custom_cycle(c, _covering_order(st))
    _, sols = solve_stations(lc, robot, cover, q0, [], None, chosen, (vmax, amax))
    lim = JointLimits(robot.qlim, ~np.asarray(robot.prismatic, dtype=bool), vmax, amax)
    boxes = cell_boxes(lc)
    n = len(st.ids)
    empty, loaded = np.full((n, n), np.inf), np.full((n, n), np.inf)
    moves: dict[tuple[int, int, bool], PlannedMove] = {}
    g = c.grippers[0]
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            # empty between every pair; carrying the part from each station to the next
            for carry in (False, True) if j == i + 1 else (False,):
                pm = _pair_move(lc, robot, st, i, j, carry, sols, lim, (vmax, amax, tau_max), boxes, g.id)
                if pm is None or pm.chosen is None:
                    continue
                moves[(i, j, carry)] = pm
                (loaded if carry else empty)[i, j] = pm.duration
    if any_loaded:
        # Two grippers or storage carry parts between any pair. A move's least time is set
        # by the joint velocity and acceleration limits, not by the payload, so those
        # loaded moves take the empty moves' times here; the kept cycle is planned in full
        # (payload, drive forces, the part's clearance) like every cycle.
        loaded = np.where(np.isfinite(loaded), loaded, empty)
    np.fill_diagonal(empty, 0.0)
    np.fill_diagonal(loaded, 0.0)
    pick = np.full(n, g.close_time)
    place = np.full(n, g.open_time)
    processing = np.array([lc.equipment(mid).processing_time for mid in c.route], float)
    ms = {"travel_times": (time.perf_counter() - t0) * 1e3}
    return TravelTimes(st, empty, loaded, pick, place, processing, chosen, moves, ms)


def _pair_move(
    lc: LoadedCell,
    robot: Any,
    st: Stations,
    i: int,
    j: int,
    carry: bool,
    sols: dict[tuple[str, str], PointSolution],
    lim: JointLimits,
    limits: tuple[Array, Array, Array],
    boxes: Any,
    gripper: str,
) -> PlannedMove | None:
    """The least-time move from station i to j: the two stations' cheapest equivalents
    (a two-visit closed cycle i → j → i, whose cost is twice the one-way move's)."""
    a, b = st.ids[i], st.ids[j]
    if any((e, k) not in sols or not sols[(e, k)].ok for e in (a, b) for k in ("approach", "part")):
        return None
    visits = cycle_visits([a, b], {key: s.q for key, s in sols.items()}, lim)
    turns = choose_turns(visits, lim, lc.cell.criterion)
    a0, p0 = turns.visit_q(visits, 0)
    a1, p1 = turns.visit_q(visits, 1)
    held = "blank" if i == 0 else "part"
    move = Move(a, b, ((gripper, held if carry else None),))
    return plan_move(lc, robot, 0, move, sols, limits, boxes, np.array([p0, a0, a1, p1]))


# ---- the optimiser ------------------------------------------------------------------------
@dataclass
class RankedOrder:
    """One cycle of the scheduler's ranking: its cycle time on the travel-time matrices
    (s), the activity order (A_i = take the part from station i to i+1) and the service
    order in the cell's words."""

    cycle_time: float
    activities: tuple[int, ...]
    order: list[str]

    def to_dict(self) -> dict[str, Any]:
        return {"cycle_time": self.cycle_time, "activities": list(self.activities), "order": self.order}


@dataclass
class ServiceOrder:
    """The optimal service order of a cell and how the cell as written compares.

    ``ranked`` are the scheduler's best cycles (estimates on the travel matrices);
    ``best_order`` the one kept after planning the top ones in full, with its planned
    ``cycle_time``; ``named`` the textbook scenes' estimates; ``lower_bound`` and
    ``exact`` from the search; ``travel`` the instance."""

    ranked: list[RankedOrder]
    best_order: list[str]
    cycle_time: float | None
    estimate: float
    lower_bound: float
    exact: bool
    named: dict[str, float]
    travel: TravelTimes
    reason: str | None = None
    #: The textbook scene the optimal order is (the same cycle), when it is one.
    textbook_scene: str | None = None

    def to_dict(self) -> dict[str, Any]:
        st = self.travel.stations
        return {
            "stations": list(st.ids),
            "ranked": [r.to_dict() for r in self.ranked],
            "best_order": self.best_order,
            "cycle_time": self.cycle_time,
            "estimate": self.estimate,
            "lower_bound": self.lower_bound,
            "exact": self.exact,
            "reason": self.reason,
            "textbook_scene": self.textbook_scene,
            "named": self.named,
            "travel_empty": _finite(self.travel.empty),
            "travel_loaded": _finite(self.travel.loaded),
            "pick": self.travel.pick.tolist(),
            "place": self.travel.place.tolist(),
            "processing": self.travel.processing.tolist(),
        }


def _finite(a: Array) -> list[list[float | None]]:
    return [[float(x) if np.isfinite(x) else None for x in row] for row in a]


def _grippers(lc: LoadedCell) -> int:
    c = lc.cell
    return 2 if len(c.grippers) == 2 and c.tool_changer is None else 1


def search(lc: LoadedCell, travel: TravelTimes, top: int = 10, max_seconds: float = 10.0) -> Any:
    """The scheduler's answer for the cell's instance (``robocell.schedule``)."""
    grippers = _grippers(lc)
    kwargs = travel.instance(any_loaded=grippers == 2 or bool(lc.cell.storage))
    return schedule.optimal_cycle(
        **kwargs,
        grippers=grippers,
        storage=len(lc.cell.storage),
        top=top,
        max_seconds=max_seconds,
    )


def order_words(
    st: Stations, operations: Sequence[tuple[str, int, int]], grippers: Sequence[str]
) -> list[str]:
    """The scheduler's operations (action, station, gripper index) as a service order."""
    return [st.operation_words(a, s, grippers[g]) for a, s, g in operations]


def ranked_orders(lc: LoadedCell, travel: TravelTimes, found: Any) -> list[RankedOrder]:
    """The scheduler's ranked cycles as service orders in the cell's words."""
    # one gripper: the order needs no gripper names
    gids = [g.id for g in lc.cell.grippers] if _grippers(lc) == 2 else [""]
    return [
        RankedOrder(float(rc.cycle_time), tuple(rc.order), order_words(travel.stations, rc.operations, gids))
        for rc in found.ranked_cycles
    ]


def order_cycle(lc: LoadedCell, order: list[str]) -> ServiceCycle:
    """The service cycle of an order found by the scheduler (scene ``optimal``), timed
    with the machines holding parts as its order implies."""
    return custom_cycle(lc.cell, order, scene="optimal", initial="consistent")


#: How many of the scheduler's best cycles are planned in full (their estimates use the
#: pairwise least-time moves; the planned cycle closes its joint turns around the cycle),
#: among those within CANDIDATE_MARGIN of the best estimate.
PLANNED_CANDIDATES = 3
CANDIDATE_MARGIN = 0.10


@dataclass
class PlannedOrder:
    """One candidate order planned, verified and timed like any scene."""

    order: list[str]
    estimate: float
    plan: CellPlan
    cycle: ServiceCycle
    result: SceneResult

    @property
    def cycle_time(self) -> float:
        return float(self.result.cycle_time) if self.result.cycle_time is not None else float("inf")


def optimize_order(
    lc: LoadedCell,
    branch: int | None = None,
    progress: Any = None,
    max_seconds: float = 10.0,
    known: dict[str, tuple[CellPlan, ServiceCycle]] | None = None,
) -> tuple[ServiceOrder, PlannedOrder | None]:
    """The optimal service order of a one-robot cell: travel times from the geometry, the
    scheduler's search, and its best cycles (up to :data:`PLANNED_CANDIDATES`, within
    :data:`CANDIDATE_MARGIN` of the best estimate) planned in full; the shortest planned
    one that verifies is kept. When the best cycle is one of the textbook scenes already
    planned in ``known`` (scene → plan, timed cycle), that scene is the answer
    (``textbook_scene``) and nothing is planned twice."""
    from robocell.cell.branch_choice import plan_best_branch

    say = progress or (lambda _m: None)
    if lc.cell.tool_changer is not None:
        raise lc.error(
            "scene", "scene: optimal does not model gripper changes at a tool stand; use a scene or `order`"
        )
    say("service order: planning the least-time move between every pair of stations")
    travel = travel_times(lc, branch, any_loaded=_grippers(lc) == 2 or bool(lc.cell.storage))
    say("service order: searching the cycles (robotic-cell scheduling)")
    t0 = time.perf_counter()
    found = search(lc, travel, max_seconds=max_seconds)
    travel.phases_ms["search"] = (time.perf_counter() - t0) * 1e3
    ranked = ranked_orders(lc, travel, found)
    book = _textbook_match(found, known or {})
    planned: list[PlannedOrder] = []
    near = (
        [r for r in ranked if r.cycle_time <= (1 + CANDIDATE_MARGIN) * ranked[0].cycle_time] if ranked else []
    )
    for r in near[:PLANNED_CANDIDATES] if book is None else []:
        say(f"service order: planning {' → '.join(r.order)}")
        cycle = order_cycle(lc, r.order)
        plan, timed = plan_best_branch(lc, cycle, full=False)
        planned.append(PlannedOrder(r.order, r.cycle_time, plan, timed, scene_result("optimal", lc, timed)))
    ok = [p for p in planned if p.result.ok]
    best = min(ok, key=lambda p: (bool(p.plan.failures), p.cycle_time)) if ok else None
    if best is not None and lc.cell.the_robot.branch == "best":
        plan, timed = plan_best_branch(lc, best.cycle, full=True, first=best.plan)  # every near branch
        best = PlannedOrder(best.order, best.estimate, plan, timed, scene_result("optimal", lc, timed))
    so = ServiceOrder(
        ranked,
        best.order if best else (ranked[0].order if ranked else []),
        best.cycle_time if best else None,
        float(found.cycle_time),
        float(found.lower_bound),
        bool(found.exact),
        {k: float(v) for k, v in found.named.items()},
        travel,
        None if (best or book) else "none of the best cycles could be planned, verified and timed",
        book,
    )
    return so, best


def _textbook_match(found: Any, known: dict[str, tuple[CellPlan, ServiceCycle]]) -> str | None:
    """The textbook scene (planned in ``known``) whose cycle is the scheduler's best one."""
    for name, ev in found.named_cycles.items():
        if name in known and tuple(ev.order) == tuple(found.order) and ev.units == found.units:
            if tuple(ev.operations) == tuple(found.operations):
                return str(name)
    return None


def scene_result(scene: str, lc: LoadedCell, cycle: ServiceCycle) -> SceneResult:
    """Verification and timing of a cycle whose machines hold parts as its order implies
    (a machine unloaded before it is loaded holds one at the start)."""
    v = verify(lc.cell, cycle, initial="consistent")
    if not v.ok:
        why = v.deadlocks[0].explanation if v.deadlocks else "; ".join(v.messages)
        return SceneResult(
            scene, True, f"the cycle does not work: {why}", False, None, None, None, {}, None, v
        )
    try:
        t = time_cycle(lc.cell, cycle, initial="consistent")
    except (RobocellError, ValueError) as err:
        return SceneResult(scene, True, str(err), True, None, None, None, {}, None, v)
    idle = {m: mt.idle for m, mt in t.machines.items()}
    return SceneResult(
        scene, True, None, True, t.cycle_time, t.throughput_per_hour, t.robot.utilization, idle, t, v
    )


def optimize_lines(result: Any, top: int = 5) -> list[str]:
    """What ``robocell cell optimize`` prints: the best orders, the textbook scenes, the
    cell as written and its gap to the optimum."""
    d = result.to_dict()
    so = d.get("service_order")
    if not so:
        return [f"cell: {d['cell']['name']}", "service order: not searched for this cell"]
    st = so["stations"]
    m = len(st) - 2 - len(result.loaded.cell.storage)
    names = [
        f"{k} {e}" + (" (input)" if k == 0 else " (output)" if k == m + 1 else "") for k, e in enumerate(st)
    ]
    kind = "exact" if so["exact"] else f"not proved optimal: {so['reason'] or 'search bounded'}"
    lines = [
        f"cell: {d['cell']['name']}",
        f"stations: {', '.join(names)}",
        f"travel times from the geometry: {len(result.service_order.travel.moves)} moves planned",
        f"best service orders on those travel times ({kind}; lower bound {so['lower_bound']:.2f} s):",
    ]
    for k, r in enumerate(so["ranked"][:top]):
        acts = " ".join(f"A{a}" for a in r["activities"])
        lines.append(f"  {k + 1}. {r['cycle_time']:.2f} s  {acts}: {' → '.join(r['order'])}")
    for name, t in so["named"].items():
        planned = so["scenes_planned"].get(name)
        words = f", planned {planned:.2f} s" if planned is not None else ""
        lines.append(f"textbook scene {name}: {t:.2f} s on the travel times{words}")
    if so["cycle_time"] is not None:
        lines.append(
            f"optimal order planned in full: {so['cycle_time']:.2f} s ({' → '.join(so['best_order'])})"
        )
    w = so["as_written"]
    if w["cycle_time"] is not None and so["saving"] is not None:
        lines.append(
            f"the cell as written ({w['scene']}): {w['cycle_time']:.2f} s — the optimal order saves "
            f"{so['saving']:.2f} s ({so['saving_percent']:.1f} %)"
        )
    return lines


__all__ = [
    "optimize_lines",
    "PlannedOrder",
    "optimize_order",
    "scene_result",
    "RankedOrder",
    "ServiceOrder",
    "Stations",
    "TravelTimes",
    "order_cycle",
    "order_words",
    "ranked_orders",
    "search",
    "travel_times",
]
