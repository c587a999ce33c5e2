"""The ``robocell petri`` command: analyze --json keys, DOT export, simulate, show."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from robocell.cli import main

ROOT = Path(__file__).resolve().parents[1]
NETS = ROOT / "examples" / "nets"

KEYS = {
    "states",
    "edges",
    "complete",
    "bounded",
    "bounds",
    "safe",
    "deadlocks",
    "dead_transitions",
    "live",
    "reversible",
    "home_marking",
    "p_invariants",
    "t_invariants",
}


def test_analyze_json_philosophers_pnml(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    dot = tmp_path / "g.dot"
    assert (
        main(
            [
                "petri",
                "analyze",
                str(NETS / "pnml" / "philosophers3_mcc_dialect.pnml"),
                "--json",
                "--semiflows",
                "--dot",
                str(dot),
            ]
        )
        == 0
    )
    r = json.loads(capsys.readouterr().out)
    assert KEYS <= r.keys()
    assert r["complete"] and r["bounded"] and r["safe"]
    assert r["deadlocks"]["count"] == 1
    assert r["deadlocks"]["witnesses"][0]["sequence"] == ["takeleft0", "takeleft1", "takeleft2"]
    assert r["live"] is False and r["reversible"] is False
    assert all(v == 1 for v in r["bounds"].values())
    assert len(r["p_invariants"]) == 6 and len(r["t_invariants"]) == 3
    assert r["incomplete"] == [] and set(r["phases"]) >= {"reachability", "properties", "semiflows"}
    # 3 philosophers: 12 places, 9 transitions, rank(C) = 6: bases of 12 − 6 and 9 − 6 vectors.
    assert len(r["p_invariant_basis"]) == 6 and len(r["t_invariant_basis"]) == 3
    text = dot.read_text(encoding="utf-8")
    assert text.startswith("digraph") and text.count("->") == r["edges"]


def test_analyze_max_states(capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        main(["petri", "analyze", str(NETS / "multi_position_cell.yaml"), "--json", "--max-states", "3"]) == 0
    )
    r = json.loads(capsys.readouterr().out)
    assert r["complete"] is False and r["stopped_by"] == "max_states = 3" and r["live"] is None


def test_simulate_token_game_and_timed(capsys: pytest.CaptureFixture[str]) -> None:
    f = str(NETS / "single_position_cell.yaml")
    assert main(["petri", "simulate", f, "--fire", "t5,t1,t5+t6,t2,t3,t4", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["rows"][-1]["marking"] == r["rows"][1]["marking"]  # μ6 = μ1
    assert main(["petri", "simulate", str(NETS / "multi_position_cell.yaml"), "--timed", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["periodic"]["cycle_time"] == pytest.approx(16.0)
    assert r["cycle_time_max_plus"] == pytest.approx(16.0)
    assert main(["petri", "simulate", f, "--fire", "t1"]) == 2
    assert "P2 has 0, needs 1" in capsys.readouterr().err


def test_show_and_convert(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "cell.pnml"
    assert main(["petri", "show", str(NETS / "multi_position_cell.yaml"), "--json", "--pnml", str(out)]) == 0
    r = json.loads(capsys.readouterr().out)
    assert len(r["C"]) == 6 and len(r["C"][0]) == 12
    assert main(["petri", "analyze", str(out)]) == 0
    assert "live: yes" in capsys.readouterr().out


def test_bad_file_is_one_line_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["petri", "analyze", str(ROOT / "tests" / "bad" / "petri" / "bad_xml.pnml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not well-formed XML" in err


def test_analyze_summarises_long_output_and_writes_it_whole(
    cli,
    tmp_path: Path,  # type: ignore[no-untyped-def]
) -> None:
    from robocell.petri import Net

    # 2^60 minimal P-semiflows, 60 markings: the basis is instant, --semiflows is bounded.
    ring = tmp_path / "pair_ring.pnml"
    Net.classic("pair_ring", 60).save(ring)
    out = tmp_path / "report.json"
    p = cli("petri", "analyze", str(ring), "--semiflows", "--max-semiflows", "2000", "--out", str(out))
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert max(len(x) for x in lines) <= 260
    assert "bounds: 120 places, largest bound 1 (per place in --json/--out)" in p.stdout
    assert "P-invariant basis: 61" in p.stdout and "… 51 more (all in --json/--out)" in p.stdout
    assert "incomplete: P-semiflows: more than 2000 intermediate rows" in p.stdout
    r = json.loads(out.read_text(encoding="utf-8"))
    assert len(r["bounds"]) == 120 and len(r["p_invariant_basis"]) == 61
    assert "incomplete" in r["p_invariants"] and len(r["t_invariants"]) == 1


def test_analyze_max_seconds_bounds_every_phase(cli, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from robocell.petri import Net

    ring = tmp_path / "token_ring.pnml"
    Net.classic("token_ring", 16).save(ring)  # 1.6 million markings
    p = cli("petri", "analyze", str(ring), "--max-seconds", "0.5")
    assert p.returncode == 0, p.stderr
    assert "INCOMPLETE (stopped by max_seconds = 0.5)" in p.stdout
    assert "incomplete: reachability: stopped by max_seconds = 0.5 after" in p.stdout
    assert "bounded: yes   safe: yes" in p.stdout  # structural bounds from the invariants
