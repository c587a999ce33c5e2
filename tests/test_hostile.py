"""The process never dies (docs/limits.md): every CLI command, on hostile input, under
a 2 GB address-space cap (RLIMIT_AS), ends with a one-line error and exit 2 — no
abort, no segfault, no MemoryError traceback. Each case runs in its own subprocess
so that a crash would show as a signal in the return code."""

from __future__ import annotations

import os
import resource
import subprocess
import sys

import pytest

from tests.conftest import ROOT

CAP = 2 * 1024**3
H = "tests/bad/{}/hostile/{}"

#: (command line, phrase of the one-line error); every subcommand appears.
CASES: list[tuple[list[str], str]] = [
    (["describe", H.format("robot", "alias_bomb.yaml")], "more than 4000000 values"),
    (["describe", H.format("robot", "urdf_deep.urdf")], "nested more than 128"),
    (["fk", H.format("robot", "deep_flow.json"), "--q", "0,0"], "nested too deeply"),
    (["fk", H.format("robot", "length_1e308.yaml"), "--q", "0,0"], "lengths must be within"),
    (["convert", H.format("robot", "alias_bomb.yaml"), "--to", "modified"], "more than 4000000 values"),
    (["ik", H.format("robot", "alias_bomb.yaml"), "--pose", "0.5,0.1,0.4"], "more than 4000000 values"),
    (["lagrange", H.format("robot", "alias_bomb.yaml")], "more than 4000000 values"),
    (
        ["view", H.format("robot", "alias_bomb.yaml"), "--no-open", "-o", "hostile-never-written.html"],
        "more than 4000000 values",
    ),
    (["cell", "check", H.format("cell", "alias_bomb.yaml")], "more than 4000000 values"),
    (["cell", "run", H.format("cell", "deep_block.yaml"), "--out", "{tmp}"], "nested more than 128"),
    (
        ["cell", "export", H.format("export", "deep_flow.json"), "--format", "json", "--out", "{tmp}"],
        "nested too deeply",
    ),
    (["petri", "analyze", H.format("petri", "deep_pages.pnml")], "nested more than 128"),
    (["petri", "show", H.format("petri", "alias_bomb.yaml")], "more than 4000000 values"),
    (["petri", "simulate", H.format("petri", "doctype_bomb.pnml"), "--fire", "t"], "DTD"),
    (["traj", H.format("motion", "too_many_segments.yaml")], "the limit is 1000 segments"),
    (["traj", H.format("motion", "huge_samples.yaml")], "the limit is 1000000"),
    (
        ["npod", H.format("parallel", "generator_huge_legs.yaml"), "examples/platforms/hexapod_motion.yaml"],
        "the limit is 1000 legs",
    ),
    (["npod", "examples/platforms/hexapod.yaml", H.format("parallel", "motion_tiny_dt.yaml")], "would need"),
    (["dyn", "two_link_planar", H.format("dynamics", "huge_samples.yaml")], "the limit is 1000000"),
    (["dyn", "two_link_planar", H.format("dynamics", "alias_bomb.yaml")], "more than 4000000 values"),
    (["track", "rp_arm", H.format("ik", "huge_samples.yaml")], "the limit is 100000"),
    (["track", "rp_arm", H.format("ik", "deep_flow.json")], "nested too deeply"),
]


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (CAP, CAP))


def test_every_subcommand_is_exercised() -> None:
    from robocell.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert set(sub.choices) <= {c[0][0] for c in CASES}  # type: ignore[union-attr]


@pytest.mark.parametrize(("argv", "phrase"), CASES, ids=[" ".join(c[0][:2]) for c in CASES])
def test_hostile_input_under_a_2gb_cap(argv: list[str], phrase: str, tmp_path) -> None:
    env = {**os.environ, "MPLBACKEND": "Agg", "RAYON_NUM_THREADS": "2"}
    env.pop("ROBOCELL_DEBUG", None)
    args = [a.replace("{tmp}", str(tmp_path / "out")) for a in argv]
    r = subprocess.run(
        [sys.executable, "-m", "robocell.cli", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        preexec_fn=_cap,
        timeout=120,
    )
    assert r.returncode >= 0, f"killed by signal {-r.returncode}: {r.stderr[-500:]}"
    assert "Traceback" not in r.stderr, r.stderr[-2000:]
    if phrase:
        assert r.returncode == 2, r.stderr
        assert phrase in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
