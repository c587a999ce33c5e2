"""The cell planner's geometry and motion (textbook §15): characteristic points reached by
FK within 0.01 mm, one IK branch around the cycle, limits held on every move, drive
forces with the payload, failures as results, bad cell files located."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from robocell import ModelError
from robocell.cell import load_cell, service_cycle
from robocell.cell.geometry import station_points
from robocell.cell.planner import POINT_TOLERANCE, plan_cycle

ROOT = Path(__file__).resolve().parent.parent
CELLS = ROOT / "examples" / "cells"
BAD = ROOT / "tests" / "bad" / "cell"


@pytest.fixture(scope="module")
def two_machine():
    lc = load_cell(CELLS / "two_machine_cell.yaml")
    return lc, plan_cycle(lc, service_cycle(lc.cell, "one_gripper"))


def test_service_order_is_the_textbook_cycle(two_machine):
    lc, plan = two_machine
    labels = [s.label for s in plan.cycle.operations]
    # §13.2: reverse process order, starting by unloading the last machine; the same
    # cycle as t5 t6 t3 t4 t1 t2 of table 16.3.
    assert labels == ["unload TO2", "put H2", "unload TO1", "load TO2", "take H1", "load TO1"]
    loaded = [m.loaded for m in plan.cycle.moves]
    assert loaded == [True, False, True, False, True, False]


def test_every_point_is_reached_by_fk_within_a_hundredth_of_a_mm(two_machine):
    lc, plan = two_machine
    assert not plan.failures, plan.failures
    for pm in plan.moves:
        assert [p.name for p in pm.points] == ["A_H", "A_Y", "A_П", "A_K"]
        for p in pm.points:
            T = plan.robot.fkine(p.q)
            assert np.linalg.norm(T[:3, 3] - p.pose[:3, 3]) <= POINT_TOLERANCE
            assert np.all(p.q >= plan.robot.qlim[:, 0]) and np.all(p.q <= plan.robot.qlim[:, 1])
        # the motion starts and ends exactly at A_H and A_K
        np.testing.assert_allclose(pm.chosen.q[0], pm.points[0].q, atol=1e-9)
        np.testing.assert_allclose(pm.chosen.q[-1], pm.points[3].q, atol=1e-6)


def test_one_branch_around_the_cycle(two_machine):
    lc, plan = two_machine
    qs = np.array([p.q for pm in plan.moves for p in pm.points])
    # wrist not flipped anywhere: q4 and q6 stay on one side (no 180° branch jumps)
    assert np.ptp(qs[:, 3]) < np.pi / 2 and np.ptp(qs[:, 5]) < np.pi / 2


def test_limits_hold_on_every_move(two_machine):
    lc, plan = two_machine
    for pm in plan.moves:
        v = pm.chosen
        assert np.all(np.abs(v.qd) <= plan.vmax * (1 + 1e-6))
        assert np.all(np.abs(v.qdd) <= plan.amax * (1 + 1e-6))
        assert np.all(v.q >= plan.robot.qlim[:, 0] - 1e-9) and np.all(v.q <= plan.robot.qlim[:, 1] + 1e-9)
        assert v.metrics["duration"] == pytest.approx(pm.duration)
        assert len(pm.variants) >= 2 and v in pm.variants


def test_departure_point_is_the_safe_distance_along_the_removal_direction():
    lc = load_cell(CELLS / "two_machine_cell.yaml")
    to1 = lc.equipment("TO1")
    st = station_points(to1, lc.cell.grippers[0], lc.cell.units)
    # vertical mill: removal +Z, safe distance 100 mm; end gripper points down (−Z).
    np.testing.assert_allclose(st.approach[:3, 3] - st.part[:3, 3], [0, 0, 0.1], atol=1e-12)
    np.testing.assert_allclose(st.part[:3, 2], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(st.part[:3, 3], [0.56, 0, 0.42], atol=1e-12)


def test_loaded_moves_carry_the_part_in_the_dynamics(two_machine):
    lc, plan = two_machine
    # the same path loaded and empty (TO1 → TO2 occurs both ways in the cycle)
    loaded = next(pm for pm in plan.moves if pm.move.source == "TO1" and pm.move.loaded)
    empty = next(pm for pm in plan.moves if pm.move.source == "TO1" and not pm.move.loaded)
    assert loaded.move.target == empty.move.target == "TO2"
    r = plan.robot
    v = loaded.chosen
    tau_empty = r.rne(v.q, v.qd, v.qdd, payload={"mass": lc.cell.grippers[0].mass})
    assert np.abs(v.tau - tau_empty).max() > 0.1  # the 1.2 kg part shows in the drive forces


def test_unreachable_point_is_a_result_with_distance():
    lc = load_cell(CELLS / "unreachable_cell.yaml")
    plan = plan_cycle(lc, service_cycle(lc.cell, "one_gripper"))
    msgs = [f for f in plan.failures if f.what.startswith("point")]
    assert msgs and all(f.where == "TO2" for f in msgs)
    assert "mm from the robot base" in msgs[0].reason


def _expected():
    with open(BAD / "EXPECTED.tsv", newline="") as fh:
        return list(csv.DictReader(fh, delimiter="\t"))


@pytest.mark.parametrize("row", _expected(), ids=lambda r: r["file"])
def test_bad_cell_files_are_located(row):
    with pytest.raises(ModelError) as info:
        load_cell(BAD / row["file"])
    err = info.value
    assert row["phrase"] in str(err), str(err)
    assert err.line == int(row["line"]), str(err)
    assert err.path == row["path"], str(err)


def test_side_gripper_entry_is_chosen_among_the_loading_zone_sides():
    lc = load_cell(CELLS / "lathe_cell.yaml")
    plan = plan_cycle(lc, service_cycle(lc.cell, "one_gripper"))
    assert not plan.failures, plan.failures
    lathe = plan.stations["L"]
    # lathe: removal along +Y of its frame; a side gripper grips across it, so the tool
    # z axis is perpendicular to the removal direction and points into the zone from a
    # side that group 60 allows (+X front or +Z top of the lathe frame).
    assert abs(lathe.part[:3, 2] @ lathe.removal_cell) < 1e-12
    E = np.array([[-1.0, 0, 0], [0, -1, 0], [0, 0, 1]])  # lathe frame rotated 180° about Z
    into = E.T @ lathe.part[:3, 2]
    assert any(np.allclose(into, -np.array(v)) for v in ([1, 0, 0], [0, 0, 1]))
    note = next(n for n in plan.notes if n.startswith("L:"))
    assert "entry +X" in note and "entry +Z" in note


def test_points_are_given_in_the_equipment_and_robot_frames():
    """result.json gives every characteristic point in its equipment's frame (A_H/A_K are
    the file's `point`, A_Y/A_П that plus the safe distance along the removal direction)
    and in the robot's base frame."""
    from robocell.cell.run import plan_cell

    res = plan_cell(CELLS / "two_machine_cell.yaml")
    d = res.to_dict()
    eq = {e.id: e for e in res.loaded.cell.equipment}
    base = res.plan.robot.base
    for m in d["moves"]:
        for p in m["points"]:
            e = eq[p["equipment"]]
            local = np.asarray(e.point) * 1e-3  # file in mm
            if p["name"] in ("A_Y", "A_П", "A_P"):
                local = local + np.array([0, 0, e.safe_distance * 1e-3])  # removal +Z here
            assert np.allclose(p["xyz_equipment"], local, atol=1e-9), (m["index"], p["name"])
            xyz_robot = np.linalg.inv(base) @ np.append(p["xyz"], 1)
            assert np.allclose(p["xyz_robot"], xyz_robot[:3], atol=1e-12)
