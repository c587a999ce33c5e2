"""The ``design:`` block's bad-input corpus (tests/bad/design/EXPECTED.tsv: every broken
entry is a located error) and ``robocell cell design`` end to end."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from robocell.cell import load_cell, plan_cell
from robocell.design.candidate import the_design
from robocell.errors import ModelError

ROOT = Path(__file__).resolve().parent.parent
BAD = ROOT / "tests" / "bad" / "design"
SYMMETRIC = ROOT / "tests" / "design" / "symmetric_cell.yaml"


def _cases() -> list[dict[str, str]]:
    with open(BAD / "EXPECTED.tsv", newline="") as fh:
        return list(csv.DictReader(fh, delimiter="\t"))


@pytest.mark.parametrize("case", _cases(), ids=lambda c: c["file"])
def test_bad_design_block_is_a_located_error(case):
    path = BAD / case["file"]
    with pytest.raises(ModelError) as err:
        the_design(load_cell(path))
    msg = str(err.value)
    assert msg.startswith(f"{path}:{case['line']}:"), msg
    assert f"at `{case['path']}`" in msg, msg
    assert case["phrase"] in msg, msg
    assert err.value.path == case["path"]


def test_the_planner_ignores_the_design_block():
    r = plan_cell(SYMMETRIC)
    assert r.ok and r.loaded.cell.design is not None


def test_cli_design_writes_the_report_and_resumes(cli, tmp_path):
    out = tmp_path / "d"
    first = cli("cell", "design", str(SYMMETRIC), "--out", str(out), "--workers", "0", "--quiet")
    assert first.returncode == 0, first.stderr
    assert "best layout: cycle time" in first.stdout and "9 candidates" in first.stdout
    for f in ("index.html", "design.json", "design.sqlite", "best_cell.yaml", "best/index.html"):
        assert (out / f).exists(), f
    data = json.loads((out / "design.json").read_text())
    assert data["best"]["values"] == {"base.x": 0.0, "base.y": 0.0}
    html = (out / "index.html").read_text()
    assert "Pareto front" in html and "robot base position" in html and "best/index.html" in html
    again = cli("cell", "design", str(SYMMETRIC), "--out", str(out), "--workers", "0", "--quiet")
    assert again.returncode == 0, again.stderr
    assert "0 planned in this run, 12 from the store" in again.stdout


def test_cli_refuses_another_directory_and_bad_blocks(cli, tmp_path):
    (tmp_path / "x.txt").write_text("mine")
    r = cli("cell", "design", str(SYMMETRIC), "--out", str(tmp_path), "--quiet")
    assert r.returncode == 2 and "not empty" in r.stderr
    r = cli("cell", "design", str(BAD / "unknown_equipment.yaml"), "--out", str(tmp_path / "n"), "--quiet")
    assert (
        r.returncode == 2 and "design.equipment[0].id" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    )


def test_cli_design_where_nothing_works_exits_1(cli, tmp_path):
    text = SYMMETRIC.read_text().replace("base: {x: [-100, 100], y: [-100, 100]}", "base: {x: [3000, 4000]}")
    cell = tmp_path / "far.yaml"
    cell.write_text(text)
    r = cli("cell", "design", str(cell), "--out", str(tmp_path / "o"), "--budget", "3", "--quiet")
    assert r.returncode == 1, r.stderr
    assert "no candidate works (3 infeasible)" in r.stdout and "beyond the arm's reach" in r.stdout
    assert (tmp_path / "o" / "index.html").exists() and not (tmp_path / "o" / "best_cell.yaml").exists()
