"""The cell's Petri net, generated from the cell description, and its verification
(textbook §16.2).

The net is built by the two principles of §16.2:

- **modularity** — one module per structural element of the cell: the robot (a circuit
  of places, one per state between its steps: "robot at TO1 holds the part from TO1,
  about to move to TO2"), each gripper (free / holds the blank / holds the part from
  TO1 …), each machine (free → working → done), each intermediate storage position
  (free / holds a blank) and each store (the input store always has a blank, the
  output store always has room: self-loop places, like P0 and P11 of fig. 16.10);
- **structural similarity** — the marking of each module's places is that element's
  state; every module is a P-invariant (exactly one token).

The modules are joined by the robot's steps: an operation (take, put, load, unload) is
a transition that needs the robot's state before it, the gripper's and the
equipment's states, and a move is a transition of the robot circuit alone.

Detail levels (``detail=``):

- ``"timed"`` (default): every step of the service cycle is a transition whose delay
  is the step's duration (s), and each machine's processing is a transition
  ``machining_M`` (working → done) with the machine's ``processing_time``; this is the
  net that :mod:`robocell.cell.timing` times.
- ``"logic"``: the textbook's level of fig. 16.10 — the transitions are the robot's
  operations only (each move is folded into the robot place between two operations:
  "robot carries the part from TO1 to TO2") and machining is collapsed (a loaded
  machine is ``working`` until unloaded, no done state). For the two-machine cell this
  net has the reachability graph of ``examples/nets/multi_position_cell.yaml``.
- ``"textbook"``: the finer level of fig. 16.8 for a single-position cell (one
  machine): grip, drives forward, chuck clamps, gripper opens, drives return; the
  transfer table feeds blanks itself and the machine is unloaded by its own catcher (so
  the cycle's unload/put of the finished part are not robot steps). For the lathe
  cell this net has the reachability graph of ``examples/nets/single_position_cell.yaml``.

Initial marking μ0 (the "home" marking the cycle must return to): the robot is in the
state before step 0 of the cycle, each gripper holds what it holds after the cycle's
last operation, and (``initial="full"``, default) every machine holds a part that is
being machined — the production steady state §13.2 reasons about ("the cycle starts
by unloading the last machine, to make unloading the previous one possible"). With
``initial="consistent"`` a machine starts loaded only if its first operation in the
cycle is an unload. Storage positions hold a blank iff their first operation is a take.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from robocell.cell.description import Cell, Equipment
from robocell.cell.scenes import Action, Initial, Move, Operation, ServiceCycle
from robocell.errors import InputError
from robocell.petri import Invariant, Net

Detail = Literal["timed", "logic", "textbook"]
DETAILS = ("timed", "logic", "textbook")


# ---- held items and their words ------------------------------------------------------


def item_words(item: str | None) -> str:
    """ "blank" → "the blank"; a machine id → "the part from TO1"; None → "nothing"."""
    if item is None:
        return "nothing"
    return "the blank" if item == "blank" else f"the part from {item}"


def _holding_words(held: dict[str, str | None]) -> str:
    full = [(g, it) for g, it in held.items() if it is not None]
    if not full:
        return "empty" if len(held) == 1 else "with both grippers empty"
    if len(held) == 1:
        return f"holds {item_words(full[0][1])}"
    return "holds " + " and ".join(f"{item_words(it)} in {g}" for g, it in full)


def held_before_steps(cycle: ServiceCycle) -> list[dict[str, str | None]]:
    """What each gripper holds (item key: ``"blank"`` or the machine the part left, or
    None) before each step, in the cyclic steady state of the cycle."""
    grippers: list[str] = []
    for s in cycle.steps:
        for g, _ in s.holding:
            if g not in grippers:
                grippers.append(g)
    state: dict[str, str | None] = {g: None for g in grippers}

    def apply(op: Operation) -> None:
        state[op.gripper] = op.item if op.action in ("take", "unload") else None

    for s in cycle.steps:  # first pass: the state the cycle ends in
        if isinstance(s, Operation):
            apply(s)
    out = []
    for s in cycle.steps:
        out.append(dict(state))
        if isinstance(s, Operation):
            apply(s)
    return out


# ---- the result type -----------------------------------------------------------------


@dataclass(frozen=True)
class PlaceMeaning:
    """What a place of the cell net stands for.

    ``module`` is the structural element (``"robot"``, a gripper id, an equipment id),
    ``state`` its state in this place (``"before step 3"``, ``"free"``, ``"working"``,
    ``"done"``, ``"holds TO1"`` …), ``description`` the sentence in the cell's words and
    ``phrase`` a short form used in explanations ("the robot holds the part from TO1 at
    TO2", "TO2 is occupied")."""

    module: str
    kind: str
    state: str
    description: str
    phrase: str


@dataclass
class CellNet:
    """The generated net of a cell cycle.

    ``net`` is the :class:`robocell.petri.Net`; ``places`` maps place id → meaning;
    ``step_of`` maps each robot transition id → index into ``cycle.steps`` (in the
    ``"textbook"`` detail a load is two transitions, clamp and release, with the same
    index); ``machining`` maps each machining transition id → machine id. ``implicit``
    lists the gripper places, which are implicit once the robot's circuit is fixed (the
    gripper's state is a function of the robot's place): :meth:`event_graph` drops them
    to get a timed event graph for the exact max-plus cycle time."""

    cell: Cell
    cycle: ServiceCycle
    detail: str
    net: Net
    places: dict[str, PlaceMeaning]
    step_of: dict[str, int]
    machining: dict[str, str]
    implicit: list[str] = field(default_factory=list)
    _event_graph: Net | None = field(default=None, init=False, repr=False, compare=False)

    def transitions_of_step(self, step: int) -> list[str]:
        """Transition ids of step ``step`` of the cycle (one, or two for a split load)."""
        return [t for t, k in self.step_of.items() if k == step]

    def transition_words(self, tid: str) -> str:
        """The description of a transition ("load the part from TO1 into TO2")."""
        for t in self.net.transitions:
            if t.id == tid:
                return t.description or t.name
        raise InputError(f"the cell net has no transition `{tid}`")

    def marking_words(self, marking: Sequence[int] | np.ndarray) -> list[str]:
        """The descriptions of the marked places of a marking (one per token holder)."""
        ids = self.net.place_ids
        return [
            self.places[ids[i]].description for i, v in enumerate(marking) if v > 0 and ids[i] in self.places
        ]

    def event_graph(self) -> Net:
        """The net without the implicit gripper places (a timed event graph when every
        machine is loaded and unloaded once per cycle). Built once and kept."""
        if self._event_graph is None:
            self._event_graph = self._build_event_graph() if self.implicit else self.net
        return self._event_graph

    def _build_event_graph(self) -> Net:
        d = self.net.to_dict()
        drop = set(self.implicit)
        d = dict(d)
        d["places"] = [p for p in d["places"] if p["id"] not in drop]
        ts = []
        for t in d["transitions"]:
            t = dict(t)
            for key in ("inputs", "outputs", "inhibitors", "reads"):
                if key in t:
                    t[key] = {p: w for p, w in t[key].items() if p not in drop}
            ts.append(t)
        d["transitions"] = ts
        return Net.from_dict(d, f"{self.net.name} (event graph)")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the net description, place meanings, step map."""
        return {
            "detail": self.detail,
            "scene": self.cycle.scene,
            "net": self.net.to_dict(),
            "places": {
                p: {"module": m.module, "kind": m.kind, "state": m.state, "description": m.description}
                for p, m in self.places.items()
            },
            "step_of": dict(self.step_of),
            "machining": dict(self.machining),
            "implicit": list(self.implicit),
        }


# ---- building ------------------------------------------------------------------------


class _Builder:
    def __init__(self) -> None:
        self.places: list[dict[str, Any]] = []
        self.transitions: list[dict[str, Any]] = []
        self.meanings: dict[str, PlaceMeaning] = {}
        self._tids: set[str] = set()

    def place(self, pid: str, tokens: int, meaning: PlaceMeaning, name: str | None = None) -> str:
        if pid not in self.meanings:
            self.places.append(
                {"id": pid, "tokens": int(tokens), "name": name or pid, "description": meaning.description}
            )
            self.meanings[pid] = meaning
        return pid

    def has(self, pid: str) -> bool:
        return pid in self.meanings

    def transition(
        self,
        base: str,
        name: str,
        description: str,
        delay: float,
        inputs: dict[str, int],
        outputs: dict[str, int],
    ) -> str:
        tid, k = base, 2
        while tid in self._tids:
            tid, k = f"{base}_{k}", k + 1
        self._tids.add(tid)
        self.transitions.append(
            {
                "id": tid,
                "name": name,
                "description": description,
                "delay": float(delay),
                "inputs": inputs,
                "outputs": outputs,
            }
        )
        return tid

    def net(self, name: str, description: str) -> Net:
        return Net.from_dict(
            {
                "name": name,
                "description": description,
                "places": self.places,
                "transitions": self.transitions,
            },
            f"<cell net {name}>",
        )


def _add(d: dict[str, int], p: str, w: int = 1) -> None:
    d[p] = d.get(p, 0) + w


def _equipment(cell: Cell) -> dict[str, Equipment]:
    return {e.id: e for e in cell.equipment}


def _check_cycle(cell: Cell, cycle: ServiceCycle) -> None:
    eq = _equipment(cell)
    grippers = {g.id for g in cell.grippers}
    if not cycle.operations:
        raise InputError("the service cycle has no operations")
    for i, s in enumerate(cycle.steps):
        names = [s.equipment] if isinstance(s, Operation) else [s.source, s.target]
        for n in names:
            if n not in eq:
                raise InputError(
                    f"step {i} ({s.label}) names unknown equipment `{n}`; known: {', '.join(eq)}"
                )
        if isinstance(s, Operation) and s.gripper not in grippers:
            raise InputError(
                f"step {i} ({s.label}) uses unknown gripper `{s.gripper}`; "
                f"the cell has {', '.join(sorted(grippers))}"
            )
        d = float(s.duration)
        if not np.isfinite(d) or d < 0:
            raise InputError(
                f"step {i} ({s.label}) has duration {s.duration}; durations must be finite and ≥ 0 s"
            )


def _machine_initially_loaded(cycle: ServiceCycle, machine: str, initial: str) -> bool:
    if initial == "full":
        return True
    for op in cycle.operations:
        if op.equipment == machine:
            return op.action in ("unload", "take")
    return False


def _storage_initially_full(cycle: ServiceCycle, sid: str) -> bool:
    for op in cycle.operations:
        if op.equipment == sid:
            return op.action in ("take", "unload")
    return False


def _changer_module(b: _Builder, cell: Cell, cycle: ServiceCycle) -> list[str]:
    """The tool changer's places ``G_mounted`` (one token: the gripper on the arm, in μ0
    the one the cycle's last change couples); [] without a tool changer."""
    if cell.tool_changer is None:
        return []
    changes = [op for op in cycle.operations if op.action == "change"]
    grips = [op.gripper for op in cycle.operations]
    first = changes[-1].gripper if changes else (grips[0] if grips else cell.grippers[0].id)
    out = []
    for g in cell.grippers:
        out.append(
            b.place(
                f"{g.id}_mounted",
                1 if g.id == first else 0,
                PlaceMeaning(
                    "tool changer",
                    "changer",
                    f"{g.id} on the arm",
                    f"gripper {g.id} is on the arm (the others on the stand {cell.tool_changer.station})",
                    f"{g.id} is on the arm",
                ),
                name=f"{g.id} on the arm",
            )
        )
    return out


def _op_words(op: Operation, held_before: dict[str, str | None], cell: Cell) -> tuple[str, str]:
    """(name, description) of an operation in the cell's words."""
    if op.action == "change":
        return (
            f"change to {op.gripper}",
            f"change gripper at {op.equipment}: put {op.replaces} down, couple {op.gripper}",
        )
    n_g = len(cell.grippers)
    with_g = f" with {op.gripper}" if n_g > 1 else ""
    carried = item_words(held_before.get(op.gripper) or op.item)
    if op.action == "take":
        return f"take {op.equipment}", f"take {item_words(op.item)} from {op.equipment}{with_g}"
    if op.action == "unload":
        return f"unload {op.equipment}", f"unload {op.equipment}{with_g}: grip {item_words(op.item)}"
    if op.action == "load":
        return f"load {op.equipment}", f"load {carried} into {op.equipment}{with_g}"
    return f"put {op.equipment}", f"put {carried} into {op.equipment}{with_g}"


def _robot_state_words(held: dict[str, str | None], at: str, nxt: Operation | Move | None) -> tuple[str, str]:
    """(description, phrase) of the robot's state at equipment ``at`` before step ``nxt``."""
    hw = _holding_words(held)
    phrase = f"the robot {hw} at {at}" if hw.startswith("holds") else f"the robot is {hw} at {at}"
    if isinstance(nxt, Move):
        return f"robot at {at} {hw}, about to move to {nxt.target}", phrase
    if isinstance(nxt, Operation):
        return f"robot at {at} {hw}, ready to {nxt.action} {nxt.equipment}", phrase
    return f"robot at {at} {hw}", phrase


def cell_net(
    cell: Cell, cycle: ServiceCycle, *, detail: Detail = "timed", initial: Initial = "full"
) -> CellNet:
    """Generate the cell's Petri net for a service cycle (see the module docstring).

    ``detail`` is ``"timed"`` (moves and machining as timed transitions, delays in s),
    ``"logic"`` (robot operations only, the level of fig. 16.10) or ``"textbook"``
    (fig. 16.8's gripper/drive/chuck level, single-position cells only). ``initial``
    chooses the machines' state in μ0 (``"full"``: every machine holds a part)."""
    if detail not in DETAILS:
        raise InputError(f"unknown detail `{detail}`; use one of {', '.join(DETAILS)}")
    if initial not in ("full", "consistent"):
        raise InputError(f"unknown initial `{initial}`; use full or consistent")
    _check_cycle(cell, cycle)
    if detail == "textbook":
        return _textbook_single_position(cell, cycle)
    eq = _equipment(cell)
    b = _Builder()
    steps = cycle.steps
    held = held_before_steps(cycle)
    timed = detail == "timed"

    # Robot module: the circuit of its states. Timed: one place before each step.
    # Logic: one place before each operation (the move before it folded in).
    if timed:
        nodes = list(range(len(steps)))
    else:
        nodes = [i for i, s in enumerate(steps) if isinstance(s, Operation)]
    robot_place: dict[int, str] = {}
    for k, i in enumerate(nodes):
        s = steps[i]
        prev = steps[nodes[k - 1]]
        if timed:
            at = s.source if isinstance(s, Move) else s.equipment
            desc, phrase = _robot_state_words(held[i], at, s)
        else:
            assert isinstance(s, Operation)
            hw = _holding_words(held[i])
            src = prev.equipment if isinstance(prev, Operation) else s.equipment
            if src == s.equipment:
                desc = f"robot at {s.equipment} {hw}, ready to {s.action} {s.equipment}"
            elif hw.startswith("holds"):
                what = hw[6:]
                frm = "" if what.endswith(f"from {src}") else f" from {src}"
                desc = f"robot carries {what}{frm} to {s.equipment} to {s.action} it"
            else:
                desc = f"robot free and ready to {s.action} {s.equipment} (moving empty from {src})"
            phrase = (
                f"the robot {hw} at {s.equipment}"
                if hw.startswith("holds")
                else f"the robot is {hw} at {s.equipment}"
            )
        pid = f"robot_{k}"
        robot_place[i] = b.place(
            pid,
            1 if k == 0 else 0,
            PlaceMeaning("robot", "robot", f"before step {i}", desc, phrase),
            name=f"robot before {s.label}",
        )

    # Gripper modules (state machines: free or holding one item).
    last_held = held[0]
    for g in cell.grippers:
        b.place(
            f"{g.id}_free",
            1 if last_held.get(g.id) is None else 0,
            PlaceMeaning(g.id, "gripper", "free", f"gripper {g.id} free", f"{g.id} is free"),
            name=f"{g.id} free",
        )
    implicit = [f"{g.id}_free" for g in cell.grippers]
    changer = _changer_module(b, cell, cycle)
    implicit += changer

    def gripper_hold(g: str, item: str) -> str:
        pid = f"{g}_holds_{item}"
        if not b.has(pid):
            b.place(
                pid,
                1 if last_held.get(g) == item else 0,
                PlaceMeaning(
                    g,
                    "gripper",
                    f"holds {item}",
                    f"gripper {g} holds {item_words(item)}",
                    f"{g} holds {item_words(item)}",
                ),
                name=f"{g} holds {item}",
            )
            implicit.append(pid)
        return pid

    # Equipment modules.
    machining: dict[str, str] = {}
    for mid in dict.fromkeys(op.equipment for op in cycle.operations):
        e = eq[mid]
        if e.kind == "machine":
            loaded = _machine_initially_loaded(cycle, mid, initial)
            cap = e.capacity
            b.place(
                f"{mid}_free",
                cap - 1 if loaded else cap,
                PlaceMeaning(mid, "machine", "free", f"{mid} free and ready for a part", f"{mid} is free"),
                name=f"{mid} free",
            )
            work_desc = f"{mid} working" if timed else f"{mid} working (holds its part until unloaded)"
            b.place(
                f"{mid}_working",
                1 if loaded else 0,
                PlaceMeaning(mid, "machine", "working", work_desc, f"{mid} is working"),
                name=f"{mid} working",
            )
            if timed:
                b.place(
                    f"{mid}_done",
                    0,
                    PlaceMeaning(
                        mid,
                        "machine",
                        "done",
                        f"{mid} done: holds a machined part waiting to be unloaded",
                        f"{mid} holds a machined part waiting to be unloaded",
                    ),
                    name=f"{mid} done",
                )
        elif e.kind == "storage":
            full = _storage_initially_full(cycle, mid)
            b.place(
                f"{mid}_free",
                e.capacity - 1 if full else e.capacity,
                PlaceMeaning(mid, "storage", "free", f"storage position {mid} free", f"{mid} is free"),
                name=f"{mid} free",
            )
            b.place(
                f"{mid}_holds",
                1 if full else 0,
                PlaceMeaning(
                    mid, "storage", "holds", f"storage position {mid} holds a blank", f"{mid} holds a blank"
                ),
                name=f"{mid} holds a blank",
            )

    def store_place(e: Equipment, action: Action) -> str:
        if action == "take":
            pid = f"{e.id}_blank"
            m = PlaceMeaning(
                e.id,
                "store",
                "has a blank",
                f"{e.id} ({e.kind.replace('_', ' ')}) always has a blank",
                f"{e.id} has a blank",
            )
        else:
            pid = f"{e.id}_room"
            m = PlaceMeaning(
                e.id,
                "store",
                "has room",
                f"{e.id} ({e.kind.replace('_', ' ')}) always has room for a part",
                f"{e.id} has room",
            )
        return b.place(pid, 1, m, name=m.state.join([f"{e.id} ", ""]))

    # Transitions: the robot's steps.
    step_of: dict[str, int] = {}
    for k, i in enumerate(nodes):
        s = steps[i]
        nxt_place = robot_place[nodes[(k + 1) % len(nodes)]]
        ins: dict[str, int] = {robot_place[i]: 1}
        outs: dict[str, int] = {nxt_place: 1}
        if isinstance(s, Move):
            hw = _holding_words(held[i])
            loaded = hw.startswith("holds")
            name = f"move {s.source}→{s.target}"
            desc = (
                f"move loaded from {s.source} to {s.target} ({hw.replace('holds', 'holding')})"
                if loaded
                else f"move empty from {s.source} to {s.target}"
            )
            tid = b.transition(f"move_{s.source}_{s.target}", name, desc, s.duration, ins, outs)
            step_of[tid] = i
            continue
        op = s
        name, desc = _op_words(op, held[i], cell)
        delay = op.duration
        if not timed:
            # the folded move's duration goes with the operation (the logic net is untimed
            # in the textbook; the sum keeps the robot circuit's total)
            j = (i - 1) % len(steps)
            if isinstance(steps[j], Move):
                delay += steps[j].duration
        e = eq[op.equipment]
        if changer:
            # every gripping operation needs its gripper on the arm (a read arc); a change
            # swaps which one is, with the one put down empty
            old = op.replaces if op.action == "change" else op.gripper
            _add(ins, f"{old}_mounted")
            _add(outs, f"{op.gripper}_mounted")
        if op.action == "change":
            assert op.replaces is not None
            _add(ins, f"{op.replaces}_free")
            _add(outs, f"{op.replaces}_free")
            tid = b.transition(f"change_{op.gripper}", name, desc, delay, ins, outs)
            step_of[tid] = i
            continue
        if op.action in ("take", "unload"):
            _add(ins, f"{op.gripper}_free")
            _add(outs, gripper_hold(op.gripper, op.item))
        else:
            carried = held[i].get(op.gripper) or op.item
            _add(ins, gripper_hold(op.gripper, carried))
            _add(outs, f"{op.gripper}_free")
        if e.kind == "machine":
            if op.action in ("load", "put"):
                _add(ins, f"{e.id}_free")
                _add(outs, f"{e.id}_working")
            else:
                _add(ins, f"{e.id}_done" if timed else f"{e.id}_working")
                _add(outs, f"{e.id}_free")
        elif e.kind == "storage":
            if op.action in ("load", "put"):
                _add(ins, f"{e.id}_free")
                _add(outs, f"{e.id}_holds")
            else:
                _add(ins, f"{e.id}_holds")
                _add(outs, f"{e.id}_free")
        else:
            p = store_place(e, op.action)
            _add(ins, p)
            _add(outs, p)
        tid = b.transition(f"{op.action}_{op.equipment}", name, desc, delay, ins, outs)
        step_of[tid] = i

    # Machining: working → done, delay = processing time.
    if timed:
        for mid in dict.fromkeys(op.equipment for op in cycle.operations):
            e = eq[mid]
            if e.kind == "machine":
                tid = b.transition(
                    f"machining_{mid}",
                    f"{mid} machining",
                    f"{mid} machines its part ({e.processing_time:g} s)",
                    e.processing_time,
                    {f"{mid}_working": 1},
                    {f"{mid}_done": 1},
                )
                machining[tid] = mid
    _device_modules(b, cell, cycle, eq, timed)

    net = b.net(f"{cell.name}: {cycle.scene}", f"generated from the cell description ({detail})")
    return CellNet(cell, cycle, detail, net, b.meanings, step_of, machining, implicit)


def _device_modules(
    b: _Builder, cell: Cell, cycle: ServiceCycle, eq: dict[str, Equipment], timed: bool
) -> None:
    """A machine's own unloader (catcher) empties it when it is done; a loader fills it
    from its own supply when it is free (§12.1, fig. 16.6): transitions of the machine
    module, with the device's time."""
    served = set(op.equipment for op in cycle.operations)
    for mid in cell.route:
        e = eq[mid]
        if e.unloader is not None and mid in served:
            b.transition(
                f"{e.unloader}_{mid}",
                f"{e.unloader} unloads {mid}",
                f"the {e.unloader} of {mid} removes the machined part ({e.device_time:g} s)",
                e.device_time,
                {f"{mid}_done" if timed else f"{mid}_working": 1},
                {f"{mid}_free": 1},
            )
        if e.loader is not None and mid in served:
            b.transition(
                f"{e.loader}_{mid}",
                f"{e.loader.replace('_', ' ')} loads {mid}",
                f"the {e.loader.replace('_', ' ')} of {mid} loads a blank ({e.device_time:g} s)",
                e.device_time,
                {f"{mid}_free": 1},
                {f"{mid}_working": 1},
            )


def _textbook_single_position(cell: Cell, cycle: ServiceCycle) -> CellNet:
    """Fig. 16.8: the single-position cell at the level of grip, drives, chuck and
    gripper events. The machine's catcher unloads it (the robot does not); the
    transfer table (or conveyor) feeds blanks to its pick position itself."""
    if len(cell.route) != 1:
        raise InputError(
            f"detail='textbook' models a single-position cell (one machine, fig. 16.8); "
            f"the route has {len(cell.route)} machines — use detail='logic'"
        )
    m = cell.route[0]
    eq = _equipment(cell)
    if eq[m].unloader is None:
        raise InputError(
            f"detail='textbook' is fig. 16.8's net of a machine unloaded by its own catcher; "
            f"{m} has no `unloader` (set `unloader: catcher`), use detail='logic'"
        )
    src = cell.input
    take = next(
        (
            i
            for i, s in enumerate(cycle.steps)
            if isinstance(s, Operation) and s.action == "take" and s.equipment == src
        ),
        None,
    )
    load = next(
        (
            i
            for i, s in enumerate(cycle.steps)
            if isinstance(s, Operation) and s.action == "load" and s.equipment == m
        ),
        None,
    )
    if take is None or load is None:
        raise InputError(f"detail='textbook' needs a cycle that takes a blank from {src} and loads {m}")
    g = cycle.steps[take].gripper  # type: ignore[union-attr]
    fwd = next(
        (i for i, s in enumerate(cycle.steps) if isinstance(s, Move) and s.source == src and s.target == m),
        take,
    )
    back = next((i for i, s in enumerate(cycle.steps) if isinstance(s, Move) and s.source == m), load)
    d = [s.duration for s in cycle.steps]
    b = _Builder()
    table = eq[src].kind in ("transfer_table", "conveyor")

    def P(pid: str, tokens: int, module: str, kind: str, state: str, desc: str, phrase: str) -> str:
        return b.place(pid, tokens, PlaceMeaning(module, kind, state, desc, phrase))

    store = P(
        f"{src}_store",
        1,
        src,
        "store",
        "has a blank",
        f"a blank is in the input store of {src}",
        f"{src}'s input store has a blank",
    )
    if table:
        free = P(f"{src}_free", 1, src, "table", "free", f"{src} free", f"{src} is free")
        ready = P(
            f"{src}_blank",
            0,
            src,
            "table",
            "blank ready",
            f"a blank is at the pick position of {src}",
            f"{src} has a blank ready",
        )
    done = P(
        f"{m}_done",
        1,
        m,
        "machine",
        "done",
        f"{m} has machined its part and waits to be unloaded",
        f"{m} waits to be unloaded",
    )
    grip = P(
        f"{g}_closed",
        0,
        "robot",
        "robot",
        "gripper closed",
        f"gripper {g} closed, the blank gripped",
        f"the robot holds the blank at {src}",
    )
    fwd_p = P(
        "forward_stroke",
        0,
        "robot",
        "robot",
        "forward stroke",
        f"drives on the forward stroke ({src} → {m})",
        f"the robot carries the blank to {m}",
    )
    clamped = P(
        f"{m}_clamped",
        0,
        m,
        "robot",
        "chuck clamped",
        f"chuck of {m} clamped, the blank fixed",
        f"the blank is clamped in {m}",
    )
    chuck_open = P(
        f"{m}_open",
        0,
        m,
        "machine",
        "chuck open",
        f"chuck of {m} open, the finished part removed",
        f"{m}'s chuck is open and empty",
    )
    g_open = P(
        f"{g}_open",
        0,
        "robot",
        "robot",
        "gripper open",
        f"gripper {g} open and free",
        f"the robot's gripper is open at {m}",
    )
    ret = P(
        "return_stroke",
        1,
        "robot",
        "robot",
        "return stroke",
        f"drives on the return stroke (robot at {src})",
        f"the robot is empty at {src}",
    )
    step_of: dict[str, int] = {}
    ins = {ready: 1} if table else {store: 1}
    outs = {free: 1} if table else {store: 1}
    t = b.transition(
        f"grip_{src}",
        "grip blank",
        f"grip the blank at {src} (the catcher unloads {m})",
        d[take],
        {**ins, done: 1, ret: 1},
        {**outs, grip: 1, chuck_open: 1},
    )
    step_of[t] = take
    t = b.transition(
        f"clamp_{m}",
        "clamp chuck",
        f"clamp the blank in the chuck of {m}",
        0.0,
        {fwd_p: 1, chuck_open: 1},
        {clamped: 1},
    )
    step_of[t] = load
    t = b.transition(f"open_{g}", "open gripper", f"open gripper {g}", d[load], {clamped: 1}, {g_open: 1})
    step_of[t] = load
    t = b.transition(
        "drives_return",
        "drives return",
        f"drives on the return stroke ({m} → {src})",
        d[back] if back != load else 0.0,
        {g_open: 1},
        {done: 1, ret: 1},
    )
    step_of[t] = back
    if table:
        b.transition(
            f"feed_{src}",
            "feed blank",
            f"{src} delivers a blank to the pick position",
            0.0,
            {store: 1, free: 1},
            {store: 1, ready: 1},
        )
    t = b.transition(
        "drives_forward",
        "drives forward",
        f"drives on the forward stroke ({src} → {m})",
        d[fwd] if fwd != take else 0.0,
        {grip: 1},
        {fwd_p: 1},
    )
    step_of[t] = fwd
    net = b.net(f"{cell.name}: {cycle.scene}", "generated from the cell description (textbook, fig. 16.8)")
    return CellNet(cell, cycle, "textbook", net, b.meanings, step_of, {}, [])


# ---- orders that are not one of the standard scenes ------------------------------------


def custom_cycle(
    cell: Cell, order: Sequence[str | tuple[str, ...]], scene: str = "custom", initial: Initial = "full"
) -> ServiceCycle:
    """A service cycle from an explicit order of operations, e.g.
    ``["take H1", "load TO1", "unload TO1", …]`` or tuples ``("load", "TO1", "G2")``.

    The gripper defaults to the first gripper; a take/unload's item is ``"blank"`` at a
    store or storage position and the machine's id at a machine, a load/put carries what
    the gripper holds. Moves are inserted between operations at different equipment.
    ``initial`` is the machines' state the cycle starts from (:data:`Initial`). The order
    is not checked for sense: that is what :func:`verify` is for."""
    from robocell.cell.scenes import _with_moves

    eq = _equipment(cell)
    entries = [e.split() if isinstance(e, str) else list(e) for e in order]
    changes = [p[2] for p in entries if len(p) == 3 and p[0] == "change"]
    # with a tool changer the gripper on the arm at the start is the one the last change couples
    mounted = changes[-1] if changes and cell.tool_changer else cell.grippers[0].id
    state: dict[str, str | None] = {g.id: None for g in cell.grippers}
    ops: list[Operation] = []
    for k, (entry, parts) in enumerate(zip(order, entries, strict=True)):
        if len(parts) not in (2, 3) or parts[0] not in ("take", "put", "load", "unload", "change"):
            raise InputError(
                f"order[{k}] = {entry!r}: write `<take|put|load|unload> <equipment> [gripper]` "
                "or `change <tool stand> <gripper>`"
            )
        action, e_id = parts[0], parts[1]
        g = parts[2] if len(parts) == 3 else mounted
        if action == "change" and (len(parts) != 3 or cell.tool_changer is None):
            raise InputError(
                f"order[{k}] = {entry!r}: a change needs the cell's `tool_changer` "
                "and names the gripper to couple"
            )
        if e_id not in eq:
            raise InputError(f"order[{k}] = {entry!r}: unknown equipment `{e_id}`; known: {', '.join(eq)}")
        if g not in state:
            raise InputError(
                f"order[{k}] = {entry!r}: unknown gripper `{g}`; the cell has {', '.join(state)}"
            )
        if action == "change":
            ops.append(Operation("change", e_id, g, ((g, None),), item="", replaces=mounted))
            mounted = g
            continue
        if action in ("take", "unload"):
            item = e_id if eq[e_id].kind == "machine" else (cell.incoming if e_id == cell.input else "blank")
            grip = next(x for x in cell.grippers if x.id == g)
            if not grip.can_hold(item):
                raise InputError(
                    f"order[{k}] = {entry!r}: gripper {g} does not hold {item_words(item)} "
                    f"(it handles {', '.join(grip.handles or [])})"
                )
            state[g] = item
        else:
            item = state[g] or "blank"
            state[g] = None
        on_arm = [g] if cell.tool_changer else list(state)
        hold = tuple(
            (gg, None if state[gg] is None else ("blank" if state[gg] == "blank" else "part"))
            for gg in on_arm
        )
        ops.append(Operation(action, e_id, g, hold, item=item))  # type: ignore[arg-type]
    if not ops:
        raise InputError("the order is empty")
    return ServiceCycle(scene, _with_moves(ops), initial)


def forward_cycle(cell: Cell) -> ServiceCycle:
    """The naive one-gripper order that follows the part: take a blank, load M1, unload
    M1, load M2, …, unload Mk, put into the output store. With every machine holding a
    part (the production state) it deadlocks at once — the reason §13.2 serves the
    machines in reverse order. Used to test that verification reports deadlocks."""
    order = [f"take {cell.input}", f"load {cell.route[0]}"]
    for a, b in zip(cell.route, cell.route[1:], strict=False):
        order += [f"unload {a}", f"load {b}"]
    order += [f"unload {cell.route[-1]}", f"put {cell.output}"]
    return custom_cycle(cell, order, scene="forward")


# ---- verification --------------------------------------------------------------------


@dataclass(frozen=True)
class DeadlockWitness:
    """A dead marking: the shortest firing ``sequence`` (transition ids) from μ0, the
    same in words, the state in words and why nothing can fire."""

    sequence: list[str]
    sequence_words: list[str]
    marking: dict[str, int]
    state_words: list[str]
    explanation: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "sequence": self.sequence,
            "sequence_words": self.sequence_words,
            "marking": self.marking,
            "state_words": self.state_words,
            "explanation": self.explanation,
        }


@dataclass(frozen=True)
class InvariantWords:
    """A P-invariant: ``weights`` by place id, its constant ``value`` = y·μ0 and ``words``."""

    weights: dict[str, int]
    value: int
    module: str | None
    words: str

    def to_dict(self) -> dict[str, Any]:
        return {"weights": self.weights, "value": self.value, "module": self.module, "words": self.words}


@dataclass(frozen=True)
class Verification:
    """Behavioural properties of the cell net (reachability graph from μ0) in the cell's words.

    ``ok`` = deadlock-free, live, bounded and reversible (μ0 is reached again from
    every reachable marking: the cell returns to its home state)."""

    scene: str
    detail: str
    ok: bool
    states: int
    edges: int
    complete: bool
    deadlock_free: bool
    live: bool | None
    bounded: bool | None
    safe: bool | None
    reversible: bool | None
    home_marking: bool | None
    dead_transitions: list[str]
    deadlocks: list[DeadlockWitness]
    deadlock_count: int
    p_invariants: list[InvariantWords]
    covered_by_p_invariants: bool
    messages: list[str]
    cell_net: CellNet | None = field(default=None, repr=False, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready. Besides the fields: ``verified`` (= ok), the net as ``places``,
        ``transitions`` and ``arcs`` (source, target, weight), ``analysis`` (the verdicts
        in one mapping) and ``deadlocks`` as sentences (``deadlock_witnesses`` in full)."""
        analysis = {
            "states": self.states,
            "edges": self.edges,
            "complete": self.complete,
            "deadlock_free": self.deadlock_free,
            "live": self.live,
            "bounded": self.bounded,
            "safe": self.safe,
            "reversible": self.reversible,
            "home_marking": self.home_marking,
            "dead_transitions": self.dead_transitions,
            "p_invariants": [p.words for p in self.p_invariants],
            "covered_by_p_invariants": self.covered_by_p_invariants,
        }
        out: dict[str, Any] = {
            "scene": self.scene,
            "detail": self.detail,
            "ok": self.ok,
            "verified": self.ok,
            **{k: v for k, v in analysis.items() if k != "p_invariants"},
            "deadlock_count": self.deadlock_count,
            "deadlocks": [m for m in self.messages if m.startswith("deadlock after")],
            "deadlock_witnesses": [w.to_dict() for w in self.deadlocks],
            "p_invariants": [p.to_dict() for p in self.p_invariants],
            "messages": self.messages,
            "analysis": analysis,
        }
        if self.cell_net is not None:
            out.update(net_export(self.cell_net))
        return out


def net_export(cn: CellNet) -> dict[str, Any]:
    """The verified net, whole, for result.json and the report: ``places`` (with their
    capacity), ``transitions`` (inputs, outputs, reads, inhibitors), ``arcs`` (source,
    target, weight, kind: normal, read or inhibitor) and ``net`` (the description that
    :meth:`Net.from_dict` reads back). Everything the analysis saw is here, so a drawing,
    an incidence matrix or a re-import shows the net that was verified."""
    ts = cn.net.transitions
    places = []
    for p in cn.net.places:
        d: dict[str, Any] = {
            "id": p.id,
            "name": p.name,
            "description": p.description,
            "tokens": p.tokens,
            "module": cn.places[p.id].module if p.id in cn.places else None,
        }
        if p.capacity is not None:
            d["capacity"] = p.capacity
        places.append(d)
    transitions = [
        {
            "id": t.id,
            "name": t.name,
            "description": t.description,
            "delay": t.delay,
            "inputs": t.inputs,
            "outputs": t.outputs,
            "reads": t.reads,
            "inhibitors": t.inhibitors,
            "step": cn.step_of.get(t.id),
        }
        for t in ts
    ]
    arcs = [
        {"source": p, "target": t.id, "weight": w, "kind": "normal"} for t in ts for p, w in t.inputs.items()
    ]
    arcs += [
        {"source": t.id, "target": p, "weight": w, "kind": "normal"} for t in ts for p, w in t.outputs.items()
    ]
    arcs += [
        {"source": p, "target": t.id, "weight": w, "kind": "read"} for t in ts for p, w in t.reads.items()
    ]
    arcs += [
        {"source": p, "target": t.id, "weight": w, "kind": "inhibitor"}
        for t in ts
        for p, w in t.inhibitors.items()
    ]
    return {"places": places, "transitions": transitions, "arcs": arcs, "net": cn.net.to_dict()}


def _explain(cn: CellNet, marking: np.ndarray) -> str:
    """Why nothing fires at a dead marking, in the cell's words."""
    ids = cn.net.place_ids
    mk = {p: int(v) for p, v in zip(ids, marking.tolist(), strict=True)}
    trans = {t.id: t for t in cn.net.transitions}
    parts = []
    for p, v in mk.items():
        meaning = cn.places.get(p)
        if v <= 0 or meaning is None or meaning.kind != "robot":
            continue
        nxt = [t for t in trans.values() if p in t.inputs and t.id in cn.step_of]
        if not nxt:
            continue
        t = nxt[0]
        reasons = []
        for q, w in {**t.inputs, **t.reads}.items():
            if mk[q] >= w:
                continue
            qm = cn.places[q]
            same = [r for r, rm in cn.places.items() if rm.module == qm.module and mk[r] > 0 and r != q]
            now = cn.places[same[0]].phrase if same else None
            if qm.kind in ("machine", "storage") and qm.state == "free":
                reasons.append(f"{qm.module} is occupied" + (f" ({now})" if now else ""))
            elif qm.kind in ("machine", "storage"):
                reasons.append(
                    f"{qm.module} is empty" if now is None or "free" in now else f"not {qm.phrase} ({now})"
                )
            elif qm.kind == "zone":
                reasons.append(f"another robot is in the zone of {qm.module.removesuffix(' zone')}")
            elif qm.kind == "changer":
                reasons.append(
                    f"gripper {qm.state.split(' ')[0]} is not on the arm" + (f" ({now})" if now else "")
                )
            elif qm.kind == "gripper" and qm.state == "free":
                reasons.append(f"gripper {qm.module} is not free" + (f" ({now})" if now else ""))
            elif qm.kind == "gripper":
                reasons.append(
                    f"gripper {qm.module} does not hold {qm.phrase.split(' holds ', 1)[-1]}"
                    + (f" ({now})" if now else "")
                )
            else:
                reasons.append(f"not {qm.phrase}")
        what = t.description or t.name
        parts.append(
            f"{cn.places[p].phrase} while {' and '.join(reasons) or 'a condition is missing'}, "
            f"so it cannot {what}"
        )
    return "; ".join(parts) if parts else "no transition is enabled"


def _module_of(cn: CellNet, weights: dict[str, int]) -> str | None:
    mods = {cn.places[p].module for p in weights if p in cn.places}
    return mods.pop() if len(mods) == 1 else None


def _invariants(cn: CellNet) -> list[Invariant]:
    """The P-invariants of the modules (structural similarity: each element of the cell
    is in exactly one of its states), checked on the incidence matrix (C·y = 0); a store
    place (a self-loop) is an invariant alone. Where the modules do not cover every place
    (the textbook detail shares places between robot and chuck), the minimal P-semiflows
    of a small net are computed instead (Farkas; exponential in general, so not for the
    large nets whose modules already cover every place)."""
    m = cn.net.matrices()
    m0 = cn.net.initial_marking
    col = {p: i for i, p in enumerate(m.places)}
    groups: dict[str, list[str]] = {}
    for p in m.places:
        meaning = cn.places.get(p)
        if meaning is None:
            continue
        key = f"{meaning.module}:{p}" if meaning.kind == "store" else meaning.module
        groups.setdefault(key, []).append(p)
    out: list[Invariant] = []
    covered: set[str] = set()
    for places in groups.values():
        y = np.zeros(len(m.places), dtype=np.int64)
        y[[col[p] for p in places]] = 1
        if not np.any(m.C @ y):
            out.append(Invariant({p: 1 for p in places}, int(y @ m0)))
            covered |= set(places)
    if covered != set(m.places) and len(m.places) <= 30:
        return list(cn.event_graph().p_invariants()) if cn.implicit else list(cn.net.p_invariants())
    return out


def _invariant_words(cn: CellNet, weights: dict[str, int], value: int) -> InvariantWords:
    terms = " + ".join(
        (cn.places[p].description if p in cn.places else p) if w == 1 else f"{w}·({cn.places[p].description})"
        for p, w in weights.items()
    )
    return InvariantWords(dict(weights), value, _module_of(cn, weights), f"{terms} = {value}")


def verify(
    cell: Cell,
    cycle: ServiceCycle,
    *,
    detail: Detail = "timed",
    initial: Initial = "full",
    net: CellNet | None = None,
    max_states: int = 1_000_000,
) -> Verification:
    """Deadlock-freedom, liveness, boundedness, reversibility (return to μ0), P-invariants
    of the cell net, with deadlock witnesses in the cell's words. One reachability run.

    Pass ``net`` (from :func:`cell_net`) to reuse a generated net."""
    cn = net if net is not None else cell_net(cell, cycle, detail=detail, initial=initial)
    graph = cn.net.reachability(max_states=max_states)
    a = graph.properties()
    words = {t.id: (t.description or t.name) for t in cn.net.transitions}
    witnesses = []
    for dl in a.deadlocks:
        mk = {p: int(v) for p, v in zip(cn.net.place_ids, dl.marking.tolist(), strict=True) if v}
        witnesses.append(
            DeadlockWitness(
                list(dl.sequence),
                [words[t] for t in dl.sequence],
                mk,
                cn.marking_words(dl.marking),
                _explain(cn, dl.marking),
            )
        )
    invs = [_invariant_words(cn, y.weights, y.value) for y in _invariants(cn)]
    covered: set[str] = set().union(*(set(y.weights) for y in invs)) if invs else set()
    complete = graph.complete
    bounded = True if complete else None
    deadlock_free = a.deadlock_count == 0 and complete
    ok = bool(deadlock_free and a.live and bounded and a.reversible)
    msgs = []
    if not complete:
        msgs.append(f"the reachability graph was cut at {graph.stopped_by}: the properties are not proven")
    for w in witnesses:
        steps = " → ".join(w.sequence_words) if w.sequence_words else "(at the start)"
        msgs.append(f"deadlock after {steps}: {w.explanation}")
    if a.dead_transitions:
        msgs.append("never possible: " + "; ".join(words[t] for t in a.dead_transitions))
    if deadlock_free and a.live is False:
        msgs.append("not live: some step can become impossible for ever")
    if a.reversible is False and deadlock_free:
        msgs.append("the cell does not return to its home state μ0")
    if ok:
        msgs.append(f"the cycle works: no deadlock, live, bounded, returns to μ0 ({graph.num_states} states)")
    return Verification(
        cycle.scene,
        cn.detail,
        ok,
        graph.num_states,
        graph.num_edges,
        complete,
        deadlock_free,
        a.live,
        bounded,
        a.safe if complete else None,
        a.reversible,
        a.home_marking,
        list(a.dead_transitions),
        witnesses,
        a.deadlock_count,
        invs,
        covered >= set(cn.net.place_ids),
        msgs,
        cn,
    )


__all__ = [
    "CellNet",
    "PlaceMeaning",
    "DeadlockWitness",
    "InvariantWords",
    "Verification",
    "cell_net",
    "verify",
    "custom_cycle",
    "forward_cycle",
    "held_before_steps",
    "item_words",
    "DETAILS",
]
