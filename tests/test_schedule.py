"""Interface tests of robocell.schedule: the contract, closed forms of Sethi et al. (1992),
brute force over orders, schedules, textbook scenes, limits and bad input. The
algorithms themselves are tested in crates/robocell-schedule/tests."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from robocell.errors import InputError, RobocellError
from robocell.schedule import evaluate_cycle, optimal_cycle, textbook_cycles


def additive(p: list[float], d: float = 1.0, e: float = 0.2, storage: int = 0) -> dict:
    """Sethi et al. (1992) additive cell: travel |i − j|·d, pick = place = e (storage
    positions beside M1, d/4 to the side)."""
    m = len(p)
    n = m + 2 + storage
    pos = [float(i) for i in range(m + 2)] + [1.0] * storage
    side = [0.0] * (m + 2) + [0.25 * d] * storage
    t = np.array(
        [
            [0.0 if i == j else abs(pos[i] - pos[j]) * d + side[i] + side[j] for j in range(n)]
            for i in range(n)
        ]
    )
    return dict(processing=p, travel_empty=t, travel_loaded=t, pick=[e] * n, place=[e] * n, storage=storage)


def random_cell(seed: int, m: int) -> dict:
    rng = np.random.default_rng(seed)
    n = m + 2
    empty = rng.uniform(0.5, 4.0, (n, n))
    loaded = rng.uniform(0.8, 5.0, (n, n))
    np.fill_diagonal(empty, 0.0)
    np.fill_diagonal(loaded, 0.0)
    return dict(
        processing=rng.uniform(0.0, 25.0, m),
        travel_empty=empty,
        travel_loaded=loaded,
        pick=rng.uniform(0.1, 1.0, n),
        place=rng.uniform(0.1, 1.0, n),
    )


@pytest.mark.parametrize("p1,p2", [(0.0, 0.0), (10.0, 2.0), (3.0, 12.0), (20.0, 20.0)])
def test_sethi_two_machine_closed_forms(p1: float, p2: float) -> None:
    d, e = 1.5, 0.3
    cell = additive([p1, p2], d, e)
    s1 = 6 * d + 6 * e + p1 + p2
    s2 = max(6 * e + 8 * d, p1 + 4 * e + 4 * d, p2 + 4 * e + 4 * d)
    assert evaluate_cycle((0, 1, 2), **cell).cycle_time == pytest.approx(s1, rel=1e-12)
    assert evaluate_cycle((0, 2, 1), **cell).cycle_time == pytest.approx(s2, rel=1e-12)
    r = optimal_cycle(**cell)
    assert r.exact and r.cycle_time == pytest.approx(min(s1, s2), rel=1e-12)
    assert r.ranked[0][0] <= r.ranked[-1][0]


def test_optimum_matches_brute_force_over_orders() -> None:
    for seed in range(4):
        cell = random_cell(seed, 4)
        times = sorted(
            evaluate_cycle((0, *p), **cell).cycle_time for p in itertools.permutations(range(1, 5))
        )
        r = optimal_cycle(**cell, top=5)
        assert r.exact
        assert [t for t, _ in r.ranked] == pytest.approx(times[:5], rel=1e-9)
        assert r.order[0] == 0 and sorted(r.order) == list(range(5))
        assert r.lower_bound <= r.cycle_time + 1e-9


def test_result_contract_and_schedule() -> None:
    cell = additive([12.0, 4.0, 9.0])
    r = optimal_cycle(**cell)
    assert r.operations[0] == ("unload", 0, 0)
    assert [op for op in r.operations if op[0] == "unload"][0][1] == 0
    assert r.units == 1 and r.period == pytest.approx(r.cycle_time)
    assert "one_gripper" in r.named and r.named["one_gripper"] >= r.cycle_time - 1e-9
    s = r.schedule
    assert s is not None and s.period == pytest.approx(r.cycle_time)
    ops = s.operations
    assert len(ops) == len(r.operations)
    # the robot does one thing at a time and the period closes
    for a, b in zip(ops, ops[1:], strict=False):
        assert b.start == pytest.approx(a.end + b.travel + b.wait, abs=1e-9)
    busy = sum(o.end - o.start + o.travel + o.wait for o in ops)
    assert busy == pytest.approx(s.period, rel=1e-9)
    for mach in s.machines:
        total = sum(b - a for a, b, _ in mach.intervals)
        assert total == pytest.approx(s.period, rel=1e-9)
        proc = sum(b - a for a, b, st in mach.intervals if st == "processing")
        assert proc == pytest.approx(cell["processing"][mach.station - 1], rel=1e-9)
    other = r.schedule_of((0, 1, 2, 3))
    assert other is not None and other.period == pytest.approx(evaluate_cycle((0, 1, 2, 3), **cell).period)
    assert "best cycle" in str(r)
    sec, pct = r.saving("one_gripper")
    assert sec >= -1e-9 and pct >= -1e-9


def test_textbook_cycles() -> None:
    tb = textbook_cycles(3, grippers=2, storage=1)
    assert set(tb) == {"one_gripper", "one_gripper_storage", "two_grippers"}
    one = tb["one_gripper"]
    assert [s for a, s, _ in one if a == "unload"] == [0, 3, 2, 1]
    assert ("load", 5, 0) in tb["one_gripper_storage"]
    two = tb["two_grippers"]
    assert two[0] == ("unload", 0, 0) and two[-1][0:2] == ("load", 4)
    assert set(textbook_cycles(2)) == {"one_gripper"}


def test_two_grippers_beat_one_and_are_named() -> None:
    cell = additive([30.0, 30.0], 1.0, 0.3)
    one = optimal_cycle(**cell)
    two = optimal_cycle(**cell, grippers=2, swap=0.2)
    assert two.exact and two.cycle_time < one.cycle_time - 1.0
    assert set(two.named) == {"one_gripper", "two_grippers"}
    assert any(g == 1 for _, _, g in two.operations)
    ev = evaluate_cycle(textbook_cycles(2, grippers=2)["two_grippers"], **cell, grippers=2, swap=0.2)
    assert ev.feasible and ev.cycle_time == pytest.approx(two.named["two_grippers"])


def test_storage_helps() -> None:
    cell = additive([30.0], 2.0, 0.5, storage=1)
    r = optimal_cycle(**cell)
    plain = evaluate_cycle((0, 1), **cell)
    assert r.exact and r.cycle_time < plain.cycle_time - 1.0
    assert any(s == 3 for _, s, _ in r.operations)
    assert r.named["one_gripper_storage"] >= r.cycle_time - 1e-9


def test_no_wait_infeasible_order_has_reason() -> None:
    cell = additive([2.0, 10.0])
    ev = evaluate_cycle((0, 2, 1), **cell, no_wait=[True, False])
    assert not ev.feasible and "M1" in (ev.reason or "") and math.isinf(ev.cycle_time)
    assert ev.schedule is None
    r = optimal_cycle(**cell, no_wait=[True, False])
    assert r.order == (0, 1, 2) and len(r.ranked) == 1


def test_two_unit_not_reported_on_additive_cell() -> None:
    r = optimal_cycle(**additive([8.0, 3.0, 6.0]), k=2)
    assert r.exact and all(len(o) == 4 for _, o in r.ranked)


def test_limits_give_inexact_with_reason() -> None:
    r = optimal_cycle(**random_cell(1, 8), max_nodes=40, top=2)
    assert not r.exact and r.reason and "node limit" in r.reason
    assert r.cycle_time >= r.lower_bound and r.gap >= 0.0


def test_impossible_operations_are_infeasible_not_errors() -> None:
    cell = additive([1.0, 1.0])
    ev = evaluate_cycle([("unload", 0, 0), ("load", 2, 0), ("unload", 2, 0), ("load", 3, 0)], **cell)
    assert not ev.feasible and ev.reason


@pytest.mark.parametrize(
    "change,name",
    [
        (dict(processing=[]), "processing"),
        (dict(processing=[1.0, float("nan")]), "processing"),
        (dict(processing=[1.0, -2.0]), "processing"),
        (dict(travel_empty=np.zeros((3, 4))), "travel_empty"),
        (dict(travel_empty=np.zeros(4)), "travel_empty"),
        (dict(travel_loaded=[1.0, 1.0]), "travel_loaded"),
        (dict(travel_loaded=np.full((4, 4), np.inf)), "travel_loaded"),
        (dict(pick=[0.1] * 3), "pick"),
        (dict(place=[0.1, 0.1, -0.1, 0.1]), "place"),
        (dict(no_wait=[True]), "no_wait"),
        (dict(grippers=3), "grippers"),
        (dict(k=3), "k"),
        (dict(top=0), "top"),
        (dict(swap=float("nan")), "swap"),
        (dict(max_seconds=0.0), "max_seconds"),
    ],
)
def test_bad_input_names_the_argument(change: dict, name: str) -> None:
    cell = dict(additive([3.0, 4.0]), **change)
    with pytest.raises(InputError) as err:
        optimal_cycle(**cell)
    assert isinstance(err.value, ValueError) and isinstance(err.value, RobocellError)
    assert name in str(err.value)


@pytest.mark.parametrize(
    "cycle,needle",
    [
        ((0, 1), "order"),
        ((0, 1, 1), "order"),
        ((0, 1, 5), "order"),
        ([("jump", 0, 0)], "operations"),
        ([("unload", 9, 0)], "operations"),
        ([("unload", 0, 1)], "gripper"),
    ],
)
def test_bad_cycle_names_it(cycle: tuple, needle: str) -> None:
    with pytest.raises(InputError, match=needle):
        evaluate_cycle(cycle, **additive([3.0, 4.0]))


def test_textbook_bad_m() -> None:
    with pytest.raises(InputError):
        textbook_cycles(0)
