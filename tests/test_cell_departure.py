"""``motion.departure``: ``spline`` (default) compares the straight departure/approach
with the splines by the criterion; ``straight`` makes every move the straight variant
(§15 approach (3): the gripper leaves and enters along the approach direction), slowed
in time where the joints could not follow the cartesian law, and the splines are shown
beside it as not straight."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from robocell.cell import load_cell, plan_cell, service_cycle
from robocell.cell.planner import _slowed, move_duration_bound, plan_cycle, within_limits

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "examples" / "cells" / "two_machine_cell.yaml"
STRAIGHT = "straight departure/approach"


@pytest.fixture(scope="module")
def straight_demo(tmp_path_factory):
    text = DEMO.read_text(encoding="utf-8")
    assert "departure: spline" in text
    path = tmp_path_factory.mktemp("departure") / "two_machine_straight.yaml"
    path.write_text(text.replace("departure: spline", "departure: straight"), encoding="utf-8")
    return path


def test_straight_departure_makes_every_move_straight(straight_demo):
    d = plan_cell(straight_demo).to_dict()
    assert d["failures"] == []
    spline_cycle = plan_cell(DEMO).to_dict()["timing"]["cycle_time"]
    for m in d["moves"]:
        chosen = [v for v in m["variants"] if v["chosen"]]
        assert [v["label"] for v in chosen] == [STRAIGHT]
        others = [v for v in m["variants"] if not v["chosen"]]
        why = "not straight: motion.departure: straight"
        assert others and all(v["rejected"].startswith(why) for v in others)
    # the splines are faster on this cell (what the default compares and chooses)
    assert d["timing"]["cycle_time"] > spline_cycle


def test_straight_moves_stay_within_the_joint_limits(straight_demo):
    lc = load_cell(straight_demo)
    plan = plan_cycle(lc, service_cycle(lc.cell, lc.cell.scene))
    for pm in plan.moves:
        assert pm.chosen is not None and pm.chosen.label == STRAIGHT and pm.forced_by
        assert within_limits(pm.chosen, plan.robot, plan.vmax, plan.amax)
        assert pm.violations == []


def test_the_bound_of_a_forced_straight_move_is_its_duration(straight_demo):
    lc = load_cell(straight_demo)
    cycle = service_cycle(lc.cell, lc.cell.scene)
    plan = plan_cycle(lc, cycle)
    for k, pm in enumerate(plan.moves):
        bound = move_duration_bound(lc, plan.robot, pm.points, plan.vmax, plan.amax)
        assert bound == pytest.approx(pm.duration, rel=1e-12), k


def test_slowing_keeps_the_path_and_meets_the_limits_exactly():
    rng = np.random.default_rng(3)
    for _ in range(50):
        t = np.linspace(0.0, rng.uniform(0.2, 2.0), 40)
        q = rng.normal(size=(40, 3)).cumsum(axis=0)
        qd, qdd = rng.normal(size=(40, 3)) * 3, rng.normal(size=(40, 3)) * 10
        vmax, amax = rng.uniform(0.5, 4.0, 3), rng.uniform(2.0, 20.0, 3)
        t2, q2, qd2, qdd2 = _slowed(t, q, qd, qdd, vmax, amax)
        assert q2 is q
        k = t2[-1] / t[-1]
        assert k >= 1.0
        np.testing.assert_allclose(qd2, qd / k)
        np.testing.assert_allclose(qdd2, qdd / k**2)
        worst = max((np.abs(qd2) / vmax).max(), (np.abs(qdd2) / amax).max())
        assert worst <= 1.0 + 1e-12
        if k > 1.0:  # the smallest such scaling: some joint is at its limit
            assert worst == pytest.approx(1.0, rel=1e-9)
