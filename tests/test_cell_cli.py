"""``robocell cell check`` / ``cell run`` from the command line."""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CELLS = ROOT / "examples" / "cells"


def test_check_verifies_and_times_the_demo_cell(cli):
    out = cli("cell", "check", str(CELLS / "two_machine_cell.yaml"), "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["petri"]["ok"] is True
    assert d["timing"]["cycle_time"] > 0
    assert d["fitness"]["ok"] is True
    assert not d["failures"]


def test_check_reports_a_deadlock_in_the_cells_words(cli):
    out = cli("cell", "check", str(CELLS / "deadlock_cell.yaml"))
    assert out.returncode == 1
    assert "NOT verified" in out.stdout
    assert "the robot holds the blank at TO1 while TO1 is occupied" in out.stdout


def test_check_reports_unreachable_points(cli):
    out = cli("cell", "check", str(CELLS / "unreachable_cell.yaml"))
    assert out.returncode == 1
    assert "unreachable at TO2" in out.stdout and "mm from the robot base" in out.stdout


def test_bad_cell_file_is_one_line_exit_2(cli):
    out = cli("cell", "check", str(ROOT / "tests" / "bad" / "cell" / "unknown_route_machine.yaml"))
    assert out.returncode == 2
    assert len(out.stderr.strip().splitlines()) == 1
    assert "unknown_route_machine.yaml:7" in out.stderr and "TO3" in out.stderr


def test_run_refuses_a_non_empty_directory(cli, tmp_path):
    mine = tmp_path / "notes.txt"
    mine.write_text("keep me")
    out = cli("cell", "run", str(CELLS / "two_machine_cell.yaml"), "--out", str(tmp_path), "--quiet")
    assert out.returncode == 2 and "not empty" in out.stderr
    assert mine.read_text() == "keep me"
