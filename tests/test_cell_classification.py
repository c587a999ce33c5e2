"""The cell's class (§11.2, §12.1): structure, layout scheme and production situation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from robocell.cell import parse_cell, plan_cell
from robocell.cell.classification import arrangement, classify, first_axis
from robocell.cell.planner import cell_robot, posture

CELLS = Path(__file__).resolve().parents[1] / "examples/cells"


def test_arrangements_from_service_points():
    origin = np.zeros(2)
    line = np.array([[0.0, 0.5], [0.4, 0.5], [0.8, 0.5], [1.2, 0.5]])
    assert arrangement(line, origin)[0] == "linear"
    rows = np.array([[0.0, 0.6], [0.5, 0.6], [1.0, 0.6], [0.2, -0.6], [0.8, -0.6]])
    kind, words = arrangement(rows, np.array([0.5, 0.0]))
    assert kind == "linear_parallel" and "1200 mm apart" in words
    ang = np.radians([0, 70, 150, 220, 300])
    circle = 0.55 * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    kind, words = arrangement(circle, origin)
    assert kind == "circular" and "radius 550 mm" in words
    scatter = np.array([[0.1, 0.2], [0.9, -0.4], [-0.5, 0.7], [0.3, 1.1], [-0.8, -0.9]])
    assert arrangement(scatter, origin)[0] == "irregular"


def test_first_axis_of_a_ur5_is_vertical_through_its_base():
    lc = parse_cell((CELLS / "two_machine_cell.yaml").read_text(), "demo.yaml", CELLS)
    robot = cell_robot(lc)
    axis, point = first_axis(robot, posture(lc, robot))
    assert abs(axis[2]) == pytest.approx(1.0, abs=1e-6)
    assert np.linalg.norm(point[:2] - robot.base[:2, 3]) < 1e-4


def test_the_demo_is_a_group_cell_of_scheme_5_on_a_circle():
    r = plan_cell(CELLS / "two_machine_cell.yaml")
    k = r.classification
    assert (k.structure, k.arrangement, k.scheme, k.situation) == ("group", "circular", 5, 2)
    assert "angular" in k.scheme_reason and "TO1, TO2" in k.structure_reason
    d = r.to_dict()["classification"]
    assert d["scheme"] == 5 and d["structure"] == "group"


def test_the_lathe_cell_is_single_position_and_the_robot_only_loads():
    r = plan_cell(CELLS / "lathe_cell.yaml")
    assert r.classification.structure == "single_position"
    assert r.classification.situation == 1
    assert "only loads L" in r.classification.situation_reason


def test_two_robots_make_a_multi_position_cell_of_the_mixed_scheme():
    r = plan_cell(CELLS / "two_robot_cell.yaml")
    k = r.classification
    assert (k.structure, k.scheme) == ("multi_position", 6)
    assert r.to_dict()["classification"]["scheme"] == 6


_LINE_CELL = """
name: gantry line
units: {length: mm, angle: deg}
robot: {model: %s}
equipment:
  - {id: A, kind: input_store, frame: {xyz: [%s]}}
  - {id: M, kind: machine, frame: {xyz: [%s]}, processing_time: 10}
  - {id: B, kind: output_store, frame: {xyz: [%s]}}
route: [M]
input: A
output: B
"""


@pytest.mark.parametrize(
    ("model", "points", "scheme"),
    [
        ("cartesian_ppp", ("0, 300, 0", "400, 300, 0", "800, 300, 0"), 1),
        ("cartesian_ppp", ("0, 300, 0", "800, 300, 0", "400, -300, 0"), 2),
        ("scara", ("400, 0, 0", "0, 400, 0", "-400, 0, 0"), 4),
    ],
)
def test_the_scheme_follows_the_robot_and_the_arrangement(model, points, scheme):
    lc = parse_cell(_LINE_CELL % (model, *points), "line.yaml", CELLS)
    robot = cell_robot(lc)
    assert classify(lc, robot, posture(lc, robot)).scheme == scheme
