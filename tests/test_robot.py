"""The robot model from Python: loading, round trips, shapes, errors, CLI.

The mathematics is tested once in Rust (crates/robocell-core/tests); here we test the
interface: shapes, units, batching, error types and messages, the command line.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import robocell
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell import InputError, ModelError, Robot, models

ROOT = Path(__file__).resolve().parent.parent
BAD = ROOT / "tests" / "bad" / "robot"


def random_q(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    lim = np.where(np.isfinite(robot.qlim), robot.qlim, np.array([-3.0, 3.0]))
    return rng.uniform(lim[:, 0], lim[:, 1])


def test_zoo_has_the_required_robots():
    need = {
        "textbook_rpr",
        "cartesian_ppp",
        "cylindrical",
        "two_link_planar",
        "rp_arm",
        "scara",
        "stanford",
        "puma560",
        "ur5",
        "panda",
    }
    assert need <= set(models.names())
    assert any(
        models.load(n).n == 6 and models.load(n).scheme == "RRRRRR"
        for n in ("irb140", "kr16")
        if n in models.names()
    )
    panda = models.load("panda")
    assert panda.n == 7 and panda.convention == "modified"


def test_rpr_example_units_and_shapes():
    r = Robot.load("textbook_rpr")
    assert r.n == 3 and r.scheme == "RPR" and r.prismatic == [False, True, False]
    np.testing.assert_allclose(r.qlim[1], [0.1, 0.6])  # mm in the file, m in the API
    np.testing.assert_allclose(r.qlim[0], np.radians([-170, 170]))
    T = r.fkine([0.0, 0.3, 0.0])
    assert T.shape == (4, 4)
    # θ2 = 180°, a2 = 250 mm, a3 = 150 mm: at q1 = q3 = 0 the gripper is at x = −(a2 + a3), z = q2.
    np.testing.assert_allclose(T[:3, 3], [-0.4, 0.0, 0.3], atol=1e-12)


def test_dict_round_trip_is_the_same_robot():
    rng = np.random.default_rng(1)
    for name in models.names():
        r = models.load(name)
        r2 = Robot.from_dict(r.to_dict())
        q = random_q(r, rng)
        np.testing.assert_allclose(r2.fkine(q), r.fkine(q), atol=1e-14)


def test_conversion_between_conventions_keeps_fk():
    rng = np.random.default_rng(2)
    for name in ("puma560", "panda", "stanford"):
        r = models.load(name)
        other = "standard" if r.convention == "modified" else "modified"
        c = r.convert(other)
        assert c.convention == other
        q = random_q(r, rng)
        np.testing.assert_allclose(c.fkine(q), r.fkine(q), atol=1e-12)


@settings(derandomize=True, max_examples=30, deadline=None)
@given(
    st.integers(min_value=1, max_value=50), st.sampled_from(["puma560", "ur5", "panda", "stanford", "scara"])
)
def test_batched_fk_and_jacobian_equal_single_calls(n, name):
    r = models.load(name)
    rng = np.random.default_rng(n)
    Q = np.array([random_q(r, rng) for _ in range(n)])
    Tb = r.fkine(Q)
    Jb = r.jacob0(Q)
    assert Tb.shape == (n, 4, 4) and Jb.shape == (n, 6, r.n)
    for k in range(n):
        np.testing.assert_array_equal(Tb[k], r.fkine(Q[k]))
        np.testing.assert_array_equal(Jb[k], r.jacob0(Q[k]))


def test_frames_link_transforms_and_points():
    r = models.load("puma560")
    q = np.array([0.1, -0.5, 0.4, 0.2, 0.3, -0.1])
    F = r.fkine_all(q)
    assert F.shape == (7, 4, 4)
    np.testing.assert_allclose(F[-1] @ r.tool, r.fkine(q), atol=1e-14)
    np.testing.assert_allclose(r.link_transform(q, 2, 5), np.linalg.inv(F[2]) @ F[5], atol=1e-12)
    np.testing.assert_allclose(r.point_on_link(q, 3, [0.1, 0, 0]), (F[3] @ [0.1, 0, 0, 1])[:3], atol=1e-14)


def test_velocities_agree_between_methods():
    r = models.load("stanford")
    q = np.array([0.3, -0.4, 0.5, 0.1, 0.7, -0.2])
    qd = np.array([0.2, 0.1, -0.05, 0.3, -0.2, 0.4])
    Tdot, V = r.tdot(q, qd)
    J = r.jacob0(q)
    np.testing.assert_allclose(Tdot[:3, 3], J[:3] @ qd, atol=1e-12)
    assert V == pytest.approx(np.linalg.norm(J[:3] @ qd), rel=1e-12)
    Je = r.jacobe(q)
    R = r.fkine(q)[:3, :3]
    np.testing.assert_allclose(R @ Je[:3], J[:3], atol=1e-12)
    assert r.manipulability(q) > 0


def test_orientation_read_outs_and_singularity_flag():
    R = Robot.orientation(np.eye(4), "zxz")
    assert R[1] is True  # θ = 0: gimbal lock is reported
    T = np.eye(4)
    T[:3, :3] = robocell._native.euler_to_matrix([0.3, 0.8, -0.4], "zxz")
    a, singular = Robot.orientation(T, "zxz")
    assert not singular
    np.testing.assert_allclose(a, [0.3, 0.8, -0.4], atol=1e-12)
    np.testing.assert_allclose(Robot.direction_angles(T), np.arccos([T[0, 2], T[1, 2], T[0, 1]]))


def test_bad_shapes_and_values_raise_input_errors():
    r = models.load("puma560")
    with pytest.raises(InputError, match="q has 3 values, expected 6"):
        r.fkine([0, 0, 0])
    with pytest.raises(InputError, match="shape"):
        r.jacob0(np.zeros((2, 2, 6)))
    with pytest.raises(InputError, match="finite"):
        r.fkine([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(InputError):
        r.fkine(np.zeros((3, 5)))
    with pytest.raises(InputError, match="finite"):
        r.jacob0(np.full((2, 6), np.inf))
    with pytest.raises(ValueError):  # InputError is a ValueError
        r.jacob0([1, 2])
    with pytest.raises(ModelError, match="no robot `nope` in the zoo"):
        Robot.load("nope")


def _expected_rows():
    with open(BAD / "EXPECTED.tsv", newline="") as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    return [r for r in rows if not r["file"].endswith(".urdf")]


@pytest.mark.parametrize("row", _expected_rows(), ids=lambda r: r["file"])
def test_bad_robot_files_give_located_messages(row):
    path = BAD / row["file"]
    with pytest.raises(ModelError) as info:
        Robot.load(path)
    err = info.value
    assert row["phrase"] in str(err), str(err)
    assert err.file == str(path)
    if row["line"] != "-":
        assert err.line == int(row["line"]), str(err)
    if row["path"] != "-":
        assert err.path == row["path"], str(err)


def test_every_bad_file_is_in_the_expected_table():
    listed = {r["file"] for r in csv.DictReader(open(BAD / "EXPECTED.tsv"), delimiter="\t")}
    present = {p.name for p in BAD.iterdir() if p.suffix in (".yaml", ".json", ".urdf")}
    assert present == listed


# ---- CLI ------------------------------------------------------------------------------
def test_cli_describe_prints_table_and_analysis(cli):
    out = cli("describe", "textbook_rpr")
    assert out.returncode == 0, out.stderr
    assert "| pair | type" in out.stdout and "prismatic" in out.stdout
    assert "W = 6·3 − 5·3 = 3" in out.stdout
    js = cli("describe", "stanford", "--json")
    data = json.loads(js.stdout)
    assert data["structure"]["coordinate_system"] == "spherical"


def test_cli_fk_single_and_batch(cli, tmp_path):
    out = cli("fk", "textbook_rpr", "--q", "0,300,0", "--deg", "--mm", "--json")
    assert out.returncode == 0, out.stderr
    rec = json.loads(out.stdout)
    np.testing.assert_allclose(rec["position_m"], [-0.4, 0, 0.3], atol=1e-12)
    f = tmp_path / "q.csv"
    f.write_text("q1,q2,q3\n0,200,0\n90,300,45\n")
    out = cli("fk", "textbook_rpr", "--q-file", str(f), "--deg", "--mm", "--json")
    assert out.returncode == 0, out.stderr
    assert len(json.loads(out.stdout)) == 2
    txt = cli("fk", "puma560", "--q", "0,0,0,0,0,0", "--all")
    assert "T_06" in txt.stdout and "super-diagonal" in txt.stdout


def test_cli_errors_are_one_line_exit_2(cli):
    out = cli("describe", str(BAD / "both_theta_and_s_q.yaml"))
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1
    assert "both_theta_and_s_q.yaml:6" in out.stderr
    out = cli("fk", "puma560", "--q", "1,2")
    assert out.returncode == 2 and "has 2 values" in out.stderr


def test_cli_convert_never_overwrites(cli, tmp_path):
    target = tmp_path / "p.yaml"
    target.write_text("mine")
    out = cli("convert", "puma560", "--to", "modified", "-o", str(target))
    assert out.returncode == 2 and target.read_text() == "mine"
    out = cli("convert", "puma560", "--to", "modified")
    assert out.returncode == 0
    back = Robot.from_text(out.stdout, "converted.yaml")
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(back.fkine(q), models.load("puma560").fkine(q), atol=1e-9)


def test_native_batches_read_fortran_ordered_arrays_in_row_order():
    r = models.load("puma560")
    Q = np.random.default_rng(3).uniform(-1, 1, (7, 6))
    np.testing.assert_array_equal(r._native.fkine_batch(np.asfortranarray(Q)), r._native.fkine_batch(Q))
    np.testing.assert_array_equal(r._native.jacob0_batch(np.asfortranarray(Q)), r._native.jacob0_batch(Q))
