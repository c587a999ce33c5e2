"""Robotics Toolbox habits: named zoo configurations (inside the limits, FK against the
independent reference FK and closed forms), Robot.from_dh ≡ the YAML robot, jtraj
(quintic closed form, boundary conditions), ctraj (straight line, SLERP), IK branch
names ↔ numbers, and the CLI's --version, python -m robocell, closed pipe, warnings."""

from __future__ import annotations

import importlib.util
import math
import subprocess
import sys

import numpy as np
import pytest
import robocell
from robocell import Pose, Robot, models, motion
from robocell.ik import branch_bits, branch_name

from tests.conftest import ROOT, run_cli

ZOO_WITH_CONFIGS = ("puma560", "panda", "ur5", "irb140", "scara")


def reference_fk():
    """tools/reference_fk.py: numpy + PyYAML DH products, no robocell."""
    spec = importlib.util.spec_from_file_location("reference_fk", ROOT / "tools" / "reference_fk.py")
    assert spec and spec.loader
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ---- named configurations ---------------------------------------------------------------
@pytest.mark.parametrize("name", models.names())
def test_zoo_configs_are_inside_the_limits_and_match_the_reference_fk(name: str) -> None:
    robot = models.load(name)
    if name in ZOO_WITH_CONFIGS:
        assert len(robot.configs) >= 1
    ref = reference_fk().Robot(models.path(name))
    for cname, q in robot.configs.items():
        assert q.shape == (robot.n,)
        assert np.all(q >= robot.qlim[:, 0]) and np.all(q <= robot.qlim[:, 1]), cname
        np.testing.assert_allclose(robot.fkine(q), ref.fk(q), atol=1e-12, err_msg=cname)


def test_puma_named_configs_are_rtbs_and_match_closed_forms() -> None:
    puma = models.load("puma560")
    assert set(puma.configs) == {"qz", "qr", "qs", "qn"}
    d = math.pi / 180
    np.testing.assert_allclose(puma.configs["qr"], [0, 90 * d, -90 * d, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(puma.configs["qs"], [0, 0, -90 * d, 0, 0, 0], atol=1e-15)
    ref = reference_fk()
    rob = ref.Robot(models.path("puma560"))
    for q in puma.configs.values():  # Paul & Shimano's closed form, not a DH product
        np.testing.assert_allclose(puma.fkine(q), ref.puma_closed_form(rob, q), atol=1e-12)
    h = 0.67183  # shoulder height (base)
    # qz: the L-shaped zero pose (reference/fk/puma560.json case 1)
    np.testing.assert_allclose(
        puma.fkine(puma.configs["qz"])[:3, 3], [0.4521, -0.15005, h + 0.4318], atol=1e-12
    )
    # qr: arm straight up, tool frame = world frame rotated by nothing
    T = puma.fkine(puma.configs["qr"])
    np.testing.assert_allclose(T[:3, :3], np.eye(3), atol=1e-12)
    np.testing.assert_allclose(T[:3, 3], [0.0203, -0.15005, h + 0.4318 + 0.4318], atol=1e-12)
    # qs: arm stretched horizontally along x0, approach vector +x0
    T = puma.fkine(puma.configs["qs"])
    np.testing.assert_allclose(T[:3, 3], [0.4318 + 0.4318, -0.15005, h - 0.0203], atol=1e-12)
    np.testing.assert_allclose(T[:3, 2], [1, 0, 0], atol=1e-12)
    # qn: RTB writes q3 = +180°; the file's -180° is the same joint angle
    rtb_qn = np.array([0, 45 * d, 180 * d, 0, 45 * d, 0])
    np.testing.assert_allclose(puma.fkine(puma.configs["qn"]), puma.fkine(rtb_qn), atol=1e-12)


def test_irb140_home_is_abbs_calibration_pose() -> None:
    irb = models.load("irb140")
    T = irb.fkine(irb.configs["home"])
    np.testing.assert_allclose(T[:3, 3], [0.515, 0, 0.712], atol=1e-12)
    np.testing.assert_allclose(irb.configs["qz"], [0, math.pi / 2, 0, 0, 0, 0], atol=1e-15)


def test_configs_round_trip_through_to_dict_convert_and_units() -> None:
    puma = models.load("puma560")
    again = Robot.from_dict(puma.to_dict())
    assert again.configs.keys() == puma.configs.keys()
    for k in puma.configs:
        np.testing.assert_allclose(again.configs[k], puma.configs[k], atol=1e-15)
    mod = puma.convert("modified")
    for k, q in puma.configs.items():
        np.testing.assert_allclose(mod.fkine(q), puma.fkine(q), atol=1e-12)
        np.testing.assert_allclose(mod.configs[k], q, atol=1e-15)
    text = models.path("puma560").read_text()
    assert np.array_equal(Robot.from_text(text).configs["qr"], puma.configs["qr"])


def test_unknown_config_name_is_a_key_error_and_a_robocell_error() -> None:
    puma = models.load("puma560")
    assert "ready" not in puma.configs and puma.configs.get("ready") is None
    with pytest.raises(KeyError):
        puma.configs["ready"]
    with pytest.raises(robocell.InputError, match="known: qz, qr, qs, qn"):
        puma.configs["ready"]


BAD_CONFIGS = [
    ("qr: [0, 0]", "configs.qr", "has 2 values, expected 3"),
    ("qr: [0, 200, 999]", "configs.qr[2]", "outside joint 3's limits [-120, 120] deg"),
    ("qr: [0, 50, 0]", "configs.qr[1]", "outside joint 2's limits [100, 600] mm"),
    ("qr: [0, 200, x]", "configs.qr[2]", "expected a number"),
    ("9lives: [0, 200, 0]", "configs.9lives", "is not a name"),
]


@pytest.mark.parametrize(("entry", "path", "phrase"), BAD_CONFIGS)
def test_bad_configs_are_located(entry: str, path: str, phrase: str) -> None:
    text = models.path("textbook_rpr").read_text().replace("\njoints:", f"\nconfigs:\n  {entry}\njoints:")
    line = text.splitlines().index(f"  {entry}") + 1
    with pytest.raises(robocell.ModelError) as e:
        Robot.from_text(text, "arm.yaml")
    assert e.value.file == "arm.yaml" and e.value.line == line and e.value.path == path
    assert phrase in str(e.value) and str(e.value).startswith(f"arm.yaml:{line}:")


def test_an_error_elsewhere_in_a_file_with_configs_keeps_its_line() -> None:
    text = (
        models.path("textbook_rpr").read_text().replace("\njoints:", "\nconfigs:\n  qz: [0, 200, 0]\njoints:")
    )
    bad = text.replace("limits: [-120, 120]", "limits: [120, -120]")
    line = next(i for i, s in enumerate(bad.splitlines(), 1) if "[120, -120]" in s)
    with pytest.raises(robocell.ModelError) as e:
        Robot.from_text(bad, "arm.yaml")
    assert e.value.line == line and "joints[2].limits" in str(e.value), str(e.value)


# ---- from_dh --------------------------------------------------------------------------
def _rows_of(robot: Robot) -> list[tuple[object, object, float, float]]:
    """(theta, d, a, alpha) rows in SI from a zoo robot's file."""
    d = robot.to_dict()
    lu = {"m": 1.0, "cm": 0.01, "mm": 0.001}[d["units"]["length"]]
    au = math.pi / 180 if d["units"]["angle"] == "deg" else 1.0
    rows = []
    for j in d["joints"]:
        th = "q" if j["theta"] == "q" else j["theta"] * au
        s = "q" if j["s"] == "q" else j["s"] * lu
        rows.append((th, s, j["a"] * lu, j["alpha"] * au))
    return rows


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford", "textbook_rpr", "scara"])
def test_from_dh_is_the_yaml_robot(name: str) -> None:
    robot = models.load(name)
    d = robot.to_dict()
    au = math.pi / 180 if d["units"]["angle"] == "deg" else 1.0
    lu = {"m": 1.0, "cm": 0.01, "mm": 0.001}[d["units"]["length"]]
    scale = np.where(robot.prismatic, lu, au)
    offsets = np.array([j.get("offset", 0.0) for j in d["joints"]]) * scale
    built = Robot.from_dh(
        _rows_of(robot),
        robot.convention,
        qlim=robot.qlim,
        offset=offsets,
        base=robot.base,
        tool=Pose(robot.tool),
        name=name,
    )
    rng = np.random.default_rng(11)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    for _ in range(25):
        q = rng.uniform(lo, hi)
        np.testing.assert_allclose(built.fkine(q), robot.fkine(q), atol=1e-12)
        np.testing.assert_allclose(built.jacob0(q), robot.jacob0(q), atol=1e-12)
    np.testing.assert_allclose(built.qlim, robot.qlim, atol=1e-15)


def test_from_dh_file_units_and_bad_rows() -> None:
    deg = Robot.from_dh(
        [("q", 0, 0.5, 0), ("q", 0, 0.4, 0)],
        units={"angle": "deg", "length": "m"},
        qlim=[[-180, 180], [-170, 170]],
        configs={"up": [90, 0]},
    )
    np.testing.assert_allclose(deg.configs["up"], [math.pi / 2, 0], atol=1e-15)
    np.testing.assert_allclose(deg.fkine(deg.configs["up"])[:3, 3], [0, 0.9, 0], atol=1e-12)
    mm = Robot.from_dh([(0, "q", 0, 0)], units={"length": "mm"}, qlim=[[0, 500]])
    np.testing.assert_allclose(mm.qlim, [[0, 0.5]], atol=1e-15)
    with pytest.raises(robocell.InputError, match="exactly one of theta"):
        Robot.from_dh([("q", "q", 0, 0)])
    with pytest.raises(robocell.InputError, match="theta, d, a, alpha"):
        Robot.from_dh([(0, 0, 0)])
    with pytest.raises(robocell.InputError, match="qlim must have shape"):
        Robot.from_dh([("q", 0, 1, 0)], qlim=[[0, 1], [0, 1]])
    with pytest.raises(robocell.ModelError, match="outside joint 1's limits"):
        Robot.from_dh([("q", 0, 1, 0)], qlim=[[-1, 1]], configs={"far": [2.0]})


# ---- jtraj / ctraj --------------------------------------------------------------------
def quintic(q0, q1, v0, v1, T, t):
    """The quintic with q, q̇ given and q̈ = 0 at both ends, solved from its 6×6 system."""
    m = np.array(
        [
            [1, 0, 0, 0, 0, 0],
            [0, 1, 0, 0, 0, 0],
            [0, 0, 2, 0, 0, 0],
            [1, T, T**2, T**3, T**4, T**5],
            [0, 1, 2 * T, 3 * T**2, 4 * T**3, 5 * T**4],
            [0, 0, 2, 6 * T, 12 * T**2, 20 * T**3],
        ],
        dtype=float,
    )
    c = np.linalg.solve(m, np.array([q0, v0, 0.0, q1, v1, 0.0]))
    p = np.polynomial.Polynomial(c)
    return p(t), p.deriv(1)(t), p.deriv(2)(t)


@pytest.mark.parametrize("seed", range(8))
def test_jtraj_is_the_quintic(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 3
    q0, q1 = rng.uniform(-2, 2, n), rng.uniform(-2, 2, n)
    v0, v1 = (rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)) if seed % 2 else (np.zeros(n), np.zeros(n))
    T = rng.uniform(0.5, 3.0)
    t = np.linspace(0.0, T, 41)
    tr = motion.jtraj(q0, q1, t, qd0=v0, qd1=v1)
    for j in range(n):
        q, qd, qdd = quintic(q0[j], q1[j], v0[j], v1[j], T, t)
        np.testing.assert_allclose(tr.q[:, j], q, atol=1e-10)
        np.testing.assert_allclose(tr.qd[:, j], qd, atol=1e-9)
        np.testing.assert_allclose(tr.qdd[:, j], qdd, atol=1e-8)
    np.testing.assert_allclose(tr.q[[0, -1]], [q0, q1], atol=1e-12)
    np.testing.assert_allclose(tr.qd[[0, -1]], [v0, v1], atol=1e-10)
    np.testing.assert_allclose(tr.qdd[[0, -1]], 0.0, atol=1e-9)
    if seed % 2 == 0:  # zero end velocities: q0 + (q1 − q0)(10τ³ − 15τ⁴ + 6τ⁵)
        tau = t / T
        s = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
        np.testing.assert_allclose(tr.q, q0 + np.outer(s, q1 - q0), atol=1e-12)


def test_jtraj_with_a_count_samples_the_unit_interval() -> None:
    puma = models.load("puma560")
    tr = motion.jtraj(puma.configs["qz"], puma.configs["qr"], 11)
    assert len(tr) == 11
    np.testing.assert_allclose(tr.t, np.linspace(0, 1, 11))
    np.testing.assert_allclose(tr.q[5], (puma.configs["qz"] + puma.configs["qr"]) / 2, atol=1e-12)
    with pytest.raises(robocell.InputError, match="increasing"):
        motion.jtraj([0], [1], [0.0, 0.0, 1.0])


@pytest.mark.parametrize("seed", range(6))
def test_ctraj_is_a_straight_line_with_slerp(seed: int) -> None:
    rng = np.random.default_rng(50 + seed)
    a = Pose.RPY(rng.uniform(-1, 1, 3), t=rng.uniform(-1, 1, 3))
    b = Pose.RPY(rng.uniform(-1, 1, 3), t=rng.uniform(-1, 1, 3))
    s = np.linspace(0, 1, 9)
    P = motion.ctraj(a, b, s)
    assert P.shape == (9, 4, 4)
    np.testing.assert_allclose(P[0], a.A, atol=1e-12)
    np.testing.assert_allclose(P[-1], b.A, atol=1e-12)
    np.testing.assert_allclose(P[:, :3, 3], a.t + np.outer(s, b.t - a.t), atol=1e-12)
    whole, axis = (a.inv() @ b).angvec()
    for k, sk in enumerate(s):
        ang, ax = (a.inv() @ Pose(P[k])).angvec()  # one axis, angle growing linearly
        assert ang == pytest.approx(sk * whole, abs=1e-9)
        if ang > 1e-6:
            np.testing.assert_allclose(ax, axis, atol=1e-8)
        assert Pose(P[k]).allclose(a.interp(b, sk), 1e-12)


def test_ctraj_count_uses_the_trapezoidal_profile_and_allows_pure_rotation() -> None:
    a, b = Pose(), Pose.Rz(1.2)
    P = motion.ctraj(a, b, 7)
    assert np.all(P[:, :3, 3] == 0)
    yaw = np.array([Pose(m).rpy()[2] for m in P])
    # RTB's default profile: accelerate, cruise, decelerate a third of the time each
    t = np.linspace(0, 1, 7)
    s = np.where(t < 1 / 3, 2.25 * t**2, np.where(t <= 2 / 3, 1.5 * t - 0.25, 1 - 2.25 * (1 - t) ** 2))
    np.testing.assert_allclose(yaw, 1.2 * s, atol=1e-12)


# ---- IK branch names ------------------------------------------------------------------
CLOSED_FORM_ZOO = [n for n in models.names() if n not in ("panda", "textbook_rpr")]


@pytest.mark.parametrize("name", CLOSED_FORM_ZOO)
def test_branch_names_round_trip_on_every_branch(name: str) -> None:
    robot = models.load(name)
    rng = np.random.default_rng(5)
    seen: set[int] = set()
    for _ in range(40):
        q = rng.uniform(np.maximum(robot.qlim[:, 0], -3), np.minimum(robot.qlim[:, 1], 3))
        a = robot.ikine_a(robot.fkine(q))
        for bits, word in zip(a.branches, a.names, strict=True):
            seen.add(bits)
            assert branch_bits(word) == bits and branch_name(bits) == word
            assert branch_bits(branch_name(bits, words=True)) == bits
            np.testing.assert_array_equal(a.branch(word), a.branch(bits))
    assert seen
    for bits in range(8):
        assert branch_bits(branch_name(bits)) == bits


def test_puma_branch_letters_mean_what_rtb_means() -> None:
    """Right arm: wrist centre in front of the shoulder along x1; elbow up: the elbow
    above the shoulder–wrist line; noflip: q5 ≤ 0 (Corke's twists, RTB ``ikine_a``)."""
    puma = models.load("puma560")
    rng = np.random.default_rng(9)
    checked = 0
    for _ in range(60):
        q = rng.uniform(puma.qlim[:, 0], puma.qlim[:, 1])
        a = puma.ikine_a(puma.fkine(q))
        for qq, word in zip(a.solutions, a.names, strict=True):
            F = puma.fkine_all(qq)
            s, e, c = F[1][:3, 3], F[2][:3, 3], F[4][:3, 3]
            assert (word[0] == "r") == (np.dot(c - F[0][:3, 3], F[1][:3, 0]) > 0)
            up = np.cross(F[1][:3, 2], c - s)
            if abs(up[2]) > 1e-3 * np.linalg.norm(up):
                up = up if up[2] > 0 else -up
                assert (word[1] == "u") == (np.dot(e - s, up) > 0), word
            assert (word[2] == "n") == (qq[4] <= 0)
            checked += 1
    assert checked > 100


def test_config_strings_follow_rtbs_defaults_and_refuse_nonsense() -> None:
    assert branch_name(branch_bits("")) == "lun"  # RTB's default config
    assert branch_name(branch_bits("r")) == "run"
    assert branch_name(branch_bits("fd")) == "ldf"
    assert branch_bits("right-down flip") == branch_bits("rdf")
    puma = models.load("puma560")
    T = puma.fkine(np.array([0.2, 0.4, -0.6, 0.5, 0.7, 0.3]))
    a = puma.ikine_a(T)
    for word, q in zip(a.names, a.solutions, strict=True):
        np.testing.assert_allclose(puma.ikine(T, branch=word).q, q, atol=1e-9)
    for bad, phrase in (
        ("lr", "both"),
        ("x", "not a config letter"),
        ("sideways", "not a config letter"),
        ("left sideways", "not one of"),
    ):
        with pytest.raises(robocell.InputError, match=phrase):
            branch_bits(bad)
    with pytest.raises(robocell.InputError, match="0–7"):
        branch_name(8)


# ---- CLI ------------------------------------------------------------------------------
def test_version_and_python_dash_m() -> None:
    r = run_cli("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"robocell {robocell.__version__}"
    m = subprocess.run([sys.executable, "-m", "robocell", "--help"], capture_output=True, text=True)
    assert m.returncode == 0 and "usage: robocell" in m.stdout and "fk" in m.stdout


def test_a_closed_pipe_ends_quietly(tmp_path) -> None:
    rows = tmp_path / "q.csv"
    rows.write_text("0,0.1,0.2,0,0.1,0\n" * 3000)
    p = subprocess.Popen(
        [sys.executable, "-m", "robocell", "fk", "puma560", "--q-file", str(rows)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert p.stdout is not None and p.stderr is not None
    p.stdout.readline()
    p.stdout.close()  # the reader goes away, like `| head -1`
    err = p.stderr.read().decode()
    assert p.wait() == 141
    assert "BrokenPipe" not in err and "Traceback" not in err and err == ""


def test_fk_warns_about_degrees_given_as_radians() -> None:
    r = run_cli("fk", "puma560", "--q", "0,30,-45,0,10,0")
    assert r.returncode == 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("robocell: warning: --q: joint 2 = 30 rad")
    assert "add --deg" in lines[0]
    beyond = run_cli("fk", "puma560", "--q", "0,0,0,0,2,0")  # |q5| = 2 rad > 100°
    assert "joint 5 = 2 rad is outside its limits" in beyond.stderr
    quiet = run_cli("fk", "puma560", "--q", "0,30,-45,0,10,0", "--deg")
    assert quiet.stderr == ""
    mm = run_cli("fk", "textbook_rpr", "--q", "0,0.2,0")  # file lengths are mm: 0.2 mm < 100 mm
    assert mm.stderr == ""
    metres = run_cli("fk", "cylindrical", "--q", "0,500,300")
    assert "joint 2 = 500 m is outside its limits" in metres.stderr and "add --mm" in metres.stderr


def test_ik_warns_about_millimetres_given_as_metres() -> None:
    puma = models.load("puma560")
    r = run_cli("ik", "puma560", "--pose", "400,100,900")
    assert r.returncode == 1
    warn = [s for s in r.stderr.splitlines() if "warning" in s]
    assert len(warn) == 1
    distance = math.dist([400, 100, 900], puma.base[:3, 3])
    assert f"{distance:.4g} m from the base" in warn[0] and f"reach of {puma.reach:.4g} m" in warn[0]
    assert "add --mm" in warn[0]
    ok = run_cli("ik", "puma560", "--pose", "400,100,900", "--mm")
    assert "warning" not in ok.stderr
    q0 = run_cli("ik", "puma560", "--pose", "0.4,0.1,0.9", "--q0", "0,45,-90,0,0,0")
    assert "--q0: joint 2 = 45 rad" in q0.stderr


def test_reach_bounds_every_reachable_tool_point() -> None:
    for name in models.names():
        robot = models.load(name)
        rng = np.random.default_rng(1)
        lo = np.maximum(robot.qlim[:, 0], -10)
        hi = np.minimum(robot.qlim[:, 1], 10)
        T = robot.fkine(rng.uniform(lo, hi, size=(500, robot.n)))
        d = np.linalg.norm(T[:, :3, 3] - robot.base[:3, 3], axis=1)
        assert d.max() <= robot.reach + 1e-12, name
