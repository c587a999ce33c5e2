"""The parts of the design search without a plan: candidate cells, the cheap bounds, the
objective's geometry and the Pareto front (robocell.design)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from robocell.cell import load_cell, parse_cell
from robocell.cell.planner import cell_robot, robot_reach
from robocell.design.bounds import arm_bounds, screen
from robocell.design.candidate import candidate_cell, candidate_loaded, the_design
from robocell.design.objective import Evaluation, _hull_area, pareto_front
from robocell.design.space import Variable, decode, grid_points, variables

ROOT = Path(__file__).resolve().parent.parent
DEMO = ROOT / "examples" / "design" / "two_machine_design.yaml"


def test_variables_decode_the_unit_cube():
    d = the_design(load_cell(DEMO))
    vs = variables(d)
    assert [v.target for v in vs] == [
        "base.x",
        "base.y",
        "equipment.H2.radius",
        "equipment.H2.angle",
        "equipment.H1.orientation",
    ]
    vals = decode(vs, [0.0, 1.0, 0.5, 0.25, 0.99])
    assert vals == {
        "base.x": -150.0,
        "base.y": 150.0,
        "equipment.H2.radius": 520.0,
        "equipment.H2.angle": 120.0,
        "equipment.H1.orientation": 180.0,
    }
    assert Variable("p", "t", choices=(0, 90, 180, 270)).grid(5) == [0.125, 0.375, 0.625, 0.875]
    assert len(grid_points(vs[:2], 3)) == 9


def test_candidate_cell_writes_the_values_in():
    lc = load_cell(DEMO)
    d = the_design(lc)
    c = candidate_cell(
        lc.cell,
        d,
        {
            "base.x": 10.0,
            "base.rotation": 30.0,
            "equipment.H2.angle": 90.0,
            "equipment.H2.radius": 500.0,
            "equipment.H1.orientation": 90.0,
        },
    )
    assert c.the_robot.base.xyz == (10.0, 0.0, 0.0) and c.the_robot.base.rotation == 30.0
    h2 = next(e for e in c.equipment if e.id == "H2")
    assert h2.frame.xyz[0] == pytest.approx(0.0, abs=1e-6) and h2.frame.xyz[1] == pytest.approx(500.0)
    assert h2.frame.rotation == 270.0  # +X toward the centre
    h1 = next(e for e in c.equipment if e.id == "H1")
    assert h1.frame.rotation == 120.0  # 90° to the robot's axes, the robot turned by 30°
    assert c.design is None and lc.cell.the_robot.base.xyz == (0.0, 0.0, 0.0)  # the file's cell untouched
    fast = candidate_cell(lc.cell, d, {}, fast=True)
    assert fast.the_robot.branch == "posture" and fast.motion.variants is False
    written = candidate_cell(lc.cell, d, {})
    assert [e.frame for e in written.equipment] == [e.frame for e in lc.cell.equipment]
    # errors about a candidate stay located in the user's file
    err = candidate_loaded(lc, written).error("equipment[1].processing_time", "x")
    assert str(err).startswith(f"{DEMO}:") and err.line is not None


def test_robot_scene_and_region_choices():
    text = (ROOT / "tests" / "design" / "symmetric_cell.yaml").read_text()
    text = text.replace(
        "  base: {x: [-100, 100], y: [-100, 100]}\n",
        "  base: {x: [-100, 100]}\n  equipment: [{id: M1, x: [-400, -300], y: [550, 650]}]\n"
        "  robots: [ur5, irb140]\n  scenes: [one_gripper, optimal]\n",
    )
    lc = parse_cell(text, "choices.yaml")
    d = the_design(lc)
    vs = variables(d)
    assert [v.target for v in vs] == ["base.x", "equipment.M1.x", "equipment.M1.y", "robot.model", "scene"]
    assert decode(vs, [0.5, 0.0, 1.0, 0.9, 0.9])["scene"] == "optimal"
    vals = decode(vs, [0.5, 0.0, 1.0, 0.9, 0.1])
    assert vals == {
        "base.x": 0.0,
        "equipment.M1.x": -400.0,
        "equipment.M1.y": 650.0,
        "robot.model": "irb140",
        "scene": "one_gripper",
    }
    c = candidate_cell(lc.cell, d, vals)
    assert c.the_robot.model == "irb140" and c.the_robot.posture is None  # the ur5's posture dropped
    m1 = next(e for e in c.equipment if e.id == "M1")
    assert m1.frame.xyz == (-400.0, 650.0, 0.0) and m1.frame.rotation == -60.0  # place only
    same = candidate_cell(lc.cell, d, {**vals, "robot.model": "ur5"})
    assert same.the_robot.posture == lc.cell.the_robot.posture


def test_reach_bound_is_above_the_sampled_reach():
    lc = load_cell(DEMO)
    arm = arm_bounds(lc)
    assert arm.reach >= robot_reach(cell_robot(lc))
    assert arm.tool_speed > 0


BODIES = """name: bodies
robot: {model: ur5, base: {xyz: [BX, 0, 0]}}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [500, 0, 0], rotation: 180},
     obstacles: [{min: [-100, -100, 0], max: [100, 100, 200]}]}
  - {id: M1, kind: machine, frame: {xyz: [MX, 0, 0], rotation: 180}, point: [0, 0, 300],
     obstacles: [{min: [-100, -100, 0], max: [100, 100, 200]}]}
  - {id: H2, kind: output_store, frame: {xyz: [0, -500, 0], rotation: 90}}
route: [M1]
input: H1
output: H2
design:
  base: {x: [-100, 100]}
  equipment: [{id: M1, operator_side: -X}]
"""


def _screen(bx: float, mx: float):
    lc = parse_cell(BODIES.replace("BX", str(bx)).replace("MX", str(mx)), "bodies.yaml")
    return screen(lc, arm_bounds(lc), {"M1": "-X"}, "one_gripper")


def test_screen_footprints_operator_side_and_reach():
    s = _screen(0, 450)
    assert not s.feasible and "the bodies of H1 and M1 overlap" in s.reasons
    assert _screen(0, 300).feasible
    assert _screen(0, 300).cycle_lower_bound > 0
    beyond = _screen(350, 300)  # the base behind M1 (its -X side faces +X of the cell)
    assert any("operator's side (-X) of M1" in r for r in beyond.reasons)
    far = _screen(-3000, 300)
    assert not far.feasible and any("beyond the arm's reach" in r for r in far.reasons)
    assert far.violation > 1.0


def test_hull_and_pareto():
    assert _hull_area([(0, 0), (1, 0), (1, 1), (0, 1), (0.5, 0.5)]) == pytest.approx(1.0)  # type: ignore[arg-type]
    ev = [
        Evaluation("a", {}, "ok", 10.0, {"energy": 5.0}),
        Evaluation("b", {}, "ok", 11.0, {"energy": 3.0}),
        Evaluation("c", {}, "ok", 12.0, {"energy": 4.0}),  # dominated by b
        Evaluation("d", {}, "failed", 1.0, {"energy": 1.0}),
    ]
    assert [e.key for e in pareto_front(ev, ["energy"])] == ["a", "b"]
    assert ev[3].fitness() > 1e5 and math.isfinite(Evaluation("e", {}, "infeasible", violation=2.0).fitness())
