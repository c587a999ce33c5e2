"""A planned move's joint law read back from ``result.json`` (``moves[].law``), evaluated at
any time: exactly for the joint splines (piecewise polynomials, textbook §15), by quintic
Hermite interpolation of q, q̇, q̈ between the samples for the motions known only at their
samples (the straight departure/approach tracked by IK). Times in s from the start of the
move, q in rad (revolute) or m (prismatic).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell.errors import InputError

Array = NDArray[np.float64]


@dataclass
class MoveLaw:
    """q(t), q̇(t), q̈(t) of one move on [0, duration]."""

    duration: float
    #: Knot times (polynomial) or sample times (samples), s.
    times: Array
    #: Per segment (n_joints, degree+1) coefficients in local time, lowest power first;
    #: None for a sampled law.
    coefficients: list[Array] | None
    #: Samples (len(times), n) of q, q̇, q̈ for a sampled law.
    q: Array
    qd: Array
    qdd: Array
    #: When the move passes A_H, A_Y, A_П, A_K (s).
    point_times: list[float]

    @classmethod
    def from_move(cls, move: dict[str, Any], where: str) -> MoveLaw:
        """The law of a ``result.json`` move (``law`` and ``samples``); ``where`` names the
        move in errors."""
        law = move.get("law")
        samples = move.get("samples") or {}
        if not isinstance(law, dict) or law.get("kind") not in ("polynomial", "samples"):
            raise InputError(
                f"{where}: no joint law (`law`); result.json was written by an older robocell — "
                "run `robocell cell run` again"
            )
        try:
            t = np.asarray(samples["t"], dtype=float)
            q = np.asarray(samples["q"], dtype=float)
            qd = np.asarray(samples["qd"], dtype=float)
            qdd = np.asarray(samples["qdd"], dtype=float)
            point_times = [float(x) for x in law["point_times"]]
            coef = None
            times = t
            if law["kind"] == "polynomial":
                times = np.asarray(law["times"], dtype=float)
                coef = [np.asarray(c, dtype=float) for c in law["coefficients"]]
        except (KeyError, TypeError, ValueError) as err:
            raise InputError(f"{where}: the joint law is malformed ({err})") from None
        if coef is not None and len(coef) != len(times) - 1:
            raise InputError(f"{where}: {len(coef)} polynomial segments for {len(times)} knot times")
        return cls(float(times[-1] - times[0]), times, coef, q, qd, qdd, point_times)

    def sample(self, t: ArrayLike) -> tuple[Array, Array, Array]:
        """(q, q̇, q̈) at times ``t`` (clamped to [0, duration]), each (len(t), n)."""
        tt: Array = np.clip(np.asarray(t, dtype=float), self.times[0], self.times[-1])
        k = np.clip(np.searchsorted(self.times, tt, side="right") - 1, 0, len(self.times) - 2)
        if self.coefficients is not None:
            return _polynomial(self.coefficients, self.times, k, tt)
        return _hermite(self.times, self.q, self.qd, self.qdd, k, tt)


def _polynomial(coef: list[Array], times: Array, k: NDArray[Any], t: Array) -> tuple[Array, Array, Array]:
    n = coef[0].shape[0]
    q, qd, qdd = (np.zeros((len(t), n)) for _ in range(3))
    for seg in np.unique(k):
        rows = k == seg
        c = coef[seg]  # (n, degree+1), lowest power first
        s = (t[rows] - times[seg])[:, None]
        p = np.arange(c.shape[1])
        q[rows] = (s**p) @ c.T
        qd[rows] = (p[1:] * s ** (p[1:] - 1)) @ c[:, 1:].T
        if c.shape[1] > 2:
            qdd[rows] = (p[2:] * (p[2:] - 1) * s ** (p[2:] - 2)) @ c[:, 2:].T
    return q, qd, qdd


def _hermite(
    times: Array, q: Array, qd: Array, qdd: Array, k: NDArray[Any], t: Array
) -> tuple[Array, Array, Array]:
    """Quintic Hermite interpolation: the polynomial of degree 5 with the samples' q, q̇,
    q̈ at both ends of each interval (exact at the samples, C² across them)."""
    h = (times[k + 1] - times[k])[:, None]
    s = ((t - times[k])[:, None]) / h
    p0, v0, a0 = q[k], qd[k] * h, qdd[k] * h**2
    p1, v1, a1 = q[k + 1], qd[k + 1] * h, qdd[k + 1] * h**2
    # basis of the quintic Hermite in s ∈ [0, 1] and its two derivatives
    s2, s3, s4, s5 = s**2, s**3, s**4, s**5
    H = [
        1 - 10 * s3 + 15 * s4 - 6 * s5,
        s - 6 * s3 + 8 * s4 - 3 * s5,
        0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
        10 * s3 - 15 * s4 + 6 * s5,
        -4 * s3 + 7 * s4 - 3 * s5,
        0.5 * s3 - s4 + 0.5 * s5,
    ]
    dH = [
        -30 * s2 + 60 * s3 - 30 * s4,
        1 - 18 * s2 + 32 * s3 - 15 * s4,
        s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
        30 * s2 - 60 * s3 + 30 * s4,
        -12 * s2 + 28 * s3 - 15 * s4,
        1.5 * s2 - 4 * s3 + 2.5 * s4,
    ]
    ddH = [
        -60 * s + 180 * s2 - 120 * s3,
        -36 * s + 96 * s2 - 60 * s3,
        1 - 9 * s + 18 * s2 - 10 * s3,
        60 * s - 180 * s2 + 120 * s3,
        -24 * s + 84 * s2 - 60 * s3,
        3 * s - 12 * s2 + 10 * s3,
    ]
    vals = (p0, v0, a0, p1, v1, a1)
    qq = sum(b * v for b, v in zip(H, vals, strict=True))
    dq = sum(b * v for b, v in zip(dH, vals, strict=True)) / h
    ddq = sum(b * v for b, v in zip(ddH, vals, strict=True)) / h**2
    return np.asarray(qq), np.asarray(dq), np.asarray(ddq)


__all__ = ["MoveLaw"]
