"""The optimal service order of a cell (robocell.cell.service_order): travel times from the
geometry, the scheduler's search, the best orders planned, verified and timed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from robocell import schedule
from robocell.cell import parse_cell, plan_cell
from robocell.cell.report import render_html
from robocell.cell.scenes import Move, Operation
from robocell.cell.service_order import Stations, travel_times
from robocell.errors import ModelError

CELLS = Path(__file__).resolve().parents[1] / "examples/cells"
DEMO = CELLS / "two_machine_cell.yaml"


@pytest.fixture(scope="module")
def optimal():
    text = DEMO.read_text().replace("scene: one_gripper", "scene: optimal")
    return plan_cell(parse_cell(text, "optimal.yaml", CELLS))


def test_travel_times_are_planned_moves_between_every_pair(optimal):
    tt = optimal.service_order.travel
    n = len(tt.stations.ids)
    assert tt.stations.ids == ("H1", "TO1", "TO2", "H2")
    off = ~np.eye(n, dtype=bool)
    assert np.all(np.isfinite(tt.empty[off])) and np.all(tt.empty[off] > 0)
    for i in range(n - 1):
        assert np.isfinite(tt.loaded[i, i + 1])
    for (i, j, carry), pm in tt.moves.items():
        assert pm.duration == pytest.approx((tt.loaded if carry else tt.empty)[i, j])
        assert pm.move.source == tt.stations.ids[i] and pm.move.target == tt.stations.ids[j]
        assert not pm.violations
    assert list(tt.processing) == [40.0, 30.0]


def test_scene_optimal_plans_verifies_and_is_no_slower_than_the_textbook_scenes(optimal):
    assert optimal.ok and optimal.scene in ("optimal", "one_gripper")
    for row in optimal.scenes:
        if row.ok and row.scene != "optimal":
            assert optimal.timing.cycle_time <= row.cycle_time + 1e-9
    so = optimal.service_order
    assert so.exact and so.lower_bound <= so.estimate + 1e-9
    assert so.ranked[0].cycle_time == pytest.approx(so.estimate)
    assert [r.cycle_time for r in so.ranked] == sorted(r.cycle_time for r in so.ranked)
    assert "one_gripper" in so.named


def _instance_of(result):
    """The scheduling instance whose travel times are the plan's own moves (stations,
    processing times, gripper times of the cell), and the cycle's operations."""
    lc = result.loaded
    st = Stations.of(lc)
    n = len(st.ids)
    empty, loaded = np.full((n, n), 1e3), np.full((n, n), 1e3)
    np.fill_diagonal(empty, 0.0)
    np.fill_diagonal(loaded, 0.0)
    for pm in result.plan.moves:
        i, j = st.ids.index(pm.move.source), st.ids.index(pm.move.target)
        (loaded if pm.move.loaded else empty)[i, j] = pm.duration
    g = lc.cell.grippers[0]
    ops = []
    for s in result.cycle.steps:
        if isinstance(s, Operation):
            ops.append(("unload" if s.action in ("take", "unload") else "load", st.ids.index(s.equipment), 0))
    proc = np.array([lc.equipment(m).processing_time for m in lc.cell.route])
    loaded_adjacent = np.array([loaded[i, i + 1] for i in range(n - 1)])
    return ops, dict(
        processing=proc,
        travel_empty=empty,
        travel_loaded=loaded_adjacent,
        pick=np.full(n, g.close_time),
        place=np.full(n, g.open_time),
    )


def test_the_scheduler_and_the_planned_cycle_agree(optimal):
    """The scheduler's steady state of the planned cycle (its own move durations) is the
    max-plus cycle time of the generated Petri net."""
    ops, inst = _instance_of(optimal)
    ev = schedule.evaluate_cycle(ops, **inst)
    assert ev.feasible
    assert ev.cycle_time == pytest.approx(optimal.timing.cycle_time, rel=1e-9)


def test_the_textbook_scene_agrees_with_the_scheduler_too():
    res = plan_cell(DEMO)  # scene one_gripper as written
    ops, inst = _instance_of(res)
    assert schedule.evaluate_cycle(ops, **inst).cycle_time == pytest.approx(res.timing.cycle_time, rel=1e-9)


def test_cell_optimize_prints_the_orders_and_the_gap(cli):
    out = cli("cell", "optimize", str(DEMO), "--top", "3")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert "best service orders" in text and "  1. " in text
    assert "textbook scene one_gripper" in text
    assert "the cell as written (one_gripper)" in text and "saves" in text


def test_the_report_has_a_service_order_section(optimal):
    page = render_html(optimal.to_dict())
    assert (
        "Service order" in page
        and "optimal order" in page
        and "The textbook&#x27;s scenes" in page
        or ("The textbook's scenes" in page)
    )


def test_two_grippers_are_searched_with_swaps():
    text = (
        DEMO.read_text()
        .replace(
            "grippers:\n  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}",
            "grippers:\n  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}\n"
            "  - {id: G2, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}",
        )
        .replace("scene: one_gripper", "scene: optimal")
    )
    assert "G2" in text
    res = plan_cell(parse_cell(text, "two.yaml", CELLS))
    assert res.ok
    so = res.service_order
    assert "two_grippers" in so.named
    two = next(r for r in res.scenes if r.scene == "two_grippers")
    assert res.timing.cycle_time <= two.cycle_time + 1e-9


def test_travel_times_with_loaded_moves_between_every_pair():
    lc = parse_cell(DEMO.read_text(), "demo.yaml", CELLS)
    tt = travel_times(lc, any_loaded=True)
    n = len(tt.stations.ids)
    off = ~np.eye(n, dtype=bool)
    assert np.all(np.isfinite(tt.loaded[off]))
    assert all(isinstance(pm.move, Move) for pm in tt.moves.values())


def test_a_tool_changer_cell_refuses_scene_optimal_with_its_line():
    text = (CELLS / "gripper_change_cell.yaml").read_text()
    text = (
        text.replace("scene: one_gripper", "scene: optimal")
        if "scene: one_gripper" in text
        else text + "scene: optimal\n"
    )
    with pytest.raises(ModelError, match="gripper changes"):
        plan_cell(parse_cell(text, "tc.yaml", CELLS))
