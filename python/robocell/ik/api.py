"""Inverse-kinematics methods of :class:`robocell.Robot` (mixin; textbook lecture 8).

Conventions: targets are (4, 4) homogeneous matrices ``world_from_tool`` (the frame the
robot's ``base`` is given in; base and tool transforms included), joint values in rad
(revolute) / m (prismatic), tolerances in m and rad. Every method calls the compiled
core through ``self._native`` (the ``_native.Robot`` instance).
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robocell import _native
from robocell.errors import InputError
from robocell.ik.results import (
    AnalyticSolutions,
    Array,
    Deviation,
    Dropped,
    IKSolution,
    IKSolutions,
    Jump,
    PenaltyResult,
    Rates,
    RateTrack,
    Track,
    solution_from_dict,
)
from robocell.spatial import pose as _pose


def _f64(a: ArrayLike) -> Array:
    return np.ascontiguousarray(a, dtype=np.float64)


#: How far a target's rotation block may be from orthonormal (‖RᵀR − I‖max).
RIGID_TOLERANCE = _pose.RIGID_TOLERANCE


def _rigid(a: Array, what: str = "T") -> Array:
    """``a`` (4, 4) or (N, 4, 4) if every matrix is a rigid transform: finite, last row
    [0 0 0 1], an orthonormal rotation block with det +1. The one check of every IK
    entry point (closed form, LM, penalty), so all refuse the same T the same way."""
    return _pose.check_rigid(a, what)


def _pose_f64(T: Any) -> Array:
    """A target as a float64 array: (4, 4) arrays, :class:`robocell.Pose`, spatialmath
    ``SE3`` (one or many values) and sequences of them."""
    return _pose.pose_array(T)


def _targets(T: ArrayLike) -> tuple[Array, bool]:
    a = _rigid(_pose_f64(T))
    if a.shape == (4, 4):
        return a.reshape(1, 4, 4), True
    if a.ndim == 3 and a.shape[1:] == (4, 4):
        return a, False
    raise InputError(f"T must have shape (4, 4) or (N, 4, 4), got {a.shape}")


_DEFAULT_LM: dict[str, Any] = {
    "tol_position": 1e-9,
    "tol_angle": 1e-9,
    "max_iterations": 30,
    "max_searches": 100,
    "seed": 0,
    "respect_limits": True,
    "posture": None,
    "posture_gain": 0.0,
    "diagnose": True,
    "mask": None,
}


def _mask_args(mask: Any) -> dict[str, Any]:
    """``mask``: None/"auto", "full", "position", "position+approach", a 6-vector of
    weights on [x, y, z, rx, ry, rz] (world frame) or ("axis", (dx, dy, dz))."""
    if mask is None or isinstance(mask, str):
        return {"mask": mask}
    if isinstance(mask, tuple) and len(mask) == 2 and mask[0] == "axis":
        return {"axis": [float(v) for v in mask[1]]}
    w = np.asarray(mask, dtype=float).ravel()
    return {"weights": [float(v) for v in w]}


class IKMethods:
    """Inverse kinematics: ``ikine_LM`` (default, numerical), ``ikine_a`` (closed forms),
    ``ikine`` (branch-consistent convenience), ``ikine_penalty`` (the textbook's §8.3
    method), ``track`` (paths), ``joint_rates`` / ``resolved_rate`` (§8.4)."""

    _native: Any

    # ---- numerical -----------------------------------------------------------------
    def ikine_LM(
        self,
        T: ArrayLike,
        q0: ArrayLike | None = None,
        *,
        tol_position: float = 1e-9,
        tol_angle: float = 1e-9,
        max_iterations: int = 30,
        max_searches: int = 100,
        mask: Any = None,
        seed: int = 0,
        respect_limits: bool = True,
        posture: ArrayLike | None = None,
        posture_gain: float | None = None,
        diagnose: bool = True,
    ) -> IKSolution | IKSolutions:
        """Levenberg–Marquardt IK of ``T`` (4, 4) → :class:`IKSolution`, or of a batch
        (N, 4, 4) → :class:`IKSolutions` (solved across threads, GIL released).

        ``q0``: start (n,) or one per target (N, n); default q = 0 projected into the
        limits. The first search starts at q0 (so a nearby q0 keeps the branch); further
        searches restart at seeded random q inside the limits. ``mask`` defaults from the
        DOF (6+: full pose, 5: position + approach axis, 4 with parallel revolute axes:
        position + rotation about them, otherwise position). ``posture`` (n,) is the
        null-space target of redundant arms, pulled toward with ``posture_gain``
        (default 0.1 when a posture is given, else off). Never reports success outside
        the joint limits.
        """
        post = None if posture is None else [float(v) for v in _f64(posture).ravel()]
        if posture_gain is None:
            posture_gain = 0.0 if posture is None else 0.1
        kw: dict[str, Any] = dict(
            tol_position=tol_position,
            tol_angle=tol_angle,
            max_iterations=max_iterations,
            max_searches=max_searches,
            seed=seed,
            respect_limits=respect_limits,
            posture=post,
            posture_gain=posture_gain,
            diagnose=diagnose,
            **_mask_args(mask),
        )
        Ta = _rigid(_pose_f64(T))
        if Ta.shape == (4, 4) and (q0 is None or np.ndim(q0) == 1):
            # one target: the direct path (no batch arrays)
            q1 = None if q0 is None else _f64(q0).tolist()
            defaults = not kw["posture"] and kw == _DEFAULT_LM
            if defaults:
                q, ok, reason, iters, searches, res = _native.ik_lm_one(self._native, Ta, q1)
            else:
                q, ok, reason, iters, searches, res = _native.ik_lm_one(self._native, Ta, q1, **kw)
            return IKSolution(
                q=np.asarray(q, dtype=float),
                success=bool(ok),
                reason=str(reason),
                iterations=int(iters),
                searches=int(searches),
                residual=(float(res[0]), float(res[1])),
            )
        tg, single = _targets(Ta)
        n = self._native.n
        q0a = None
        if q0 is not None:
            q0a = np.atleast_2d(_f64(q0))
            if q0a.shape[1] != n or q0a.shape[0] not in (1, tg.shape[0]):
                raise InputError(f"q0 must have shape ({n},) or ({tg.shape[0]}, {n}), got {np.shape(q0)}")
        qb, okb, reasonb, itersb, searchesb, resb = _native.ik_lm(self._native, tg, q0a, **kw)
        batch = IKSolutions(
            q=np.asarray(qb),
            success=np.asarray(okb, dtype=bool),
            reason=list(reasonb),
            iterations=np.asarray(itersb, dtype=np.int64),
            searches=np.asarray(searchesb, dtype=np.int64),
            residual=np.asarray(resb),
        )
        return batch[0] if single else batch

    # ---- closed forms --------------------------------------------------------------
    def ikine_a(self, T: ArrayLike) -> AnalyticSolutions:
        """Every closed-form solution of ``T`` (4, 4) inside the joint limits, each
        verified by FK; those outside the limits are listed in ``dropped``. Which closed
        form applies is decided from the geometry (see ``ikine_a_method``); raises
        ``ModelError`` when none does."""
        Ta = _pose_f64(T)
        if Ta.shape != (4, 4):
            raise InputError(f"T must have shape (4, 4), got {Ta.shape}")
        d = json.loads(_native.ik_analytic(self._native, _rigid(Ta)))
        n = self._native.n
        return AnalyticSolutions(
            solutions=np.asarray(d["solutions"], dtype=float).reshape(-1, n),
            branches=[int(b) for b in d["branches"]],
            dropped=[
                Dropped(q=np.asarray(x["q"], dtype=float), joints=list(x["joints"])) for x in d["dropped"]
            ],
            method=str(d["method"]),
            position_only=bool(d["position_only"]),
        )

    def ikine_a_method(self) -> str:
        """The closed form the robot's geometry allows (``ModelError`` when none)."""
        method, _ = _native.ik_analytic_method(self._native)
        return str(method)

    def ikine(
        self,
        T: ArrayLike,
        q_ref: ArrayLike | None = None,
        *,
        branch: int | str | None = None,
        mask: Any = None,
        seed: int = 0,
        tol_position: float = 1e-9,
        tol_angle: float = 1e-9,
        max_searches: int = 100,
    ) -> IKSolution:
        """One solution of ``T`` (4, 4), chosen consistently: with a closed form, the
        solution on ``branch`` (bits as in :class:`AnalyticSolutions`, or a config
        string like ``"lun"``, :mod:`robocell.ik.branches`) or else the one
        nearest ``q_ref``, polished by LM; without one (or when it finds none inside the
        limits), ``ikine_LM`` started at ``q_ref``. For a planner: pass the previous
        characteristic point's q as ``q_ref`` (or fix ``branch``) to keep one branch
        around the cycle."""
        if branch is not None:
            from robocell.ik.branches import branch_bits

            branch = branch_bits(branch)
        q, ok, reason, iters, searches, res = _native.ik_near(
            self._native,
            _rigid(_pose_f64(T)),
            None if q_ref is None else [float(v) for v in _f64(q_ref)],
            branch,
            tol_position=tol_position,
            tol_angle=tol_angle,
            max_searches=max_searches,
            seed=seed,
            **_mask_args(mask),
        )
        return IKSolution(
            q=np.asarray(q, dtype=float),
            success=bool(ok),
            reason=str(reason),
            iterations=int(iters),
            searches=int(searches),
            residual=(float(res[0]), float(res[1])),
        )

    # ---- the textbook's method -----------------------------------------------------
    def ikine_penalty(
        self,
        T: ArrayLike,
        q0: ArrayLike,
        *,
        h: float | ArrayLike = 0.5,
        dq: float | ArrayLike = 1e-7,
        delta: float | ArrayLike = 1e-10,
        w1: float | ArrayLike = 10.0,
        w2: float | ArrayLike = 10.0,
        max_iterations: int = 20000,
        step: str = "backtracking",
        difference: str = "forward",
        tolerance: float = 1e-6,
    ) -> PenaltyResult:
        """The §8.3 method: criterion R over a12, a13, a14, a23, a24, a34, penalties
        F1 = W1 (q_min − q) / F2 = W2 (q − q_max) outside the limits, Z = R + ΣF,
        simultaneous gradient steps q_i ← q_i − h_i ∂Z/∂q_i, stop at |Δq_i| ≤ δ_i or
        ``max_iterations``. Scalars apply to every joint.

        ``step``: ``"backtracking"`` (default) scales the textbook's step by α ≤ 1 until
        Z decreases enough (Armijo), which removes the 2-cycle a fixed h falls into when
        h·λmax(∇²Z) > 2; ``"fixed"`` is the textbook's literal step with its answer
        0.5 (q^{m+1} + q^m). ``difference``: ``"forward"`` (the textbook's
        (Z(q + Δq_i e_i) − Z(q)) / Δq_i) or ``"central"`` (error O(Δq²)). ``converged``
        only when the search stopped by its own test and √R ≤ ``tolerance``
        (docs/ik.md)."""

        def vec(x: Any) -> list[float]:
            return [float(v) for v in np.atleast_1d(np.asarray(x, dtype=float))]

        d = json.loads(
            _native.ik_penalty(
                self._native,
                _pose_f64(T),
                vec(q0),
                h=vec(h),
                dq=vec(dq),
                delta=vec(delta),
                w1=vec(w1),
                w2=vec(w2),
                max_iterations=int(max_iterations),
                step=str(step),
                difference=str(difference),
                tolerance=float(tolerance),
            )
        )
        return PenaltyResult(
            q=np.asarray(d["q"], dtype=float),
            iterations=int(d["iterations"]),
            criterion=float(d["criterion"]),
            objective=float(d["objective"]),
            converged=bool(d["converged"]),
            position_residual=float(d["position_residual"]),
            reason=str(d["reason"]),
            evaluations=int(d["evaluations"]),
        )

    # ---- paths ---------------------------------------------------------------------
    def track(
        self,
        poses: ArrayLike,
        t: ArrayLike | None = None,
        q0: ArrayLike | None = None,
        *,
        jump_threshold: float = 0.5,
        mask: Any = None,
        seed: int = 0,
        tol_position: float = 1e-9,
        tol_angle: float = 1e-9,
        max_searches: int = 100,
        solutions: bool = True,
    ) -> Track:
        """Solve sampled poses (N, 4, 4) at times ``t`` (N,; default 0, 1, …) point by
        point, each started from the previous answer (``q0`` for the first), into the
        §8.3 table q_i^k with central-difference q̇, q̈. Branch flips (a joint step above
        ``jump_threshold`` rad/m), limit hits and failed samples are listed in ``jumps``
        with their sample index. ``solutions=False`` leaves ``Track.solutions`` empty
        (each sample's solver report; the joint table is the same)."""
        tg, _ = _targets(poses)
        tt = np.arange(tg.shape[0], dtype=float) if t is None else _f64(t)
        (t_, q, qd, qdd, manip), rest = _native.ik_track(
            self._native,
            [float(v) for v in tt],
            tg,
            None if q0 is None else [float(v) for v in _f64(q0)],
            jump_threshold=jump_threshold,
            seed=seed,
            tol_position=tol_position,
            tol_angle=tol_angle,
            max_searches=max_searches,
            solutions=solutions,
            **_mask_args(mask),
        )
        d = json.loads(rest)
        return Track(
            t=t_,
            q=q,
            qd=qd,
            qdd=qdd,
            manipulability=manip,
            success=bool(d["success"]),
            solutions=[solution_from_dict(s) for s in d["solutions"]],
            jumps=[
                Jump(int(j["index"]), str(j["kind"]), int(j["joint"]), float(j["step"])) for j in d["jumps"]
            ],
        )

    def path_deviation(
        self,
        t: ArrayLike,
        q: ArrayLike,
        points: ArrayLike | None = None,
        *,
        law: str = "linear",
        samples: int = 50,
    ) -> Deviation:
        """How far the tool point leaves the straight segments between the reference
        points (N, 3) (default: FK of the table rows) when the joints follow ``law``
        (``linear``, ``lagrange`` or ``spline``) through the table q (N, n) at times t —
        the §8.3 accuracy/number-of-points trade-off, in m."""
        qa = np.atleast_2d(_f64(q))
        if points is None:
            pts = np.array([self._native.fkine(_f64(row))[:3, 3] for row in qa])
        else:
            pts = np.atleast_2d(_f64(points))
        d = json.loads(
            _native.ik_path_deviation(self._native, [float(v) for v in _f64(t)], qa, pts, law, int(samples))
        )
        return Deviation(
            max=float(d["max"]),
            segment=int(d["segment"]),
            t=float(d["t"]),
            per_segment=np.asarray(d["per_segment"], dtype=float),
        )

    # ---- velocity control ----------------------------------------------------------
    def joint_rates(
        self,
        q: ArrayLike,
        xd: ArrayLike,
        rows: list[int] | None = None,
        *,
        damping: float = 1e-2,
        singular_threshold: float = 1e-3,
    ) -> Rates:
        """§8.4: Q̇ = J⁻¹(Q) Ẋ for the task velocity ``xd`` on the Jacobian ``rows``
        (0–2 linear m/s, 3–5 angular rad/s, world frame; default all six for n ≥ 6, else
        the active rows among x, y, z, ωz, ωy, ωx). Exact inverse where J is square and
        σ_min ≥ ``singular_threshold``, damped pseudo-inverse otherwise."""
        d = json.loads(
            _native.ik_rates(
                self._native,
                [float(v) for v in _f64(q)],
                [float(v) for v in np.atleast_1d(_f64(xd))],
                rows,
                damping,
                singular_threshold,
            )
        )
        return Rates(
            qd=np.asarray(d["qd"], dtype=float),
            manipulability=float(d["manipulability"]),
            sigma_min=float(d["sigma_min"]),
            singular=bool(d["singular"]),
            exact=bool(d["exact"]),
            rows=list(d["rows"]),
        )

    def jacobian_inverse(self, q: ArrayLike, rows: list[int] | None = None) -> Array:
        """J⁻¹ of the task rows at q (square and regular only; e.g. eq. 8.16 for the R-P arm)."""
        return np.asarray(_native.ik_jacobian_inverse(self._native, [float(v) for v in _f64(q)], rows))

    def resolved_rate(
        self,
        q0: ArrayLike,
        t: ArrayLike,
        xd: ArrayLike,
        rows: list[int] | None = None,
        *,
        damping: float = 1e-2,
        singular_threshold: float = 1e-3,
    ) -> RateTrack:
        """Integrate q̇ = J⁻¹(q) Ẋ(t) from ``q0`` (RK4; Ẋ (N, m) piecewise linear between
        the times t (N,)), reporting manipulability and singularity at every sample."""
        d = json.loads(
            _native.ik_resolved_rate(
                self._native,
                [float(v) for v in _f64(q0)],
                [float(v) for v in _f64(t)],
                np.atleast_2d(_f64(xd)),
                rows,
                damping,
                singular_threshold,
            )
        )
        n = self._native.n
        return RateTrack(
            t=np.asarray(d["t"], dtype=float),
            q=np.asarray(d["q"], dtype=float).reshape(-1, n),
            qd=np.asarray(d["qd"], dtype=float).reshape(-1, n),
            manipulability=np.asarray(d["manipulability"], dtype=float),
            singular=np.asarray(d["singular"], dtype=bool),
            damped=list(d["damped"]),
            rows=list(d["rows"]),
        )
