"""Joint turns chosen around the whole cycle (robocell.cell.turns): the closing property,
optimality against brute force, limits forcing the long way, and the demo cell."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell.cell import parse_cell, plan_cell
from robocell.cell.description import load_cell
from robocell.cell.planner import plan_cycle
from robocell.cell.run import _base_cycle
from robocell.cell.turns import JointLimits, Visit, choose_turns, cruise_cost, joint_equivalents

ROOT = Path(__file__).resolve().parents[1]
CELLS = ROOT / "examples/cells"
DEMO = CELLS / "two_machine_cell.yaml"
D = np.radians


def _limits(qlim_deg: list[tuple[float, float]], v: float = 1.0, a: float = 2.0) -> JointLimits:
    n = len(qlim_deg)
    return JointLimits(D(np.array(qlim_deg, float)), np.ones(n, bool), np.full(n, v), np.full(n, a))


def _visit(name: str, deg: list[float]) -> Visit:
    q = D(np.array(deg, float))
    return Visit(name, q, q.copy())


def _brute_force(visits: list[Visit], lim: JointLimits, criterion: str) -> float:
    """The least closed-cycle cost over every combination of every visit's equivalents."""
    per_visit = [list(itertools.product(*joint_equivalents(v, lim))) for v in visits]
    best = np.inf
    for combo in itertools.product(*per_visit):
        q = [v.approach + np.array(o) for v, o in zip(visits, combo, strict=True)]
        cost = sum(float(cruise_cost(q[(i + 1) % len(q)] - q[i], criterion, lim)) for i in range(len(q)))
        best = min(best, cost)
    return best


def test_the_short_way_across_a_joint_limit_takes_the_long_way_and_says_why():
    lim = _limits([(-170, 170)])
    visits = [_visit("A", [160]), _visit("B", [-160])]
    plan = choose_turns(visits, lim)
    qa, _ = plan.visit_q(visits, 0)
    qb, _ = plan.visit_q(visits, 1)
    assert np.degrees(qb - qa) == pytest.approx([-320.0])  # 40° the short way would cross ±180°
    assert any(
        "A→B: joint 1 turns -320.0° the long way round" in n and "leaves the joint's limits" in n
        for n in plan.notes
    )


def test_with_room_the_short_way_is_taken_and_the_cycle_closes():
    lim = _limits([(-360, 360)])
    visits = [_visit("A", [160]), _visit("B", [-160])]
    plan = choose_turns(visits, lim)
    d = [np.degrees(plan.visit_q(visits, (i + 1) % 2)[0] - plan.visit_q(visits, i)[0])[0] for i in range(2)]
    assert sorted(np.abs(d)) == pytest.approx([40.0, 40.0])
    assert sum(d) == pytest.approx(0.0)
    assert not plan.notes


def test_a_winding_cycle_is_said_not_chosen():
    # three stations 120° apart: the nearest way everywhere winds the joint a turn per cycle
    lim = _limits([(-360, 360)])
    visits = [_visit("A", [0]), _visit("B", [120]), _visit("C", [-120])]
    plan = choose_turns(visits, lim)
    turns = [plan.visit_q(visits, (i + 1) % 3)[0][0] - plan.visit_q(visits, i)[0][0] for i in range(3)]
    assert sum(turns) == pytest.approx(0.0)
    assert plan.winding[0] != 0 and plan.nearest_cost < plan.cost
    assert any("winds joint 1 by" in n and "kept closed" in n for n in plan.notes)


@settings(max_examples=40, deadline=None)
@given(
    st.integers(2, 4),
    st.integers(1, 3),
    st.sampled_from(["duration", "joint_travel"]),
    st.integers(0, 2**32 - 1),
)
def test_the_choice_is_the_brute_force_optimum_on_random_cycles(n_visits, dof, criterion, seed):
    rng = np.random.default_rng(seed)
    span = rng.uniform(190, 400, dof)
    lim = JointLimits(
        D(np.stack([-span, span], axis=1)),
        np.ones(dof, bool),
        rng.uniform(0.5, 3, dof),
        rng.uniform(1, 8, dof),
    )
    visits = [_visit(f"S{i}", list(rng.uniform(-180, 180, dof))) for i in range(n_visits)]
    plan = choose_turns(visits, lim, criterion)
    assert plan.exact
    assert plan.cost == pytest.approx(_brute_force(visits, lim, criterion), rel=1e-9, abs=1e-9)
    for i, v in enumerate(visits):  # every chosen value inside the limits, a whole turn away
        q, _ = plan.visit_q(visits, i)
        assert np.all(q >= lim.qlim[:, 0] - 1e-12) and np.all(q <= lim.qlim[:, 1] + 1e-12)
        k = (q - v.approach) / (2 * np.pi)
        assert np.allclose(k, np.round(k))


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_continuous_joints_use_the_bounded_search_and_stay_closed(seed):
    rng = np.random.default_rng(seed)
    dof = 6
    lim = JointLimits(
        np.full((dof, 2), [-np.inf, np.inf]),
        np.ones(dof, bool),
        rng.uniform(0.5, 3, dof),
        rng.uniform(1, 8, dof),
    )
    visits = [_visit(f"S{i}", list(rng.uniform(-180, 180, dof))) for i in range(4)]
    plan = choose_turns(visits, lim)
    assert not plan.exact  # 3⁶ equivalents per visit: one joint at a time
    # never worse than taking the IK's values as they are, and closed by construction
    raw = sum(
        float(cruise_cost(visits[(i + 1) % 4].approach - visits[i].approach, "duration", lim))
        for i in range(4)
    )
    assert plan.cost <= raw + 1e-9


@pytest.fixture(scope="module")
def demo_cycle():
    lc = load_cell(DEMO)
    return lc, _base_cycle(lc, "one_gripper")


def _base_travel_deg(plan) -> float:
    return float(sum(abs(np.degrees(pm.turn[0])) for pm in plan.moves))


def test_demo_closes_with_808_degrees_of_base_travel_and_is_no_slower_than_the_ik_values(demo_cycle):
    lc, cycle = demo_cycle
    chosen = plan_cycle(lc, cycle, branch=7)  # the posture's branch, as the cell was timed before
    as_ik = plan_cycle(lc, cycle, branch=7, turns="ik")
    assert _base_travel_deg(as_ik) == pytest.approx(994, abs=1.0)  # two long ways where wrapping put them
    assert _base_travel_deg(chosen) == pytest.approx(808, abs=1.0)
    total = sum(pm.turn for pm in chosen.moves)
    assert np.allclose(total, 0.0, atol=1e-9)  # after one cycle every joint is back
    assert sum(pm.duration for pm in chosen.moves) < sum(pm.duration for pm in as_ik.moves)


def test_every_example_cell_closes_its_cycle():
    for path in sorted(CELLS.glob("*.yaml")):
        res = plan_cell(path)
        for r in [res] if hasattr(res, "plan") else res.results:
            if r.plan.failures:
                continue
            total = sum(pm.turn for pm in r.plan.moves)
            assert np.allclose(total, 0.0, atol=1e-9), path.name


def test_a_limited_base_joint_takes_the_long_way_in_the_demo(tmp_path):
    robot = (ROOT / "python/robocell/models/ur5.yaml").read_text()
    robot = robot.replace("limits: [-360, 360]", "limits: [-170, 170]", 1)
    robot = robot.replace("  qr: [180, 0, 0, 0, 90, 0]\n", "")  # RTB's qr turns joint 1 by 180°
    (tmp_path / "ur5_170.yaml").write_text(robot)
    text = DEMO.read_text().replace("model: ur5", "model: ur5_170.yaml")
    res = plan_cell(parse_cell(text, str(tmp_path / "cell.yaml"), tmp_path))
    long = [n for n in res.plan.notes if "TO2→H2: joint 1" in n]
    assert long and "leaves the joint's limits [-170°, 170°]" in long[0]
    [move] = [pm for pm in res.plan.moves if pm.move.source == "TO2" and pm.move.target == "H2"]
    assert abs(np.degrees(move.turn[0])) > 180  # the long way, forced
    for pm in res.plan.moves:
        assert np.all(np.abs(np.degrees([p.q[0] for p in pm.points])) <= 170 + 1e-9)


def test_each_move_turn_is_in_result_json(demo_cycle, tmp_path):
    res = plan_cell(DEMO)
    data = json.loads(json.dumps(res.to_dict()))
    for m, pm in zip(data["moves"], res.plan.moves, strict=True):
        assert m["turn"] == pytest.approx(list(pm.turn))


def test_straight_departures_follow_the_chosen_turns_without_jumps():
    res = plan_cell(DEMO)
    seen = 0
    for pm in res.plan.moves:
        for v in pm.variants:
            if not v.label.startswith("straight"):
                continue
            seen += 1
            # the tracked segments start and end at the move's points with their turns
            assert np.allclose(v.q[0], pm.points[0].q, atol=1e-6)
            assert np.allclose(v.q[-1], pm.points[3].q, atol=1e-4)
            steps = np.abs(np.diff(v.q, axis=0)).max()
            assert steps < 1.0, (pm.move.label, steps)  # no 2π (or π) jump anywhere along it
    assert seen == len(res.plan.moves)
