"""IK branches as variants of the whole cycle and entry sides by the cell's criterion
(textbook §12.2 variants; robocell.cell.branches)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell.cell import parse_cell, plan_cell
from robocell.cell.branches import rest_to_rest_time, solve_on_branch
from robocell.cell.description import load_cell
from robocell.cell.planner import plan_cycle, step_durations
from robocell.cell.report import render_html
from robocell.cell.scenes import service_cycle, with_durations
from robocell.cell.timing import time_cycle

CELLS = Path(__file__).resolve().parents[1] / "examples/cells"
DEMO = CELLS / "two_machine_cell.yaml"


def _bang_bang_time(d: float, v: float, a: float) -> float:
    """Least rest-to-rest time of one joint, derived the other way round from the closed
    form under test: the farthest a joint can go from rest to rest in time T is a·T²/4
    (accelerate half the time, brake the other half) while T ≤ 2v/a, else v·(T − v/a);
    the least time is the T where that reaches d (bisection)."""

    def reach(T: float) -> float:
        return a * T * T / 4 if T <= 2 * v / a else v * (T - v / a)

    lo, hi = 0.0, 1.0
    while reach(hi) < d:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if reach(mid) < d else (lo, mid)
    return hi


@settings(max_examples=25, deadline=None)
@given(
    st.floats(0.01, 3.0),
    st.floats(0.2, 3.0),
    st.floats(0.5, 10.0),
)
def test_rest_to_rest_time_matches_a_numerical_bang_bang(d, v, a):
    t = rest_to_rest_time(np.array([d]), np.array([v]), np.array([a]))
    assert t == pytest.approx(_bang_bang_time(d, v, a), rel=1e-9)


def test_rest_to_rest_time_is_the_slowest_joint():
    v, a = np.array([1.0, 2.0]), np.array([4.0, 4.0])
    # joint 0: 0.1 rad < v²/a = 0.25 → triangle 2√(0.1/4); joint 1: 2 rad ≥ 1 → 2/2 + 2/4
    assert rest_to_rest_time(np.array([0.1, 2.0]), v, a) == pytest.approx(1.5)
    assert rest_to_rest_time(np.array([0.1, 0.0]), v, a) == pytest.approx(2 * np.sqrt(0.025))


@pytest.fixture(scope="module")
def demo():
    return plan_cell(DEMO)


def test_every_reachable_branch_is_one_branch_around_the_cycle(demo):
    robot = demo.plan.robot
    branches = demo.plan.branches
    assert len(branches) == 8  # UR-type closed form: shoulder × elbow × wrist
    reachable = [b for b in branches if b.reachable]
    assert reachable and any(not b.reachable and b.reason for b in branches)
    points = [
        (eq, kind, getattr(st_, kind))
        for eq, st_ in demo.plan.stations.items()
        for kind in ("approach", "part")
    ]
    for b in reachable:
        q, why = solve_on_branch(robot, points, b.branch, np.zeros(robot.n))
        assert why is None
        for (eq, kind, pose), qq in zip(points, (q[(e, k)] for e, k, _ in points), strict=True):
            assert np.linalg.norm(robot.fkine(qq)[:3, 3] - pose[:3, 3]) < 1e-5
            on = robot.ikine_a(pose).branch(b.branch)
            wrapped = np.angle(np.exp(1j * (qq - on)))  # equal up to 2π per revolute joint
            assert np.allclose(wrapped, 0, atol=1e-6), (eq, kind, b.branch)


@pytest.fixture(scope="module")
def posture():
    text = DEMO.read_text().replace(
        "  default_acceleration: 8 ", "  branch: posture\n  default_acceleration: 8 "
    )
    assert "branch: posture" in text
    return plan_cell(parse_cell(text, "posture.yaml", DEMO.parent))


def test_branch_posture_keeps_the_posture_branch_and_names_the_better_one(posture):
    chosen = [b for b in posture.plan.branches if b.chosen]
    assert len(chosen) == 1 and chosen[0].preferred
    best = min(
        (b for b in posture.plan.branches if b.reachable), key=lambda b: b.metrics["duration_estimate"]
    )
    if best.branch != chosen[0].branch:
        assert any(n.startswith("IK branches:") and best.label in n for n in posture.plan.notes)


def test_best_branch_is_the_default_and_is_best_by_the_planned_cycle(demo, posture):
    """The branches within 10 % of the best estimate are candidates: each is planned in full
    or ruled out by a lower bound no shorter than the kept plan; the kept one has the
    shortest planned cycle, and no note is left that the file could have avoided."""
    assert demo.ok
    planned = {
        b.branch: b.metrics["planned_cycle_time"]
        for b in demo.plan.branches
        if "planned_cycle_time" in b.metrics
    }
    bounds = {
        b.branch: b.metrics["cycle_time_bound"] for b in demo.plan.branches if "cycle_time_bound" in b.metrics
    }
    assert len(planned) + len(bounds) >= 2 and not set(planned) & set(bounds)
    [chosen] = [b.branch for b in demo.plan.branches if b.chosen]
    assert planned[chosen] == pytest.approx(min(planned.values()))
    assert all(t >= planned[chosen] * (1 - 1e-9) for t in bounds.values())
    assert demo.timing.cycle_time == pytest.approx(planned[chosen])
    robot = demo.plan.robot
    for pm in demo.plan.moves:
        for p in pm.points:  # every planned point lies on the chosen branch
            on = robot.ikine_a(p.pose).branch(chosen)
            assert on is not None and np.allclose(np.angle(np.exp(1j * (p.q - on))), 0, atol=1e-6)
    assert demo.timing.cycle_time <= posture.timing.cycle_time + 1e-9
    assert not any(n.startswith("IK branches:") for n in demo.plan.notes)
    assert any(n.startswith("IK branches:") for n in demo.plan.info)


def test_entry_sides_are_compared_by_the_criterion():
    lathe = (CELLS / "lathe_cell.yaml").read_text()
    by_time = plan_cell(parse_cell(lathe, "lathe.yaml", CELLS))
    notes = [n for n in by_time.plan.notes if n.startswith("L:")]
    assert notes and "s from the previous point" in notes[0]
    travel = lathe + "criterion: joint_travel\n"
    by_travel = plan_cell(parse_cell(travel, "lathe.yaml", CELLS))
    notes = [n for n in by_travel.plan.notes if n.startswith("L:")]
    assert notes and "joint travel" in notes[0]


def test_report_shows_the_branch_comparison(demo):
    page = render_html(demo.to_dict())
    assert "IK branches around the cycle" in page
    assert page.count("(posture)") == 1


def test_a_posture_whose_branch_misses_points_reports_the_flip():
    # posture with the wrist flipped the other way: branch 3, on which TO1 and TO2 have no
    # solution inside the limits — those points are solved on another branch, and said so
    text = DEMO.read_text().replace(
        "posture: [0, -90, 90, -90, -90, 0]", "posture: [0, -90, 90, -90, 90, 0]\n  branch: posture"
    )
    res = plan_cell(parse_cell(text, "flip.yaml", DEMO.parent))
    flips = [n for n in res.plan.notes if n.startswith("branch flip")]
    assert flips and all("branch 3" in n for n in flips)
    assert {n.split(" of ")[1].split(" ")[0] for n in flips} >= {"TO1"}
    reachable = {b.branch: b.reachable for b in res.plan.branches}
    assert reachable[3] is False
    assert "Planner notes" in render_html(res.to_dict())


def test_a_branch_bound_is_below_its_planned_cycle_time(demo):
    """The lower bound that rules a branch out is one: each ruled-out branch, planned in
    full independently, takes at least its bound and no less than the kept branch."""
    lc = load_cell(DEMO)
    cycle = service_cycle(lc.cell, demo.scene)
    kept = demo.timing.cycle_time
    ruled_out = {
        b.branch: b.metrics["cycle_time_bound"] for b in demo.plan.branches if "cycle_time_bound" in b.metrics
    }
    assert ruled_out
    for branch, bound in ruled_out.items():
        p = plan_cycle(lc, cycle, branch, branches=demo.plan.branches)
        t = time_cycle(lc.cell, with_durations(cycle, step_durations(lc, p))).cycle_time
        assert t >= bound * (1 - 1e-9) and t >= kept * (1 - 1e-9)
