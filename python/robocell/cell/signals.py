"""The robot's digital I/O in the cell file (``robot.io`` / ``robots[].io``): which output
closes a gripper or starts a machine, which input says a machine is done or a transfer
position is free. The exported robot programs (robocell.export) set and wait on them in
the order of the cell's verified Petri net.

Signals are named ``<id>.<signal>``, ``<id>`` a gripper or a piece of equipment the robot
serves. What each kind of element offers:

==================  ==========================================  =========================
element             inputs (the robot waits until it is on)      outputs (the robot sets)
==================  ==========================================  =========================
gripper             —                                           ``close`` (on = closed);
                                                                ``open`` (a second valve)
machine             ``done`` (part machined), ``free``           ``start`` (a pulse)
transfer_table      ``holds`` (a part), ``free`` (room),         ``request`` (the robot
                    ``granted`` (the zone is the robot's)         asks for the zone)
storage             ``holds``, ``free``                          —
input/output store  ``ready`` (a blank / room; only if given)    —
tool_stand          —                                           ``release`` (the arm's
                                                                tool changer uncouples)
==================  ==========================================  =========================

A signal is written as its number (``3``), its name (``diTO1Done``) or both
(``{name: diTO1Done, index: 3}``). The number is the controller's own: URScript standard
digital I/O 0–7 and configurable 8–15 (written as configurable 0–7), KRL ``$IN[n]`` /
``$OUT[n]``, RAPID signal names only. Defaults: the name ``do_<id>_<signal>`` /
``di_<id>_<signal>``, the first free number from 1 (inputs and outputs counted apart,
in the order of the table: grippers, then the equipment as listed). A gripper without
``open`` has one valve (off = open); a store without ``ready`` is not waited on.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    from robocell.cell.description import Cell, LoadedCell

#: Signals by element kind: (inputs, outputs).
SIGNALS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "gripper": ((), ("close", "open")),
    "machine": (("done", "free"), ("start",)),
    "transfer_table": (("holds", "free", "granted"), ("request",)),
    "storage": (("holds", "free"), ()),
    "input_store": (("ready",), ()),
    "output_store": (("ready",), ()),
    "conveyor": (("ready",), ()),
    "tool_stand": ((), ("release",)),
}
#: Signals that exist only when the cell file gives them.
OPTIONAL = {"open", "ready"}
#: Longest signal name: KRL identifiers have at most 24 characters (RAPID 32).
NAME_MAX = 24
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SignalSpec(_Strict):
    """One digital signal: its name in the controller and/or its number."""

    name: str | None = None
    index: int | None = Field(None, ge=0, le=4096)


SignalRef = int | str | SignalSpec


class RobotIO(_Strict):
    """The robot's digital I/O for the exported programs (see the module docstring)."""

    #: Output signals by ``<id>.<signal>``: gripper close/open, machine start, zone request.
    outputs: dict[str, SignalRef] = Field(default_factory=dict)
    #: Input signals by ``<id>.<signal>``: machine done/free, transfer holds/free/granted …
    inputs: dict[str, SignalRef] = Field(default_factory=dict)
    #: Length of the start pulse sent to a machine after loading it (s).
    pulse: float = Field(0.2, gt=0, le=10)
    #: Controller joint value = sign · q + offset (per joint; offset in the cell's angle /
    #: length units): the robot file's joint zero and direction against the controller's.
    joint_sign: list[int] | None = None
    joint_offset: list[float] | None = None


@dataclass(frozen=True)
class Signal:
    """A resolved signal: ``key`` ``<id>.<signal>``, ``direction`` ``in`` or ``out``."""

    key: str
    direction: str
    name: str
    index: int

    def to_dict(self) -> dict[str, Any]:
        return {"key": self.key, "direction": self.direction, "name": self.name, "index": self.index}


def _elements(cell: Cell) -> list[tuple[str, str]]:
    """(id, kind) of every element that can have signals, grippers first."""
    return [(g.id, "gripper") for g in cell.grippers] + [(e.id, e.kind) for e in cell.equipment]


def valid_keys(cell: Cell, direction: str) -> list[str]:
    """Every signal key of ``direction`` (``in``/``out``) the cell's elements offer."""
    k = 0 if direction == "in" else 1
    return [f"{i}.{s}" for i, kind in _elements(cell) for s in SIGNALS.get(kind, ((), ()))[k]]


def _spec(ref: SignalRef) -> SignalSpec:
    if isinstance(ref, SignalSpec):
        return ref
    return SignalSpec(index=ref) if isinstance(ref, int) else SignalSpec(name=ref)


def check_io(lc: LoadedCell) -> None:
    """Located errors for ``robot.io``: unknown signal keys (the valid ones are listed),
    names that are not controller identifiers, a number used twice, joint maps of the
    wrong length."""
    io = lc.cell.the_robot.io
    if io is None:
        return
    for direction, table in (("in", io.inputs), ("out", io.outputs)):
        field = "inputs" if direction == "in" else "outputs"
        valid = valid_keys(lc.cell, direction)
        used: dict[int, str] = {}
        for key, ref in table.items():
            where = f"robot.io.{field}.{key}"
            if key not in valid:
                raise lc.error(
                    where, f"unknown {field[:-1]} `{key}`; valid {field}: {', '.join(valid) or 'none'}"
                )
            s = _spec(ref)
            if s.name is not None and (not _NAME.match(s.name) or len(s.name) > NAME_MAX):
                raise lc.error(
                    where,
                    f"signal name `{s.name[:40]}` is not a controller identifier (a letter, then letters, "
                    f"digits or _, at most {NAME_MAX} characters)",
                )
            if s.index is not None:
                if s.index in used:
                    raise lc.error(where, f"{field[:-1]} number {s.index} is already `{used[s.index]}`")
                used[s.index] = key
    for name in ("joint_sign", "joint_offset"):
        v = getattr(io, name)
        if v is not None and name == "joint_sign" and any(x not in (-1, 1) for x in v):
            raise lc.error(f"robot.io.{name}", "joint_sign values are 1 or -1")


def resolve_io(cell: Cell) -> list[Signal]:
    """Every signal of the robot with its name and number (the file's, else the defaults)."""
    io = cell.the_robot.io
    out: list[Signal] = []
    for direction in ("in", "out"):
        given = (io.inputs if direction == "in" else io.outputs) if io is not None else {}
        specs = {k: _spec(v) for k, v in given.items()}
        taken = {s.index for s in specs.values() if s.index is not None}
        nxt = 1
        for key in valid_keys(cell, direction):
            if key.split(".")[1] in OPTIONAL and key not in specs:
                continue
            s = specs.get(key, SignalSpec())
            index = s.index
            if index is None:
                while nxt in taken:
                    nxt += 1
                index, nxt = nxt, nxt + 1
                taken.add(index)
            ident, sig = key.split(".")
            name = s.name or f"{'di' if direction == 'in' else 'do'}_{ident}_{sig}"
            out.append(Signal(key, direction, name, index))
    return out


def io_dict(lc: LoadedCell, prismatic: list[bool]) -> dict[str, Any]:
    """``result.json``'s ``io`` entry of a robot: its signals, the start pulse (s) and the
    joint map to the controller (``joint_sign``, ``joint_offset`` in SI: rad or m)."""
    from robocell.cell.geometry import length_scale

    cell = lc.cell
    io = cell.the_robot.io or RobotIO()
    n = len(prismatic)
    for name in ("joint_sign", "joint_offset"):
        v = getattr(io, name)
        if v is not None and len(v) != n:
            raise lc.error(f"robot.io.{name}", f"{name} has {len(v)} values; the robot has {n} joints")
    ls, au = length_scale(cell.units), (math.pi / 180 if cell.units.angle == "deg" else 1.0)
    offset = [v * (ls if pr else au) for v, pr in zip(io.joint_offset or [0.0] * n, prismatic, strict=True)]
    return {
        "signals": [s.to_dict() for s in resolve_io(cell)],
        "pulse": io.pulse,
        "joint_sign": list(io.joint_sign or [1] * n),
        "joint_offset": offset,
    }


__all__ = ["RobotIO", "Signal", "SignalSpec", "check_io", "io_dict", "resolve_io", "valid_keys"]
