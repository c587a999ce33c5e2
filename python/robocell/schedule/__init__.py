"""The robot's service order in a flow-shop robotic cell: steady-state cycle time of any
cycle and the best cycle (robotic-cell scheduling: Sethi, Sriskandarajah, Sorger,
Blazewicz & Kubiak 1992; Crama & van de Klundert 1997; Dawande, Geismar, Sethi &
Sriskandarajah, *Throughput Optimization in Robotic Cells*, 2007; Brauner 2008).

Stations: 0 = input, 1 … m = machines in process order, m + 1 = output, m + 2 … m + 1 +
storage = storage positions (each holds one part of any stage). One robot with one or
two grippers. Activity A_i = take the part from station i, carry it to i + 1, place it.
All times are seconds. Pure computation in Rust; searches release the GIL.

>>> import numpy as np
>>> from robocell.schedule import optimal_cycle
>>> d, e = 1.0, 0.2                                    # additive cell: |i − j|·d, pick = place = e
>>> T = np.abs(np.subtract.outer(np.arange(4), np.arange(4))) * d
>>> r = optimal_cycle([10.0, 2.0], T, [d, d, d], [e] * 4, [e] * 4)
>>> r.order, round(r.cycle_time, 6), r.exact
((0, 2, 1), 14.8, True)

See docs/schedule.md for the model, the evaluation and the searches.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

import numpy as np

from robocell import _native
from robocell.errors import InputError
from robocell.schedule.results import (
    CycleResult,
    Evaluation,
    MachineTimeline,
    Operation,
    OperationTime,
    RankedCycle,
    Schedule,
    ranked_from,
)


def _array(name: str, x: Any, ndims: tuple[int, ...], dtype: type = float) -> np.ndarray:
    try:
        a: np.ndarray = np.asarray(x, dtype=dtype)
    except (TypeError, ValueError) as err:
        raise InputError(f"{name}: not an array of numbers ({err})") from None
    if a.ndim not in ndims:
        want = " or ".join(f"{n}-D" for n in ndims)
        raise InputError(f"{name}: expected a {want} array, got shape {a.shape}")
    return a


def _cell_args(
    processing: Any,
    travel_empty: Any,
    travel_loaded: Any,
    pick: Any,
    place: Any,
    no_wait: Any,
) -> dict[str, Any]:
    nw = None if no_wait is None else [bool(b) for b in _array("no_wait", no_wait, (1,), bool)]
    return {
        "processing": _array("processing", processing, (1,)).tolist(),
        "travel_empty": _array("travel_empty", travel_empty, (2,)).tolist(),
        "travel_loaded": _array("travel_loaded", travel_loaded, (1, 2)).tolist(),
        "pick": _array("pick", pick, (1,)).tolist(),
        "place": _array("place", place, (1,)).tolist(),
        "no_wait": nw,
    }


def _cycle_args(cycle: Any) -> tuple[list[int] | None, list[tuple[str, int, int]] | None]:
    items = list(cycle)
    if items and all(isinstance(x, (int, np.integer)) for x in items):
        return [int(x) for x in items], None
    try:
        return None, [(str(a), int(s), int(g)) for a, s, g in items]
    except (TypeError, ValueError):
        raise InputError(
            "cycle: expected an activity order (ints) or operations (action, station, gripper)"
        ) from None


def evaluate_cycle(
    cycle: Sequence[int] | Sequence[Operation],
    processing: Any,
    travel_empty: Any,
    travel_loaded: Any,
    pick: Any,
    place: Any,
    grippers: int = 1,
    storage: int = 0,
    no_wait: Sequence[bool] | None = None,
    swap: float = 0.0,
) -> Evaluation:
    """Steady-state cycle time and schedule of one cycle of a cell.

    ``cycle`` is an activity order (ints, each activity 0 … m exactly k times: a
    one-gripper k-unit cycle) or a sequence of operations ``(action, station,
    gripper)``. The cell arguments are those of :func:`optimal_cycle`. A cycle that
    cannot run (a load onto a full machine, a no-wait machine the robot cannot serve in
    time) gives ``feasible = False`` with the ``reason``; malformed input raises
    :class:`~robocell.errors.InputError` (a ``ValueError``) naming the argument.
    """
    order, ops = _cycle_args(cycle)
    args = _cell_args(processing, travel_empty, travel_loaded, pick, place, no_wait)
    raw = _native.schedule_evaluate(order, ops, grippers=grippers, storage=storage, swap=swap, **args)
    return Evaluation.from_dict(json.loads(raw))


def optimal_cycle(
    processing: Any,
    travel_empty: Any,
    travel_loaded: Any,
    pick: Any,
    place: Any,
    grippers: int = 1,
    storage: int = 0,
    k: int = 1,
    top: int = 10,
    no_wait: Sequence[bool] | None = None,
    swap: float = 0.0,
    max_seconds: float = 60.0,
    max_nodes: int = 50_000_000,
    seed: int = 0,
) -> CycleResult:
    """The best robot service cycle of a flow-shop cell.

    Parameters (times in s):
        processing: (m,) processing time of machines 1 … m.
        travel_empty: (n, n) empty robot travel from station i to j, n = m + 2 + storage.
        travel_loaded: (m + 1,) loaded travel i → i + 1, or (n, n) loaded travel between
            any pair (with only the vector, other loaded moves take ``travel_empty``).
        pick, place: (n,) pick and place time at each station.
        grippers: 1 or 2 (two grippers: unload and load one machine in one visit).
        storage: number of storage positions (rows/columns m + 2 … of the matrices).
        k: 1, or 2 to also search 2-unit cycles (reported only where they beat every
            1-unit cycle; ``cycle_time`` is then per part).
        top: how many cycles to rank.
        no_wait: (m,) True where the part must leave the machine on completion;
            default free pickup everywhere.
        swap: gripper switch time θ at a station (two grippers).
        max_seconds, max_nodes: limits of the whole search; when one stops it the
            result has ``exact = False`` and the ``reason``.
        seed: seed of the local search (m > 10, or after a limit).

    Returns a :class:`CycleResult`: ``cycle_time``, ``order``, ``operations``,
    ``ranked``, ``lower_bound``, ``exact``/``reason``/``gap``, ``named`` (the textbook
    scenes beside the optimum), ``schedule``.
    """
    args = _cell_args(processing, travel_empty, travel_loaded, pick, place, no_wait)
    cell = dict(args, grippers=grippers, storage=storage, swap=swap)
    raw = json.loads(
        _native.schedule_optimal(
            k=k, top=top, max_seconds=max_seconds, max_nodes=max_nodes, seed=seed, **cell
        )
    )
    return _result(raw, cell)


def _result(raw: dict[str, Any], cell: dict[str, Any]) -> CycleResult:
    def evaluate(cycle: Any) -> Evaluation:
        order, ops = _cycle_args(cycle)
        return Evaluation.from_dict(json.loads(_native.schedule_evaluate(order, ops, **cell)))

    ranked = ranked_from(raw["ranked"])
    best = ranked[0] if ranked else None
    named_cycles = {n: Evaluation.from_dict(v) for n, v in raw["named"].items()}
    best_eval = raw["best"]
    lb = raw["lower_bound"]
    ct = best.cycle_time if best else float("inf")
    return CycleResult(
        cycle_time=ct,
        period=best.period if best else float("inf"),
        units=best.units if best else 0,
        order=best.order if best else (),
        operations=best.operations if best else (),
        ranked=tuple((r.cycle_time, r.order) for r in ranked),
        ranked_cycles=ranked,
        lower_bound=lb,
        exact=raw["exact"],
        reason=raw["reason"],
        gap=(ct - lb) / lb if lb > 0 else 0.0,
        method=raw["method"],
        nodes=raw["nodes"],
        seconds=raw["seconds"],
        named={n: e.cycle_time for n, e in named_cycles.items()},
        named_cycles=named_cycles,
        schedule=None if not best_eval else Evaluation.from_dict(best_eval).schedule,
        _evaluate=evaluate,
    )


def textbook_cycles(m: int, grippers: int = 1, storage: int = 0) -> dict[str, tuple[Operation, ...]]:
    """The textbook's service scenes a cell of m machines can run, as operations:
    ``one_gripper`` (reverse process order starting by unloading the last machine:
    order (0, m, m − 1, …, 1)), ``one_gripper_storage`` (storage ≥ 1: the next blank is
    fetched to storage m + 2 next to M1 while M1 works) and ``two_grippers`` (grippers
    = 2: at each machine unload with the free gripper, switch, load the carried part)."""
    return {
        name: tuple((a, s, g) for a, s, g in ops)
        for name, ops in _native.schedule_textbook(m, grippers, storage)
    }


__all__ = [
    "optimal_cycle",
    "evaluate_cycle",
    "textbook_cycles",
    "CycleResult",
    "Evaluation",
    "RankedCycle",
    "Schedule",
    "OperationTime",
    "MachineTimeline",
    "Operation",
]
