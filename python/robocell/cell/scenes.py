"""Service scenes (§13.2): the order in which one robot serves the cell, as a cycle of
robot steps — operations at equipment (take, put, load, unload) and the moves between.

- ``one_gripper``: serve the machines in reverse process order, starting by unloading
  the last one: unload Mk → put in the output store → unload Mk−1 → load Mk → … →
  unload M1 → load M2 → take a blank from the input store → load M1 → (to Mk). For two
  machines this is the textbook's cycle t5 t6 t3 t4 t1 t2 (fig. 16.10, table 16.3).
- ``one_gripper_storage``: as one_gripper, but the next blank waits on an intermediate
  storage position S next to M1, fetched from the input store while M1 works: … →
  take from S → load M1 → take a blank from the input store → put it on S → (to Mk).
- ``two_grippers``: the robot arrives at each machine holding what it needs and swaps
  there: take a blank (G1) → at M1 unload with the free gripper and load the blank →
  at M2 the same → … → put the finished part in the output store → back to the input.

A last machine with its own ``unloader`` (a catcher, fig. 16.6) is only loaded by the
robot, and a first machine with a ``loader`` only unloaded: those operations drop out.

Every step names its gripper and what the gripper holds after it, so the planner can
set the payload of each move (loaded or empty) and the Petri-net generator can build
the net module by module.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

from robocell.cell.description import Cell
from robocell.errors import InputError

Action = Literal["take", "put", "load", "unload", "change"]
SCENES = ("one_gripper", "one_gripper_storage", "two_grippers")


@dataclass(frozen=True)
class Operation:
    """The robot works at one piece of equipment: grips or releases a part there."""

    action: Action
    equipment: str
    gripper: str
    #: What the robot holds (per gripper id) after the operation: "blank", "part" or None.
    holding: tuple[tuple[str, str | None], ...]
    #: Stage of the part handled: "blank" (not yet machined), or the last machine it left.
    item: str = "blank"
    duration: float = 0.0
    #: For a ``change`` at the tool stand: the gripper put down (``gripper`` is coupled).
    replaces: str | None = None

    @property
    def label(self) -> str:
        return f"{self.action} {self.equipment}"


@dataclass(frozen=True)
class Move:
    """The robot moves from one piece of equipment to the next."""

    source: str
    target: str
    #: What each gripper holds during the move.
    holding: tuple[tuple[str, str | None], ...]
    duration: float = 0.0

    @property
    def loaded(self) -> bool:
        return any(h is not None for _, h in self.holding)

    @property
    def label(self) -> str:
        return f"{'loaded' if self.loaded else 'empty'} {self.source}→{self.target}"


#: The machines' state at the start of a cycle (robocell.cell.logic): ``"full"``, every
#: machine holds a part (the textbook's scenes); ``"consistent"``, a machine holds one
#: only if the cycle unloads it before it loads it (a service order found by search).
Initial = Literal["full", "consistent"]


@dataclass
class ServiceCycle:
    scene: str
    steps: list[Operation | Move] = field(default_factory=list)
    #: The initial marking it is verified and timed from.
    initial: Initial = "full"

    @property
    def operations(self) -> list[Operation]:
        return [s for s in self.steps if isinstance(s, Operation)]

    @property
    def moves(self) -> list[Move]:
        return [s for s in self.steps if isinstance(s, Move)]


def _devices(c: Cell) -> tuple[bool, bool]:
    """Whether the first machine loads itself and the last one unloads itself (fig. 16.6)."""
    eq = {e.id: e for e in c.equipment}
    return eq[c.route[0]].loader is not None, eq[c.route[-1]].unloader is not None


def _ops_one_gripper(c: Cell, storage: str | None) -> list[tuple[Action, str, str]]:
    m, inc = c.route, c.incoming
    self_loads, self_unloads = _devices(c)
    ops: list[tuple[Action, str, str]] = (
        [] if self_unloads else [("unload", m[-1], m[-1]), ("put", c.output, m[-1])]
    )
    for j in range(len(m) - 2, -1, -1):
        ops += [("unload", m[j], m[j]), ("load", m[j + 1], m[j])]
    if self_loads:
        return ops
    if storage is None:
        ops += [("take", c.input, inc), ("load", m[0], inc)]
    else:
        ops += [
            ("take", storage, inc),
            ("load", m[0], inc),
            ("take", c.input, inc),
            ("put", storage, inc),
        ]
    return ops


def service_cycle(c: Cell, scene: str) -> ServiceCycle:
    """The steady-state cycle of robot steps for a scene (every machine loaded at start)."""
    if scene not in SCENES:
        raise ValueError(f"unknown scene `{scene}`; use one of {', '.join(SCENES)}")
    g1 = c.grippers[0].id
    if scene == "two_grippers":
        return _two_grippers(c)
    storage = c.storage[0] if scene == "one_gripper_storage" and c.storage else None
    ops: list[Operation] = []
    for action, eq, item in _ops_one_gripper(c, storage):
        held = None if action in ("put", "load") else ("blank" if item == "blank" else "part")
        ops.append(Operation(action, eq, g1, ((g1, held),), item=item))
    return ServiceCycle(scene, _with_moves(with_tool_changes(c, ops)))


def with_tool_changes(c: Cell, ops: list[Operation]) -> list[Operation]:
    """With a tool changer: each take/unload uses the first gripper that holds its part
    stage, the put/load after it the same gripper, and a ``change`` at the stand is put
    before a take/unload whose gripper is not on the arm (the robot is empty there in the
    one-gripper scenes). Without one the operations are returned as they are."""
    tc = c.tool_changer
    if tc is None:
        return ops
    need = [
        next(g.id for g in c.grippers if g.can_hold(op.item)) if op.action in ("take", "unload") else None
        for op in ops
    ]
    mounted = next((g for g in reversed(need) if g is not None), c.grippers[0].id)  # cyclic steady state
    out: list[Operation] = []
    for op, g in zip(ops, need, strict=True):
        if g is not None and g != mounted:
            out.append(Operation("change", tc.station, g, ((g, None),), item="", replaces=mounted))
            mounted = g
        held = op.holding[0][1]
        out.append(replace(op, gripper=mounted, holding=((mounted, held),)))
    return out


def _two_grippers(c: Cell) -> ServiceCycle:
    if len(c.grippers) < 2:
        raise InputError(f"the two_grippers scene needs two grippers; the cell has {len(c.grippers)}")
    g = [c.grippers[0].id, c.grippers[1].id]
    hold: dict[str, str | None] = {g[0]: None, g[1]: None}
    ops: list[Operation] = []

    def op(action: Action, eq: str, grip: str, item: str) -> None:
        hold[grip] = None if action in ("put", "load") else ("blank" if item == "blank" else "part")
        ops.append(Operation(action, eq, grip, tuple(hold.items()), item=item))

    self_loads, self_unloads = _devices(c)
    route = list(c.route)
    if self_loads:  # the first machine is loaded by its own device: start by unloading it
        op("unload", route[0], g[0], route[0])
        carrying, item = g[0], route.pop(0)
    else:
        op("take", c.input, g[0], c.incoming)
        carrying, item = g[0], c.incoming
    for k, mach in enumerate(route):
        free = g[1] if carrying == g[0] else g[0]
        if self_unloads and k == len(route) - 1:
            op("load", mach, carrying, item)  # its catcher unloads it
            return ServiceCycle("two_grippers", _with_moves(ops))
        op("unload", mach, free, mach)
        op("load", mach, carrying, item)
        carrying, item = free, mach
    op("put", c.output, carrying, item)
    return ServiceCycle("two_grippers", _with_moves(ops))


def _with_moves(ops: list[Operation]) -> list[Operation | Move]:
    """Insert the moves between consecutive operations (none when they share equipment),
    closing the cycle from the last operation back to the first."""
    steps: list[Operation | Move] = []
    for i, o in enumerate(ops):
        steps.append(o)
        nxt = ops[(i + 1) % len(ops)]
        if nxt.equipment != o.equipment:
            steps.append(Move(o.equipment, nxt.equipment, o.holding))
    return steps


def with_durations(cycle: ServiceCycle, durations: dict[int, float]) -> ServiceCycle:
    """A copy with step ``i``'s duration set from ``durations[i]`` (s)."""
    steps = [replace(s, duration=durations.get(i, s.duration)) for i, s in enumerate(cycle.steps)]
    return ServiceCycle(cycle.scene, steps, cycle.initial)
