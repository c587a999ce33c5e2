"""Robotics Toolbox-style trajectory helpers over robocell's motion laws.

- :func:`jtraj`: the joint-space quintic between two configurations — one degree-5
  segment of :meth:`robocell.motion.Spline.general` with q, q̇ given at both ends and
  q̈ = 0 there (Corke, *Robotics, Vision and Control*, 3rd ed., §3.3.1; RTB ``jtraj``).
  With zero end velocities it is q(τ) = q0 + (q1 − q0)(10τ³ − 15τ⁴ + 6τ⁵),
  τ = (t − t0)/(t1 − t0).
- :func:`ctraj`: a Cartesian straight line between two poses, the translation on the
  segment and the rotation along the geodesic R0·exp(σ·log(R0ᵀR1)) (SLERP), driven
  by the path fraction σ ∈ [0, 1] (RTB ``ctraj``; §3.3.5).

Units SI (rad / m, s). Poses are (4, 4) ``world_from_tool`` matrices; :class:`Pose` and
spatialmath ``SE3`` are accepted.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell.errors import InputError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class JointTrajectory:
    """Samples of a joint trajectory: times ``t`` (N,) s, ``q``, ``qd``, ``qdd`` (N, n)
    in rad, rad/s, rad/s² (m, m/s, m/s² for prismatic joints)."""

    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray

    def __len__(self) -> int:
        return int(self.t.shape[0])


def _times(t: ArrayLike | int) -> FloatArray:
    if isinstance(t, (int, np.integer)) and not isinstance(t, bool):
        if t < 2:
            raise InputError(f"t = {t}: give at least 2 samples (or an array of times)")
        return np.linspace(0.0, 1.0, int(t))
    tv = np.asarray(t, dtype=np.float64).ravel()
    if tv.size < 2 or not np.all(np.isfinite(tv)) or np.any(np.diff(tv) <= 0):
        raise InputError("t must be a sample count ≥ 2 or at least 2 finite, strictly increasing times (s)")
    return tv


def jtraj(
    q0: ArrayLike,
    q1: ArrayLike,
    t: ArrayLike | int,
    qd0: ArrayLike | None = None,
    qd1: ArrayLike | None = None,
) -> JointTrajectory:
    """The quintic from ``q0`` at ``t[0]`` to ``q1`` at ``t[-1]`` (each (n,), SI), with
    end velocities ``qd0``/``qd1`` (default 0) and zero end accelerations, sampled at
    the times ``t`` (s). ``t`` as an integer N samples the unit interval [0, 1] s at N
    points, as RTB's ``jtraj`` does."""
    from robocell.motion import Spline, _vec

    tv = _times(t)
    a = _vec(q0, "q0")
    n = len(a)
    b = _vec(q1, "q1", n)
    spline = Spline.general(
        [5],
        [float(tv[0]), float(tv[-1])],
        [a, b],
        qd0=None if qd0 is None else _vec(qd0, "qd0", n),
        qd1=None if qd1 is None else _vec(qd1, "qd1", n),
    )
    q, qd, qdd = spline.sample(tv)
    return JointTrajectory(tv, np.asarray(q), np.asarray(qd), np.asarray(qdd))


def _fractions(t: ArrayLike | int) -> FloatArray:
    """Path fractions σ: given in [0, 1], or for a count N RTB's default trapezoidal
    profile (accelerate, cruise, decelerate a third of the time each)."""
    from robocell.motion import trapezoidal

    if isinstance(t, (int, np.integer)) and not isinstance(t, bool):
        if t < 2:
            raise InputError(f"t = {t}: give at least 2 samples (or an array of fractions in [0, 1])")
        move = trapezoidal([0.0], [1.0], 1.0, [1.0 / 3.0])
        s = move.sample(np.linspace(0.0, 1.0, int(t)))[0][:, 0]
        return np.clip(s, 0.0, 1.0)
    s = np.asarray(t, dtype=np.float64).ravel()
    if s.size < 1 or not np.all(np.isfinite(s)) or s.min() < 0.0 or s.max() > 1.0:
        raise InputError("t must be a sample count ≥ 2 or path fractions in [0, 1]")
    return s


def _skew(w: FloatArray) -> FloatArray:
    z = np.zeros(w.shape[:-1])
    return np.stack(
        [
            np.stack([z, -w[..., 2], w[..., 1]], -1),
            np.stack([w[..., 2], z, -w[..., 0]], -1),
            np.stack([-w[..., 1], w[..., 0], z], -1),
        ],
        -2,
    )


def ctraj(T0: Any, T1: Any, t: ArrayLike | int) -> FloatArray:
    """Poses (N, 4, 4) on the straight line from ``T0`` to ``T1``: position
    p0 + σ(p1 − p0), rotation R0·exp(σ·log(R0ᵀR1)), for the path fractions σ = ``t``
    (in [0, 1]) or, for an integer N, N samples of a trapezoidal profile in σ (RTB's
    ``ctraj``). A pure reorientation (p0 = p1) is allowed."""
    from robocell.spatial.pose import _so3_log, check_rigid, pose_array

    a = check_rigid(pose_array(T0).copy(), "T0")
    b = check_rigid(pose_array(T1).copy(), "T1")
    if a.shape != (4, 4) or b.shape != (4, 4):
        raise InputError(f"T0 and T1 must be single (4, 4) poses, got {a.shape} and {b.shape}")
    s = _fractions(t)
    w = _so3_log(a[:3, :3].T @ b[:3, :3])
    theta = float(np.linalg.norm(w))
    out = np.zeros((s.size, 4, 4))
    out[:, 3, 3] = 1.0
    out[:, :3, 3] = a[:3, 3] + s[:, None] * (b[:3, 3] - a[:3, 3])
    if theta < 1e-12:
        out[:, :3, :3] = a[:3, :3]
        return out
    k = _skew((w / theta)[None, :])[0]
    ang = s * theta
    rot = (
        np.eye(3)[None]
        + np.sin(ang)[:, None, None] * k[None]
        + (1.0 - np.cos(ang))[:, None, None] * (k @ k)[None]
    )
    out[:, :3, :3] = a[:3, :3][None] @ rot
    return out


__all__ = ["JointTrajectory", "jtraj", "ctraj"]
