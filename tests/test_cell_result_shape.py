"""One result shape for one- and several-robot cells: a script written for one reads the other."""

from __future__ import annotations

from pathlib import Path

import pytest
from robocell.cell import plan_cell

CELLS = Path(__file__).resolve().parents[1] / "examples/cells"


@pytest.fixture(scope="module")
def both():
    return plan_cell(CELLS / "two_machine_cell.yaml"), plan_cell(CELLS / "two_robot_cell.yaml")


def _keys(d: dict, pre: str = "") -> set[str]:
    out = set()
    for k, v in d.items():
        out.add(pre + k)
        if isinstance(v, dict) and k in ("cell", "layout", "timing", "petri"):
            out |= _keys(v, pre + k + ".")
    return out


def test_result_json_has_the_same_keys(both):
    one, two = (r.to_dict() for r in both)
    assert _keys(one) == _keys(two)
    assert set(one["moves"][0]) == set(two["moves"][0])
    assert {m["robot"] for m in one["moves"]} == {"R1"}
    assert {m["robot"] for m in two["moves"]} == {"R1", "R2"}


def _script(result) -> dict[str, float]:
    """What a user script does with any cell result: per robot, its moving time."""
    out = {}
    for rid, rr in result.robots.items():
        out[rid] = sum(pm.duration for pm in rr.plan.moves)
    assert all(pm.robot in result.robots for pm in result.moves)
    assert result.cell_net.net.reachability().num_states > 0
    rows = {s.resource for s in result.timing.gantt}
    assert {f"robot {rid}" for rid in result.robots} <= rows
    return out


def test_one_script_reads_both(both):
    one, two = both
    assert set(_script(one)) == {"R1"}
    assert set(_script(two)) == {"R1", "R2"}


def test_print_gives_a_short_summary(both):
    for r in both:
        text = str(r)
        assert text.startswith("cell: ") and "cycle time:" in text and len(text) < 4000
        assert repr(r).startswith("<") and len(repr(r)) < 200
