"""The layout design search (robocell.design, docs/design.md): a cell whose best base
position is known by symmetry, resume after an interruption, a design where nothing
works, the same result on a 2-worker Dask LocalCluster as in-process."""

from __future__ import annotations

import json
import math
from concurrent.futures import Executor, Future
from pathlib import Path

import pytest
from robocell.cell import load_cell, parse_cell
from robocell.design import design_search

HERE = Path(__file__).parent
SYMMETRIC = HERE / "design" / "symmetric_cell.yaml"


def _sym_text(**search: object) -> str:
    text = SYMMETRIC.read_text()
    old = "  search: {method: grid, grid: 3, budget: 9, top: 2}\n"
    assert old in text
    items = {"method": "grid", "grid": 3, "budget": 9, "top": 2, **search}
    return text.replace(old, "  search: {" + ", ".join(f"{k}: {v}" for k, v in items.items()) + "}\n")


def _summary(r):  # what must not depend on where the candidates ran
    return [
        (e.key, e.status, None if e.cycle_time is None else round(e.cycle_time, 9)) for e in r.evaluations
    ] + [("best", r.best.key if r.best else None, round(r.best.cycle_time, 9) if r.best else None)]


@pytest.fixture(scope="module")
def symmetric():
    return design_search(SYMMETRIC)


def test_symmetric_cell_best_base_is_the_centre(symmetric):
    r = symmetric
    assert r.best is not None
    assert r.best.values == {"base.x": 0.0, "base.y": 0.0}
    assert r.best.stage == "full" and r.best.ok
    # the file's base (100, 0) is worse, and the comparison is in the result
    assert r.as_written.ok and r.as_written.cycle_time > r.best.cycle_time
    assert r.improvement == pytest.approx(1 - r.best.cycle_time / r.as_written.cycle_time)
    # 3 x 3 grid: the corners and the far sides cannot reach every approach point
    assert len(r.evaluations) == 9
    assert r.stats["status"]["ok"] == 2
    bad = [e for e in r.evaluations if not e.ok]
    assert all("unreachable" in e.reasons[0] for e in bad)
    assert {tuple(e.values.values()) for e in r.evaluations if e.ok} == {(0.0, 0.0), (100.0, 0.0)}
    # both re-planned in full (the first pass, on one IK branch, only ranks): the centre wins
    full = {tuple(e.values.values()): e.cycle_time for e in r.top}
    assert full[(0.0, 0.0)] < full[(100.0, 0.0)]
    # secondary criteria measured, the front holds working candidates only
    assert r.best.metrics["energy"] > 0 and r.best.metrics["footprint_area"] > 0
    assert all(e.ok for e in r.pareto) and r.pareto


def test_resume_after_an_interrupted_search(tmp_path, symmetric):
    class Interrupted(Executor):
        """Runs tasks at once; a Ctrl-C arrives at the 5th submission."""

        def __init__(self) -> None:
            self.n = 0

        def submit(self, fn, /, *args, **kwargs):  # type: ignore[override]
            self.n += 1
            if self.n == 5:
                raise KeyboardInterrupt
            f: Future = Future()
            f.set_result(fn(*args, **kwargs))
            return f

    lc = parse_cell(_sym_text(population=3), str(SYMMETRIC), SYMMETRIC.parent)
    store = tmp_path / "design.sqlite"
    with pytest.raises(KeyboardInterrupt):
        design_search(lc, executor=Interrupted(), store=store)
    again = design_search(lc, store=store)
    # the first batch of 3 was stored; the other 6, the 2 re-plans and the file as written are planned now
    assert again.stats["planned_here"] == 6 + 2 + 1
    assert again.stats["from_store"] == 3
    assert _summary(again) == _summary(symmetric)
    # a third run plans nothing
    assert design_search(lc, store=store).stats["planned_here"] == 0


def test_a_design_where_nothing_works_is_a_result(tmp_path):
    text = SYMMETRIC.read_text().replace("base: {x: [-100, 100], y: [-100, 100]}", "base: {x: [3000, 4000]}")
    lc = parse_cell(text, str(SYMMETRIC), SYMMETRIC.parent)
    r = design_search(lc, budget=3)
    assert r.best is None and r.top == []
    assert r.stats["status"] == {"infeasible": 3}
    assert "no candidate works (3 infeasible)" in r.message()
    assert "beyond the arm's reach" in r.message()
    from robocell.design import write_design

    index = write_design(r, tmp_path / "out")
    assert "no candidate works" in index.read_text()
    assert not (tmp_path / "out" / "best_cell.yaml").exists()
    assert json.loads((tmp_path / "out" / "design.json").read_text())["best"] is None


def test_wall_time_bound_stops_after_a_batch():
    lc = parse_cell(_sym_text(population=3, top=1), str(SYMMETRIC), SYMMETRIC.parent)
    r = design_search(lc, wall_time=1e-3)
    assert len(r.evaluations) == 3 and r.stats["stopped_by"] == "the wall-time bound"


def test_cma_search_is_seeded():
    lc = parse_cell(_sym_text(method="cma", budget=6, population=3, top=1), str(SYMMETRIC), SYMMETRIC.parent)
    a = design_search(lc)
    b = design_search(lc)
    assert _summary(a) == _summary(b) and len(a.evaluations) == 6
    c = design_search(lc, seed=7)
    assert [e.key for e in c.evaluations] != [e.key for e in a.evaluations]
    for e in a.evaluations:
        assert -100 <= e.values["base.x"] <= 100 and -100 <= e.values["base.y"] <= 100


def test_two_dask_workers_give_the_in_process_result(symmetric):
    pytest.importorskip("dask.distributed")
    from robocell.design.executor import local_cluster

    # the search's own LocalCluster (loopback, no dashboard), reached by its scheduler's
    # address as a real cluster would be; started and stopped here
    with local_cluster(2) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        r = design_search(SYMMETRIC, scheduler=cluster.scheduler_address)
    assert r.stats["workers"] == 2 and r.stats["runner"] == "dask"
    assert _summary(r) == _summary(symmetric)


def test_best_cell_file_is_written_and_planned(tmp_path, symmetric):
    from robocell.design.report import best_cell_text

    text = best_cell_text(symmetric, tmp_path)
    assert text is not None
    (tmp_path / "best.yaml").write_text(text)
    best = load_cell(tmp_path / "best.yaml").cell
    assert best.design is None
    assert best.the_robot.base.xyz == (0.0, 0.0, 0.0)
    assert [e.frame.xyz for e in best.equipment] == [e.frame.xyz for e in load_cell(SYMMETRIC).cell.equipment]
    assert math.isclose(symmetric.best.cycle_time, symmetric.top[0].cycle_time)
