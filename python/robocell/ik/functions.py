"""Robot-independent parts of inverse kinematics: the §8.5 inverse-transform gimbals,
Lagrange and spline interpolation, central differences, cartesian paths."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robocell import _native
from robocell.ik.results import Array
from robocell.spatial.pose import pose_array


def _f64(a: ArrayLike) -> Array:
    return np.ascontiguousarray(a, dtype=np.float64)


def _rotation(R: Any) -> Array:
    """A rotation (3, 3), or the rotation block of a pose: (4, 4) array, Pose, SE3."""
    a = pose_array(R)
    return np.ascontiguousarray(a[:3, :3]) if a.shape == (4, 4) else a


def zyz(R: Any) -> list[tuple[float, float, float]]:
    """§8.5 inverse transform of the z-y-z gimbal ``Rz(φ) Ry(θ) Rz(ψ) = R``: every
    (φ, θ, ψ) in rad — two solutions (φ and φ + π), one at the gimbal lock θ = 0.
    ``R``: a rotation (3, 3) or a pose (4, 4 array, Pose, SE3) whose rotation is used."""
    return [(a, b, c) for a, b, c in _native.ik_zyz(_rotation(R))]


def zxz(R: Any) -> list[tuple[float, float, float]]:
    """Every (ψ, θ, φ) in rad with ``Rz(ψ) Rx(θ) Rz(φ) = R`` (precession, nutation,
    proper rotation; two solutions, one at θ = 0)."""
    return [(a, b, c) for a, b, c in _native.ik_zxz(_rotation(R))]


def lagrange(t: ArrayLike, y: ArrayLike, at: ArrayLike) -> Array:
    """Lagrange's interpolation formula (§8.3) through (t_k, y_k), evaluated at ``at``."""
    return np.asarray(_native.ik_lagrange(list(_f64(t)), list(_f64(y)), list(np.atleast_1d(_f64(at)))))


def lagrange_polynomial(t: ArrayLike, y: ArrayLike) -> Array:
    """Coefficients c_0, c_1, … (ascending powers of t) of the Lagrange polynomial.
    The textbook example: t = 0, 2, 4 s, y = 50, 60, 40 mm → [50, 12.5, −3.75]."""
    return np.asarray(_native.ik_lagrange_polynomial(list(_f64(t)), list(_f64(y))))


def spline(t: ArrayLike, y: ArrayLike, at: ArrayLike) -> tuple[Array, Array, Array]:
    """Natural cubic spline through (t_k, y_k) at ``at``: (value, first, second derivative)."""
    v, d, dd = _native.ik_spline(list(_f64(t)), list(_f64(y)), list(np.atleast_1d(_f64(at))))
    return np.asarray(v), np.asarray(d), np.asarray(dd)


def central_differences(t: ArrayLike, q: ArrayLike) -> tuple[Array, Array]:
    """§8.3: q̇^k = (q^{k+1} − q^{k−1}) / 2Δt, q̈^k = (q^{k+1} − 2q^k + q^{k−1}) / Δt²
    for a table q (N, n) at times t (N,) (one-sided at the ends)."""
    qd, qdd = _native.ik_central_differences(list(_f64(t)), np.atleast_2d(_f64(q)))
    return np.asarray(qd), np.asarray(qdd)


def line(
    a: ArrayLike, b: ArrayLike, duration: float, samples: int, law: str = "cosine"
) -> tuple[Array, Array]:
    """Poses (samples, 4, 4) on the straight line from pose ``a`` to ``b`` (orientation by
    the shortest rotation) and their times (samples,), s(t) by ``law``
    (``linear`` or ``cosine`` = zero speed at the ends)."""
    t, p = _native.ik_line(pose_array(a), pose_array(b), float(duration), int(samples), law)
    return np.asarray(t), np.asarray(p)


def arc(
    a: ArrayLike, via: ArrayLike, b: ArrayLike, duration: float, samples: int, law: str = "cosine"
) -> tuple[Array, Array]:
    """Poses on the circular arc from ``a`` through the point ``via`` (3,) to ``b``."""
    v = [float(x) for x in np.asarray(via, dtype=float).reshape(3)]
    t, p = _native.ik_arc(pose_array(a), v, pose_array(b), float(duration), int(samples), law)
    return np.asarray(t), np.asarray(p)
