"""Bounded fuzzing of the Python-side readers (docs/limits.md): motion and path files
(YAML/JSON and CSV), URDF. A mutated valid file gives a value or one located
RobocellError line that is a ValueError — never another exception. hypothesis with
``derandomize=True`` (a fixed sequence of examples), 60 examples per reader."""

from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from robocell.cli.track import read_csv, read_yaml
from robocell.dynamics.motion_file import read_motion
from robocell.errors import RobocellError
from robocell.urdf import urdf_to_dict

from tests.conftest import ROOT

TOKENS = [
    "",
    " ",
    "\n",
    ":",
    "- ",
    "[",
    "]",
    "{",
    "}",
    ",",
    "&a ",
    "*a",
    "'",
    '"',
    "#",
    "~",
    "-1",
    "0",
    "1e308",
    "1e400",
    ".nan",
    "nan",
    "inf",
    "2.5",
    "q",
    "deg",
    "\0",
    "é",
    "<",
    ">",
    "</",
    "/>",
    "&amp;",
    "<!--",
    "<!DOCTYPE x>",
    "unit",
    "units",
    "99999999999999999999999",
]
FUZZ = settings(max_examples=60, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))


def mutated(base: str) -> st.SearchStrategy[str]:
    edit = st.tuples(st.floats(0, 1), st.integers(0, 8), st.sampled_from(TOKENS))

    def apply(edits: list[tuple[float, int, str]]) -> str:
        s = base
        for at, cut, tok in edits:
            i = int(len(s) * at)
            s = s[:i] + tok + s[i + cut :]
        return s

    return st.lists(edit, min_size=1, max_size=6).map(apply)


def check(err: RobocellError) -> None:
    assert isinstance(err, ValueError), type(err)
    text = str(err)
    assert "\n" not in text and len(text) < 1500, text


def _run(tmp: Path, name: str, text: str, read) -> None:  # type: ignore[no-untyped-def]
    p = tmp / name
    p.write_text(text, encoding="utf-8")
    try:
        read(p)
    except RobocellError as err:
        check(err)


MOTION = (ROOT / "examples/motions/two_link_fast.yaml").read_text()
SAMPLES = "type: samples\nunits: {angle: deg}\nt: [0, 0.1, 0.2, 0.3]\nq: [[0, 0], [1, 2], [2, 3], [3, 3]]\n"
MOTION_CSV = "t,q1,q2,qd_q1,qd_q2\n0,0,0,0,0\n0.1,0.1,0.2,1,1\n0.2,0.2,0.3,1,1\n0.3,0.3,0.3,0,0\n"
PATH_YAML = (ROOT / "examples/paths/puma_line.yaml").read_text()
PATH_CSV = (ROOT / "examples/paths/rp_arm_line.csv").read_text()
URDF = (ROOT / "examples/robots/polar_rp.urdf").read_text()


@FUZZ
@given(text=mutated(MOTION) | mutated(SAMPLES))
def test_motion_files(text: str, tmp_path_factory) -> None:  # type: ignore[no-untyped-def]
    _run(tmp_path_factory.mktemp("m"), "m.yaml", text, lambda p: read_motion(p, [False, False]))


@FUZZ
@given(text=mutated(MOTION_CSV))
def test_motion_csv(text: str, tmp_path_factory) -> None:  # type: ignore[no-untyped-def]
    _run(tmp_path_factory.mktemp("m"), "m.csv", text, lambda p: read_motion(p, [False, False]))


@FUZZ
@given(text=mutated(PATH_YAML))
def test_path_files(text: str, tmp_path_factory) -> None:  # type: ignore[no-untyped-def]
    _run(tmp_path_factory.mktemp("p"), "p.yaml", text, read_yaml)


@FUZZ
@given(text=mutated(PATH_CSV))
def test_path_csv(text: str, tmp_path_factory) -> None:  # type: ignore[no-untyped-def]
    _run(tmp_path_factory.mktemp("p"), "p.csv", text, lambda p: read_csv(p, "rpy", False, False))


@FUZZ
@given(text=mutated(URDF))
def test_urdf(text: str) -> None:
    try:
        urdf_to_dict(text.encode("utf-8"), "r.urdf")
    except RobocellError as err:
        check(err)
