"""The design search of a cell with several robots (docs/design.md, "Several robots"):
each robot's base and model by its id, written into its own ``robots[]`` entry, each
robot screened on its own station, the whole cell planned, verified and timed, the best
layout written as a cell file that ``cell run`` plans to the same cycle time, the same
result in another process as in-process (the Dask runner sends candidates the same way
and is tested on a LocalCluster in tests/test_design.py)."""

from __future__ import annotations

import json
import pickle
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest
from robocell.cell import load_cell, parse_cell, plan_cell
from robocell.design import design_search, write_design
from robocell.design.bounds import Screening
from robocell.design.candidate import candidate_cell, candidate_loaded, the_design
from robocell.design.evaluate import Context, context_cell, evaluate, screen_candidate
from robocell.design.objective import Evaluation
from robocell.design.space import variables
from robocell.errors import ModelError

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "design" / "two_robot_design.yaml"


def _with_design(block: str) -> str:
    """The example's cell with another ``design:`` block."""
    text = EXAMPLE.read_text()
    return text[: text.index("design:\n")] + "design:\n" + block


def _loaded(block: str):
    return parse_cell(_with_design(block), str(EXAMPLE), EXAMPLE.parent)


def _screen(block: str, values: dict) -> Screening:
    lc = _loaded(block)
    d = the_design(lc)
    cand = candidate_loaded(lc, candidate_cell(lc.cell, d, values))
    return screen_candidate(Context.of(lc), cand, d)


@pytest.fixture(scope="module")
def searched():
    # the example, cut to 12 candidates (two CMA generations) and the top 2 re-planned
    text = EXAMPLE.read_text().replace("budget: 30", "budget: 12").replace("top: 3", "top: 2")
    return design_search(parse_cell(text, str(EXAMPLE), EXAMPLE.parent))


def test_variables_name_the_robot():
    vs = variables(the_design(load_cell(EXAMPLE)))
    assert [v.target for v in vs] == ["R1.base.x", "R1.base.y", "R2.base.x", "R2.base.y", "equipment.T1.x"]
    assert [v.path for v in vs][:3] == ["design.bases[0].x", "design.bases[0].y", "design.bases[1].x"]
    assert (vs[2].lo, vs[2].hi) == (1100.0, 1300.0)
    lc = _loaded("  models: [{id: R2, choices: [ur5, irb140]}]\n  bases: [{id: R1, z: [0, 200]}]\n")
    vs = variables(the_design(lc))
    assert [(v.path, v.target) for v in vs] == [
        ("design.bases[0].z", "R1.base.z"),
        ("design.models[0].choices", "R2.model"),
    ]
    assert vs[1].choices == ("ur5", "irb140")


def test_each_robots_values_land_in_that_robot():
    lc = _loaded(
        "  bases:\n    - {id: R2, x: [1100, 1300], rotation: [0, 90]}\n    - {id: R1, y: [-100, 100]}\n"
        "  models: [{id: R1, choices: [ur5, irb140]}]\n"
        "  equipment: [{id: TO2, orientation: [0, 90]}, {id: T1, rotation: [90, 270]}]\n"
    )
    d = the_design(lc)
    values = {
        "R2.base.x": 1250.0,
        "R2.base.rotation": 30.0,
        "R1.base.y": -40.0,
        "R1.model": "irb140",
        "equipment.TO2.orientation": 90.0,
        "equipment.T1.rotation": 200.0,
    }
    c = candidate_cell(lc.cell, d, values)
    r1, r2 = c.robots
    assert (r1.id, r1.base.xyz, r1.base.rotation, r1.model) == ("R1", (0.0, -40.0, 0.0), None, "irb140")
    assert r1.posture is None  # another arm: the ur5's posture dropped
    assert (r2.id, r2.base.xyz, r2.base.rotation, r2.model) == ("R2", (1250.0, 0.0, 0.0), 30.0, "ur5")
    assert r2.posture == lc.cell.robots[1].posture and r2.serves == lc.cell.robots[1].serves
    eq = {e.id: e for e in c.equipment}
    assert eq["TO2"].frame.rotation == 120.0  # §12: 90° to the axes of R2, its robot, turned by 30°
    assert eq["T1"].frame.rotation == 200.0  # the transfer table (served by both) turns in the cell frame
    assert lc.cell.robots[1].base.xyz == (1200.0, 0.0, 0.0)  # the file's cell untouched
    fast = candidate_cell(lc.cell, d, {}, fast=True)
    assert [r.branch for r in fast.robots] == ["posture", "posture"] and fast.motion.variants is False
    assert candidate_cell(lc.cell, d, {}).robots == lc.cell.robots


def test_the_cheap_tests_name_the_robot():
    block = "  bases: [{id: R1, x: [-100, 100]}, {id: R2, x: [1100, 3000]}]\n"
    far = _screen(block, {"R2.base.x": 3000.0})
    assert not far.feasible and far.violation > 0.5
    assert all(r.startswith("robot R2: ") and "beyond the arm's reach" in r for r in far.reasons), far.reasons
    assert any("of TO2 is" in r and "from its base" in r for r in far.reasons)
    # R1 reaches its station from anywhere in its box
    assert _screen(block, {"R1.base.x": 100.0}).feasible
    # the operator's side of TO2 (+X of its frame: the cell's +Y) binds R2, who serves it;
    # R1 stands beyond that side too, but does not serve TO2
    sides = _screen(block + "  equipment: [{id: TO2, operator_side: +X}]\n", {})
    assert sides.reasons == ["the base of robot R2 stands on the operator's side (+X) of TO2"]
    region = "  bases: [{id: R2, polygon: [[1100, -100], [1300, -100], [1300, 100]]}]\n"
    out = _screen(region, {"R2.base.x": 1100.0, "R2.base.y": 100.0})
    assert out.reasons == ["the base of robot R2 stands 141 mm outside its region (design polygon)"]
    # no base inside any body of the cell, whoever serves it
    bodies = _with_design(block).replace(
        "processing_time: 30}",
        "processing_time: 30, obstacles: [{min: [500, -100, 0], max: [700, 100, 500]}]}",
    )
    assert "obstacles" in bodies
    lc = parse_cell(bodies, str(EXAMPLE), EXAMPLE.parent)
    d = the_design(lc)
    inside = screen_candidate(Context.of(lc), candidate_loaded(lc, candidate_cell(lc.cell, d, {})), d)
    assert inside.reasons == ["the base of robot R2 stands inside the body of TO2"]


def test_the_cycle_bound_is_below_the_planned_cycle():
    scr = _screen("  bases: [{id: R1, x: [-100, 100]}]\n", {})
    r = plan_cell(EXAMPLE)
    assert scr.feasible and 0 < scr.cycle_lower_bound <= r.timing.cycle_time
    # the slowest station's bound: TO1's 40 s of machining plus its load and unload at least
    assert scr.cycle_lower_bound >= 40.0


def test_as_written_is_the_file_planned_and_the_best_no_worse(searched):
    r = searched
    assert len(r.evaluations) == 12 and r.stats["status"].get("ok", 0) >= 6
    assert r.as_written.ok and r.as_written.stage == "full"
    assert r.as_written.cycle_time == pytest.approx(plan_cell(EXAMPLE).timing.cycle_time, rel=1e-9)
    assert r.best is not None and r.best.stage == "full"
    assert r.best.cycle_time <= r.as_written.cycle_time
    assert set(r.best.values) == {"R1.base.x", "R1.base.y", "R2.base.x", "R2.base.y", "equipment.T1.x"}
    # every candidate's values inside its robot's box
    for e in r.evaluations:
        assert -100 <= e.values["R1.base.x"] <= 100 and 1100 <= e.values["R2.base.x"] <= 1300
    # the metrics sum every robot's moves; the footprint holds both bases
    assert r.best.metrics["energy"] > 0 and r.best.metrics["footprint_area"] > 1.0


def test_best_cell_is_written_and_cell_run_reproduces_it(searched, tmp_path):
    r = searched
    index = write_design(r, tmp_path)
    best = load_cell(tmp_path / "best_cell.yaml").cell
    assert best.design is None and best.robots is not None
    v = r.best.values
    assert best.robots[0].base.xyz == (v["R1.base.x"], v["R1.base.y"], 0.0)
    assert best.robots[1].base.xyz == (v["R2.base.x"], v["R2.base.y"], 0.0)
    assert next(e for e in best.equipment if e.id == "T1").frame.xyz[0] == v["equipment.T1.x"]
    # `cell run` of the written file (DIR/best/) gives the best candidate's cycle time
    ran = json.loads((tmp_path / "best" / "result.json").read_text())
    assert ran["timing"]["cycle_time"] == pytest.approx(r.best.cycle_time, rel=1e-9)
    data = json.loads((tmp_path / "design.json").read_text())
    assert [x["xyz"][:2] for x in data["robots"]["best"]] == [
        [v["R1.base.x"], v["R1.base.y"]],
        [v["R2.base.x"], v["R2.base.y"]],
    ]
    assert [x["xyz"] for x in data["robots"]["as_written"]] == [[0.0, 0.0, 0.0], [1200.0, 0.0, 0.0]]
    page = index.read_text()
    assert "<h2>The robots</h2>" in page
    assert "robot R1&#x27;s base position" in page and "robot R2&#x27;s base position" in page


def test_a_model_choice_is_planned_for_its_robot():
    lc = _loaded("  models: [{id: R2, choices: [ur5, irb140]}]\n  search: {method: grid, top: 1}\n")
    r = design_search(lc)
    by = {e.values["R2.model"]: e for e in r.evaluations}
    assert set(by) == {"ur5", "irb140"} and by["ur5"].ok
    # the IRB 140 without a posture of its own turns joint 1 out of its limits at R2's station
    irb = by["irb140"]
    assert irb.status == "failed" and irb.reasons and all(x.startswith("robot R2: ") for x in irb.reasons)
    assert r.best is not None and r.best.values == {"R2.model": "ur5"}


def test_a_several_robot_candidate_pickles_and_evaluates_in_another_process():
    lc = load_cell(EXAMPLE)
    ctx = Context.of(lc)
    values = {
        "R1.base.x": -50.0,
        "R1.base.y": 10.0,
        "R2.base.x": 1200.0,
        "R2.base.y": 0.0,
        "equipment.T1.x": 580.0,
    }
    ctx2, values2 = pickle.loads(pickle.dumps((ctx, values)))
    assert context_cell(ctx2).cell.robots is not None
    here = Evaluation.from_dict(evaluate(ctx2, values2, "fast", None))
    with ProcessPoolExecutor(1) as pool:
        there = Evaluation.from_dict(pool.submit(evaluate, ctx, values, "fast", None).result())
    assert here.ok and there.ok and here.key == there.key
    assert there.cycle_time == pytest.approx(here.cycle_time, rel=1e-12)


@pytest.mark.parametrize(
    ("block", "path", "phrase"),
    [
        ("  scenes: [one_gripper, two_grippers]\n", "design.scenes[1]", "(robot R1 has 1)"),
        ("  scenes: [one_gripper_storage]\n", "design.scenes[0]", "among the equipment robot R1 serves"),
    ],
)
def test_scenes_must_apply_to_every_robot_that_takes_them(block, path, phrase):
    with pytest.raises(ModelError) as err:
        the_design(_loaded(block))
    assert err.value.path == path and phrase in str(err.value)
    assert str(err.value).startswith(f"{EXAMPLE}:")


def test_robots_with_their_own_scenes_refuse_the_cells():
    text = _with_design("  scenes: [one_gripper]\n").replace(
        "    serves: [", "    scene: one_gripper\n    serves: ["
    )
    with pytest.raises(ModelError) as err:
        the_design(parse_cell(text, str(EXAMPLE), EXAMPLE.parent))
    assert err.value.path == "design.scenes" and "no robot takes the cell's" in str(err.value)
