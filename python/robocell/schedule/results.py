"""Typed results of the scheduling core (:mod:`robocell.schedule`).

Times are seconds. Stations: 0 = input, 1 … m = machines in process order, m + 1 =
output, m + 2 … = storage positions. An operation is ``(action, station, gripper)``
with action ``"unload"`` (take the station's part) or ``"load"`` (put it down). An
order lists the activities of one cycle (A_i = take the part from station i to
i + 1), A_0 first.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

Operation = tuple[str, int, int]
"""``(action, station, gripper)``: ``("unload", 2, 0)`` takes M2's part with gripper 0."""


@dataclass(frozen=True)
class OperationTime:
    """One robot operation in the steady-state period: ``start``/``end`` (s, in [0, T)),
    the ``travel`` from the previous operation (including a gripper switch) and the
    robot's ``wait`` before it starts."""

    action: str
    station: int
    gripper: int
    start: float
    end: float
    travel: float
    wait: float


@dataclass(frozen=True)
class MachineTimeline:
    """A machine's period: ``intervals`` ``(start, end, state)`` covering [0, T) with
    state ``loading``, ``processing``, ``blocked`` (finished part waits for the robot),
    ``unloading`` or ``idle``; ``utilization`` = processing time / T."""

    station: int
    utilization: float
    intervals: tuple[tuple[float, float, str], ...]


@dataclass(frozen=True)
class Schedule:
    """One steady-state period of a cycle (enough to draw a Gantt chart): the robot's
    operations with start/end/travel/wait, the total robot wait, each machine's states."""

    period: float
    units: int
    robot_wait: float
    operations: tuple[OperationTime, ...]
    machines: tuple[MachineTimeline, ...]

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Schedule:
        return Schedule(
            period=d["period"],
            units=d["units"],
            robot_wait=d["robot_wait"],
            operations=tuple(OperationTime(**o) for o in d["operations"]),
            machines=tuple(
                MachineTimeline(
                    station=m["station"],
                    utilization=m["utilization"],
                    intervals=tuple((a, b, s) for a, b, s in m["intervals"]),
                )
                for m in d["machines"]
            ),
        )


def _ops(raw: list[list[Any]]) -> tuple[Operation, ...]:
    return tuple((str(a), int(s), int(g)) for a, s, g in raw)


@dataclass(frozen=True)
class Evaluation:
    """A cycle evaluated: ``cycle_time`` per part (= ``period`` / ``units``, ∞ when
    infeasible), whether it is ``feasible`` and the ``reason`` when not, the operations
    on the cycle that sets the period (``critical``, indices into ``operations``) and
    the steady-state ``schedule``."""

    feasible: bool
    reason: str | None
    cycle_time: float
    period: float
    units: int
    order: tuple[int, ...]
    operations: tuple[Operation, ...]
    critical: tuple[int, ...]
    schedule: Schedule | None

    @staticmethod
    def from_dict(d: dict[str, Any]) -> Evaluation:
        sched = d.get("schedule")
        return Evaluation(
            feasible=d["feasible"],
            reason=d["reason"],
            cycle_time=math.inf if d["cycle_time"] is None else d["cycle_time"],
            period=math.inf if d["period"] is None else d["period"],
            units=d["units"],
            order=tuple(d["order"]),
            operations=_ops(d["operations"]),
            critical=tuple(d["critical"]),
            schedule=None if sched is None else Schedule.from_dict(sched),
        )


@dataclass(frozen=True)
class RankedCycle:
    """One of the best cycles: cycle time per part, period, units, order, operations."""

    cycle_time: float
    period: float
    units: int
    order: tuple[int, ...]
    operations: tuple[Operation, ...]


@dataclass(frozen=True)
class CycleResult:
    """The best service order of a cell and how sure the search is of it.

    ``cycle_time`` is the steady-state time per part (s) of the best cycle (its
    ``period`` over its ``units``); ``order`` and ``operations`` describe it (the
    operations are the truth for two-gripper and storage cycles). ``ranked`` holds the
    best ``top`` cycles as ``(cycle_time, order)`` pairs, ascending, and
    ``ranked_cycles`` the same with operations. ``lower_bound`` is a valid bound on
    every cycle searched (the optimum itself when ``exact``); ``gap`` = (cycle_time −
    lower_bound) / lower_bound; ``reason`` says why the result is not exact (which
    search stopped at which limit). ``named`` maps the textbook scenes the cell can run
    to their cycle times (``named_cycles`` to their evaluations). ``schedule`` is the
    best cycle's steady-state period; :meth:`schedule_of` gives any other cycle's.
    """

    cycle_time: float
    period: float
    units: int
    order: tuple[int, ...]
    operations: tuple[Operation, ...]
    ranked: tuple[tuple[float, tuple[int, ...]], ...]
    ranked_cycles: tuple[RankedCycle, ...]
    lower_bound: float
    exact: bool
    reason: str | None
    gap: float
    method: str
    nodes: int
    seconds: float
    named: dict[str, float]
    named_cycles: dict[str, Evaluation]
    schedule: Schedule | None
    _evaluate: Callable[[Any], Evaluation] = field(repr=False, compare=False)

    def schedule_of(self, cycle: Any) -> Schedule | None:
        """The steady-state period of another cycle of the same cell: an activity order
        (ints) or operations; ``None`` if that cycle is infeasible."""
        return self._evaluate(cycle).schedule

    def saving(self, name: str) -> tuple[float, float]:
        """What the best cycle saves against the named scene: (seconds, per cent)."""
        t = self.named[name]
        return t - self.cycle_time, 100.0 * (t - self.cycle_time) / t

    def __str__(self) -> str:
        named = ", ".join(f"{k} {v:.3f} s" for k, v in self.named.items())
        exact = "exact" if self.exact else f"not exact: {self.reason}"
        return (
            f"best cycle {self.cycle_time:.3f} s/part, order {self.order} ({exact}; "
            f"lower bound {self.lower_bound:.3f} s); textbook scenes: {named}"
        )


def ranked_from(raw: list[dict[str, Any]]) -> tuple[RankedCycle, ...]:
    return tuple(
        RankedCycle(
            cycle_time=r["cycle_time"],
            period=r["period"],
            units=r["units"],
            order=tuple(r["order"]),
            operations=_ops(r["operations"]),
        )
        for r in raw
    )


__all__ = [
    "Operation",
    "OperationTime",
    "MachineTimeline",
    "Schedule",
    "Evaluation",
    "RankedCycle",
    "CycleResult",
]
