"""Collision check against obstacle boxes and the floor (robocell.cell.collision):
the box geometry, the planner's preference for clear variants, failures with reasons."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell.cell import parse_cell, plan_cell
from robocell.cell.collision import Box, BoxSet, first_collision

CELLS = Path(__file__).resolve().parents[1] / "examples/cells"
DEMO = CELLS / "two_machine_cell.yaml"


def _pose(yaw: float, xyz: tuple[float, float, float]) -> np.ndarray:
    T = np.eye(4)
    c, s = np.cos(yaw), np.sin(yaw)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = xyz
    return T


@settings(max_examples=40, deadline=None)
@given(
    st.floats(-np.pi, np.pi),
    st.lists(st.floats(-1, 1), min_size=3, max_size=3),
    st.floats(0, 0.05),
)
def test_depth_agrees_with_the_inverse_transform(yaw, p, margin):
    box = Box("b", _pose(yaw, (0.2, -0.1, 0.3)), np.array([-0.3, -0.2, -0.1]), np.array([0.3, 0.2, 0.5]))
    point = np.array(p)
    local = (np.linalg.inv(box.pose) @ np.append(point, 1))[:3]
    inside = np.all(local > box.lo - margin) and np.all(local < box.hi + margin)
    d = BoxSet([box]).depths(point[None, :], np.array([margin]))[0, 0]
    assert (d > 0) == inside
    if inside:  # distance to the nearest face of the inflated box
        faces = np.concatenate([local - (box.lo - margin), (box.hi + margin) - local])
        assert d == pytest.approx(faces.min())


def _with(text: str, **subs: str) -> str:
    for a, b in subs.items():
        assert a in text, a
        text = text.replace(a, b)
    return text


@pytest.fixture(scope="module")
def demo():
    return plan_cell(DEMO)


def test_demo_moves_stay_above_the_floor(demo):
    # variant "7" of H1→TO1 dives under the floor (z < 0): with `floor: 0` it is not chosen
    for pm in demo.plan.moves:
        assert pm.chosen.collision is None
        assert pm.chosen.tool_xyz[:, 2].min() >= 0.0
        checked = [v for v in pm.variants if "collision_free" in v.metrics]
        assert checked and pm.chosen in checked


def test_floor_check_prefers_a_clear_variant():
    text = DEMO.read_text()
    no_floor = plan_cell(parse_cell(_with(text, **{"floor: 0\n": ""}), "nofloor.yaml", DEMO.parent))
    dives = [v for pm in no_floor.plan.moves for v in pm.variants if v.tool_xyz[:, 2].min() < -0.02]
    assert dives, "expected some variant below the floor in this layout"
    robot = no_floor.plan.robot
    floor = BoxSet([Box("floor", np.eye(4), np.array([-9, -9, -9.0]), np.array([9, 9, 0.0]))])
    for v in dives:
        c = first_collision(robot, v.t, v.q, v.tool_xyz, floor, 0.02)
        assert c is not None and c.obstacle == "floor" and c.point[2] < 0.02 + 1e-12


def test_a_pillar_on_the_path_is_avoided_or_reported(demo):
    # put a pillar where the chosen H1→TO1 motion passes half way
    pm = next(p for p in demo.plan.moves if (p.move.source, p.move.target) == ("H1", "TO1"))
    mid = pm.chosen.tool_xyz[len(pm.chosen.t) // 2] * 1000
    lo = [round(mid[0] - 40), round(mid[1] - 40), 0]
    hi = [round(mid[0] + 40), round(mid[1] + 40), 2000]
    text = _with(
        DEMO.read_text(), **{"floor: 0\n": f"floor: 0\nobstacles: [{{name: pillar, min: {lo}, max: {hi}}}]\n"}
    )
    res = plan_cell(parse_cell(text, "pillar.yaml", DEMO.parent))
    again = next(p for p in res.plan.moves if (p.move.source, p.move.target) == ("H1", "TO1"))
    pillar = Box("pillar", np.eye(4), np.array(lo) / 1000, np.array(hi) / 1000)
    # the old choice now collides with the pillar (checked independently on its samples)
    old = pm.chosen
    assert BoxSet([pillar]).depths(old.tool_xyz, np.zeros(len(old.t))).max() > 0
    assert first_collision(demo.plan.robot, old.t, old.q, old.tool_xyz, BoxSet([pillar]), 0.02) is not None
    if again.chosen.collision is None:
        xyz = again.chosen.tool_xyz
        assert BoxSet([pillar]).depths(xyz, np.full(len(xyz), 0.02)).max() <= 0
    else:
        assert any(
            f.what == "move" and "collision" in f.reason and "pillar" in f.reason for f in res.plan.failures
        )
        assert not res.ok


def test_point_inside_an_obstacle_is_a_failure():
    text = _with(
        DEMO.read_text(),
        **{"floor: 0\n": "floor: 0\nobstacles: [{name: crate, min: [-60, 460, 250], max: [60, 580, 360]}]\n"},
    )
    res = plan_cell(parse_cell(text, "crate.yaml", DEMO.parent))
    bad = [f for f in res.plan.failures if f.what == "point inside an obstacle"]
    assert bad and bad[0].where == "H1" and "crate" in bad[0].reason
    assert not res.ok


def test_group_cell_machine_bodies_are_cleared():
    res = plan_cell(CELLS / "group_cell.yaml")
    assert res.ok
    for pm in res.plan.moves:
        assert pm.chosen.metrics.get("collision_free") == 1.0
    # independently: no chosen tool sample is inside a machine body (10 boxes, 5 machines)
    from robocell.cell.collision import equipment_boxes

    boxes = BoxSet(equipment_boxes(res.loaded.cell, res.loaded.cell.equipment))
    assert len(boxes) == 10
    for pm in res.plan.moves:
        xyz = pm.chosen.tool_xyz
        assert boxes.depths(xyz, np.zeros(len(xyz))).max() <= 0
