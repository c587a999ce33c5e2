"""Motion laws and joint-space splines with exact limit checks (textbook §6.1, §15).

- Point-to-point laws of textbook §6.1: :func:`trapezoidal` (rectangular
  acceleration), :func:`sinusoidal`, :func:`poly414`, any of them with
  per-axis ``tp``/``tT``; :func:`ptp_sync` for the minimal-time synchronised move
  from velocity and acceleration limits.
- Multi-segment splines of textbook §15 solved by one general solver that is C2
  in real time: :meth:`Spline.plan` with a family (``"7"``, ``"4-3-4"``,
  ``"3-5-3"``, ``"5-2-4"``, ``"4-2-5"``, ``"3-3-3-3-3"``, ``"through"``,
  ``"free"``, any ``"d-d-…-d"``) or :meth:`Spline.general`.
- Exact extrema (:meth:`Spline.extrema`), limit checks (:meth:`Spline.check`) and
  least-time scaling (:meth:`Spline.scale_to_limits`).
- Cartesian straight-line and circular-arc gripper paths (:class:`CartesianPath`)
  with a law along the arc length, for departure and approach segments.
- Robotics Toolbox-style helpers: :func:`jtraj` (joint-space quintic with q, q̇, q̈
  samples) and :func:`ctraj` (straight-line poses with SLERP orientation).

Units are SI: joint values in rad (revolute) or m (prismatic), time in s.
Arrays returned by ``sample`` have shape ``(len(t), n_joints)``.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell import _native
from robocell.errors import InputError

FloatArray = NDArray[np.float64]
LAWS = ("trapezoidal", "sinusoidal", "poly414")
SEGMENT_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def _vec(x: ArrayLike, what: str, n: int | None = None, broadcast: bool = False) -> list[float]:
    """A finite float list of length ``n`` (one value broadcast to ``n`` when
    ``broadcast``, for per-joint limits); cheap for small inputs."""
    try:
        lst: list[float] = np.asarray(x, dtype=np.float64).ravel().tolist()
    except (TypeError, ValueError) as err:
        raise InputError(f"{what} must be numbers: {err}") from None
    if broadcast and n is not None and len(lst) == 1 and n > 1:
        lst = lst * n
    if n is not None and len(lst) != n:
        raise InputError(f"{what} has {len(lst)} values, expected {n}")
    if not all(map(math.isfinite, lst)):
        raise InputError(f"{what} has a non-finite value: {lst}")
    return lst


def _rows(x: ArrayLike, what: str) -> list[list[float]]:
    a = np.asarray(x, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise InputError(f"{what} must be 2-D (points × joints), got shape {a.shape}")
    return [[float(v) for v in row] for row in a]


def _times(t: ArrayLike) -> FloatArray:
    return np.ascontiguousarray(np.asarray(t, dtype=float).reshape(-1))


# --------------------------------------------------------------------------- results


@dataclass(frozen=True)
class Extremum:
    """Maximum and minimum of one quantity (``q``, ``qd``, ``qdd``, ``jerk``) of one
    joint on one segment; times in s (absolute), values in the joint's SI unit."""

    joint: int
    segment: int
    quantity: str
    t_max: float
    max: float
    t_min: float
    min: float


@dataclass(frozen=True)
class Violation:
    """One limit violation: the worst value of ``quantity`` on ``segment`` of ``joint``."""

    joint: int
    segment: int
    quantity: str
    t: float
    value: float
    limit: float

    def __str__(self) -> str:
        return (
            f"joint {self.joint} segment {self.segment}: {self.quantity} = {self.value:.6g} "
            f"at t = {self.t:.6g} s exceeds the limit {self.limit:.6g}"
        )


@dataclass
class Limits:
    """Per-joint drive limits (any may be ``None``): position range ``[q_min, q_max]``,
    symmetric ``|qd| ≤ qd_max``, ``|qdd| ≤ qdd_max``, ``|jerk| ≤ jerk_max`` (SI)."""

    q_min: Sequence[float] | None = None
    q_max: Sequence[float] | None = None
    qd_max: Sequence[float] | None = None
    qdd_max: Sequence[float] | None = None
    jerk_max: Sequence[float] | None = None

    @classmethod
    def coerce(cls, limits: Limits | dict[str, Any] | None) -> Limits:
        if limits is None:
            return cls()
        if isinstance(limits, Limits):
            return limits
        unknown = set(limits) - {"q_min", "q_max", "qd_max", "qdd_max", "jerk_max"}
        if unknown:
            raise InputError(
                f"unknown limit(s) {sorted(unknown)}; expected q_min, q_max, qd_max, qdd_max, jerk_max"
            )
        return cls(**limits)

    def lists(self, n: int) -> dict[str, list[float] | None]:
        out: dict[str, list[float] | None] = {}
        for name in ("q_min", "q_max", "qd_max", "qdd_max", "jerk_max"):
            v = getattr(self, name)
            out[name] = None if v is None else _vec(v, f"limits.{name}", n, True)
        return out


# --------------------------------------------------------------------------- splines


class Spline:
    """A multi-segment polynomial joint trajectory, C2 in real time.

    Segment ``m`` spans ``[times[m], times[m+1]]``; its polynomial in normalised time
    ``τ = (t − t_m)/h_m`` has coefficients ``coefficients(normalised=True)[m]`` (the
    textbook's a, b, c … for m = 0, 1, 2 …), in real local time ``s = t − t_m``
    ``coefficients()[m]``.
    """

    def __init__(self, native: Any) -> None:
        self._s = native

    # ---- construction
    @classmethod
    def plan(
        cls,
        family: str | Sequence[int],
        times: ArrayLike,
        q_points: ArrayLike,
        *,
        qd0: ArrayLike | None = None,
        qdd0: ArrayLike | None = None,
        qd1: ArrayLike | None = None,
        qdd1: ArrayLike | None = None,
    ) -> Spline:
        """Plan a named family through joint values ``q_points`` (rows = points,
        columns = joints) at knot ``times`` (s).

        ``family``: ``"7"`` (one degree-7 polynomial; 4 times and 4 points A_H, A_Y,
        A_П, A_K), ``"4-3-4"``, ``"3-5-3"``, ``"5-2-4"``, ``"4-2-5"``,
        ``"3-3-3-3-3"`` or any degree list; ``"through"`` (4-3-…-3-4, every knot
        prescribed); ``"free"`` (interior free, degree sum 5 + 2M). ``q_points`` has
        one row per knot, or 4 rows (A_H, A_Y, A_П, A_K) for free-interior families.
        Boundary velocities/accelerations default to zero; pass arrays (one value per
        joint) for a non-zero start/end (e.g. a conveyor).
        """
        fam = family if isinstance(family, str) else "-".join(str(int(d)) for d in family)
        pts = np.asarray(q_points, dtype=np.float64)
        if pts.ndim == 1:
            pts = pts[:, None]
        if pts.ndim != 2:
            raise InputError(f"q_points must be 2-D (points × joints), got shape {pts.shape}")
        n = pts.shape[1]
        opt = [
            None if v is None else _vec(v, name, n)
            for v, name in ((qd0, "qd0"), (qdd0, "qdd0"), (qd1, "qd1"), (qdd1, "qdd1"))
        ]
        tv = np.asarray(times, dtype=np.float64).reshape(-1)
        return cls(_native.MotionSpline.from_family(fam, tv, pts, *opt))

    @classmethod
    def general(
        cls,
        degrees: Sequence[int],
        times: ArrayLike,
        knots: Sequence[ArrayLike | None],
        *,
        qd0: ArrayLike | str | None = None,
        qdd0: ArrayLike | str | None = None,
        qd1: ArrayLike | str | None = None,
        qdd1: ArrayLike | str | None = None,
        via: Sequence[tuple[float, ArrayLike]] = (),
    ) -> Spline:
        """The general solver: ``knots[j]`` is a joint vector or ``None`` (free knot);
        boundary derivatives default to zero, ``"free"`` leaves one unimposed;
        ``via`` adds ``(time, q)`` pass-through points inside segments."""
        rows: list[list[float] | None] = [
            None if k is None else _vec(k, f"knots[{i}]") for i, k in enumerate(knots)
        ]
        first = rows[0] if rows else None
        n = len(first) if first is not None else 0

        def bc(v: ArrayLike | str | None, name: str) -> list[float] | None:
            if isinstance(v, str):
                if v != "free":
                    raise InputError(f"{name} = {v!r}; expected an array, None (zero) or 'free'")
                return None
            return [0.0] * n if v is None else _vec(v, name, n)

        return cls(
            _native.MotionSpline.general(
                [int(d) for d in degrees],
                _vec(times, "times"),
                rows,
                bc(qd0, "qd0"),
                bc(qdd0, "qdd0"),
                bc(qd1, "qd1"),
                bc(qdd1, "qdd1"),
                [float(t) for t, _ in via],
                [_vec(q, "via q", n) for _, q in via],
            )
        )

    # ---- properties
    @property
    def duration(self) -> float:
        """Total time t_M − t_0 (s)."""
        return float(self._s.duration)

    @property
    def times(self) -> FloatArray:
        """Knot times (s), shape (M+1,)."""
        return np.asarray(self._s.times)

    @property
    def degrees(self) -> list[int]:
        """Polynomial degree of each segment."""
        return list(self._s.degrees)

    @property
    def n_joints(self) -> int:
        return int(self._s.n_joints)

    @property
    def knots(self) -> FloatArray:
        """Joint values at the knots as solved (free knots filled in), shape (M+1, n_joints)."""
        return np.asarray(self._s.knot_values())

    @property
    def knot_prescribed(self) -> list[bool]:
        return list(self._s.knot_prescribed())

    def counts(self) -> tuple[int, int]:
        """(number of conditions, number of coefficients) of the linear system (per joint)."""
        c, u = self._s.counts()
        return int(c), int(u)

    # ---- evaluation
    def sample(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(q, qd, qdd)`` at times ``t`` (s), each of shape (len(t), n_joints);
        times outside [t_0, t_M] are clamped."""
        q, qd, qdd = self._s.sample(_times(t))
        return q, qd, qdd

    def jerk(self, t: ArrayLike) -> FloatArray:
        """Jerk d³q/dt³ at ``t``, shape (len(t), n_joints)."""
        return self._s.sample(_times(t), True)[3]

    def sample_uniform(self, n: int = 201) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(t, q, qd, qdd)`` on ``n`` equally spaced times over the whole spline."""
        t = np.linspace(self.times[0], self.times[-1], n)
        return (t, *self.sample(t))

    def coefficients(self, normalised: bool = False) -> list[FloatArray]:
        """Per segment an array (n_joints, degree+1), lowest power first: in normalised
        time τ ∈ [0, 1] (``normalised=True``, the textbook's layout) or in real local
        time ``s = t − t_m`` (s)."""
        return list(self._s.coefficients(normalised))

    def coefficient_table(self, normalised: bool = True) -> dict[str, list[list[float]]]:
        """Coefficients named as in the textbook: ``{"a0": [per joint], "a1": …, "b0": …}``."""
        out: dict[str, list[list[float]]] = {}
        for m, c in enumerate(self.coefficients(normalised)):
            letter = SEGMENT_LETTERS[m] if m < len(SEGMENT_LETTERS) else f"s{m}_"
            for k in range(c.shape[1]):
                out[f"{letter}{k}"] = [[float(v)] for v in c[:, k]]
        return out

    # ---- limits
    def extrema(self) -> list[Extremum]:
        """Exact max/min of q, qd, qdd and jerk for every joint and segment (from the
        real roots of the derivative polynomials, not sampling)."""
        return [Extremum(*e) for e in self._s.extrema()]

    def max_abs(self, quantity: str = "qd") -> FloatArray:
        """Largest |quantity| per joint over the spline (``q``, ``qd``, ``qdd``, ``jerk``)."""
        order = {"q": 0, "qd": 1, "qdd": 2, "jerk": 3}.get(quantity)
        if order is None:
            raise InputError(f"quantity {quantity!r}; expected q, qd, qdd or jerk")
        return np.asarray(self._s.max_abs(order))

    def check(self, limits: Limits | dict[str, Any]) -> list[Violation]:
        """Every violation of ``limits`` (a :class:`Limits` or dict with keys q_min,
        q_max, qd_max, qdd_max, jerk_max), one per joint, segment and quantity, at
        the exact worst point. An empty list means within limits."""
        lim = Limits.coerce(limits).lists(self.n_joints)
        return [Violation(*v) for v in self._s.check(**lim)]

    def scale_to_limits(self, vmax: ArrayLike, amax: ArrayLike, mode: str = "uniform") -> Spline:
        """The least-time spline through the same knot positions with
        ``|qd| ≤ vmax`` and ``|qdd| ≤ amax`` (per joint, or one value for all).

        ``mode="uniform"`` scales every duration by one factor k (closed form
        ``k = max(V/v, sqrt(A/a))`` when boundary derivatives are zero);
        ``"per_segment"`` also varies the segment durations independently
        (coordinate descent from the uniform result; never slower)."""
        n = self.n_joints
        return Spline(self._s.scale_to_limits(_vec(vmax, "vmax", n, True), _vec(amax, "amax", n, True), mode))

    def limit_ratio(self, vmax: ArrayLike, amax: ArrayLike) -> float:
        """``max_j max(V_j/vmax_j, A_j/amax_j)``; ≤ 1 means within the limits."""
        n = self.n_joints
        return float(self._s.limit_ratio(_vec(vmax, "vmax", n, True), _vec(amax, "amax", n, True)))

    # ---- export
    def to_dict(self, samples: int = 0, joints: Sequence[str] | None = None) -> dict[str, Any]:
        """JSON-ready description: knots, degrees, coefficients (both layouts), extrema,
        and optionally ``samples`` uniform samples."""
        names = list(joints) if joints else [f"q{i + 1}" for i in range(self.n_joints)]
        d: dict[str, Any] = {
            "joints": names,
            "degrees": self.degrees,
            "times": self.times.tolist(),
            "duration": self.duration,
            "knots": self.knots.tolist(),
            "knot_prescribed": self.knot_prescribed,
            "counts": {"conditions": self.counts()[0], "coefficients": self.counts()[1]},
            "coefficients_normalised": [c.tolist() for c in self.coefficients(True)],
            "coefficients_real": [c.tolist() for c in self.coefficients(False)],
            "max_abs": {q: self.max_abs(q).tolist() for q in ("qd", "qdd", "jerk")},
        }
        if samples:
            t, q, qd, qdd = self.sample_uniform(samples)
            d["samples"] = {"t": t.tolist(), "q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist()}
        return d

    def to_json(self, path: str | Path, samples: int = 0) -> None:
        Path(path).write_text(json.dumps(self.to_dict(samples), indent=2))

    def to_csv(
        self, path: str | Path, samples: int = 201, joints: Sequence[str] | None = None, scale: float = 1.0
    ) -> None:
        """Write ``t, q_<j>…, qd_<j>…, qdd_<j>…`` rows; values divided by ``scale``
        (e.g. π/180 to write degrees)."""
        names = list(joints) if joints else [f"q{i + 1}" for i in range(self.n_joints)]
        t, q, qd, qdd = self.sample_uniform(samples)
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(
                ["t"] + [f"q_{n}" for n in names] + [f"qd_{n}" for n in names] + [f"qdd_{n}" for n in names]
            )
            for i in range(len(t)):
                w.writerow([f"{t[i]:.9g}"] + [f"{v / scale:.9g}" for v in (*q[i], *qd[i], *qdd[i])])

    def plot(self, path: str | Path, limits: Limits | dict[str, Any] | None = None, **kw: Any) -> None:
        """SVG/PNG plot of q, qd, qdd against t with knots and limits (see :mod:`robocell.motion.plot`)."""
        from robocell.motion.plot import plot_spline

        plot_spline(self, path, limits=limits, **kw)

    def __repr__(self) -> str:
        return (
            f"Spline({'-'.join(map(str, self.degrees))}, {self.n_joints} joints, "
            f"duration={self.duration:.6g} s)"
        )


def spline_7(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    """One degree-7 polynomial per joint through A_H, A_Y, A_П, A_K (§15.2)."""
    return Spline.plan("7", times, q_points, **bc)


def spline_434(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    """The 4-3-4 trajectory (§15.3), the most used."""
    return Spline.plan("4-3-4", times, q_points, **bc)


def spline_353(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    return Spline.plan("3-5-3", times, q_points, **bc)


def spline_524(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    return Spline.plan("5-2-4", times, q_points, **bc)


def spline_425(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    return Spline.plan("4-2-5", times, q_points, **bc)


def spline_33333(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    """3-3-3-3-3 with two free interior points: 6 times, 4 points (A_H, A_Y, A_П, A_K)."""
    return Spline.plan("3-3-3-3-3", times, q_points, **bc)


def spline_through(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    """4-3-…-3-4 through every point (§15.4 second case, degree sum 2 + 3M)."""
    return Spline.plan("through", times, q_points, **bc)


def spline_free(times: ArrayLike, q_points: ArrayLike, **bc: Any) -> Spline:
    """M segments with free interior points between A_Y and A_П (§15.4 first case,
    degree sum 5 + 2M); ``q_points`` are A_H, A_Y, A_П, A_K."""
    return Spline.plan("free", times, q_points, **bc)


# --------------------------------------------------------------------------- point-to-point


class PtpMove:
    """A synchronised point-to-point move: every axis starts at t = 0 and stops at
    ``duration`` (s); per axis intervals (t_p, t_c, t_T)."""

    def __init__(self, native: Any) -> None:
        self._m = native

    @property
    def duration(self) -> float:
        return float(self._m.duration)

    @property
    def law(self) -> str:
        return str(self._m.law)

    @property
    def intervals(self) -> FloatArray:
        """Per axis (t_p, t_c, t_T) in s, shape (n_axes, 3)."""
        return np.asarray(self._m.intervals(), dtype=float).reshape(-1, 3)

    @property
    def cruise_velocity(self) -> FloatArray:
        """Per axis v = (q1 − q0)/(0.5 t_p + t_c + 0.5 t_T)."""
        return np.asarray(self._m.cruise_velocities())

    @property
    def peak_acceleration(self) -> FloatArray:
        """Per axis (acceleration-phase, deceleration-phase) peak, signed, shape (n, 2)."""
        return np.asarray(self._m.peak_accelerations(), dtype=float).reshape(-1, 2)

    def sample(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(q, qd, qdd)`` at ``t``, each (len(t), n_axes); clamped outside [0, T]."""
        q, qd, qdd, _ = self._m.sample(_times(t))
        return q, qd, qdd

    def jerk(self, t: ArrayLike) -> FloatArray:
        return self._m.sample(_times(t))[3]

    def __repr__(self) -> str:
        return f"PtpMove({self.law}, {len(self.intervals)} axes, duration={self.duration:.6g} s)"


def ptp(
    law: str, q0: ArrayLike, q1: ArrayLike, T: float, tp: ArrayLike, tT: ArrayLike | None = None
) -> PtpMove:
    """A move from ``q0`` to ``q1`` in ``T`` s by ``law`` (trapezoidal, sinusoidal,
    poly414) with acceleration time ``tp`` and deceleration time ``tT`` (default
    ``tp``), each one value or one per axis; ``t_c = T − t_p − t_T``."""
    a0 = _vec(q0, "q0")
    n = len(a0)
    tpv = _vec(tp, "tp")
    ttv = tpv if tT is None else _vec(tT, "tT")
    if len(tpv) not in (1, n) or len(ttv) not in (1, n):
        raise InputError(f"tp/tT must have 1 or {n} values")
    return PtpMove(_native.MotionPtp.new(law, a0, _vec(q1, "q1", n), float(T), tpv, ttv))


def trapezoidal(
    q0: ArrayLike, q1: ArrayLike, T: float, tp: ArrayLike, tT: ArrayLike | None = None
) -> PtpMove:
    """Rectangular-acceleration law (§6.1.1): q̈_p = v/t_p, q̈_T = v/t_T."""
    return ptp("trapezoidal", q0, q1, T, tp, tT)


def sinusoidal(q0: ArrayLike, q1: ArrayLike, T: float, tp: ArrayLike, tT: ArrayLike | None = None) -> PtpMove:
    """Sinusoidal shock-free law (§6.1.3): peak acceleration πv/(2t_p)."""
    return ptp("sinusoidal", q0, q1, T, tp, tT)


def poly414(q0: ArrayLike, q1: ArrayLike, T: float, tp: ArrayLike, tT: ArrayLike | None = None) -> PtpMove:
    """Polynomial 4-1-4 shock-free law (§6.1.4): peak acceleration 1.5v/t_p."""
    return ptp("poly414", q0, q1, T, tp, tT)


class JerkLimitedMove:
    """A synchronised jerk-limited (double-S, 7-segment) rest-to-rest move: each
    axis's minimal-time profile within v/a/j limits, the slowest sets ``duration``,
    the others are their own profiles stretched in time (so they stay in limits)."""

    def __init__(self, native: Any) -> None:
        self._m = native

    @property
    def duration(self) -> float:
        return float(self._m.duration)

    @property
    def phases(self) -> FloatArray:
        """Per axis (T_j, T_a, T_v, stretch): jerk phase, acceleration phase, cruise (s,
        before stretching) and the time stretch factor; shape (n_axes, 4)."""
        return np.asarray(self._m.phases(), dtype=float).reshape(-1, 4)

    def sample(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(q, qd, qdd)`` at ``t``, each (len(t), n_axes)."""
        q, qd, qdd, _ = self._m.sample(_times(t))
        return q, qd, qdd

    def jerk(self, t: ArrayLike) -> FloatArray:
        return self._m.sample(_times(t))[3]

    def __repr__(self) -> str:
        return f"JerkLimitedMove({len(self.phases)} axes, duration={self.duration:.6g} s)"


def double_s_sync(
    q0: ArrayLike, q1: ArrayLike, vmax: ArrayLike, amax: ArrayLike, jmax: ArrayLike
) -> JerkLimitedMove:
    """Minimal-time synchronised jerk-limited move within per-axis ``vmax``, ``amax``, ``jmax``."""
    a0 = _vec(q0, "q0")
    n = len(a0)
    return JerkLimitedMove(
        _native.MotionDoubleS.minimal_time(
            a0,
            _vec(q1, "q1", n),
            _vec(vmax, "vmax", n, True),
            _vec(amax, "amax", n, True),
            _vec(jmax, "jmax", n, True),
        )
    )


def ptp_sync(
    q0: ArrayLike,
    q1: ArrayLike,
    vmax: ArrayLike,
    amax: ArrayLike,
    law: str = "trapezoidal",
    jmax: ArrayLike | None = None,
) -> PtpMove | JerkLimitedMove:
    """Minimal-time synchronised move within per-axis ``vmax``, ``amax``: the slowest
    axis sets T, every other axis is stretched to T with the smallest peak
    acceleration its velocity limit allows. ``law="double_s"`` (with ``jmax``) gives
    the jerk-limited law instead (:func:`double_s_sync`)."""
    if law in ("double_s", "double-s", "jerk_limited"):
        if jmax is None:
            raise InputError("law 'double_s' needs jmax (per-axis jerk limit)")
        return double_s_sync(q0, q1, vmax, amax, jmax)
    a0 = _vec(q0, "q0")
    n = len(a0)
    return PtpMove(
        _native.MotionPtp.minimal_time(
            law, a0, _vec(q1, "q1", n), _vec(vmax, "vmax", n, True), _vec(amax, "amax", n, True)
        )
    )


# --------------------------------------------------------------------------- cartesian


@dataclass(frozen=True)
class CartesianSamples:
    """Samples of a cartesian path: times ``t`` (N,) s, arc length ``s``, path speed
    ``sd`` and acceleration ``sdd`` (N,), poses ``base_from_tool`` (N, 4, 4) in m."""

    t: FloatArray
    s: FloatArray
    sd: FloatArray
    sdd: FloatArray
    poses: FloatArray
    velocity: FloatArray = field(repr=False)  # (N, 3) linear velocity, m/s


class CartesianPath:
    """A straight line or circular arc of the gripper, parameterised by arc length
    ``s ∈ [0, length]``; orientation by SLERP from the start to the end rotation.
    Poses are 4×4 homogeneous ``base_from_tool`` matrices (m)."""

    def __init__(self, native: Any) -> None:
        self._p = native

    @classmethod
    def line(cls, start: ArrayLike, end: ArrayLike) -> CartesianPath:
        """Straight segment between two 4×4 poses (arrays, :class:`robocell.Pose` or SE3)."""
        from robocell.spatial.pose import pose_array

        return cls(_native.MotionCartesianPath.line(pose_array(start), pose_array(end)))

    @classmethod
    def arc(cls, start: ArrayLike, via: ArrayLike, end: ArrayLike) -> CartesianPath:
        """Circular arc from pose ``start`` through point ``via`` (3,) to pose ``end``."""
        from robocell.spatial.pose import pose_array

        return cls(_native.MotionCartesianPath.arc(pose_array(start), _vec(via, "via", 3), pose_array(end)))

    @property
    def length(self) -> float:
        """Arc length L (m)."""
        return float(self._p.length)

    def poses(self, s: ArrayLike) -> FloatArray:
        """Poses (N, 4, 4) at arc lengths ``s`` (m), clamped to [0, L]."""
        return np.asarray(self._p.poses(_times(s)))

    def sample(
        self,
        t: ArrayLike | int = 101,
        *,
        law: str = "trapezoidal",
        duration: float | None = None,
        tp: float | None = None,
        tT: float | None = None,
        vmax: float | None = None,
        amax: float | None = None,
    ) -> CartesianSamples:
        """Poses along the path driven by a point-to-point ``law`` in arc length:
        either a fixed ``duration`` with ``tp``/``tT`` (default T/2 each) or the
        minimal time within path speed ``vmax`` (m/s) and acceleration ``amax``
        (m/s²). ``t`` is an array of times or a sample count over [0, T]."""
        if vmax is not None and amax is not None:
            move = ptp_sync([0.0], [self.length], [vmax], [amax], law=law)
        elif duration is not None:
            tpv = 0.5 * duration if tp is None else tp
            move = ptp(law, [0.0], [self.length], duration, [tpv], [tpv if tT is None else tT])
        else:
            raise InputError("give either duration (with tp, tT) or vmax and amax")
        ts = np.linspace(0.0, move.duration, int(t)) if isinstance(t, int) else _times(t)
        s, sd, sdd = (a[:, 0] for a in move.sample(ts))
        tang = np.asarray(self._p.tangents(np.ascontiguousarray(s)))
        return CartesianSamples(ts, s, sd, sdd, self.poses(s), tang * sd[:, None])


# --------------------------------------------------------------------------- plan files


@dataclass
class Plan:
    """A plan file read by :func:`read_plan`: the spline as planned from the file's
    times and after the requested scaling, the limits (SI), and report settings.
    ``unit_scale`` converts file units to SI (π/180 for ``units: deg``)."""

    planned: Spline
    spline: Spline
    limits: Limits
    scale: str | None
    joints: list[str]
    units: str
    unit_scale: float
    samples: int
    family: str

    def violations(self) -> list[Violation]:
        return self.spline.check(self.limits)


def read_plan(path: str | Path) -> Plan:
    """Read a YAML/JSON motion plan (schema in ``docs/motion.md``); errors are
    :class:`robocell.errors.ModelError` with file, line, column and field path."""
    d = _native.motion_plan_read(str(path))
    return Plan(
        planned=Spline(d["planned"]),
        spline=Spline(d["spline"]),
        limits=Limits(**d["limits"]),
        scale=d["scale"],
        joints=list(d["joints"]),
        units=d["units"],
        unit_scale=float(d["unit_scale"]),
        samples=int(d["samples"]),
        family=d["family"],
    )


from robocell.motion.interpolation import JointTrajectory, ctraj, jtraj  # noqa: E402

__all__ = [
    "CartesianPath",
    "JointTrajectory",
    "ctraj",
    "jtraj",
    "JerkLimitedMove",
    "double_s_sync",
    "CartesianSamples",
    "Extremum",
    "LAWS",
    "Limits",
    "Plan",
    "PtpMove",
    "Spline",
    "Violation",
    "poly414",
    "ptp",
    "ptp_sync",
    "read_plan",
    "sinusoidal",
    "spline_7",
    "spline_33333",
    "spline_353",
    "spline_425",
    "spline_434",
    "spline_524",
    "spline_free",
    "spline_through",
    "trapezoidal",
]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
