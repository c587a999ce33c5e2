"""Dynamics methods of :class:`robocell.Robot` (textbook lecture 9).

The equations of motion ``M(q) q̈ + C(q, q̇) q̇ + g(q) + τ_f(q̇) = τ`` (Lagrange's
equations of the second kind in numerical form) are computed in Rust: recursive
Newton–Euler (:meth:`rne`), the composite-rigid-body mass matrix (:meth:`inertia`),
the Coriolis matrix (:meth:`coriolis`), gravity load (:meth:`gravload`), forward
dynamics (:meth:`accel`, :meth:`fdyn`), energies (:meth:`energy`) and drive forces
along a motion (:meth:`drive_forces`). :meth:`lagrange` derives the equations
symbolically (sympy) the textbook's way.

Conventions: SI units; q, q̇, q̈ (n,) or batches (N, n) in rad, rad/s, rad/s² (m, m/s,
m/s² for prismatic joints); τ in N·m or N. ``gravity`` is the gravitational
acceleration in the base frame (frame 0), m/s², default the robot file's. A
``payload`` (:class:`Payload` or dict ``{mass, com, inertia}``) is a rigid body fixed
to the tool, com in the tool frame. A ``wrench`` (6,) = (force N, moment N·m about the
tool origin) is what the tool exerts on its environment, in the tool frame; it adds
``Jᵀ w`` to τ. Friction (viscous + Coulomb, joint side) and reflected motor inertia
G²J_m come from the robot file and can be switched off.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell import _native
from robocell.dynamics.results import DriveForces, FdynResult, Payload, Violation
from robocell.errors import InputError

if TYPE_CHECKING:
    from robocell.dynamics.lagrange import LagrangeEquations

Array = NDArray[np.float64]
PayloadLike = Payload | dict[str, Any] | None


def _a(x: ArrayLike) -> Array:
    return np.ascontiguousarray(x, dtype=np.float64)


def _payload(p: PayloadLike) -> tuple[float, list[float], list[float]] | None:
    if p is None:
        return None
    pl = Payload.coerce(p)
    return None if pl is None else pl.native()


def _g(gravity: ArrayLike | None) -> list[float] | None:
    g = np.asarray(gravity, dtype=float).reshape(-1)
    if g.size != 3:
        raise InputError(f"gravity must have 3 values (m/s², base frame), got {g.size}")
    return [float(v) for v in g]


def _w(wrench: ArrayLike | None) -> list[float] | None:
    w = np.asarray(wrench, dtype=float).reshape(-1)
    if w.size != 6:
        raise InputError(f"wrench must have 6 values (force N, moment N·m; tool frame), got {w.size}")
    return [float(v) for v in w]


def _call(f: Callable[..., Any], native: Any, arrays: tuple[Any, ...], *rest: Any) -> Any:
    """Call a native kernel with the arrays as given (fast path for float64 ndarrays);
    lists, integer arrays and other array-likes are converted and the call retried."""
    try:
        return f(native, *arrays, *rest)
    except TypeError:
        return f(native, *(_a(x) for x in arrays), *rest)


class DynamicsMethods:
    """Mixin of :class:`robocell.Robot`: rigid-body dynamics computed in Rust."""

    _native: Any

    # ---- inverse dynamics ------------------------------------------------------------
    def rne(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        gravity: ArrayLike | None = None,
        payload: PayloadLike = None,
        wrench: ArrayLike | None = None,
        friction: bool = True,
        motor_inertia: bool = True,
    ) -> Array:
        """Joint forces τ = M q̈ + C q̇ + g + τ_f (+ Jᵀw) by recursive Newton–Euler.

        q, qd, qdd: (n,) or (N, n). Returns τ of the same shape (N·m / N).
        """
        return _call(
            _native.dyn_rne,
            self._native,
            (q, qd, qdd),
            (None if gravity is None else _g(gravity)),
            (None if payload is None else _payload(payload)),
            (None if wrench is None else _w(wrench)),
            friction,
            motor_inertia,
        )

    def inertia(self, q: ArrayLike, payload: PayloadLike = None, motor_inertia: bool = True) -> Array:
        """Joint-space mass matrix M(q), (n, n) or (N, n, n) (kg·m², kg), by the
        composite-rigid-body algorithm; includes G²J_m on the diagonal unless
        ``motor_inertia=False``."""
        return _call(
            _native.dyn_inertia,
            self._native,
            (q,),
            (None if payload is None else _payload(payload)),
            motor_inertia,
        )

    def coriolis(self, q: ArrayLike, qd: ArrayLike, payload: PayloadLike = None) -> Array:
        """Coriolis/centrifugal matrix C(q, q̇), (n, n) or (N, n, n); C q̇ is the velocity
        term of :meth:`rne` and Ṁ − 2C is skew-symmetric."""
        return _call(
            _native.dyn_coriolis, self._native, (q, qd), (None if payload is None else _payload(payload))
        )

    def gravload(self, q: ArrayLike, gravity: ArrayLike | None = None, payload: PayloadLike = None) -> Array:
        """Gravity load g(q), (n,) or (N, n) (N·m / N): the forces that hold the arm still."""
        return _call(
            _native.dyn_gravload,
            self._native,
            (q,),
            (None if gravity is None else _g(gravity)),
            (None if payload is None else _payload(payload)),
        )

    def energy(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        gravity: ArrayLike | None = None,
        payload: PayloadLike = None,
        motor_inertia: bool = True,
    ) -> tuple[Any, Any]:
        """Kinetic and potential energy (K, Π) in J (floats, or (N,) arrays for batches).
        Π = −Σ m_k gᵀ c_k is zero at the base origin."""
        k, p = _call(
            _native.dyn_energy,
            self._native,
            (q, qd),
            (None if gravity is None else _g(gravity)),
            (None if payload is None else _payload(payload)),
            motor_inertia,
        )
        if np.ndim(k) == 0:
            return float(k), float(p)
        return k, p

    # ---- forward dynamics ------------------------------------------------------------
    def accel(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        tau: ArrayLike,
        gravity: ArrayLike | None = None,
        payload: PayloadLike = None,
        wrench: ArrayLike | None = None,
        friction: bool = True,
        motor_inertia: bool = True,
    ) -> Array:
        """Joint accelerations q̈ = M⁻¹(τ − C q̇ − g − τ_f − Jᵀw) (Cholesky), (n,) or (N, n)."""
        return _call(
            _native.dyn_accel,
            self._native,
            (q, qd, tau),
            (None if gravity is None else _g(gravity)),
            (None if payload is None else _payload(payload)),
            (None if wrench is None else _w(wrench)),
            friction,
            motor_inertia,
        )

    def fdyn(
        self,
        T: float,
        q0: ArrayLike,
        qd0: ArrayLike | None = None,
        torque: Callable[[float, Array, Array], ArrayLike]
        | tuple[ArrayLike, ArrayLike]
        | ArrayLike
        | None = None,
        *,
        reference: Any = None,
        controller: str = "computed_torque",
        kp: ArrayLike | float = 100.0,
        kd: ArrayLike | float = 20.0,
        gravity_compensation: bool = True,
        t0: float = 0.0,
        method: str = "dopri5",
        dt: float = 1e-3,
        rtol: float = 1e-8,
        atol: float = 1e-10,
        max_step: float = np.inf,
        max_steps: int = 1_000_000,
        on_limit: str = "report",
        saturate: bool = False,
        coulomb_velocity: float = 1e-3,
        gravity: ArrayLike | None = None,
        payload: PayloadLike = None,
        wrench: ArrayLike | None = None,
        friction: bool = True,
        motor_inertia: bool = True,
    ) -> FdynResult:
        """Integrate the motion from (q0, q̇0) over [t0, T] s (the textbook's dynamic
        analysis).

        Drive forces: ``torque`` is None (τ = 0, or the controller when ``reference``
        is given), a constant (n,), a table ``(t (M,), tau (M, n))`` interpolated
        linearly, or a function ``f(t, q, qd) -> tau (n,)``. ``reference`` — a planned
        trajectory to track: ``(t, q, qd, qdd)`` samples, a :class:`SampledMotion` or any
        object with ``duration`` and ``sample(t) -> (q, qd, qdd)`` (robocell.motion) —
        with ``controller`` "computed_torque" (τ = M(q̈_d + Kd ė + Kp e) + h) or "pd"
        (τ = Kp e + Kd ė [+ g(q)]).

        ``method``: "dopri5" (adaptive Dormand–Prince 5(4), ``rtol``/``atol``,
        ``max_step`` s) or "rk4" (fixed ``dt`` s). ``on_limit``: "ignore", "report" or
        "stop" when a joint reaches a limit. ``saturate`` clips τ to ±effort_limit.
        Coulomb friction is linear below ``coulomb_velocity`` (rad/s or m/s) during
        integration. Returns an :class:`FdynResult`.
        """
        n = int(self._native.n)
        q0v = [float(v) for v in np.asarray(q0, dtype=float).reshape(-1)]
        qd0v = [0.0] * n if qd0 is None else [float(v) for v in np.asarray(qd0, dtype=float).reshape(-1)]
        kw: dict[str, Any] = {
            "t0": float(t0),
            "method": method,
            "dt": float(dt),
            "rtol": float(rtol),
            "atol": float(atol),
            "max_step": float(max_step),
            "max_steps": int(max_steps),
            "on_limit": on_limit,
            "saturate": saturate,
            "coulomb_velocity": float(coulomb_velocity),
            "gravity": (None if gravity is None else _g(gravity)),
            "payload": (None if payload is None else _payload(payload)),
            "wrench": (None if wrench is None else _w(wrench)),
            "friction": friction,
            "motor_inertia": motor_inertia,
        }
        if reference is not None:
            if torque is not None:
                raise InputError("give either torque or reference (a trajectory to track), not both")
            if controller not in ("pd", "computed_torque"):
                raise InputError(f"controller must be 'pd' or 'computed_torque', got {controller!r}")
            rt, rq, rqd, rqdd = _reference_samples(reference, T)
            kw.update(
                source=controller,
                ref_t=[float(v) for v in rt],
                ref_q=_a(rq),
                ref_qd=_a(rqd),
                ref_qdd=_a(rqdd),
                kp=[float(v) for v in np.broadcast_to(np.asarray(kp, dtype=float), (n,))],
                kd=[float(v) for v in np.broadcast_to(np.asarray(kd, dtype=float), (n,))],
                gravity_compensation=gravity_compensation,
            )
        elif torque is None:
            kw["source"] = "zero"
        elif callable(torque):
            kw.update(source="function", function=torque)
        elif isinstance(torque, tuple) and len(torque) == 2:
            tt = np.asarray(torque[0], dtype=float).reshape(-1)
            kw.update(source="table", table_t=[float(v) for v in tt], table_tau=_a(torque[1]))
        else:
            tau = np.asarray(torque, dtype=float).reshape(-1)
            if tau.size != n:
                raise InputError(f"a constant torque needs {n} values, got {tau.size}")
            kw.update(source="table", table_t=[0.0], table_tau=_a(tau[None, :]))
        d = _native.dyn_fdyn(self._native, q0v, qd0v, float(T), **kw)
        return FdynResult.from_native(d)

    # ---- drive forces along a motion -------------------------------------------------
    def drive_forces(
        self,
        motion: Any = None,
        t: ArrayLike | None = None,
        q: ArrayLike | None = None,
        qd: ArrayLike | None = None,
        qdd: ArrayLike | None = None,
        *,
        samples: int = 401,
        payload: PayloadLike = None,
        gravity: ArrayLike | None = None,
        wrench: ArrayLike | None = None,
        friction: bool = True,
        motor_inertia: bool = True,
    ) -> DriveForces:
        """Drive forces F_i(t) along a planned motion (the textbook's dynamic synthesis,
        fig. 9.2), with peak and RMS per joint against ``effort_limits``, power F·q̇ and
        work per joint.

        Give either ``motion`` — a :class:`SampledMotion`, a motion file path, or any
        object with ``duration`` and ``sample(t) -> (q, qd, qdd)`` (robocell.motion
        splines and PTP moves; sampled at ``samples`` uniform times) — or arrays ``t``
        (N,) and ``q``, ``qd``, ``qdd`` (N, n). The planner calls this loaded (``payload``
        = part + gripper at the tool) and empty and checks :attr:`DriveForces.ok`.
        """
        tt, qq, qqd, qqdd, file_payload = _motion_samples(self, motion, t, q, qd, qdd, samples)
        pl = Payload.coerce(payload) if payload is not None else file_payload
        d = _native.dyn_drive_forces(
            self._native,
            _a(tt),
            _a(qq),
            _a(qqd),
            _a(qqdd),
            (None if gravity is None else _g(gravity)),
            None if pl is None else pl.native(),
            (None if wrench is None else _w(wrench)),
            friction,
            motor_inertia,
        )
        return DriveForces(
            t=d["t"],
            q=_a(qq),
            qd=_a(qqd),
            qdd=_a(qqdd),
            tau=d["tau"],
            power=d["power"],
            peak=d["peak"],
            t_peak=d["t_peak"],
            rms=d["rms"],
            work=d["work"],
            work_positive=d["work_positive"],
            limit=d["limit"],
            violations=[Violation(**v) for v in d["violations"]],
            joint_names=list(self._native.joint_names),
            prismatic=list(self._native.prismatic),
            payload=pl,
        )

    # ---- Lagrange's equations shown ---------------------------------------------------
    def lagrange(self, latex: bool = False, symbolic: bool | str = "auto") -> LagrangeEquations:
        """Lagrange's equations of the second kind derived symbolically (sympy; up to 4
        joints): K, Π, L, ∂L/∂q̇_i, d/dt(∂L/∂q̇_i), ∂L/∂q_i and the equations F_i.

        ``symbolic``: "auto" uses the textbook's symbols (b1, a1, a2, m1, m2, J1, J2, g)
        for a planar two-link arm like fig. 9.1 and numbers otherwise; True uses symbols
        for every parameter; False numbers only. ``str(result)`` is text;
        ``result.latex()`` LaTeX (``latex=True`` makes ``str`` give LaTeX).
        """
        from robocell.dynamics.lagrange import derive

        return derive(self, symbolic=symbolic, latex=latex)


def _reference_samples(reference: Any, T: float) -> tuple[Array, Array, Array, Array]:
    from robocell.dynamics.motion_file import SampledMotion

    if isinstance(reference, SampledMotion):
        return reference.t, reference.q, reference.qd, reference.qdd
    if isinstance(reference, tuple) and len(reference) == 4:
        return tuple(np.asarray(x, dtype=float) for x in reference)  # type: ignore[return-value]
    if hasattr(reference, "sample"):
        dur = float(getattr(reference, "duration", T))
        ts = np.linspace(0.0, dur, max(201, int(dur * 500) + 1))
        q, qd, qdd = reference.sample(ts)
        return ts, np.asarray(q), np.asarray(qd), np.asarray(qdd)
    raise InputError("reference must be (t, q, qd, qdd), a SampledMotion or an object with sample(t)")


def _motion_samples(
    robot: Any, motion: Any, t: Any, q: Any, qd: Any, qdd: Any, samples: int
) -> tuple[Array, Array, Array, Array, Payload | None]:
    from pathlib import Path

    from robocell.dynamics.motion_file import SampledMotion, read_motion

    if motion is not None:
        if any(x is not None for x in (t, q, qd, qdd)):
            raise InputError("give either a motion or the arrays t, q, qd, qdd, not both")
        if isinstance(motion, (str, Path)):
            motion = read_motion(motion, list(robot._native.prismatic))
        if isinstance(motion, SampledMotion):
            return motion.t, motion.q, motion.qd, motion.qdd, motion.payload
        if hasattr(motion, "sample") and hasattr(motion, "duration"):
            ts = np.linspace(0.0, float(motion.duration), int(samples))
            qq, qqd, qqdd = motion.sample(ts)
            return ts, np.asarray(qq), np.asarray(qqd), np.asarray(qqdd), None
        raise InputError(
            "motion must be a SampledMotion, a motion file or an object with duration and sample(t)"
        )
    if t is None or q is None or qd is None or qdd is None:
        raise InputError("drive_forces needs a motion or all of t, q, qd, qdd")
    return np.asarray(t, dtype=float).reshape(-1), np.asarray(q), np.asarray(qd), np.asarray(qdd), None
