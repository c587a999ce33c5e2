"""The cycle program: one robot's planned cycle as the ordered list of what its controller
does — joint moves, waits on digital inputs, digital outputs, dwell times — derived from
the plan (the moves and their characteristic points, the operations' times) and from the
cell's verified Petri net (docs/cell.md, "Cell logic and timing"). Every language writer
(URScript, RAPID, KRL) prints this one model.

**Order.** The robot's steps are the transitions of its module, a circuit through its
places ``robot_0 → robot_1 → …`` (textbook §16.2, modularity): the program follows that
circuit, so its order is the order the net was verified in.

**Handshakes.** A step's arcs from other modules are the cell logic the controller must
respect (§16.2: the machines', transfer positions' and storage positions' places):

- an input or read place is a condition → wait on its digital input: ``M_done`` →
  ``M.done`` (before unloading), ``M_free`` → ``M.free`` (before loading), a transfer
  position's ``T_free`` / ``T_holds`` → ``T.free`` / ``T.holds``, a storage position's
  likewise, a store's ``H_blank`` / ``H_room`` → ``H.ready`` when the cell file gives it;
- a zone interlock place ``T_zone`` taken by a move → set ``T.request`` and wait on
  ``T.granted`` (the cell's PLC grants the zone to one robot at a time); given back by
  the move out → reset ``T.request``;
- an output place ``M_working`` (the load starts the machine) → pulse ``M.start``.

The gripper closes at a take or unload and opens at a put or load (``G.close``, and
``G.open`` for a second valve), then the program dwells the gripper's close/open time. A
gripper change at a tool stand (§12.2) is, as the plan models it, one operation at the
stand's point: ``TS.release`` on (the arm's tool changer uncouples the gripper on the
arm), the change time, ``TS.release`` off (it couples the other one).

**Moves.** A planned move passes A_H → A_Y → A_П → A_K (§15); the program makes three
joint moves, to A_Y, A_П and A_K, each stopping at its target, so the part leaves and
enters its fixture through the approach points as planned, and each taking the time the
plan takes between those points. Each is the controllers' synchronised joint move (every
joint starts and stops together, the same trapezoidal velocity profile scaled to its
travel) inside the plan's joint limits — the drives' limits times the cell's speed and
acceleration fractions: the leading joint (the largest travel) accelerates at
``a = min_j a_j·|Δq_lead|/|Δq_j|`` and cruises at the speed that takes the planned time,
at most ``min_j v_j·|Δq_lead|/|Δq_j|``, so no joint exceeds its own limit. Where the plan's
spline flies through A_Y or A_П faster than a move from rest to rest can, the program's
move takes its least time within the limits (``|Δq|/v + v/a``, or ``2√(|Δq|/a)``) and a
note says so; :attr:`CycleProgram.program_time` is the program's busy time.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocell.cell.signals import Signal
from robocell.errors import InputError
from robocell.export.result import load_result, robot_ids, station

POINTS = ("A_Y", "A_P", "A_K")


@dataclass(frozen=True)
class JointMove:
    """A synchronised joint move to ``q`` (robot-file joint values, rad / m)."""

    move: int
    point: str
    q: tuple[float, ...]
    #: Leading joint's speed (rad/s or m/s) and acceleration, and the move's time (s).
    v: float
    a: float
    duration: float
    lead: int
    words: str
    #: The target's tool centre in the cell frame (m).
    xyz: tuple[float, ...] = ()


@dataclass(frozen=True)
class SetOutput:
    signal: Signal
    value: bool
    words: str


@dataclass(frozen=True)
class PulseOutput:
    signal: Signal
    length: float
    words: str


@dataclass(frozen=True)
class WaitInput:
    """Wait until ``signal`` is on (the net's condition ``place``)."""

    signal: Signal
    place: str
    words: str


@dataclass(frozen=True)
class Dwell:
    seconds: float
    words: str


Item = JointMove | SetOutput | PulseOutput | WaitInput | Dwell


@dataclass
class Step:
    """One transition of the robot's circuit and what the controller does for it."""

    transition: str
    words: str
    items: list[Item]


@dataclass
class CycleProgram:
    """One robot's cycle as its controller runs it (see the module docstring)."""

    cell: str
    robot: str
    model: str
    joint_names: list[str]
    prismatic: list[bool]
    #: Where the robot stands before the first step (A_K of the cycle's last move).
    start: tuple[float, ...]
    start_xyz: tuple[float, ...]
    #: Outputs set before the loop: every gripper as μ0 has it, requests and starts off.
    initial: list[SetOutput]
    steps: list[Step]
    signals: list[Signal]
    #: The plan's joint limits (rad/s, rad/s²; the drives' times the cell's fractions).
    vmax: list[float]
    amax: list[float]
    #: The robot file's drive limits (None where it gives none).
    vdrive: list[float | None]
    adrive: list[float | None]
    #: Controller joint value = sign · q + offset (SI).
    joint_sign: list[int]
    joint_offset: list[float]
    cycle_time: float
    source: str = ""
    notes: list[str] = field(default_factory=list)

    @property
    def items(self) -> list[Item]:
        return [x for s in self.steps for x in s.items]

    @property
    def program_time(self) -> float:
        """The program's cycle without waiting (s): joint moves, dwells and pulses."""
        return float(
            sum(
                x.duration if isinstance(x, JointMove) else x.seconds if isinstance(x, Dwell) else 0.0
                for x in self.items
            )
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the start, the initial outputs and every step with its items
        (``move``: target q in rad / m, leading joint's v, a, the time; ``set``, ``pulse``,
        ``wait``: the signal's key, name and number; ``dwell``: seconds)."""

        def item(x: Item) -> dict[str, Any]:
            if isinstance(x, JointMove):
                return {
                    "kind": "move",
                    "move": x.move,
                    "point": x.point,
                    "q": list(x.q),
                    "v": x.v,
                    "a": x.a,
                    "duration": x.duration,
                    "lead": x.lead,
                }
            if isinstance(x, Dwell):
                return {"kind": "dwell", "seconds": x.seconds, "words": x.words}
            kind = {SetOutput: "set", PulseOutput: "pulse", WaitInput: "wait"}[type(x)]
            out = {"kind": kind, "signal": x.signal.key, "name": x.signal.name, "index": x.signal.index}
            if isinstance(x, SetOutput):
                out["value"] = x.value
            if isinstance(x, PulseOutput):
                out["length"] = x.length
            return {**out, "words": x.words}

        return {
            "robot": self.robot,
            "start": list(self.start),
            "initial": [item(x) for x in self.initial],
            "steps": [
                {"transition": s.transition, "words": s.words, "items": [item(x) for x in s.items]}
                for s in self.steps
            ],
            "program_time": self.program_time,
            "cycle_time": self.cycle_time,
            "notes": self.notes,
        }

    def controller_q(self, q: tuple[float, ...]) -> list[float]:
        """Joint values as the controller counts them (sign · q + offset; rad / m)."""
        return [s * v + o for v, s, o in zip(q, self.joint_sign, self.joint_offset, strict=True)]


def synchronised_move(
    dq: np.ndarray, vmax: np.ndarray, amax: np.ndarray, duration: float = 0.0
) -> tuple[int, float, float, float]:
    """(leading joint, its speed, its acceleration, time) of the synchronised trapezoidal
    joint move over ``dq`` within every joint's limits that takes ``duration`` s — or the
    least time within the limits when the move cannot take so little (``duration`` 0:
    always the least time). With the acceleration at its limit a, the cruise speed that
    takes T over the leading joint's travel D is the root of v² − aTv + aD = 0."""
    d = np.abs(dq)
    lead = int(np.argmax(d))
    moving = d > 1e-12
    v = float(np.min(vmax[moving] * d[lead] / d[moving]))
    a = float(np.min(amax[moving] * d[lead] / d[moving]))
    x = float(d[lead])
    least = x / v + v / a if x >= v * v / a else 2.0 * math.sqrt(x / a)
    if duration <= least:
        return lead, min(v, math.sqrt(x * a)), a, least
    disc = max(a * a * duration * duration - 4.0 * a * x, 0.0)
    return lead, 0.5 * (a * duration - math.sqrt(disc)), a, duration


def cycle_programs(result: Any) -> dict[str, CycleProgram]:
    """Robot id → its cycle program, of a result directory, result.json, its dict or a
    plan_cell result (robocell.export.result.load_result)."""
    d = load_result(result)
    return {rid: cycle_program(d, rid) for rid in robot_ids(d)}


def cycle_program(d: dict[str, Any], rid: str) -> CycleProgram:
    """The cycle program of robot ``rid`` (see the module docstring)."""
    one = len(robot_ids(d)) == 1
    st = station(d, rid)
    io = (d.get("io") or {}).get(rid)
    if io is None:
        raise InputError(f"result: no `io` for robot {rid}")
    signals = {s["key"]: Signal(s["key"], s["direction"], s["name"], int(s["index"])) for s in io["signals"]}
    moves = {m["index"]: m for m in d["moves"] if m.get("robot", "R1") == rid}
    ops = {o["index"]: o for o in d["operations"] if o.get("robot", rid) == rid}
    if not moves:
        raise InputError(f"result: robot {rid} has no moves")
    kinds = {e["id"]: e["kind"] for e in d["layout"]["equipment"]}
    net = d["petri"]
    places = {p["id"]: p for p in net["places"]}
    prefix = "" if one else f"{rid}."
    order = _robot_circuit(net, prefix)
    last = moves[max(moves)]
    limits = last["limits"]
    vmax, amax = np.asarray(limits["qd_max"], float), np.asarray(limits["qdd_max"], float)
    q_now = tuple(float(x) for x in _point(last, "A_K")["q"])
    start = q_now
    steps = []
    slower: list[float] = []
    for t in order:
        k = int(t["step"])
        items: list[Item] = []
        items += _conditions(t, places, kinds, signals)
        if k in moves:
            moved = _joint_moves(moves[k], q_now, vmax, amax, slower)
            items += moved
            q_now = moved[-1].q if moved else q_now
        elif k in ops:
            items += _gripper(ops[k], signals)
        else:
            raise InputError(f"result: step {k} of robot {rid} is neither a move nor an operation")
        items += _effects(t, places, kinds, signals, float(io.get("pulse", 0.2)))
        steps.append(Step(t["id"], t.get("description") or t["id"], items))
    return CycleProgram(
        cell=d["cell"].get("name", ""),
        robot=rid,
        model=next((r.get("model", "") for r in d["cell"].get("robots", []) if r.get("id") == rid), ""),
        joint_names=list(st["joint_names"]),
        prismatic=[bool(x) for x in st["prismatic"]],
        start=start,
        start_xyz=tuple(float(c) for c in _point(last, "A_K")["xyz"]),
        initial=_initial(net, places, prefix, signals),
        steps=steps,
        signals=list(signals.values()),
        vmax=vmax.tolist(),
        amax=amax.tolist(),
        vdrive=list(limits.get("qd_drive") or [None] * len(vmax)),
        adrive=list(limits.get("qdd_drive") or [None] * len(vmax)),
        joint_sign=[int(x) for x in io["joint_sign"]],
        joint_offset=[float(x) for x in io["joint_offset"]],
        cycle_time=float(d["timing"]["cycle_time"]),
        source=str(d["cell"].get("file", "")),
        notes=[
            f"{len(slower)} joint moves take longer than the plan between their points (+{sum(slower):.2f} s "
            "per cycle): the plan's spline flies through A_Y and A_П, a joint move stops there"
        ]
        if slower
        else [],
    )


def _joint_moves(
    m: dict[str, Any], q_now: tuple[float, ...], vmax: np.ndarray, amax: np.ndarray, slower: list[float]
) -> list[JointMove]:
    """The joint moves of a planned move from ``q_now``: to A_Y, A_П, A_K, each taking the
    plan's time between its points if it can (else its least time, appended to ``slower``)."""
    at = (m.get("law") or {}).get("point_times") or [0.0, 0.0, 0.0, 0.0]
    how = "loaded" if m["loaded"] else "empty"
    out = []
    for i, name in enumerate(POINTS):
        target = tuple(float(x) for x in _point(m, name)["q"])
        dq = np.asarray(target) - np.asarray(q_now)
        if np.max(np.abs(dq)) <= 1e-12:
            continue  # already there (a zero safe distance)
        planned = float(at[i + 1] - at[i])
        lead, v, a, dur = synchronised_move(dq, vmax, amax, planned)
        if dur > planned + 1e-9:
            slower.append(dur - planned)
        words = f"move {m['index']} {m['source']} → {m['target']} ({how}): to {name}"
        xyz = tuple(float(c) for c in _point(m, name)["xyz"])
        out.append(JointMove(int(m["index"]), name, target, v, a, dur, lead, words, xyz))
        q_now = target
    return out


def _point(move: dict[str, Any], name: str) -> dict[str, Any]:
    for p in move["points"]:
        if p["name"] in (name, name.replace("_P", "_П")):
            return p
    raise InputError(f"result: move {move['index']} has no point {name}")


def _robot_circuit(net: dict[str, Any], prefix: str) -> list[dict[str, Any]]:
    """The robot's step transitions in the order of its circuit from ``robot_0``."""
    place = re.compile(rf"^{re.escape(prefix)}robot_(\d+)$")
    by_input = {}
    for t in net["transitions"]:
        for p in t["inputs"]:
            if place.match(p):
                by_input[p] = t
    out: list[dict[str, Any]] = []
    p = f"{prefix}robot_0"
    while p in by_input and len(out) <= len(by_input):
        t = by_input[p]
        out.append(t)
        p = next(x for x in t["outputs"] if place.match(x))
        if p == f"{prefix}robot_0":
            return out
    raise InputError(f"result: the robot {prefix or 'robot'} places of the net do not form a circuit")


def _external(place: dict[str, Any], kinds: dict[str, str]) -> tuple[str, str] | None:
    """(equipment id, state) of a place of an equipment or zone module, else None."""
    module = str(place.get("module") or "")
    if module.endswith(" zone"):
        return module.removesuffix(" zone"), "zone"
    if module in kinds and place["id"].startswith(f"{module}_"):
        return module, place["id"][len(module) + 1 :]
    return None


#: Place state → input signal it is waited on with.
_CONDITION = {"done": "done", "free": "free", "holds": "holds", "blank": "ready", "room": "ready"}


def _need(signals: dict[str, Signal], key: str, why: str) -> Signal:
    if key not in signals:
        raise InputError(f"result: the net needs the signal `{key}` ({why}), which the robot's io lacks")
    return signals[key]


def _conditions(
    t: dict[str, Any], places: dict[str, Any], kinds: dict[str, str], signals: dict[str, Signal]
) -> list[Item]:
    out: list[Item] = []
    zone = []
    for pid in [*t["inputs"], *(t.get("reads") or {})]:
        ext = _external(places[pid], kinds)
        if ext is None:
            continue
        eq, state = ext
        if state == "zone":
            zone.append(eq)
            continue
        sig = _CONDITION.get(state)
        if sig is None:
            continue
        key = f"{eq}.{sig}"
        if sig == "ready" and key not in signals:
            continue  # a store is not waited on unless the cell file gives its signal
        words = places[pid].get("description") or pid
        out.append(WaitInput(_need(signals, key, words), pid, words))
    for eq in zone:
        req = _need(signals, f"{eq}.request", f"the zone interlock of {eq}")
        out.append(SetOutput(req, True, f"ask for the zone of {eq}"))
        grant = _need(signals, f"{eq}.granted", f"the zone interlock of {eq}")
        out.append(WaitInput(grant, f"{eq}_zone", f"the zone of {eq} is granted to this robot"))
    return out


def _effects(
    t: dict[str, Any], places: dict[str, Any], kinds: dict[str, str], signals: dict[str, Signal], pulse: float
) -> list[Item]:
    out: list[Item] = []
    for pid in t["outputs"]:
        ext = _external(places[pid], kinds)
        if ext is None or pid in t["inputs"]:
            continue
        eq, state = ext
        if state == "zone":
            out.append(SetOutput(_need(signals, f"{eq}.request", "zone"), False, f"leave the zone of {eq}"))
        elif state == "working":
            out.append(PulseOutput(_need(signals, f"{eq}.start", "start"), pulse, f"start {eq}"))
    return out


def _change(op: dict[str, Any], signals: dict[str, Signal]) -> list[Item]:
    """A gripper change at the stand, as the plan models it (one point, ``change_time``):
    the arm's tool changer uncouples the gripper on the arm into the stand, the stand
    presents the other one during the change time, the changer couples it."""
    ts, g = op["equipment"], op["gripper"]
    release = _need(signals, f"{ts}.release", f"the tool changer at {ts}")
    return [
        SetOutput(release, True, f"change to {g}: uncouple the gripper on the arm"),
        Dwell(float(op["duration"]), f"the stand {ts} presents {g}"),
        SetOutput(release, False, f"couple {g}"),
    ]


def _gripper(op: dict[str, Any], signals: dict[str, Signal]) -> list[Item]:
    if op["action"] == "change":
        return _change(op, signals)
    g = op["gripper"]
    close = op["action"] in ("take", "unload")
    what = f"{op['action']} {op['equipment']}: {'close' if close else 'open'} {g}"
    out: list[Item] = []
    valve = _need(signals, f"{g}.close", f"gripper {g}")
    second = signals.get(f"{g}.open")
    if second is not None:
        out.append(SetOutput(second if close else valve, False, what))
        out.append(SetOutput(valve if close else second, True, what))
    else:
        out.append(SetOutput(valve, close, what))
    out.append(Dwell(float(op["duration"]), f"{g} {'closes' if close else 'opens'}"))
    return out


def _initial(
    net: dict[str, Any], places: dict[str, Any], prefix: str, signals: dict[str, Signal]
) -> list[SetOutput]:
    """Outputs before the loop: each gripper as it is at μ0 (open when free, closed when it
    holds a part), every zone request and machine start off."""
    out: list[SetOutput] = []
    for p in net["places"]:
        m = re.match(rf"^{re.escape(prefix)}([^.]+)_(free|holds_.+)$", p["id"])
        if m is None or p.get("tokens", 0) < 1 or f"{m.group(1)}.close" not in signals:
            continue
        g, closed = m.group(1), m.group(2) != "free"
        why = f"{g} {'holds a part' if closed else 'is free'} at the start"
        second = signals.get(f"{g}.open")
        out.append(SetOutput(signals[f"{g}.close"], closed, why))
        if second is not None:
            out.append(SetOutput(second, not closed, why))
    for s in signals.values():
        if s.direction == "out" and s.key.split(".")[1] in ("request", "start", "release"):
            out.append(SetOutput(s, False, "off at the start"))
    return out


__all__ = [
    "CycleProgram",
    "Dwell",
    "Item",
    "JointMove",
    "PulseOutput",
    "SetOutput",
    "Signal",
    "Step",
    "WaitInput",
    "cycle_program",
    "cycle_programs",
    "synchronised_move",
]
