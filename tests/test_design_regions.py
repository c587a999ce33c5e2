"""Polygon regions and gripper sets of the ``design:`` block (robocell.design,
docs/design.md): the point-in-polygon distance against matplotlib's path test and the
edge distances, a search whose base region is a triangle, and a search over gripper sets."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.path import Path as MplPath
from robocell.cell import parse_cell
from robocell.design import design_search
from robocell.design.bounds import outside_distance
from robocell.design.report import best_cell_text

HERE = Path(__file__).parent
SYMMETRIC = HERE / "design" / "symmetric_cell.yaml"
SEARCH = "  search: {method: grid, grid: 3, budget: 9, top: 2}\n"


def _edge_distance(poly: np.ndarray, p: np.ndarray) -> float:
    """Distance to the boundary, by sampling every edge densely (independent of the code)."""
    t = np.linspace(0.0, 1.0, 20001)[:, None]
    return min(
        float(np.linalg.norm(a + t * (b - a) - p, axis=1).min())
        for a, b in zip(poly, np.roll(poly, -1, 0), strict=True)
    )


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1)), min_size=2, max_size=2),
)
def test_outside_distance_agrees_with_matplotlib_and_the_edges(pts):
    # an L-shaped (non-convex) region
    poly = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)
    for x, y in pts:
        p = np.array([x, y]) * 1.5 + 0.5
        d = outside_distance(poly, p)
        inside = MplPath(poly).contains_point(p)
        ref = _edge_distance(poly, p)
        if ref < 1e-3:
            continue  # on the boundary: either answer
        assert (d == 0.0) == inside
        if not inside:
            assert d == pytest.approx(ref, abs=2e-4)


def test_a_base_region_polygon_keeps_the_base_inside():
    # the symmetric cell's 3 x 3 grid over the box of a triangle: only the centre and
    # (100, 0) reach every station, and (100, 0) lies outside the triangle's hypotenuse
    text = SYMMETRIC.read_text().replace(
        "base: {x: [-100, 100], y: [-100, 100]}", "base: {polygon: [[-100, -100], [100, -100], [-100, 100]]}"
    )
    assert "polygon" in text
    r = design_search(parse_cell(text, str(SYMMETRIC), SYMMETRIC.parent))
    assert len(r.evaluations) == 9
    outside = [e for e in r.evaluations if e.status == "infeasible"]
    assert {tuple(e.values.values()) for e in outside} == {(0.0, 100.0), (100.0, 0.0), (100.0, 100.0)}
    assert all("outside its region" in e.reasons[0] for e in outside)
    for e in outside:  # the violation ranks the misses: the distance to the hypotenuse (m)
        p = np.array([e.values["base.x"], e.values["base.y"]]) / 1000
        assert e.violation >= (p[0] + p[1]) / np.sqrt(2) - 1e-9
    assert r.best is not None and r.best.values == {"base.x": 0.0, "base.y": 0.0}


def test_gripper_sets_are_searched_with_the_scenes(tmp_path):
    text = SYMMETRIC.read_text()
    text = text.replace(
        "  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}\n",
        "  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}\n"
        "  - {id: G2, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}\n",
    )
    text = text.replace(
        "  base: {x: [-100, 100], y: [-100, 100]}\n",
        "  grippers: [[G1], [G1, G2]]\n  scenes: [one_gripper, two_grippers]\n",
    ).replace("base: {xyz: [100, 0, 0]}", "base: {xyz: [0, 0, 0]}")
    r = design_search(parse_cell(text, str(SYMMETRIC), SYMMETRIC.parent))
    by = {(e.values["grippers"], e.values["scene"]): e for e in r.evaluations}
    assert set(by) == {(g, s) for g in ("G1", "G1+G2") for s in ("one_gripper", "two_grippers")}
    assert by[("G1", "two_grippers")].status == "infeasible"
    assert "needs two grippers" in by[("G1", "two_grippers")].reasons[0]
    assert by[("G1", "one_gripper")].ok and by[("G1+G2", "two_grippers")].ok
    # one gripper: the second one's mass is not carried, so the one-gripper cycle is no slower
    assert by[("G1", "one_gripper")].cycle_time <= by[("G1+G2", "one_gripper")].cycle_time + 1e-9
    assert r.best is not None
    best = min((e for e in r.top if e.ok), key=lambda e: e.cycle_time)
    assert r.best.key == best.key
    written = best_cell_text(r, tmp_path)
    assert written is not None
    n_grippers = written.split("grippers:")[1].split("part:")[0].count("id: G")
    assert n_grippers == len(r.best.values["grippers"].split("+"))
