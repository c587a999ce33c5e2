"""The bad-input corpus (tests/bad/, docs/limits.md): every file of every kind through
the command a user would run, with the exit status and a phrase of the one-line error
listed in tests/bad/CLI.tsv. Runs in-process (robocell.cli.main) so the whole corpus
takes seconds; tests/test_hostile.py repeats the hostile ones in subprocesses under an
address-space cap."""

from __future__ import annotations

import csv
import shlex
from pathlib import Path

import pytest
from robocell.cli import main

from tests.conftest import ROOT

BAD = ROOT / "tests" / "bad"
TABLE = BAD / "CLI.tsv"
NOT_CASES = {"EXPECTED.tsv", "README.md", "CLI.tsv"}


def corpus() -> list[dict[str, str]]:
    with open(TABLE, newline="", encoding="utf-8") as fh:
        rows = csv.DictReader((line for line in fh if not line.startswith("#")), delimiter="\t")
        return list(rows)


def args_of(row: dict[str, str]) -> list[str]:
    return [str(BAD / row["case"]) if a == "{}" else a for a in shlex.split(row["command"])]


def test_every_corpus_file_is_listed_once() -> None:
    listed = [r["case"] for r in corpus()]
    assert len(listed) == len(set(listed)), "a case is listed twice"
    present = {
        str(p.relative_to(BAD))
        for p in BAD.rglob("*")
        if p.is_file() and p.name not in NOT_CASES and not p.name.endswith(".expect.json")
    }
    assert present == set(listed), (sorted(present - set(listed)), sorted(set(listed) - present))


def test_the_corpus_covers_every_file_kind() -> None:
    rows = corpus()
    assert len(rows) >= 200
    kinds = {r["case"].split("/")[0] for r in rows}
    assert kinds == {"robot", "cell", "design", "petri", "motion", "parallel", "dynamics", "ik", "export"}
    suffixes = {Path(r["case"]).suffix for r in rows}
    assert {".yaml", ".json", ".csv", ".urdf", ".pnml"} <= suffixes


@pytest.mark.parametrize("row", corpus(), ids=lambda r: r["case"])
def test_case_gives_its_exit_status_and_one_bounded_line(
    row: dict[str, str], capsys: pytest.CaptureFixture[str]
) -> None:
    status = main(args_of(row))
    err = capsys.readouterr().err
    assert status == int(row["exit"]), err
    assert row["phrase"] in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("robocell: error: "), err
    assert len(lines[0]) < 1000, f"unbounded echo: {len(lines[0])} characters"
    for rust_word in ("struct ", "f64", "usize", "u32", "Vec<", "panicked"):
        assert rust_word not in lines[0], err
