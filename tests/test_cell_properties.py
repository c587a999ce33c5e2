"""Randomised cells (hypothesis): machines at random places around the arm, random
processing times. Whatever the layout, a planned cell keeps the planner's promises:
every point reached by FK within 0.01 mm, the chosen motions inside the velocity and
acceleration limits, the max-plus cycle time equal to the simulated one and no shorter
than the robot's busy time or any machine's own circuit, and the one-gripper cycle
verified. The same for a random line of two robots."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from robocell.cell import parse_cell, plan_cell
from robocell.cell.linked import LinkedResult

HERE = Path(__file__).resolve().parent

ROBOT = """  model: ur5
  tool: {xyz: [0, 0, 120]}
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
"""


def _station(
    eid: str, kind: str, angle: float, radius: float, height: float, extra: str = "", cx: float = 0.0
) -> str:
    """Equipment at ``angle`` (deg) and ``radius`` (mm) around the base at (cx, 0)."""
    a = np.radians(angle)
    x, y = cx + radius * np.cos(a), radius * np.sin(a)
    # the equipment's X (its front) faces the robot base
    return (
        f"  - {{id: {eid}, kind: {kind}, frame: {{xyz: [{x:.1f}, {y:.1f}, 0], rotation: {angle + 180:.1f}}}, "
        f"point: [0, 0, {height:.1f}]{extra}}}\n"
    )


layouts = st.integers(2, 4).flatmap(
    lambda k: st.tuples(
        st.lists(st.floats(0, 359), min_size=k + 2, max_size=k + 2, unique_by=lambda a: round(a / 30)),
        st.lists(st.floats(470, 580), min_size=k + 2, max_size=k + 2),
        st.lists(st.floats(250, 430), min_size=k + 2, max_size=k + 2),
        st.lists(st.floats(5, 60), min_size=k, max_size=k),
    )
)


def _cell_text(angles, radii, heights, times) -> str:
    k = len(times)
    eq = _station("H1", "input_store", angles[0], radii[0], heights[0])
    eq += _station("H2", "output_store", angles[1], radii[1], heights[1])
    for j in range(k):
        eq += _station(
            f"M{j + 1}",
            "machine",
            angles[j + 2],
            radii[j + 2],
            heights[j + 2],
            f", processing_time: {times[j]:.1f}",
        )
    route = ", ".join(f"M{j + 1}" for j in range(k))
    return (
        "name: random cell\nunits: {length: mm, angle: deg}\nrobot:\n"
        + ROBOT
        + "floor: 0\nequipment:\n"
        + eq
        + f"route: [{route}]\ninput: H1\noutput: H2\nscene: one_gripper\n"
    )


def _check_plan(res) -> None:
    plan = res.plan
    unreachable = [f for f in plan.failures if f.what.startswith("point")]
    if unreachable:  # a random layout may put a point out of reach: then it is said where
        assert all(f.where for f in unreachable)
        return
    for pm in plan.moves:
        for p in pm.points:
            assert np.linalg.norm(plan.robot.fkine(p.q)[:3, 3] - p.pose[:3, 3]) <= 1e-5
        v = pm.chosen
        assert v is not None
        tol = 1 + 1e-6
        assert np.all(np.abs(v.qd) <= plan.vmax * tol)
        assert np.all(np.abs(v.qdd) <= plan.amax * tol)
    t = res.timing
    if t is None:
        return
    assert t.cycle_time == pytest.approx(t.cycle_time_simulated, rel=1e-9)
    assert t.cycle_time >= t.robot.busy - 1e-9
    for mid, mt in t.machines.items():
        assert t.cycle_time >= mt.processing - 1e-9, mid
    assert res.verification.ok


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(layouts)
def test_random_one_robot_cells(layout):
    text = _cell_text(*layout)
    res = plan_cell(parse_cell(text, "random.yaml", HERE))
    _check_plan(res)


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.floats(5, 60), st.floats(5, 60), st.floats(-30, 30), st.floats(-30, 30))
def test_random_two_robot_lines(p1, p2, a1, a2):
    """Two robots 1200 mm apart, a transfer table half way, one machine each at a random
    angle: the line's cycle time is at least the slower station's (or the transfer's),
    and the robots never share the transfer zone."""
    indented = ROBOT.replace("\n  ", "\n    ").replace("  model", "    model", 1)
    equipment = (
        _station("H1", "input_store", 90, 520, 300)
        + _station("M1", "machine", -90 + a1, 540, 420, f", processing_time: {p1:.1f}")
        + _station("T1", "transfer_table", 0, 600, 300)
        + _station("M2", "machine", -90 + a2, 540, 420, f", processing_time: {p2:.1f}", cx=1200)
        + _station("H2", "output_store", 90, 520, 250, cx=1200)
    )
    text = (
        "name: random line\nunits: {length: mm, angle: deg}\nrobots:\n"
        + "  - id: R1\n"
        + indented
        + "    serves: [H1, M1, T1]\n"
        + "  - id: R2\n    base: {xyz: [1200, 0, 0]}\n"
        + indented
        + "    serves: [T1, M2, H2]\n"
        + "floor: 0\nequipment:\n"
        + equipment
        + "route: [M1, M2]\ninput: H1\noutput: H2\nscene: one_gripper\n"
    )
    res = plan_cell(parse_cell(text, "line.yaml", HERE))
    assert isinstance(res, LinkedResult)
    for r in res.results:
        _check_plan(r)
    if res.timing is None:
        return
    t = res.timing
    alone = [r.timing.cycle_time for r in res.results if r.timing is not None]
    transfer = sum(s.duration for r in res.results for s in r.cycle.operations if s.equipment == "T1")
    assert t.cycle_time >= max([*alone, transfer]) * (1 - 1e-12)
    # no slower than the two robots taking turns at everything (a crude upper bound)
    crude = sum(
        r.timing.robot.busy + max(m.processing for m in r.timing.machines.values()) for r in res.results
    )
    assert t.cycle_time <= crude + 1e-9
    assert res.exclusive_zones == {"T1": True}
