"""robocell.Pose: round trips with 4×4 arrays and spatialmath SE3, the angle read-outs
against robocell's own angle code and closed forms, composition = matrix product, the
inverse, interpolation, and acceptance wherever a 4×4 pose is taken."""

from __future__ import annotations

import math

import numpy as np
import pytest
import robocell
from robocell import Pose, Robot
from robocell.spatial import pose_array, poses


def rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_pose(rng: np.random.Generator) -> np.ndarray:
    """A random rigid transform from a random unit quaternion (independent of robocell)."""
    w, x, y, z = rng.normal(size=4) / 1.0
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    a = np.eye(4)
    a[:3, :3] = r
    a[:3, 3] = rng.uniform(-2, 2, 3)
    return a


RNG_SEEDS = range(40)


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_pose_matrix_round_trip_and_parts(seed: int) -> None:
    a = random_pose(np.random.default_rng(seed))
    p = Pose(a)
    np.testing.assert_array_equal(p.A, a)
    np.testing.assert_array_equal(p.R, a[:3, :3])
    np.testing.assert_array_equal(p.t, a[:3, 3])
    np.testing.assert_array_equal(np.asarray(p), a)
    assert Pose(p) == p
    assert Pose.Rt(p.R, p.t).allclose(a, 0.0)


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_rpy_and_eul_against_closed_forms_and_robocell_angles(seed: int) -> None:
    rng = np.random.default_rng(seed)
    roll, yaw = rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 2)
    pitch = rng.uniform(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3)
    p = Pose.RPY([roll, pitch, yaw], t=[1, 2, 3])
    np.testing.assert_allclose(p.R, rz(yaw) @ ry(pitch) @ rx(roll), atol=1e-14)
    np.testing.assert_allclose(p.rpy(), [roll, pitch, yaw], atol=1e-12)
    np.testing.assert_allclose(p.rpy(), Robot.orientation(p.A, "rpy")[0], atol=0)
    np.testing.assert_allclose(p.rpy("deg"), np.degrees([roll, pitch, yaw]), atol=1e-10)

    phi, psi = rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 2)
    theta = rng.uniform(1e-3, math.pi - 1e-3)
    e = Pose.Eul([phi, theta, psi])
    np.testing.assert_allclose(e.R, rz(phi) @ ry(theta) @ rz(psi), atol=1e-14)
    np.testing.assert_allclose(e.eul(), [phi, theta, psi], atol=1e-12)
    np.testing.assert_allclose(e.eul(), Robot.orientation(e.A, "zyz")[0], atol=0)
    z = Pose.Eul([psi, theta, phi], convention="zxz")
    np.testing.assert_allclose(z.R, rz(psi) @ rx(theta) @ rz(phi), atol=1e-14)
    np.testing.assert_allclose(z.eul("zxz"), [psi, theta, phi], atol=1e-12)


def test_singular_sets_put_the_sum_in_the_last_angle() -> None:
    # pitch = π/2: R = Rz(y)·Ry(π/2)·Rx(r) depends on y − r only; roll is set to 0
    np.testing.assert_allclose(Pose.RPY([0.3, math.pi / 2, 0.2]).rpy(), [0, math.pi / 2, -0.1], atol=1e-12)
    # θ = 0: Rz(φ)·Rz(ψ) depends on φ + ψ only; φ is set to 0
    np.testing.assert_allclose(Pose.Eul([0.3, 0.0, 0.2]).eul(), [0, 0, 0.5], atol=1e-12)


def test_elementary_rotations_and_translation() -> None:
    np.testing.assert_allclose(Pose.Rx(0.3).R, rx(0.3), atol=1e-15)
    np.testing.assert_allclose(Pose.Ry(30, unit="deg").R, ry(math.radians(30)), atol=1e-15)
    np.testing.assert_allclose(Pose.Rz(-1.2).R, rz(-1.2), atol=1e-15)
    np.testing.assert_array_equal(Pose.Trans(1, 2, 3).t, [1, 2, 3])
    np.testing.assert_array_equal(Pose.Trans([1, 2, 3]).A, Pose.Trans(1, 2, 3).A)
    assert Pose() == Pose(np.eye(4))


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_composition_is_the_matrix_product_and_inverse_is_closed_form(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    a, b = random_pose(rng), random_pose(rng)
    np.testing.assert_allclose((Pose(a) @ Pose(b)).A, a @ b, atol=1e-15)
    np.testing.assert_allclose((Pose(a) * Pose(b)).A, a @ b, atol=1e-15)
    np.testing.assert_allclose((Pose(a) @ b).A, a @ b, atol=1e-15)
    np.testing.assert_allclose((a @ Pose(b)).A, a @ b, atol=1e-15)
    np.testing.assert_allclose(Pose(a).inv().A, np.linalg.inv(a), atol=1e-13)
    assert (Pose(a) @ Pose(a).inv()).allclose(np.eye(4), 1e-13)
    x = rng.normal(size=3)
    np.testing.assert_allclose(Pose(a) @ x, (a @ np.r_[x, 1])[:3], atol=1e-14)
    xs = rng.normal(size=(3, 5))
    np.testing.assert_allclose(Pose(a) * xs, (a @ np.vstack([xs, np.ones(5)]))[:3], atol=1e-14)


@pytest.mark.parametrize("seed", range(10))
def test_interp_ends_and_halfway_angle(seed: int) -> None:
    rng = np.random.default_rng(200 + seed)
    a, b = Pose(random_pose(rng)), Pose(random_pose(rng))
    assert a.interp(b, 0.0).allclose(a, 1e-12)
    assert a.interp(b, 1.0).allclose(b, 1e-9)
    mid = a.interp(b, 0.5)
    np.testing.assert_allclose(mid.t, (a.t + b.t) / 2, atol=1e-14)
    whole, _ = (a.inv() @ b).angvec()
    half, _ = (a.inv() @ mid).angvec()
    assert half == pytest.approx(whole / 2, abs=1e-9)


def test_printing_states_units_and_conventions() -> None:
    p = Pose.RPY([10, 20, 30], unit="deg", t=[0.1, 0.2, 0.3])
    assert repr(p) == "Pose(t=[0.1, 0.2, 0.3] m, rpy=[10, 20, 30] deg)"
    lines = str(p).splitlines()
    assert len(lines) == 4 and lines[3].split()[1:5] == ["0.000000", "0.000000", "0.000000", "1.000000"]


def test_pose_is_immutable_and_bad_input_is_refused() -> None:
    p = Pose.Trans(1, 0, 0)
    with pytest.raises(ValueError):
        p.A[0, 3] = 5.0
    np.asarray(p)[0, 3] = 5.0  # a copy: the pose is unchanged
    assert p.t[0] == 1.0
    with pytest.raises(robocell.InputError, match="not a rigid transform"):
        Pose(np.eye(4) * 2.0)
    with pytest.raises(robocell.InputError, match="shape"):
        Pose(np.eye(3))
    with pytest.raises(robocell.InputError, match="rad' or 'deg"):
        Pose.Rx(1.0, unit="grad")
    with pytest.raises(robocell.InputError, match="zyz"):
        p.eul("xyz")
    with pytest.raises(robocell.InputError, match=r"\[0, 1\]"):
        p.interp(Pose(), 1.5)


def test_batch_conversion() -> None:
    rng = np.random.default_rng(7)
    mats = np.array([random_pose(rng) for _ in range(4)])
    ps = poses(mats)
    assert len(ps) == 4 and all(isinstance(p, Pose) for p in ps)
    np.testing.assert_array_equal(pose_array(ps), mats)
    np.testing.assert_array_equal(pose_array(ps[0]), mats[0])


# ---- accepted wherever a 4×4 pose is ----------------------------------------------------
def test_ik_entry_points_accept_a_pose_like_the_array() -> None:
    puma = Robot.load("puma560")
    q = np.array([0.2, 0.4, -0.6, 0.5, 0.7, 0.3])
    T = puma.fkine(q)
    P = puma.fkine_pose(q)
    assert isinstance(P, Pose)
    np.testing.assert_array_equal(P.A, T)
    np.testing.assert_array_equal(puma.ikine_LM(P).q, puma.ikine_LM(T).q)
    np.testing.assert_array_equal(puma.ikine_a(P).solutions, puma.ikine_a(T).solutions)
    np.testing.assert_array_equal(puma.ikine(P, q).q, puma.ikine(T, q).q)
    np.testing.assert_array_equal(Robot.orientation(P)[0], Robot.orientation(T)[0])
    np.testing.assert_array_equal(Robot.direction_angles(P), Robot.direction_angles(T))
    np.testing.assert_array_equal(Robot.super_diagonal(P), Robot.super_diagonal(T))
    qs = np.array([q, q + 0.05, q + 0.1])
    batch = puma.fkine_pose(qs)
    assert isinstance(batch, list) and len(batch) == 3
    np.testing.assert_array_equal(puma.ikine_LM(batch).q, puma.ikine_LM(puma.fkine(qs)).q)
    tr = puma.track(batch, q0=q)
    assert tr.success
    np.testing.assert_allclose(tr.q, qs, atol=1e-8)


def test_motion_accepts_poses() -> None:
    from robocell import motion

    a, b = Pose.Trans(0.1, 0, 0.3), Pose.RPY([0, 0, 0.5], t=[0.4, 0.1, 0.3])
    np.testing.assert_array_equal(motion.ctraj(a, b, 5), motion.ctraj(a.A, b.A, 5))
    line = motion.CartesianPath.line(a, b)
    assert line.length == pytest.approx(float(np.linalg.norm(b.t - a.t)), abs=1e-12)
    np.testing.assert_array_equal(line.poses([0.05]), motion.CartesianPath.line(a.A, b.A).poses([0.05]))
    from robocell import ik

    e = Pose.Eul([0.3, 0.5, 0.2])
    assert ik.zyz(e) == ik.zyz(e.R)
    np.testing.assert_array_equal(ik.line(a, b, 1.0, 5)[1], ik.line(a.A, b.A, 1.0, 5)[1])


def test_base_and_tool_take_a_pose() -> None:
    puma = Robot.load("puma560")
    q = np.array([0.1, 0.5, -0.4, 0.3, 0.6, -0.2])
    tool = Pose.RPY([0.1, 0.2, 0.3], t=[0.0, 0.0, 0.12])
    base = Pose.Trans(1.0, -0.5, 0.2) @ Pose.Rz(0.7)
    moved = puma.with_tool(tool).with_base(base)
    np.testing.assert_allclose(moved.fkine(q), base.A @ _without_base(puma, q) @ tool.A, atol=1e-12)
    np.testing.assert_allclose(moved.base, base.A, atol=1e-15)
    np.testing.assert_allclose(moved.tool, tool.A, atol=1e-15)
    assert moved.configs.keys() == puma.configs.keys()


def _without_base(robot: Robot, q: np.ndarray) -> np.ndarray:
    """T_0n of the arm alone: world_from_tool with base and tool removed."""
    return np.linalg.inv(robot.base) @ robot.fkine(q) @ np.linalg.inv(robot.tool)


# ---- spatialmath interop (the `rtb` extra) ----------------------------------------------
def test_se3_round_trip_and_acceptance() -> None:
    sm = pytest.importorskip("spatialmath")
    rng = np.random.default_rng(3)
    a = random_pose(rng)
    se3 = Pose(a).to_se3()
    assert isinstance(se3, sm.SE3)
    np.testing.assert_array_equal(se3.A, a)
    assert Pose.from_se3(se3) == Pose(a)
    np.testing.assert_allclose(Pose(a).rpy(), se3.rpy(), atol=1e-12)
    np.testing.assert_allclose(Pose(a).eul(), se3.eul(), atol=1e-12)
    singular_sets = (
        Pose.RPY([0.3, math.pi / 2, 0.2]),
        Pose.Eul([0.3, 0.0, 0.2]),
        Pose.Eul([0.3, math.pi, 0.2]),
    )
    for singular in singular_sets:
        np.testing.assert_allclose(singular.rpy(), singular.to_se3().rpy(), atol=1e-12)
        np.testing.assert_allclose(singular.eul(), singular.to_se3().eul(), atol=1e-12)
    assert (sm.SE3.Rx(0.3) * Pose.Trans(1, 0, 0)).allclose(sm.SE3.Rx(0.3).A @ Pose.Trans(1, 0, 0).A, 1e-15)
    puma = Robot.load("puma560")
    q = np.array([0.2, 0.4, -0.6, 0.5, 0.7, 0.3])
    T = puma.fkine(q)
    np.testing.assert_array_equal(puma.ikine_LM(sm.SE3(T, check=False)).q, puma.ikine_LM(T).q)
    many = sm.SE3([sm.SE3(T, check=False), sm.SE3(T, check=False)])
    assert pose_array(many).shape == (2, 4, 4)
    assert len(puma.ikine_LM(many)) == 2


def test_npod_takes_an_se3_pose_like_its_platform_pose() -> None:
    from robocell.parallel import NPod
    from robocell.parallel import Pose as PlatformPose

    from tests.conftest import ROOT

    pod = NPod.load(ROOT / "examples/platforms/hexapod.yaml")
    home = pod.home
    moved = Pose.Rt(home.rotation, home.position) @ Pose.RPY([0.02, -0.03, 0.05], t=[0.01, -0.02, 0.015])
    platform = PlatformPose(moved.t.copy(), moved.R.copy())
    np.testing.assert_array_equal(pod.ik(moved).lengths, pod.ik(platform).lengths)
    np.testing.assert_array_equal(pod.cone_angles(moved), pod.cone_angles(platform))
    batch = pod.ik([moved, moved])
    np.testing.assert_array_equal(np.asarray(batch.lengths)[1], pod.ik(platform).lengths)


def test_one_matrix_rigid_test_agrees_with_the_batch_test():
    """check_rigid's plain-float test of one 4x4 accepts exactly what its vectorised batch
    test accepts: rigid transforms, near-rigid ones within the tolerance; not reflections,
    bad last rows, non-finite values or rotations off by more than the tolerance."""
    from robocell.errors import InputError
    from robocell.spatial.pose import RIGID_TOLERANCE, _is_rigid_4x4, check_rigid

    rng = np.random.default_rng(7)
    cases = []
    for _ in range(200):
        q, _r = np.linalg.qr(rng.normal(size=(3, 3)))
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = q, rng.normal(size=3)
        kind = rng.integers(6)
        if kind == 1:
            T[:3, :3] += rng.normal(size=(3, 3)) * RIGID_TOLERANCE * rng.choice([0.1, 10.0])
        elif kind == 2:
            T[3, rng.integers(4)] += rng.choice([1e-10, 1e-8])
        elif kind == 3:
            T[rng.integers(4), rng.integers(4)] = rng.choice([np.nan, np.inf])
        elif kind == 4:
            T[:3, 0] *= -1.0  # a reflection flips the determinant's sign either way
        cases.append(T)

    def batch_ok(T):
        try:
            check_rigid(np.stack([T, np.eye(4)]))  # a batch of two never takes the one-matrix path
            return True
        except InputError:
            return False

    verdicts = [(_is_rigid_4x4(T.tolist()), batch_ok(T)) for T in cases]
    assert all(a == b for a, b in verdicts)
    assert {a for a, _ in verdicts} == {True, False}
    for T in cases:  # and the public check raises (the batch's message) exactly when refused
        assert (check_rigid(T) is T) if batch_ok(T) else pytest.raises(InputError, check_rigid, T)
