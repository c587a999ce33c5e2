"""Published dynamic data that no rigid body has: link inertias breaking the triangle
inequality I1 + I2 ≥ I3 load with a warning naming the link, its principal moments and
the inequality (``inertia_check: warn``, the default) or are refused (``strict``); a
negative principal moment is always an error; a mass matrix that is not positive definite
stays a clear error in forward dynamics."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import robocell
from robocell import models
from robocell.errors import InputError, ModelError, ModelWarning, RobocellError

ZOO = Path(models.__file__).parent


def rtb_original(tmp_path: Path, name: str) -> Path:
    """The zoo file with RTB's own inertia numbers put back (models/README.md lists what
    the zoo changed to pass the strict check)."""
    text = (ZOO / f"{name}.yaml").read_text()
    if name == "puma560":
        for zoo, rtb in (
            ("inertia: [0.175, 0.35, 0.175, 0, 0, 0]", "inertia: [0, 0.35, 0, 0, 0, 0]"),
            ("inertia: [0.066, 0.086, 0.020, 0, 0, 0]", "inertia: [0.066, 0.086, 0.0125, 0, 0, 0]"),
        ):
            assert zoo in text
            text = text.replace(zoo, rtb)
    else:
        assert "[0.003, 0.0004, 0.0026" in text
        text = text.replace("[0.003, 0.0004, 0.0026", "[0.003, 0.0004, 0")
    p = tmp_path / f"{name}_rtb.yaml"
    p.write_text(text)
    return p


def _line_of(path: Path, text: str) -> int:
    """1-based line of the first line of ``path`` that contains ``text``."""
    return next(k for k, line in enumerate(path.read_text().splitlines(), 1) if text in line)


def loaded_with_warnings(*args: object, **kw: object) -> tuple[robocell.Robot, list[str]]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        robot = robocell.Robot.load(*args, **kw)  # type: ignore[arg-type]
    return robot, [str(w.message) for w in caught if issubclass(w.category, ModelWarning)]


def test_rtb_puma560_loads_with_a_warning_per_link(tmp_path: Path) -> None:
    p = rtb_original(tmp_path, "puma560")
    robot, messages = loaded_with_warnings(p)
    assert messages == robot.notes and len(messages) == 2
    link1, link3 = messages
    assert link1.startswith(f"{p}:{_line_of(p, 'inertia: [0, 0.35, 0, 0, 0, 0]')}:")
    assert "at `joints[0].link.inertia`" in link1
    assert "principal moments 0.000000e0, 0.000000e0, 3.500000e-1 kg·m²" in link1
    assert "I1 + I2 = 0.000000e0 < I3 = 3.500000e-1" in link1
    assert "at `joints[2].link.inertia`" in link3 and "I1 + I2 = 7.850000e-2 < I3 = 8.600000e-2" in link3
    # the dynamics run: M is still positive definite (link 1 spins about its Iyy)
    q = np.radians([10, -30, 45, 0, 20, 0])
    assert np.all(np.linalg.eigvalsh(robot.inertia(q)) > 0)
    assert np.all(np.isfinite(robot.accel(q, np.zeros(6), np.zeros(6))))


def test_rtb_stanford_loads_with_a_warning(tmp_path: Path) -> None:
    p = rtb_original(tmp_path, "stanford")
    robot, messages = loaded_with_warnings(p)
    assert len(messages) == 1 and "at `joints[4].link.inertia`" in messages[0]
    assert "I1 + I2 = 4.000000e-4 < I3 = 3.000000e-3" in messages[0]


def test_strict_refuses_and_the_argument_overrides_the_file(tmp_path: Path) -> None:
    p = rtb_original(tmp_path, "puma560")
    with pytest.raises(ModelError, match="`inertia_check: strict` refuses it") as info:
        robocell.Robot.load(p, inertia_check="strict")
    assert info.value.line == _line_of(p, "inertia: [0, 0.35, 0, 0, 0, 0]")
    assert info.value.path == "joints[0].link.inertia"
    strict = tmp_path / "strict.yaml"
    strict.write_text("inertia_check: strict\n" + p.read_text())
    with pytest.raises(ModelError, match="triangle inequality"):
        robocell.Robot.load(strict)
    robot, messages = loaded_with_warnings(strict, inertia_check="warn")
    assert len(messages) == 2 and robot.n == 6
    # the zoo's corrected numbers pass the strict check
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert robocell.Robot.load("puma560", inertia_check="strict").notes == []


def test_strict_is_kept_in_the_description(tmp_path: Path) -> None:
    robot = robocell.Robot.load("stanford", inertia_check="strict")
    assert robot.to_dict()["inertia_check"] == "strict"
    assert "inertia_check" not in robocell.Robot.load("stanford").to_dict()


def test_bad_inertia_check_value() -> None:
    with pytest.raises(InputError, match='inertia_check="loose" is not one of "warn", "strict"'):
        robocell.Robot.load("puma560", inertia_check="loose")
    d = models.load("puma560").to_dict()
    d["inertia_check"] = "loose"
    with pytest.raises(ModelError, match="unknown variant `loose`, expected `warn` or `strict`"):
        robocell.Robot.from_dict(d)


def test_a_negative_moment_stays_an_error() -> None:
    d = models.load("two_link_planar").to_dict()
    d["joints"][0]["link"] = {"mass": 1.0, "com": [0, 0, 0], "inertia": [0.1, 0.2, -0.05, 0, 0, 0]}
    with pytest.raises(ModelError, match=r"negative principal moment \(principal moments -5\.000000e-2"):
        robocell.Robot.from_dict(d, inertia_check="warn")


def test_random_rigid_bodies_pass_and_swapped_moments_warn() -> None:
    """Bodies made of point masses always pass; pushing one moment above the sum of the
    other two always warns — checked on rotated axes."""
    rng = np.random.default_rng(3)
    d = models.load("two_link_planar").to_dict()
    for _ in range(20):
        pts, ms = rng.normal(size=(5, 3)), rng.uniform(0.1, 1, 5)
        c = ms @ pts / ms.sum()
        i = sum(
            m * ((p - c) @ (p - c) * np.eye(3) - np.outer(p - c, p - c)) for m, p in zip(ms, pts, strict=True)
        )
        d["joints"][1]["link"] = {"mass": float(ms.sum()), "com": [0, 0, 0], "inertia": i.tolist()}
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            robocell.Robot.from_dict(d)
        w, v = np.linalg.eigh(i)
        w[2] = (w[0] + w[1]) * 1.01
        bad = v @ np.diag(w) @ v.T
        d["joints"][1]["link"]["inertia"] = bad.tolist()
        with pytest.warns(ModelWarning, match="triangle inequality"):
            robocell.Robot.from_dict(d)


def test_a_singular_mass_matrix_is_a_clear_error_in_forward_dynamics() -> None:
    d = models.load("two_link_planar").to_dict()
    d["joints"][1].pop("link", None)  # joint 2 moves nothing: M is singular
    for row in d["joints"]:
        row.pop("motor", None)
    robot = robocell.Robot.from_dict(d)
    with pytest.raises(RobocellError, match="the mass matrix is not positive definite at joint 2"):
        robot.accel([0.1, 0.2], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(RobocellError, match="every joint must move some mass or inertia"):
        robot.fdyn(1.0, [0.1, 0.2], [0.0, 0.0], lambda t, q, qd: [0.0, 0.0])
