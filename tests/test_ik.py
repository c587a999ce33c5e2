"""Inverse kinematics from Python: interface, shapes, reasons, CLI.

The mathematics is tested in Rust (crates/robocell-core/tests/ik.rs); here: the
mixin methods, result types, batching, errors and the ``ik`` / ``track`` commands.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from robocell import InputError, ModelError, Robot
from robocell import ik as rik

ROOT = Path(__file__).resolve().parent.parent


def random_q(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    lim = np.where(np.isfinite(robot.qlim), robot.qlim, np.array([-3.0, 3.0]))
    return rng.uniform(lim[:, 0], lim[:, 1])


@pytest.mark.parametrize("name", ["puma560", "ur5", "panda", "stanford", "scara", "cylindrical", "rp_arm"])
def test_ikine_lm_round_trip_batch(name: str) -> None:
    robot = Robot.load(name)
    rng = np.random.default_rng(3)
    qs = np.array([random_q(robot, rng) for _ in range(30)])
    T = np.array([robot.fkine(q) for q in qs])
    sols = robot.ikine_LM(T)
    assert isinstance(sols, rik.IKSolutions)
    assert sols.q.shape == (30, robot.n) and sols.residual.shape == (30, 2)
    assert sols.success.all(), [s for s in sols.reason if s != "converged"]
    lim = robot.qlim
    assert np.all(sols.q >= lim[:, 0]) and np.all(sols.q <= lim[:, 1])
    for k in range(30):
        assert np.linalg.norm(robot.fkine(sols.q[k])[:3, 3] - T[k, :3, 3]) <= 1e-9
    one = robot.ikine_LM(T[0])
    assert isinstance(one, rik.IKSolution) and one.success and one.reason == "converged"


def test_reasons_unreachable_and_joint_limits() -> None:
    puma = Robot.load("puma560")
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 0.5]
    s = puma.ikine_LM(far, max_searches=5)
    assert not s.success and s.reason == "unreachable"
    q = np.array([0.3, 0.5, -1.0, 0.2, np.radians(150), 0.1])
    s = puma.ikine_LM(puma.fkine(q), max_searches=20)
    assert not s.success and s.reason == "joint_limits"
    assert np.all(s.q <= puma.qlim[:, 1]) and np.all(s.q >= puma.qlim[:, 0])


def test_ikine_a_all_branches_and_choice() -> None:
    puma = Robot.load("puma560")
    q = np.array([0.2, 0.4, -0.6, 0.5, 0.7, 0.3])
    T = puma.fkine(q)
    a = puma.ikine_a(T)
    assert a.method == "RRR angular + spherical wrist" == puma.ikine_a_method()
    assert len(a) + len(a.dropped) == 8
    for sol in a.solutions:
        assert np.allclose(puma.fkine(sol), T, atol=1e-9)
    assert np.allclose(a.nearest(q), q, atol=1e-9)
    b = a.branches[int(np.argmin(np.abs(a.solutions - q).max(axis=1)))]
    # the same branch for a nearby pose gives the nearby solution
    q2 = q + 0.05
    sol = puma.ikine(puma.fkine(q2), branch=b)
    assert sol.success and np.allclose(sol.q, q2, atol=1e-7)
    with pytest.raises(ModelError, match="no closed-form"):
        Robot.load("panda").ikine_a(T)


def test_gimbals_lagrange_spline_differences() -> None:
    R = Robot.orientation  # noqa: F841  (the lead's read-out exists; we test ours)
    Rz = lambda a: np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])  # noqa: E731
    Ry = lambda a: np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])  # noqa: E731
    M = Rz(0.4) @ Ry(0.9) @ Rz(-1.1)
    sols = rik.zyz(M)
    assert len(sols) == 2 and np.allclose(sols[0], (0.4, 0.9, -1.1))
    for phi, th, psi in sols:
        assert np.allclose(Rz(phi) @ Ry(th) @ Rz(psi), M)
    assert np.allclose(rik.lagrange_polynomial([0, 2, 4], [50, 60, 40]), [50, 12.5, -3.75])
    assert np.allclose(rik.lagrange([0, 2, 4], [50, 60, 40], [1.0]), [-3.75 + 12.5 + 50])
    v, d, dd = rik.spline([0, 1, 2, 3], [0, 1, 2, 3], [0.5, 2.5])
    assert np.allclose(v, [0.5, 2.5]) and np.allclose(d, 1.0)
    qd, qdd = rik.central_differences([0, 2, 4], [[50.0], [60.0], [40.0]])
    assert qd[1, 0] == pytest.approx((40 - 50) / 4) and qdd[1, 0] == pytest.approx((40 - 120 + 50) / 4)
    with pytest.raises(InputError, match="increase"):
        rik.lagrange([0, 2, 2], [1, 2, 3], [1.0])


def test_penalty_method_and_velocity_control() -> None:
    rpr = Robot.load("textbook_rpr")
    q = np.array([0.4, 0.35, -0.5])
    r = rpr.ikine_penalty(rpr.fkine(q), [0.3, 0.3, -0.3])
    assert r.converged and r.criterion < 1e-12 and np.allclose(r.q, q, atol=1e-4)
    rp = Robot.load("rp_arm")
    q1, q2 = 0.3, 0.1
    inv = rp.jacobian_inverse([q1, q2])
    rr = 0.3 + q2
    assert np.allclose(inv, [[-np.sin(q1) / rr, np.cos(q1) / rr], [np.cos(q1), np.sin(q1)]])
    rates = rp.joint_rates([q1, q2], [0.1, 0.0])
    assert rates.exact and rates.rows == [0, 1]
    tr = rp.resolved_rate([0.0, 0.1], [0.0, 0.5, 1.0], [[0.1, 0.0]] * 3)
    assert np.allclose(tr.q[-1], [0.0, 0.2])
    assert tr.manipulability.shape == (3,)


def test_track_line_and_deviation() -> None:
    puma = Robot.load("puma560")
    qa = np.array([0.1, 0.6, -1.2, 0.3, 0.8, 0.2])
    A = puma.fkine(qa)
    B = A.copy()
    B[:3, 3] += [0.0, 0.2, -0.1]
    t, poses = rik.line(A, B, 2.0, 11)
    assert poses.shape == (11, 4, 4) and t.shape == (11,)
    tr = puma.track(poses, t, qa)
    assert tr.success and tr.q.shape == (11, 6) and not [j for j in tr.jumps if j.kind == "branch_flip"]
    assert tr.manipulability.shape == (11,) and np.all(tr.manipulability > 0)
    assert tr.manipulability[0] == pytest.approx(puma.manipulability(tr.q[0]))
    dev = puma.path_deviation(tr.t, tr.q, poses[:, :3, 3])
    assert 0 < dev.max < 1e-2 and dev.per_segment.shape == (10,)


def test_cli_ik_and_track(cli, tmp_path: Path) -> None:
    r = cli("ik", "puma560", "--pose", "0.5,0.1,0.4,180,0,0", "--deg", "--method", "all", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["lm"]["success"] and d["lm"]["reason"] == "converged"
    assert d["analytic"]["solutions"]
    r = cli("ik", "puma560", "--pose", "3,0,0")
    assert r.returncode == 1 and "unreachable" in r.stdout
    r = cli("ik", "puma560", "--pose", "1,2")
    assert r.returncode == 2 and "--pose needs" in r.stderr
    svg = tmp_path / "track.svg"
    r = cli("track", "puma560", str(ROOT / "examples/paths/puma_line.yaml"), "--plot", str(svg), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["success"] and len(d["q"]) == 21 and d["deviation"]["max_m"] < 0.01
    assert svg.read_text().lstrip().startswith("<?xml")
    r = cli("track", "rp_arm", str(ROOT / "examples/paths/rp_arm_line.csv"))
    assert r.returncode == 0, r.stderr + r.stdout
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x,y\n0,1,2\n")
    r = cli("track", "rp_arm", str(bad))
    assert r.returncode == 2 and "header must name t,x,y,z" in r.stderr


def _expected() -> list[tuple[str, str]]:
    rows = []
    for line in (ROOT / "tests/bad/ik/EXPECTED.tsv").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, phrase = line.split("\t")
            rows.append((name, phrase))
    return rows


@pytest.mark.parametrize(("name", "phrase"), _expected())
def test_bad_path_files(cli, name: str, phrase: str) -> None:
    r = cli("track", "rp_arm", str(ROOT / "tests/bad/ik" / name))
    assert r.returncode == 2, r.stdout + r.stderr
    assert phrase in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def test_penalty_method_step_rules_and_residual() -> None:
    """A target where the textbook's fixed step h = 0.5 falls into a 2-cycle 5.9 mm away
    (h·λmax just above 2): backtracking converges, central differences more closely."""
    rpr = Robot.load("textbook_rpr")
    q, q0 = np.array([-0.014, 0.5367, -1.7322]), [-0.2084, 0.5084, -1.7127]
    T = rpr.fkine(q)
    fixed = rpr.ikine_penalty(T, q0, step="fixed")
    assert not fixed.converged and 5e-3 < fixed.position_residual < 7e-3
    assert fixed.reason.startswith("iteration limit, but √R")
    bt = rpr.ikine_penalty(T, q0)
    assert bt.converged and bt.position_residual < 1e-6 and bt.reason == "step below delta"
    c = rpr.ikine_penalty(T, q0, difference="central")
    assert c.converged and c.position_residual < 1e-8 and np.allclose(c.q, q, atol=1e-7)
    assert c.evaluations > c.iterations
    with pytest.raises(InputError, match="step = `armijo`"):
        rpr.ikine_penalty(T, q0, step="armijo")
    with pytest.raises(InputError, match="difference"):
        rpr.ikine_penalty(T, q0, difference="backward")
