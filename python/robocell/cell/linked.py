"""Several robots linked by transfer positions: the whole cell's Petri net, its
verification and its cycle time (cells with ``robots:``, textbook §13.1).

**Net.** Each station (:mod:`robocell.cell.stations`) has its timed net
(:func:`robocell.cell.logic.cell_net`). The cell's net is their union, with the robot
and gripper places and every transition prefixed by the robot id (``R1.robot_0``,
``R1.G1_free``, ``R1.unload_TO1``); machines keep their ids (a machine belongs to one
robot). A transfer position T between stations k and k+1 is a store in both station
nets — an output store that always has room for station k, an input store that always
has a part for station k+1. In the cell's net it becomes two modules (§16.2 modularity):

- a bounded **buffer** ``T_free`` (capacity − parts) / ``T_holds`` (parts): station k's
  put moves a token T_free → T_holds, station k+1's take T_holds → T_free. In μ0 every
  transfer position holds one part — the production steady state, as every machine
  holds one (``initial="full"`` of the one-robot net);
- a **zone interlock** ``T_zone`` (one token: nobody inside): a robot's move into T takes
  the token and starts only when T can be served (a read arc on T_free for the robot
  that puts, on T_holds for the one that takes), its move out of T gives it back. So a
  robot waits at its previous station, not inside the other's reach, and
  ``T_zone`` + the robot places inside the zone is a P-invariant of value 1 — mutual
  exclusion proved from the structure (:attr:`LinkedNet.zone_invariants`).

**Time.** The zone place has two input and two output transitions, so the net is not a
timed event graph: its cycle time is the period of the earliest-firing simulation's
periodic regime (exact for these deterministic nets). It is at least the largest of
the stations' own cycle times and of the transfers' (d_put + d_take)/capacity — the
bound the transfer alone would give — and :attr:`LinkedTiming.bottleneck` names the
station circuit or transfer that reaches it when one does.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import numpy as np

from robocell.cell.classification import Classification, classify_several
from robocell.cell.description import Cell, LoadedCell
from robocell.cell.logic import (
    CellNet,
    PlaceMeaning,
    Verification,
    _invariant_words,
    cell_net,
    item_words,
    verify,
)
from robocell.cell.planner import PlannedMove
from robocell.cell.run import CellResult, Progress, plan_one_robot, result_dict
from robocell.cell.scenes import Move, Operation, ServiceCycle
from robocell.cell.stations import Station, split_stations
from robocell.cell.timing import (
    ROBOT,
    MachineTime,
    RobotTime,
    Segment,
    _circuits,
    gantt_segments,
    machine_times,
    parts_per_cycle,
    periodic_window,
    robot_time,
)
from robocell.errors import InputError, LimitError
from robocell.petri import Firing, Net


@dataclass
class LinkedNet:
    """The net of a several-robot cell: ``cell_net`` over the whole cell (what
    :func:`~robocell.cell.logic.verify` checks; its ``step_of`` gives each robot step's
    index in its station's cycle and ``station_of`` the robot id of every transition),
    and each station's own net, cycle and prefix."""

    cell_net: CellNet
    stations: list[Station]
    station_nets: list[CellNet]
    cycles: list[ServiceCycle]
    station_of: dict[str, str]
    transfers: list[str]
    #: The robot places of the whole net that are inside each transfer position's zone.
    in_zone: dict[str, list[str]] = field(default_factory=dict)

    @cached_property
    def zone_invariants(self) -> dict[str, bool]:
        """For each transfer position, whether ``T_zone`` + the robot places inside its zone
        is a P-invariant of value 1 (C·y = 0, y·μ0 = 1): then on every reachable marking at
        most one robot is in the zone — mutual exclusion proved from the net's structure."""
        net = self.cell_net.net
        m = net.matrices()
        m0 = net.initial_marking
        out = {}
        for t, inside in self.in_zone.items():
            y = np.zeros(len(m.places), dtype=np.int64)
            for p in [f"{t}_zone", *inside]:
                y[m.places.index(p)] = 1
            out[t] = bool(not np.any(m.C @ y) and int(y @ m0) == 1)
        return out

    def exclusive(self, markings: Any) -> dict[str, bool]:
        """For each transfer position: at most one robot in its zone on every marking of
        ``markings`` (rows: markings, columns: the net's places)."""
        ids = self.cell_net.net.place_ids
        return {
            t: bool((markings[:, [ids.index(p) for p in ps]].sum(axis=1) <= 1).all()) if ps else True
            for t, ps in self.in_zone.items()
        }

    def station_trace(self, k: int, trace: Sequence[Firing]) -> list[Firing]:
        """The firings of station ``k``'s transitions, renamed to its own net's ids."""
        pre = f"{self.stations[k].robot_id}."
        return [
            Firing(f.transition[len(pre) :], f.start, f.end) for f in trace if f.transition.startswith(pre)
        ]


def _robot_words(rid: str, text: str) -> str:
    """A station's sentence about "the robot" → about robot ``rid``."""
    return text.replace("the robot", f"robot {rid}").replace("robot at", f"robot {rid} at", 1)


def _station_meaning(rid: str, m: PlaceMeaning) -> PlaceMeaning:
    """A station's robot or gripper place, renamed into the whole cell (module ``R1`` for
    the robot, ``R1.G1`` for its gripper G1)."""
    if m.kind == "robot":
        return PlaceMeaning(
            rid, m.kind, m.state, _robot_words(rid, m.description), _robot_words(rid, m.phrase)
        )
    g = re.compile(rf"\b{re.escape(m.module)}\b")
    return PlaceMeaning(
        f"{rid}.{m.module}",
        m.kind,
        m.state,
        g.sub(f"{rid}.{m.module}", m.description),
        g.sub(f"{rid}.{m.module}", m.phrase),
    )


@dataclass
class _Joined:
    """The joined net while it is built: place and transition dicts and their maps."""

    places: list[dict[str, Any]] = field(default_factory=list)
    meanings: dict[str, PlaceMeaning] = field(default_factory=dict)
    transitions: list[dict[str, Any]] = field(default_factory=list)
    step_of: dict[str, int] = field(default_factory=dict)
    station_of: dict[str, str] = field(default_factory=dict)
    machining: dict[str, str] = field(default_factory=dict)
    implicit: list[str] = field(default_factory=list)

    def place(self, pid: str, tokens: int, name: str, meaning: PlaceMeaning) -> None:
        self.places.append({"id": pid, "tokens": tokens, "name": name, "description": meaning.description})
        self.meanings[pid] = meaning


def linked_net(cell: Cell, stations: Sequence[Station], cycles: Sequence[ServiceCycle]) -> LinkedNet:
    """Join the stations' timed nets at their transfer positions (see the module docstring).
    ``cycles[k]`` is station k's service cycle with its step durations (s)."""
    if len(stations) != len(cycles) or len(stations) < 2:
        raise InputError("linked_net needs one service cycle per station and at least two stations")
    transfers = [s.puts_into for s in stations[:-1] if s.puts_into is not None]
    j = _Joined()
    in_zone = {}
    for k, t in enumerate(transfers):
        _transfer_modules(j, cell, t, stations[k], stations[k + 1], cycles[k], cycles[k + 1])
        in_zone[t] = [
            f"{st.robot_id}.robot_{i}"
            for st, c in zip(stations, cycles, strict=True)
            for i in _steps_in_zone(c, t)
        ]
    nets = [_add_station(j, st, c, transfers) for st, c in zip(stations, cycles, strict=True)]
    scene = "; ".join(f"{st.robot_id}: {c.scene}" for st, c in zip(stations, cycles, strict=True))
    net = Net.from_dict(
        {
            "name": f"{cell.name}: {scene}",
            "description": "generated from the cell description: stations joined at their transfer positions",
            "places": j.places,
            "transitions": j.transitions,
        },
        f"<cell net {cell.name}>",
    )
    whole = CellNet(cell, ServiceCycle(scene), "timed", net, j.meanings, j.step_of, j.machining, j.implicit)
    return LinkedNet(whole, list(stations), nets, list(cycles), j.station_of, transfers, in_zone)


def _transfer_modules(
    j: _Joined, cell: Cell, t: str, up: Station, down: Station, c_up: ServiceCycle, c_down: ServiceCycle
) -> None:
    """The buffer (``T_free``/``T_holds``, one part in μ0) and the zone interlock
    (``T_zone``, free unless a robot's cycle starts inside it) of transfer position ``t``."""
    what = item_words(up.cell.route[-1])
    cap = next(e.capacity for e in cell.equipment if e.id == t)
    for pid, tokens, state, desc, phrase in (
        (f"{t}_free", cap - 1, "free", f"transfer position {t} has room", f"{t} is free"),
        (f"{t}_holds", 1, "holds", f"transfer position {t} holds {what}", f"{t} holds {what}"),
    ):
        j.place(pid, tokens, pid.replace("_", " "), PlaceMeaning(t, "storage", state, desc, phrase))
    robots_in = sum(1 for c in (c_up, c_down) if 0 in _steps_in_zone(c, t))
    if robots_in > 1:
        raise InputError(f"two robots start in the zone of transfer position {t}")
    desc = f"no robot is in the zone of transfer position {t}"
    j.place(
        f"{t}_zone",
        1 - robots_in,
        f"{t} zone free",
        PlaceMeaning(f"{t} zone", "zone", "free", desc, f"the zone of {t} is free"),
    )


def _add_station(j: _Joined, st: Station, cycle: ServiceCycle, transfers: list[str]) -> CellNet:
    """Station ``st``'s timed net into the joined one: robot and gripper places and all
    transitions prefixed with the robot id, transfer stores replaced by the buffer, the
    moves into and out of a transfer zone given the interlock's arcs."""
    cn = cell_net(st.cell, cycle, detail="timed")
    rid = st.robot_id
    rename: dict[str, str] = {}
    for p in cn.net.to_dict()["places"]:
        pid, m = p["id"], cn.places[p["id"]]
        if m.kind == "store" and m.module in transfers:
            continue  # replaced by the transfer buffer
        new = f"{rid}.{pid}" if m.kind in ("robot", "gripper") else pid
        if new != pid:
            m = _station_meaning(rid, m)
            if pid in cn.implicit:
                j.implicit.append(new)
        rename[pid] = new
        if new not in j.meanings:
            j.places.append({**p, "id": new, "description": m.description})
            j.meanings[new] = m
    for t in cn.net.to_dict()["transitions"]:
        orig, tid = t["id"], f"{rid}.{t['id']}"
        d = {
            **t,
            "id": tid,
            "name": f"{rid} {t.get('name') or orig}",
            "description": f"{_robot_words(rid, t.get('description') or orig)} ({rid})",
            "inputs": _transfer_arcs(cn, t["inputs"], rename, inputs=True),
            "outputs": _transfer_arcs(cn, t["outputs"], rename, inputs=False),
        }
        step = cycle.steps[cn.step_of[orig]] if orig in cn.step_of else None
        if isinstance(step, Move):
            _zone_arcs(d, step, st, transfers)
        j.transitions.append(d)
        j.station_of[tid] = rid
        if orig in cn.step_of:
            j.step_of[tid] = cn.step_of[orig]
        elif orig in cn.machining:
            j.machining[tid] = cn.machining[orig]
    return cn


def _steps_in_zone(cycle: ServiceCycle, t: str) -> list[int]:
    """Indices i of the steps before which the robot is inside the zone of ``t``: from the
    end of its move into ``t`` to the start of its move out (cyclically)."""
    moves = [s for s in cycle.steps if isinstance(s, Move)]
    inside = bool(moves) and moves[-1].target == t  # where the cycle leaves the robot
    out = []
    for i, s in enumerate(cycle.steps):
        if isinstance(s, Move) and s.source == t:
            inside = True  # still inside before the move out starts
        if inside:
            out.append(i)
        if isinstance(s, Move):
            inside = s.target == t
    return out


def _zone_arcs(d: dict[str, Any], move: Move, st: Station, transfers: list[str]) -> None:
    """The interlock of a transfer zone on a robot's move: entering takes the zone token
    and waits until the transfer position can be served (room for the robot that puts,
    a part for the robot that takes — read arcs); leaving gives the token back."""
    reads = dict(d.get("reads") or {})
    if move.target in transfers and move.target in (st.puts_into, st.takes_from):
        t = move.target
        d["inputs"][f"{t}_zone"] = d["inputs"].get(f"{t}_zone", 0) + 1
        reads[f"{t}_free" if st.puts_into == t else f"{t}_holds"] = 1
    if move.source in transfers and move.source in (st.puts_into, st.takes_from):
        d["outputs"][f"{move.source}_zone"] = d["outputs"].get(f"{move.source}_zone", 0) + 1
    if reads:
        d["reads"] = reads


def _transfer_arcs(
    cn: CellNet, arcs: dict[str, int], rename: dict[str, str], *, inputs: bool
) -> dict[str, int]:
    """A station transition's arcs with its transfer store places replaced by the buffer:
    a put (the ``T_room`` self-loop) takes ``T_free`` and gives ``T_holds``; a take (the
    ``T_blank`` self-loop) takes ``T_holds`` and gives ``T_free``."""
    out: dict[str, int] = {}
    for p, w in arcs.items():
        if p in rename:
            q = rename[p]
        else:
            t = cn.places[p].module
            putting = p.endswith("_room")
            q = f"{t}_free" if putting == inputs else f"{t}_holds"
        out[q] = out.get(q, 0) + w
    return out


# ---- timing ----------------------------------------------------------------------------


@dataclass(frozen=True)
class LinkedTiming:
    """The timed cycle of a several-robot cell: ``cycle_time`` (s) by ``method``
    ("max-plus" on the joined event graph, else "simulation"), the simulated value,
    throughput, each robot's and machine's time per cycle, each station's own cycle time
    (as if its transfer positions were always ready), ``circuits`` (the stations' own
    circuit values and each transfer's), the ``bottleneck`` and the Gantt rows of every
    robot, machine and transfer position."""

    cycle_time: float
    method: str
    cycle_time_simulated: float | None
    parts_per_cycle: int
    throughput_per_hour: float
    robots: dict[str, RobotTime]
    machines: dict[str, MachineTime]
    station_cycle_times: dict[str, float]
    circuits: dict[str, float]
    bottleneck: str | None
    cycles_shown: int
    gantt_window: tuple[float, float]
    gantt: list[Segment]
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        util = {f"robot {r}": t.utilization for r, t in self.robots.items()}
        idle = {f"robot {r}": t.waiting for r, t in self.robots.items()}
        util.update({m: t.utilization for m, t in self.machines.items()})
        idle.update({m: t.idle for m, t in self.machines.items()})
        return {
            "cycle_time": self.cycle_time,
            "method": self.method,
            "cycle_time_simulated": self.cycle_time_simulated,
            "parts_per_cycle": self.parts_per_cycle,
            "throughput_per_hour": self.throughput_per_hour,
            "robots": {r: t.to_dict() for r, t in self.robots.items()},
            "machines": {m: t.to_dict() for m, t in self.machines.items()},
            "station_cycle_times": dict(self.station_cycle_times),
            "utilization": util,
            "idle": idle,
            "circuits": dict(self.circuits),
            "bottleneck": self.bottleneck,
            "cycles_shown": self.cycles_shown,
            "gantt_window": list(self.gantt_window),
            "gantt": [s.to_dict() for s in self.gantt],
            "warnings": list(self.warnings),
        }


def time_linked(
    ln: LinkedNet, *, cycles_shown: int | None = None, max_firings: int = 400_000
) -> LinkedTiming:
    """Cycle time (max-plus when the joined net is a timed event graph, else the period of
    the simulation's periodic regime — the zone interlocks make it so), throughput,
    utilization and the Gantt rows of a several-robot cell. Raises
    :class:`~robocell.errors.LimitError` when the joined net has no periodic regime (it
    deadlocks: :func:`verify` says where)."""
    cn, cell = ln.cell_net, ln.cell_net.cell
    n_show = int(cycles_shown if cycles_shown is not None else cell.cycles_shown)
    run = cn.net.simulate_timed(None, max_firings, True)
    if run.deadlocked or run.periodic is None:
        raise LimitError(
            "the cell has no periodic regime: "
            + ("its net deadlocks" if run.deadlocked else f"none within {max_firings} firings")
        )
    step0 = f"{ln.stations[0].robot_id}.{ln.station_nets[0].transitions_of_step(0)[0]}"
    w = periodic_window(cn, run.periodic, step0, n_show, max_firings)
    t_cycle, method, t_sim, trace, (t0, t1), warnings = (
        w.cycle_time,
        w.method,
        w.cycle_time_simulated,
        w.trace,
        w.window,
        w.warnings,
    )
    robots: dict[str, RobotTime] = {}
    machines: dict[str, MachineTime] = {}
    own: dict[str, float] = {}
    circuits: dict[str, float] = {}
    gantt: list[Segment] = []
    for k, (st, scn, cyc) in enumerate(zip(ln.stations, ln.station_nets, ln.cycles, strict=True)):
        rid = st.robot_id
        robots[rid] = robot_time(cyc, t_cycle)
        machines.update(machine_times(st.cell, cyc, t_cycle))
        sc = _circuits(st.cell, cyc, scn)
        own[rid] = max(sc.values())
        circuits.update({(f"robot {rid}" if key == ROBOT else key): v for key, v in sc.items()})
        segs = gantt_segments(st.cell, cyc, scn, ln.station_trace(k, trace), t0, t1)
        gantt += [replace(s, resource=f"robot {rid}") if s.resource == ROBOT else s for s in segs]
    for t in ln.transfers:
        circuits[t] = _transfer_circuit(ln, t)
        gantt += _transfer_segments(ln, t, trace, t0, t1)
    best = max(circuits, key=lambda key: circuits[key])
    bottleneck = best if abs(circuits[best] - t_cycle) <= 1e-9 * max(1.0, t_cycle) else None
    if t_cycle < circuits[best] * (1 - 1e-9):
        warnings.append(
            f"cycle time {t_cycle:.6g} s is below the circuit bound {circuits[best]:.6g} s of {best}"
        )
    if bottleneck is None:
        warnings.append(
            f"the cycle time {t_cycle:.4g} s is above every circuit's ({best}: {circuits[best]:.4g} s): "
            "the robots wait for each other at the transfer zones"
        )
    last = ln.stations[-1]
    parts = parts_per_cycle(last.cell, ln.cycles[-1])
    return LinkedTiming(
        t_cycle,
        method,
        t_sim,
        parts,
        3600.0 * parts / t_cycle,
        robots,
        machines,
        own,
        circuits,
        bottleneck,
        n_show,
        (t0, t1),
        gantt,
        warnings,
    )


def _transfer_ops(ln: LinkedNet, t: str) -> list[tuple[str, Operation, str]]:
    """(transition id, operation, "put"/"take") of every robot step at transfer ``t``."""
    out = []
    for k, (st, cyc) in enumerate(zip(ln.stations, ln.cycles, strict=True)):
        for tid, i in ln.station_nets[k].step_of.items():
            s = cyc.steps[i]
            if isinstance(s, Operation) and s.equipment == t:
                out.append((f"{st.robot_id}.{tid}", s, "put" if s.action in ("put", "load") else "take"))
    return out


def _transfer_circuit(ln: LinkedNet, t: str) -> float:
    cap = next(e.capacity for e in ln.cell_net.cell.equipment if e.id == t)
    return sum(float(op.duration) for _, op, _ in _transfer_ops(ln, t)) / cap


def _transfer_segments(ln: LinkedNet, t: str, trace: Sequence[Firing], t0: float, t1: float) -> list[Segment]:
    """The transfer position's row: holding parts (a put delivers at its end, a take grips
    at its start; μ0 holds one part) or free, over the window [t0, t1]."""
    kinds = {tid: kind for tid, _, kind in _transfer_ops(ln, t)}
    # at equal times the put's delivery comes before the take that waited for it
    changes = sorted(
        (
            (f.end, +1) if kinds[f.transition] == "put" else (f.start, -1)
            for f in trace
            if f.transition in kinds
        ),
        key=lambda c: (c[0], -c[1]),
    )
    out: list[Segment] = []
    held, since = 1, 0.0
    for when, delta in [*changes, (math.inf, 0)]:
        a, b = max(since, t0), min(when, t1)
        if b > a + 1e-12:
            kind, label = (
                ("holding", f"holds {held} part(s)") if held > 0 else ("idle", "free, waiting for a part")
            )
            if out and out[-1].kind == kind:
                out[-1] = replace(out[-1], end=b - t0)
            else:
                out.append(Segment(t, kind, a - t0, b - t0, label))
        held, since = held + delta, when
    return out


def verify_linked(ln: LinkedNet, max_states: int = 1_000_000) -> Verification:
    """Deadlock-freedom, liveness, boundedness and the return to μ0 of the joined net,
    with deadlocks in the cell's words (:class:`~robocell.cell.logic.Verification`), and
    each transfer zone's mutual-exclusion P-invariant among the invariants."""
    cn = ln.cell_net
    ver = verify(cn.cell, cn.cycle, net=cn, max_states=max_states)
    invs, msgs = list(ver.p_invariants), list(ver.messages)
    for t, ok in ln.zone_invariants.items():
        if ok:
            invs.append(_invariant_words(cn, {p: 1 for p in [f"{t}_zone", *ln.in_zone[t]]}, 1))
            msgs.append(f"the robots never share the zone of {t} (P-invariant {t}_zone + robots in it = 1)")
        else:
            msgs.append(f"the zone of {t} is not protected: two robots can be in it at once")
    covered = set().union(*(set(y.weights) for y in invs)) >= set(cn.net.place_ids)
    return replace(ver, p_invariants=invs, messages=msgs, covered_by_p_invariants=covered)


# ---- the pipeline ----------------------------------------------------------------------


@dataclass
class LinkedResult:
    """A planned, verified and timed several-robot cell.

    ``results[k]`` is station k planned by the one-robot pipeline (its scene chosen, its
    moves, and its own verification and timing with its transfer positions as
    always-ready stores); ``net``, ``verification`` and ``timing`` are those of the whole
    cell (``timing`` is None, with ``timing_error`` saying why, when the net has no
    periodic regime)."""

    loaded: LoadedCell
    stations: list[Station]
    results: list[CellResult]
    net: LinkedNet
    verification: Verification
    timing: LinkedTiming | None
    timing_error: str | None = None
    phases_ms: dict[str, float] = field(default_factory=dict)

    @property
    def exclusive_zones(self) -> dict[str, bool]:
        """Transfer position → the robots never share its zone (proved by a P-invariant)."""
        return self.net.zone_invariants

    @property
    def scene(self) -> str:
        return "; ".join(
            f"{st.robot_id}: {r.scene}" for st, r in zip(self.stations, self.results, strict=True)
        )

    @property
    def ok(self) -> bool:
        """Every station planned without failures, the whole net verified, a cycle time found."""
        return (
            all(not r.plan.failures for r in self.results)
            and bool(self.verification.ok)
            and all(self.exclusive_zones.values())
            and self.timing is not None
        )

    # One shape with the one-robot result (robocell.cell.run.CellResult).
    @property
    def robots(self) -> dict[str, CellResult]:
        """Robot id → its station's one-robot result (planned alone, its transfer
        positions as always-ready stores)."""
        return {st.robot_id: r for st, r in zip(self.stations, self.results, strict=True)}

    @property
    def moves(self) -> list[PlannedMove]:
        """Every planned move of every robot, station by station; ``move.robot`` names its robot."""
        return [pm for r in self.results for pm in r.plan.moves]

    @property
    def cell_net(self) -> CellNet:
        """The joined, verified Petri net of the whole cell (``.net`` is the Net)."""
        return self.net.cell_net

    @property
    def classification(self) -> Classification:
        """Multi-position structure, mixed layout scheme (§11.2)."""
        parts = [r.classification for r in self.results if r.classification is not None]
        return classify_several(
            self.loaded, [r.plan.robot.name.split(" in ")[0] for r in self.results], parts
        )

    def to_dict(self) -> dict[str, Any]:
        return linked_result_dict(self)

    def __repr__(self) -> str:
        t = f"{self.timing.cycle_time:.2f} s" if self.timing is not None else "no cycle time"
        return (
            f"<LinkedResult {self.loaded.cell.name!r}: {len(self.results)} robots, {t}, "
            f"{'ok' if self.ok else 'not ok'}>"
        )

    def __str__(self) -> str:
        from robocell.cell.summary import summary_lines

        return "\n".join(summary_lines(self.to_dict()))

    def _repr_html_(self) -> str:
        """Jupyter: the cell's 3D view, every robot moving at once (docs/view.md)."""
        from robocell.view import ViewDisplay, cell_scene

        return ViewDisplay(cell_scene(self.to_dict()))._repr_html_()


def plan_linked(lc: LoadedCell, scene: str | None = None, progress: Progress | None = None) -> LinkedResult:
    """Plan every station of a several-robot cell (``scene`` overrides every robot's),
    join their nets at the transfer positions, verify and time the whole cell."""
    say = progress or (lambda _m: None)
    t0 = time.perf_counter()
    stations = split_stations(lc)
    results = []
    for st in stations:
        say(f"robot {st.robot_id}: {', '.join(st.cell.route)}")
        results.append(plan_one_robot(st.loaded, scene, say))
    t1 = time.perf_counter()
    say("joining the stations at their transfer positions; verifying and timing the whole cell")
    ln = linked_net(lc.cell, stations, [r.cycle for r in results])
    ver = verify_linked(ln)
    timing, why = None, None
    if ver.ok:
        try:
            timing = time_linked(ln)
        except LimitError as err:
            why = str(err)
    else:
        why = "the cell's net does not verify: " + "; ".join(ver.messages[:2])
    phases = {"stations": (t1 - t0) * 1e3, "verify_and_time": (time.perf_counter() - t1) * 1e3}
    for st, r in zip(stations, results, strict=True):
        phases.update({f"{st.robot_id}.{k}": v for k, v in r.phases_ms.items() if "." not in k})
    return LinkedResult(lc, stations, results, ln, ver, timing, why, phases)


def linked_result_dict(r: LinkedResult) -> dict[str, Any]:
    """``result.json`` of a several-robot cell: the one-robot keys for the whole cell
    (``cell``, ``layout``, ``moves`` with a ``robot`` field, ``fitness``, ``petri``,
    ``timing``, ``warnings``, ``notes``, ``failures``, ``phases_ms``) and ``stations``,
    each station's own one-robot result with ``robot``, ``takes_from``, ``puts_into``."""
    c = r.loaded.cell
    per = [result_dict(x) for x in r.results]
    robots = [
        {"id": st.robot_id, "model": x.plan.robot.name, "scene": x.scene}
        for st, x in zip(r.stations, r.results, strict=True)
    ]
    equipment: dict[str, Any] = {}
    for d in per:
        for e in d["layout"]["equipment"]:
            equipment.setdefault(e["id"], e)
    layout_robots = [
        {"id": st.robot_id, **d["layout"]["robot"]} for st, d in zip(r.stations, per, strict=True)
    ]
    moves = [{**m, "robot": st.robot_id} for st, d in zip(r.stations, per, strict=True) for m in d["moves"]]

    def tagged(key: str) -> list[Any]:
        out: list[Any] = []
        for st, d in zip(r.stations, per, strict=True):
            for x in d[key]:
                if isinstance(x, dict):
                    out.append({**x, "what": f"robot {st.robot_id}: {x.get('what', '')}"})
                else:
                    out.append(f"robot {st.robot_id}: {x}")
        return out

    fit = [d["fitness"] for d in per]
    timing: dict[str, Any] = r.timing.to_dict() if r.timing is not None else {"error": r.timing_error}
    timing["scene"] = r.scene
    timing["scenes"] = [
        {**s, "robot": st.robot_id}
        for st, d in zip(r.stations, per, strict=True)
        for s in d["timing"]["scenes"]
    ]
    timing["stations"] = [
        {
            "robot": st.robot_id,
            "scene": x.scene,
            "machines": list(st.cell.route),
            "takes_from": st.takes_from or c.input,
            "puts_into": st.puts_into or c.output,
            "cycle_time_alone": x.timing.cycle_time if x.timing is not None else None,
        }
        for st, x in zip(r.stations, r.results, strict=True)
    ]
    return {
        "cell": {
            "name": c.name,
            "description": c.description,
            "file": r.loaded.file,
            "scene": r.scene,
            "criterion": c.criterion,
            "robot": " · ".join(f"{x['id']}: {x['model']}" for x in robots),
            "robots": robots,
            "transfers": list(r.net.transfers),
        },
        "classification": r.classification.to_dict(),
        "layout": {
            "equipment": list(equipment.values()),
            "robots": layout_robots,
            "robot": layout_robots[0],
            "obstacles": list({o["name"]: o for d in per for o in d["layout"]["obstacles"]}.values()),
        },
        "moves": moves,
        # the first robot's joints (each robot's own in its station's dict)
        "joint_names": per[0]["joint_names"],
        "prismatic": per[0]["prismatic"],
        "operations": [
            {**o, "robot": st.robot_id}
            for st, d in zip(r.stations, per, strict=True)
            for o in d["operations"]
        ],
        "branches": [
            {**b, "robot": st.robot_id} for st, d in zip(r.stations, per, strict=True) for b in d["branches"]
        ],
        # the service order is searched per one-robot cell (each station's own in stations)
        "service_order": None,
        "fitness": {
            "ok": all(f["ok"] for f in fit),
            "messages": [
                f"robot {st.robot_id}: {m}"
                for st, f in zip(r.stations, fit, strict=True)
                for m in f["messages"]
            ],
        },
        "petri": {**r.verification.to_dict(), "transfer_zones_exclusive": r.exclusive_zones},
        "timing": timing,
        "warnings": tagged("warnings") + (r.timing.warnings if r.timing else []),
        "notes": tagged("notes"),
        "info": tagged("info"),
        "failures": tagged("failures"),
        "phases_ms": r.phases_ms,
        "stations": [
            {"robot": st.robot_id, "takes_from": st.takes_from, "puts_into": st.puts_into, **d}
            for st, d in zip(r.stations, per, strict=True)
        ],
        # each robot's digital I/O for the exported programs (robocell.cell.signals)
        "io": {k: v for d in per for k, v in d["io"].items()},
    }


__all__ = [
    "LinkedNet",
    "LinkedResult",
    "LinkedTiming",
    "linked_net",
    "linked_result_dict",
    "plan_linked",
    "time_linked",
    "verify_linked",
]
