"""Interface tests of robocell.motion (the math is property-tested in Rust:
crates/robocell-motion/tests/splines.rs). Values checked against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from robocell.errors import InputError, LimitError
from robocell.motion import (
    CartesianPath,
    Limits,
    Spline,
    poly414,
    ptp_sync,
    sinusoidal,
    spline_7,
    spline_434,
    spline_33333,
    trapezoidal,
)

POINTS = np.array([[0.0, -0.5, 1.0], [0.1, -0.4, 1.1], [1.2, 0.3, 0.2], [1.3, 0.35, 0.1]])
TIMES = [0.0, 0.4, 2.1, 2.5]


@pytest.mark.parametrize(("law", "factor"), [(trapezoidal, 1.0), (sinusoidal, math.pi / 2), (poly414, 1.5)])
def test_ptp_laws_closed_forms(law, factor):
    m = law([0.0, 1.0], [2.0, -1.0], 3.0, [0.6, 1.0], [0.9, 0.5])
    v = np.array([2.0 / (0.3 + 1.5 + 0.45), -2.0 / (0.5 + 1.5 + 0.25)])
    assert np.allclose(m.cruise_velocity, v, rtol=1e-14)
    t = np.linspace(0.0, 3.0, 30001)
    q, qd, qdd = m.sample(t)
    assert q.shape == (30001, 2)
    assert np.allclose(q[-1], [2.0, -1.0], atol=1e-12) and np.allclose(q[0], [0.0, 1.0])
    peak = np.abs(qdd).max(axis=0)
    # the larger of the acceleration (t_p) and deceleration (t_T) peaks
    assert np.allclose(peak, factor * np.abs(v) / np.minimum([0.6, 1.0], [0.9, 0.5]), rtol=1e-6)
    assert np.allclose(m.peak_acceleration[:, 1], -factor * v / [0.9, 0.5], rtol=1e-14)
    assert np.allclose(m.peak_acceleration[:, 0], factor * v / [0.6, 1.0], rtol=1e-14)


def test_ptp_validation_names_axis():
    with pytest.raises(InputError, match=r"axis 1: t_p \+ t_T = 1.2 s exceeds T = 1 s"):
        trapezoidal([0, 0], [1, 1], 1.0, [0.5, 0.6], [0.5, 0.6])
    with pytest.raises(InputError, match="T = -1 s, must be > 0"):
        sinusoidal([0], [1], -1.0, 0.1)


def test_ptp_sync_slowest_axis_sets_time():
    m = ptp_sync([0, 0, 0], [1.0, 2.0, 0.5], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0])
    assert m.duration == pytest.approx(2.0 / 1.0 + 1.0 / 2.0, rel=1e-14)  # axis 1 cruises at vmax
    _, qd, qdd = m.sample(np.linspace(0, m.duration, 5001))
    assert np.all(np.abs(qd).max(axis=0) <= 1.0 + 1e-12)
    assert np.all(np.abs(qdd).max(axis=0) <= 2.0 + 1e-12)


def test_spline_434_interface_and_boundary():
    s = spline_434(TIMES, POINTS)
    assert s.degrees == [4, 3, 4] and s.counts() == (14, 14) and s.duration == 2.5
    q, qd, qdd = s.sample(TIMES)
    assert q.shape == (4, 3)
    assert np.allclose(q, POINTS, atol=1e-12)
    assert np.allclose(qd[[0, -1]], 0, atol=1e-12) and np.allclose(qdd[[0, -1]], 0, atol=1e-12)
    # normalised and real coefficients: a_k = c_k h^k
    for m, (cn, cr) in enumerate(zip(s.coefficients(True), s.coefficients(False), strict=True)):
        h = TIMES[m + 1] - TIMES[m]
        assert np.allclose(cn, cr * h ** np.arange(cn.shape[1]), rtol=1e-12, atol=1e-14)
    tab = s.coefficient_table()
    assert tab["a0"] == [[0.0], [-0.5], [1.0]] and abs(tab["a1"][0][0]) < 1e-12 and "c4" in tab


def test_seventh_degree_and_33333():
    s = spline_7(TIMES, POINTS)
    c = s.coefficients()[0]
    assert c.shape == (3, 8)
    assert np.allclose(c[:, 0], POINTS[0]) and np.allclose(c[:, 1:3], 0, atol=1e-9)
    assert np.allclose(s.sample(TIMES)[0], POINTS, atol=1e-10)
    f = spline_33333([0, 0.4, 1.0, 1.6, 2.1, 2.5], POINTS)
    assert f.counts() == (20, 20) and f.knot_prescribed == [True, True, False, False, True, True]


def test_extrema_at_least_dense_sampling():
    s = spline_434(TIMES, POINTS)
    t = np.linspace(0, 2.5, 20001)
    q, qd, qdd = s.sample(t)
    for quantity, vals in (("q", q), ("qd", qd), ("qdd", qdd)):
        exact = s.max_abs(quantity)
        dense = np.abs(vals).max(axis=0)
        assert np.all(exact >= dense - 1e-12) and np.allclose(exact, dense, rtol=1e-5)
    ex = s.extrema()
    assert len(ex) == 3 * 3 * 4 and {e.quantity for e in ex} == {"q", "qd", "qdd", "jerk"}


def test_check_and_scaling_land_on_limits():
    s = spline_434(TIMES, POINTS)
    lim = Limits(qd_max=[0.5] * 3, qdd_max=[1.0] * 3, q_max=[1.25, 1.0, 2.0])
    viol = s.check(lim)
    assert viol, "the planned move is too fast for these limits"
    v0 = next(v for v in viol if v.quantity == "q")
    assert v0.joint == 0 and v0.segment == 2 and v0.value == pytest.approx(1.3) and v0.limit == 1.25
    assert "joint 0 segment 2: q = 1.3" in str(v0)
    for mode in ("uniform", "per_segment"):
        f = s.scale_to_limits(0.5, 1.0, mode=mode)
        # uniform scaling lands on the binding limit; per segment each segment's duration is
        # found to 1e-7 of itself
        assert f.limit_ratio(0.5, 1.0) == pytest.approx(1.0, abs=1e-9 if mode == "uniform" else 1e-6)
        assert f.limit_ratio(0.5, 1.0) <= 1.0 + 1e-12
        assert not f.check({"qd_max": [0.5] * 3, "qdd_max": [1.0] * 3})
        assert np.allclose(f.knots, POINTS)
    assert s.scale_to_limits(0.5, 1.0, "per_segment").duration <= s.scale_to_limits(0.5, 1.0).duration


def test_unequal_durations_continuous_in_real_time():
    s = Spline.plan("4-3-4", [0.0, 0.3, 2.3, 2.5], [[0.0], [0.1], [1.4], [1.5]])
    for tk in (0.3, 2.3):
        _, qd, qdd = s.sample([tk - 1e-9, tk + 1e-9])
        assert abs(qd[0, 0] - qd[1, 0]) < 1e-6 and abs(qdd[0, 0] - qdd[1, 0]) < 1e-5


def test_general_and_conveyor():
    s = Spline.general([3, 3, 3, 3], [0, 0.5, 1.2, 2.0, 2.5], [[0.0], [0.1], None, [0.9], [1.0]], qd1="free")
    assert s.counts() == (16, 16)
    c = Spline.plan("4-3-4", TIMES, POINTS, qd0=[0.2, 0.0, 0.0])
    assert np.allclose(c.sample([0.0])[1], [[0.2, 0.0, 0.0]])
    with pytest.raises(LimitError, match="prescribed start velocity 0.2 exceeds its limit 0.1"):
        c.scale_to_limits(0.1, 1.0)


def test_bad_inputs_raise_typed_errors():
    with pytest.raises(InputError, match="times must increase strictly"):
        spline_434([0, 1, 1, 2], POINTS)
    with pytest.raises(InputError, match="14 conditions but 13 coefficients"):
        Spline.plan("4-3-3", TIMES, POINTS)
    with pytest.raises(InputError, match=r"knots\[1\]\[0\] is NaN, must be finite"):
        spline_434(TIMES, np.where(POINTS == 0.1, np.nan, POINTS))
    s = spline_434(TIMES, POINTS)
    with pytest.raises(InputError, match="vmax has 2 values, expected 3"):
        s.scale_to_limits([1, 1], 1)
    with pytest.raises(InputError, match=r"t\[1\] is NaN"):
        s.sample([0.0, np.nan])
    with pytest.raises(InputError, match="unknown scaling mode"):
        s.scale_to_limits(1, 1, mode="fast")
    with pytest.raises(InputError, match="unknown law"):
        ptp_sync([0], [1], [1], [1], law="cubic")


def _pose(p, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0, p[0]], [s, c, 0, p[1]], [0, 0, 1, p[2]], [0, 0, 0, 1.0]])


def test_cartesian_line_and_arc():
    line = CartesianPath.line(_pose([0, 0, 0.5], 0.0), _pose([0.3, 0.4, 0.5], 0.4))
    assert line.length == pytest.approx(0.5)
    r = line.sample(51, vmax=0.2, amax=0.5)
    assert r.poses.shape == (51, 4, 4) and r.t[-1] == pytest.approx(0.5 / 0.2 + 0.2 / 0.5)
    assert np.allclose(r.poses[-1], _pose([0.3, 0.4, 0.5], 0.4), atol=1e-12)
    assert np.abs(r.sd).max() <= 0.2 + 1e-12
    assert np.allclose(np.linalg.norm(r.velocity, axis=1), np.abs(r.sd))
    h = math.sqrt(0.5)
    arc = CartesianPath.arc(_pose([1, 0, 0], 0.0), [h, h, 0], _pose([0, 1, 0], 0.0))
    assert arc.length == pytest.approx(math.pi / 2)
    p = arc.sample(np.linspace(0, 1, 11), law="sinusoidal", duration=1.0).poses
    assert np.allclose(np.linalg.norm(p[:, :2, 3], axis=1), 1.0)
    with pytest.raises(InputError, match="collinear"):
        CartesianPath.arc(_pose([0, 0, 0], 0), [1, 0, 0], _pose([2, 0, 0], 0))
    with pytest.raises(InputError, match="not a rotation"):
        CartesianPath.line(np.ones((4, 4)), np.eye(4))


def test_exports(tmp_path):
    s = spline_434(TIMES, POINTS)
    s.to_csv(tmp_path / "a.csv", samples=11)
    rows = (tmp_path / "a.csv").read_text().splitlines()
    assert rows[0].startswith("t,q_q1,q_q2,q_q3,qd_q1") and len(rows) == 12
    d = s.to_dict(samples=5)
    assert d["counts"] == {"conditions": 14, "coefficients": 14} and len(d["samples"]["t"]) == 5
    s.plot(tmp_path / "a.svg", limits={"qd_max": [1, 1, 1]})
    assert (tmp_path / "a.svg").read_text().lstrip().startswith("<?xml")


def test_double_s_sync_within_limits():
    from robocell.motion import double_s_sync

    v, a, j = np.array([1.0, 2.0]), np.array([2.0, 3.0]), np.array([10.0, 20.0])
    m = double_s_sync([0.0, 1.0], [2.0, 0.9], v, a, j)
    assert m.phases.shape == (2, 4) and m.phases[0, 3] == pytest.approx(1.0)  # axis 0 is the slowest
    # axis 0 cruises: T = D/v + T_a with T_a = a/j + v/a
    assert m.duration == pytest.approx(2.0 / 1.0 + (2.0 / 10.0 + 1.0 / 2.0), rel=1e-14)
    t = np.linspace(0, m.duration, 20001)
    q, qd, qdd = m.sample(t)
    jk = m.jerk(t)
    assert np.allclose(q[-1], [2.0, 0.9]) and np.allclose(q[0], [0.0, 1.0])
    assert np.all(np.abs(qd).max(axis=0) <= v * (1 + 1e-12))
    assert np.all(np.abs(qdd).max(axis=0) <= a * (1 + 1e-12))
    assert np.all(np.abs(jk).max(axis=0) <= j * (1 + 1e-12))
    assert np.abs(qd[:, 0]).max() == pytest.approx(1.0, rel=1e-9)
    with pytest.raises(InputError, match="needs jmax"):
        ptp_sync([0], [1], [1], [1], law="double_s")


@pytest.mark.parametrize(
    "call",
    [
        lambda: Spline.plan("4-3-4", TIMES, np.zeros((4, 3, 2))),
        lambda: Spline.plan("4-3-4", TIMES, np.zeros((0, 3))),
        lambda: Spline.plan("4-3-4", [], POINTS),
        lambda: Spline.plan("x-y", TIMES, POINTS),
        lambda: Spline.plan("0-5-5", TIMES, POINTS),
        lambda: Spline.general([], [0.0], [[0.0]]),
        lambda: Spline.general([3, 3], [0, 1, 2], [[0.0], None, None]),
        lambda: CartesianPath.line(np.eye(3), np.eye(4)),
        lambda: CartesianPath.line(np.eye(4), np.eye(4)),
        lambda: trapezoidal([0, 0], [1], 1.0, 0.5),
        lambda: ptp_sync([0.0], [1.0], [0.0], [1.0]),
        lambda: spline_434(TIMES, POINTS).check({"qd_max": [1, 1]}),
        lambda: spline_434(TIMES, POINTS).check({"speed": [1, 1, 1]}),
        lambda: spline_434(TIMES, POINTS).max_abs("snap"),
    ],
)
def test_boundary_inputs_raise_input_errors(call):
    with pytest.raises(InputError):
        call()
