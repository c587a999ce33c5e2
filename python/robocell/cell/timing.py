"""Cycle time, throughput, utilization and the straightened-trajectory diagram of a cell
cycle (textbook §13.2, figs. 13.6, 13.8, 13.10), computed on the timed cell net.

The timed cell net (:func:`robocell.cell.logic.cell_net`, ``detail="timed"``) has one
transition per robot step (delay = the step's duration, s) and one per machine's
processing (``machining_M``, delay = ``processing_time``). Without its implicit gripper
places it is a timed event graph (every place one input and one output transition)
whenever each machine is loaded and unloaded once per cycle. Then the cycle time of the
periodic regime is the maximum cycle mean

    T = max over circuits γ of  Σ_{t∈γ} d(t) / Σ_{p∈γ} μ0(p)

(max-plus algebra, Karp's algorithm in :mod:`robocell.petri`), and it is cross-checked
against the earliest-firing simulation of the full net. For one robot serving machines
the circuits are the robot's own (T ≥ R = Σ step durations) and, for each machine M,
load_M → machining → unload_M → the robot's steps from unload_M back to load_M
(T ≥ P_M + d(load_M) + d(unload_M) + the robot's time between them): the cell is
robot-bound or machine-bound, and :attr:`Timing.bottleneck` says which.

The Gantt data (``Timing.gantt``) is read from the simulated trace in the periodic
regime, over ``cell.cycles_shown`` cycles starting at a firing of step 0: robot segments
``moving_loaded``, ``moving_empty``, ``working_in_zone`` (an operation at equipment) and
``waiting``; machine segments ``machining`` and ``idle`` (labelled: being loaded, being
unloaded, done and waiting to be unloaded, empty and waiting for a part). Times are s
from the start of the shown window.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from robocell.cell.description import Cell
from robocell.cell.logic import (
    CellNet,
    Initial,
    Verification,
    cell_net,
    held_before_steps,
    item_words,
    verify,
)
from robocell.cell.scenes import SCENES, Move, Operation, ServiceCycle, service_cycle
from robocell.errors import InputError, LimitError
from robocell.petri import Firing

ROBOT = "robot"
KINDS = ("moving_loaded", "moving_empty", "waiting", "working_in_zone", "machining", "idle", "holding")


@dataclass(frozen=True)
class Segment:
    """One bar of the straightened-trajectory diagram: ``resource`` ("robot" or a machine
    id), ``kind`` (one of :data:`KINDS`), ``start``/``end`` in s from the window start,
    ``label`` in the cell's words and the cycle ``step`` index for robot activities."""

    resource: str
    kind: str
    start: float
    end: float
    label: str
    step: int | None = None

    @property
    def duration(self) -> float:
        return self.end - self.start

    def to_dict(self) -> dict[str, Any]:
        return {
            "resource": self.resource,
            "kind": self.kind,
            "start": self.start,
            "end": self.end,
            "label": self.label,
            "step": self.step,
        }


@dataclass(frozen=True)
class RobotTime:
    """The robot's time per cycle (s): moving with a part, moving empty, working in
    equipment zones (operations), waiting; ``busy`` = the first three, ``utilization`` =
    busy / cycle time."""

    busy: float
    moving_loaded: float
    moving_empty: float
    working_in_zone: float
    waiting: float
    utilization: float

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


@dataclass(frozen=True)
class MachineTime:
    """A machine's time per cycle (s): ``processing`` (processing time × loads per
    cycle), ``idle`` = cycle time − processing, ``utilization`` = processing / cycle time."""

    machine: str
    loads_per_cycle: int
    processing: float
    idle: float
    utilization: float

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Timing:
    """The timed cell cycle. ``cycle_time`` (s) of the periodic regime by ``method``
    ("max-plus" for a timed event graph, else "simulation"), ``cycle_time_simulated`` the
    simulation's value, ``throughput_per_hour`` = 3600 · parts_per_cycle / cycle_time,
    per-resource times, ``circuits`` (the robot's and each machine's circuit value, s),
    ``bottleneck`` (the resource whose circuit sets the cycle time) and ``gantt``."""

    scene: str
    cycle_time: float
    method: str
    cycle_time_simulated: float | None
    parts_per_cycle: int
    throughput_per_hour: float
    robot: RobotTime
    machines: dict[str, MachineTime]
    circuits: dict[str, float]
    bottleneck: str | None
    cycles_shown: int
    gantt_window: tuple[float, float]
    gantt: list[Segment]
    warnings: list[str] = field(default_factory=list)
    #: The robot's row name in the Gantt chart and the per-resource dicts.
    robot_row: str = ROBOT

    def segments(self, resource: str) -> list[Segment]:
        """The Gantt segments of one resource, in time order."""
        return [s for s in self.gantt if s.resource == resource]

    def renamed(self, robot_row: str) -> Timing:
        """The same timing with the robot's row called ``robot_row`` (``robot R1``: the
        several-robot cells' name, so one script reads both kinds of result)."""

        def name(k: str | None) -> str | None:
            return robot_row if k == self.robot_row else k

        return replace(
            self,
            robot_row=robot_row,
            circuits={str(name(k)): v for k, v in self.circuits.items()},
            bottleneck=name(self.bottleneck),
            gantt=[replace(g, resource=str(name(g.resource))) for g in self.gantt],
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "scene": self.scene,
            "cycle_time": self.cycle_time,
            "method": self.method,
            "cycle_time_simulated": self.cycle_time_simulated,
            "parts_per_cycle": self.parts_per_cycle,
            "throughput_per_hour": self.throughput_per_hour,
            "robot": self.robot.to_dict(),
            "machines": {m: t.to_dict() for m, t in self.machines.items()},
            "utilization": {
                self.robot_row: self.robot.utilization,
                **{m: t.utilization for m, t in self.machines.items()},
            },
            "idle": {self.robot_row: self.robot.waiting, **{m: t.idle for m, t in self.machines.items()}},
            "circuits": dict(self.circuits),
            "bottleneck": self.bottleneck,
            "cycles_shown": self.cycles_shown,
            "gantt_window": list(self.gantt_window),
            "gantt": [s.to_dict() for s in self.gantt],
            "warnings": list(self.warnings),
        }


def parts_per_cycle(cell: Cell, cycle: ServiceCycle) -> int:
    """Finished parts per cycle: puts into the output, or loads of the last machine when
    its own unloader takes the part out of the cell (fig. 16.6)."""
    out = next((e for e in cell.equipment if e.id == cell.output), None)
    if out is not None and out.kind == "machine" and out.unloader is not None:
        return sum(1 for s in cycle.operations if s.action == "load" and s.equipment == cell.output)
    return sum(1 for s in cycle.operations if s.action == "put" and s.equipment == cell.output)


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def _circuits(cell: Cell, cycle: ServiceCycle, cn: CellNet) -> dict[str, float]:
    """Cycle means (s) of the robot's circuit and of each machine's circuit through its
    machining and the robot's steps from its unload back to its load."""
    steps = cycle.steps
    n = len(steps)
    d = [float(s.duration) for s in steps]
    out = {ROBOT: sum(d)}
    eq = {e.id: e for e in cell.equipment}
    m0 = dict(zip(cn.net.place_ids, cn.net.initial_marking.tolist(), strict=True))
    for mid in cell.route:
        loads = [
            i
            for i, s in enumerate(steps)
            if isinstance(s, Operation) and s.equipment == mid and s.action in ("load", "put")
        ]
        unloads = [
            i
            for i, s in enumerate(steps)
            if isinstance(s, Operation) and s.equipment == mid and s.action in ("unload", "take")
        ]
        if len(loads) == 1 and not unloads and eq[mid].unloader is not None:
            # free → load (robot) → working → machining → done → its own unloader → free
            total = d[loads[0]] + eq[mid].processing_time + eq[mid].device_time
            tokens = sum(m0.get(f"{mid}_{k}", 0) for k in ("free", "working", "done"))
            out[mid] = total / max(tokens, 1)
            continue
        if len(loads) != 1 or len(unloads) != 1:
            continue
        l_, u = loads[0], unloads[0]
        between = [(u + k) % n for k in range(1, (l_ - u) % n)]
        total = eq[mid].processing_time + d[l_] + d[u] + sum(d[k] for k in between)
        robot_places = [(u + k) % n for k in range(1, (l_ - u) % n + 1)]  # robot_{u+1} … robot_l
        tokens = m0.get(f"{mid}_working", 0) + m0.get(f"{mid}_done", 0) + (1 if 0 in robot_places else 0)
        if tokens > 0:
            out[mid] = total / tokens
    return out


def time_cycle(
    cell: Cell,
    cycle: ServiceCycle,
    *,
    net: CellNet | None = None,
    initial: Initial = "full",
    cycles_shown: int | None = None,
    max_firings: int = 200_000,
) -> Timing:
    """Time a service cycle whose steps carry their durations (s): cycle time (max-plus,
    cross-checked by simulation), throughput, robot and machine utilization and idle
    times, and the straightened-trajectory Gantt data over ``cycles_shown`` cycles
    (default ``cell.cycles_shown``). Raises :class:`~robocell.errors.LimitError` with
    the deadlock in the cell's words when the cycle cannot run."""
    cn = net if net is not None else cell_net(cell, cycle, detail="timed", initial=initial)
    if cn.detail != "timed":
        raise InputError(f"time_cycle needs the timed cell net (detail='timed'), got detail='{cn.detail}'")
    n_show = int(cycles_shown if cycles_shown is not None else cell.cycles_shown)
    if n_show < 1:
        raise InputError(f"cycles_shown must be ≥ 1, got {n_show}")
    robot_total = sum(float(s.duration) for s in cycle.steps)
    if not robot_total > 0:
        raise InputError(
            "every robot step has zero duration; set the move and operation durations "
            "(scenes.with_durations) before timing the cycle"
        )
    run = cn.net.simulate_timed(None, max_firings, True)
    if run.deadlocked or run.periodic is None:
        v = verify(cell, cycle, net=cn)
        why = (
            v.deadlocks[0].explanation
            if v.deadlocks
            else (
                "the net deadlocks" if run.deadlocked else f"no periodic regime within {max_firings} firings"
            )
        )
        raise LimitError(f"the {cycle.scene} cycle has no periodic regime: {why}")
    step0 = cn.transitions_of_step(0)[0]
    w = periodic_window(cn, run.periodic, step0, n_show, max_firings)
    t_cycle, method, t_sim, trace, (t0, t1), warnings = (
        w.cycle_time,
        w.method,
        w.cycle_time_simulated,
        w.trace,
        w.window,
        w.warnings,
    )
    gantt = gantt_segments(cell, cycle, cn, trace, t0, t1)

    robot = robot_time(cycle, t_cycle)
    machines = machine_times(cell, cycle, t_cycle)
    parts = parts_per_cycle(cell, cycle)
    circuits = _circuits(cell, cycle, cn)
    best = max(circuits, key=lambda k: circuits[k])
    bottleneck = best if _close(circuits[best], t_cycle) else None
    return Timing(
        cycle.scene,
        t_cycle,
        method,
        t_sim,
        parts,
        3600.0 * parts / t_cycle,
        robot,
        machines,
        circuits,
        bottleneck,
        n_show,
        (t0, t1),
        gantt,
        warnings,
    )


def cycle_time(
    cell: Cell, cycle: ServiceCycle, initial: Initial = "full", max_firings: int = 200_000
) -> tuple[float, bool]:
    """Only the cycle time (s) of a service cycle whose steps carry their durations, and
    whether it is monotone in them: the max-plus eigenvalue when the cell net is an event
    graph (True: longer steps never shorten the cycle, so lower bounds of the durations
    give a lower bound of the cycle time), else the simulated period (False: with choices
    in the net a longer step can change the order of firings); inf when the cycle has no
    periodic regime. What :func:`time_cycle` reports, without the Gantt, utilisation and
    cross-checks — for ranking candidates."""
    cn = cell_net(cell, cycle, detail="timed", initial=initial)
    eg = cn.event_graph()
    if eg.is_marked_graph:
        return float(eg.cycle_time(max_firings).cycle_time), True
    run = cn.net.simulate_timed(None, max_firings, True)
    if run.deadlocked or run.periodic is None:
        return float("inf"), False
    step0 = cn.transitions_of_step(0)[0]
    return float(run.periodic.period / max(1, run.periodic.firings.get(step0, 1))), False


@dataclass(frozen=True)
class PeriodicWindow:
    """The periodic regime of a timed cell net: cycle time (s) by ``method`` (max-plus
    on a timed event graph, else the simulated period per firing of the reference
    transition), the simulated value, a trace covering the shown cycles and the
    ``window`` (t0, t1) of ``cycles_shown`` cycles starting at a firing of the reference."""

    cycle_time: float
    method: str
    cycle_time_simulated: float
    trace: list[Firing]
    window: tuple[float, float]
    warnings: list[str]


def periodic_window(cn: CellNet, per: Any, step0: str, n_show: int, max_firings: int) -> PeriodicWindow:
    """Cycle time and Gantt window of a net whose simulation found the periodic regime
    ``per``; ``step0`` is the transition one firing of which starts a cycle."""
    warnings: list[str] = []
    # cycles per period: firings of step 0's transition in one period
    t_sim = per.period / max(1, per.firings.get(step0, 1))
    eg = cn.event_graph()
    if eg.is_marked_graph:
        ct = eg.cycle_time(max_firings)
        t_cycle, method = ct.cycle_time, ct.method
        if not _close(t_cycle, t_sim):
            warnings.append(f"max-plus cycle time {t_cycle:.6g} s differs from the simulated {t_sim:.6g} s")
    else:
        t_cycle, method = t_sim, "simulation"
    # Gantt window: n_show cycles from a firing of step 0 in the periodic regime.
    need = math.ceil((n_show + 1) * t_sim / per.period) + 2
    trace = cn.net.simulate_timed(per.start + per.period * need, max_firings, False).trace
    starts = [f.start for f in trace if f.transition == step0 and f.start >= per.start - 1e-12]
    if len(starts) < n_show + 1:
        raise LimitError("the simulation did not reach the cycles to show; raise max_firings")
    return PeriodicWindow(t_cycle, method, t_sim, trace, (starts[0], starts[n_show]), warnings)


def robot_time(cycle: ServiceCycle, t_cycle: float) -> RobotTime:
    """The robot's time per cycle split by activity, for a cycle time ``t_cycle`` (s)."""
    steps = cycle.steps
    held = held_before_steps(cycle)
    busy = sum(float(s.duration) for s in steps)
    moving_loaded = sum(
        s.duration
        for i, s in enumerate(steps)
        if isinstance(s, Move) and any(v is not None for v in held[i].values())
    )
    moving_empty = sum(s.duration for s in steps if isinstance(s, Move)) - moving_loaded
    in_zone = sum(s.duration for s in steps if isinstance(s, Operation))
    return RobotTime(busy, moving_loaded, moving_empty, in_zone, t_cycle - busy, busy / t_cycle)


def machine_times(cell: Cell, cycle: ServiceCycle, t_cycle: float) -> dict[str, MachineTime]:
    """Each route machine's processing and idle time per cycle (s)."""
    eq = {e.id: e for e in cell.equipment}
    machines = {}
    for mid in cell.route:
        loads = sum(1 for s in cycle.operations if s.equipment == mid and s.action in ("load", "put"))
        proc = eq[mid].processing_time * loads
        machines[mid] = MachineTime(mid, loads, proc, t_cycle - proc, proc / t_cycle)
    return machines


def gantt_segments(
    cell: Cell, cycle: ServiceCycle, cn: CellNet, trace: Sequence[Firing], t0: float, t1: float
) -> list[Segment]:
    """The straightened-trajectory diagram of one robot's cycle over [t0, t1] of a trace
    (robot segments under the resource :data:`ROBOT`, then one row per route machine)."""
    steps = cycle.steps
    held = held_before_steps(cycle)
    words = {t.id: (t.description or t.name) for t in cn.net.transitions}

    def clip(a: float, b: float) -> tuple[float, float] | None:
        a, b = max(a, t0), min(b, t1)
        return (a - t0, b - t0) if b > a + 1e-12 else None

    out: list[Segment] = []
    # Robot: its firings tile the time with waits in between.
    robot = sorted((f for f in trace if f.transition in cn.step_of), key=lambda f: f.start)
    prev_end = t0
    last_label, last_step = "waits", None
    for f in robot:
        if f.end <= t0 or f.start >= t1:
            if f.start >= t1:
                last_step = cn.step_of[f.transition]
                last_label = _wait_label(steps[last_step])
                break
            prev_end = max(prev_end, f.end)
            continue
        i = cn.step_of[f.transition]
        s = steps[i]
        w = clip(prev_end, f.start)
        if w:
            out.append(Segment(ROBOT, "waiting", w[0], w[1], _wait_label(s), i))
        c = clip(f.start, f.end)
        if c:
            if isinstance(s, Move):
                loaded = any(v is not None for v in held[i].values())
                what = [item_words(v) for v in held[i].values() if v is not None]
                label = f"{s.source} → {s.target}" + (f" with {' and '.join(what)}" if loaded else " empty")
                out.append(
                    Segment(ROBOT, "moving_loaded" if loaded else "moving_empty", c[0], c[1], label, i)
                )
            else:
                out.append(Segment(ROBOT, "working_in_zone", c[0], c[1], words[f.transition], i))
        prev_end = max(prev_end, f.end)
    w = clip(prev_end, t1)
    if w:
        out.append(Segment(ROBOT, "waiting", w[0], w[1], last_label, last_step))

    # Machines: machining, being loaded/unloaded by the robot, and idle gaps between.
    for mid in cell.route:
        events: list[tuple[float, float, str, str, int | None]] = []
        for f in trace:
            if cn.machining.get(f.transition) == mid:
                events.append((f.start, f.end, "machining", f"{mid} machining", None))
            elif f.transition in cn.step_of:
                i = cn.step_of[f.transition]
                s = steps[i]
                if isinstance(s, Operation) and s.equipment == mid:
                    loading = s.action in ("load", "put")
                    events.append(
                        (
                            f.start,
                            f.end,
                            "load" if loading else "unload",
                            "being loaded" if loading else "being unloaded",
                            i,
                        )
                    )
        events.sort()
        prev_end, prev_kind = t0, None
        segs: list[Segment] = []
        for a, b, kind, label, ev_step in events:
            if b <= t0:
                prev_end, prev_kind = max(prev_end, b), kind
                continue
            if a >= t1:
                gap = clip(prev_end, t1)
                if gap:
                    segs.append(Segment(mid, "idle", gap[0], gap[1], _idle_label(prev_kind, kind), None))
                prev_end = t1
                break
            gap = clip(prev_end, a)
            if gap:
                segs.append(Segment(mid, "idle", gap[0], gap[1], _idle_label(prev_kind, kind), None))
            c = clip(a, b)
            if c:
                segs.append(
                    Segment(mid, "machining" if kind == "machining" else "idle", c[0], c[1], label, ev_step)
                )
            prev_end, prev_kind = max(prev_end, b), kind
        gap = clip(prev_end, t1)
        if gap:
            segs.append(Segment(mid, "idle", gap[0], gap[1], _idle_label(prev_kind, None), None))
        out.extend(segs)
    return out


def _wait_label(nxt: Operation | Move) -> str:
    if isinstance(nxt, Operation):
        if nxt.action in ("unload", "take"):
            return f"waits at {nxt.equipment} until it can {nxt.action} it"
        return f"waits at {nxt.equipment} until it is free"
    return f"waits at {nxt.source} before moving to {nxt.target}"


def _idle_label(prev: str | None, nxt: str | None) -> str:
    if prev == "machining" or (prev is None and nxt == "unload"):
        return "done, waiting to be unloaded"
    if prev == "unload" or (prev is None and nxt == "load"):
        return "empty, waiting for a part"
    return "loaded, waiting to start"


# ---- the three scenes side by side ---------------------------------------------------


@dataclass(frozen=True)
class SceneResult:
    """One row of the scene comparison: the scene, whether it applies to the cell (and
    why not), its verification and, when it runs, cycle time (s), throughput (parts/h),
    robot utilization and each machine's idle time per cycle (s)."""

    scene: str
    applicable: bool
    reason: str | None
    verified: bool | None
    cycle_time: float | None
    throughput_per_hour: float | None
    robot_utilization: float | None
    machine_idle: dict[str, float]
    timing: Timing | None = None
    verification: Verification | None = None

    @property
    def ok(self) -> bool:
        """The scene applies, its net verifies and it has a cycle time."""
        return bool(self.applicable and self.verified and self.cycle_time is not None)

    def to_dict(self) -> dict[str, Any]:
        return {
            "scene": self.scene,
            "ok": self.ok,
            "applicable": self.applicable,
            "reason": self.reason,
            "verified": self.verified,
            "cycle_time": self.cycle_time,
            "throughput_per_hour": self.throughput_per_hour,
            "robot_utilization": self.robot_utilization,
            "machine_idle": dict(self.machine_idle),
            "bottleneck": self.timing.bottleneck if self.timing else None,
            "messages": list(self.verification.messages) if self.verification else [],
        }


def compare_scenes(
    cell: Cell,
    durations_for_scene: Callable[[ServiceCycle], ServiceCycle],
    *,
    initial: Initial = "full",
    only: Collection[str] | None = None,
) -> list[SceneResult]:
    """Plan, verify and time each service scene of §13.2 on the same cell:
    ``one_gripper``; ``one_gripper_storage`` (needs ``storage``); ``two_grippers`` (needs
    two grippers). ``durations_for_scene`` turns the scene's cycle into one with step
    durations (s), e.g. the motion planner's ``lambda c: with_durations(c, …)``;
    ``only``: the scenes to compare (default all)."""
    out = []
    for scene in SCENES if only is None else [s for s in SCENES if s in only]:
        reason = None
        if scene == "one_gripper_storage" and not cell.storage:
            reason = "the cell has no intermediate storage position (`storage` is empty)"
        if scene == "two_grippers" and len(cell.grippers) < 2:
            reason = "the robot has one gripper; this scene needs two on the arm"
        elif scene == "two_grippers" and cell.tool_changer is not None:
            reason = "the grippers are changed at a tool stand, one on the arm at a time"
        if reason:
            out.append(SceneResult(scene, False, reason, None, None, None, None, {}))
            continue
        cycle = durations_for_scene(service_cycle(cell, scene))
        cn = cell_net(cell, cycle, detail="timed", initial=initial)
        v = verify(cell, cycle, net=cn)
        if not v.ok:
            why = v.deadlocks[0].explanation if v.deadlocks else "; ".join(v.messages)
            out.append(
                SceneResult(
                    scene, True, f"the cycle does not work: {why}", False, None, None, None, {}, None, v
                )
            )
            continue
        try:
            t = time_cycle(cell, cycle, net=cn)
        except (InputError, LimitError) as err:
            out.append(SceneResult(scene, True, str(err), True, None, None, None, {}, None, v))
            continue
        out.append(
            SceneResult(
                scene,
                True,
                None,
                True,
                t.cycle_time,
                t.throughput_per_hour,
                t.robot.utilization,
                {m: mt.idle for m, mt in t.machines.items()},
                t,
                v,
            )
        )
    return out


__all__ = [
    "Segment",
    "RobotTime",
    "MachineTime",
    "Timing",
    "SceneResult",
    "time_cycle",
    "compare_scenes",
    "KINDS",
]
