"""Result types of inverse kinematics (all SI: rad / m, seconds; poses world_from_tool)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

REASONS = ("converged", "unreachable", "joint_limits", "iteration_limit")


@dataclass(frozen=True)
class IKSolution:
    """One solve of ``ikine_LM``.

    ``q`` (n,) is always inside the joint limits (the best attempt when ``success`` is
    False). ``reason`` is one of ``converged``, ``unreachable`` (no q reaches the pose,
    even ignoring the limits), ``joint_limits`` (reachable only outside the limits),
    ``iteration_limit`` (still improving when the iteration budget ran out).
    ``residual`` is (position m, angle rad) of the masked task.
    """

    q: Array
    success: bool
    reason: str
    iterations: int
    searches: int
    residual: tuple[float, float]

    def __repr__(self) -> str:
        return (
            f"IKSolution(success={self.success}, reason={self.reason!r}, q={np.round(self.q, 6).tolist()}, "
            f"residual=({self.residual[0]:.1e} m, {self.residual[1]:.1e} rad), "
            f"iterations={self.iterations}, searches={self.searches})"
        )


@dataclass(frozen=True)
class IKSolutions:
    """A batch of ``ikine_LM`` solves: ``q`` (N, n), ``success`` (N,), ``reason`` (N,),
    ``iterations`` (N,), ``searches`` (N,), ``residual`` (N, 2) [m, rad]."""

    q: Array
    success: NDArray[np.bool_]
    reason: list[str]
    iterations: NDArray[np.int64]
    searches: NDArray[np.int64]
    residual: Array

    def __len__(self) -> int:
        return int(self.q.shape[0])

    def __getitem__(self, k: int) -> IKSolution:
        return IKSolution(
            q=self.q[k],
            success=bool(self.success[k]),
            reason=self.reason[k],
            iterations=int(self.iterations[k]),
            searches=int(self.searches[k]),
            residual=(float(self.residual[k, 0]), float(self.residual[k, 1])),
        )

    @property
    def success_rate(self) -> float:
        return float(np.mean(self.success)) if len(self) else 0.0


@dataclass(frozen=True)
class Dropped:
    """A closed-form solution outside the limits; ``joints`` are the 0-based joints out of range."""

    q: Array
    joints: list[int]


@dataclass(frozen=True)
class AnalyticSolutions:
    """Every closed-form solution of a pose: ``solutions`` (k, n) inside the limits (each
    verified by FK), their ``branches`` (bit 0 shoulder / first root, bit 1 elbow,
    bit 2 wrist flip; ``names`` gives them as RTB config strings like ``"lun"``, see
    :mod:`robocell.ik.branches`), the ``dropped`` ones and the ``method`` used."""

    solutions: Array
    branches: list[int]
    dropped: list[Dropped]
    method: str
    position_only: bool

    def __len__(self) -> int:
        return int(self.solutions.shape[0])

    def nearest(self, q_ref: Any) -> Array | None:
        """The solution closest to ``q_ref`` (max-norm), or None when there is none."""
        if len(self) == 0:
            return None
        d = np.max(np.abs(self.solutions - np.asarray(q_ref, dtype=float)), axis=1)
        return self.solutions[int(np.argmin(d))]

    @property
    def names(self) -> list[str]:
        """Each solution's branch as an RTB config string (``"run"``, ``"ldf"`` …)."""
        from robocell.ik.branches import branch_name

        return [branch_name(b) for b in self.branches]

    def branch(self, bits: int | str) -> Array | None:
        """The solution on branch ``bits`` (a number 0–7 or a config string such as
        ``"lun"`` / ``"left up noflip"``), or None when it is not reachable in limits."""
        from robocell.ik.branches import branch_bits

        bits = branch_bits(bits)
        for q, b in zip(self.solutions, self.branches, strict=True):
            if b == bits:
                return q
        return None


@dataclass(frozen=True)
class PenaltyResult:
    """Result of the textbook's §8.3 method: the answer ``q`` (0.5 (q^{m+1} + q^m) with
    the fixed step), the number of gradient ``iterations``, the ``criterion`` R and the
    ``objective`` Z = R + ΣF at q, the ``position_residual`` |p* − p(q)| (m),
    ``converged`` = the search stopped by its own test and √R ≤ tolerance, ``reason``
    in words and ``evaluations`` of Z."""

    q: Array
    iterations: int
    criterion: float
    objective: float
    converged: bool
    position_residual: float
    reason: str
    evaluations: int


@dataclass(frozen=True)
class Jump:
    """A discontinuity of a tracked path at sample ``index``: ``kind`` is
    ``branch_flip``, ``limit_hit`` or ``failed``; ``joint`` 0-based; ``step`` rad or m."""

    index: int
    kind: str
    joint: int
    step: float


@dataclass(frozen=True)
class Track:
    """The §8.3 table q_i^k of a tracked path: ``t`` (N,), ``q``, ``qd``, ``qdd`` (N, n)
    (central differences), ``manipulability`` (N,) (near 0: close to a singularity),
    per-sample ``solutions`` and the ``jumps``."""

    t: Array
    q: Array
    qd: Array
    qdd: Array
    manipulability: Array
    success: bool
    solutions: list[IKSolution]
    jumps: list[Jump] = field(default_factory=list)


@dataclass(frozen=True)
class Deviation:
    """Largest distance (m) of the tool point from the straight segments between the
    reference points: ``max``, on ``segment`` k → k+1 at time ``t``; ``per_segment``."""

    max: float
    segment: int
    t: float
    per_segment: Array


@dataclass(frozen=True)
class Rates:
    """Joint rates ``qd`` for a task velocity; ``rows`` of the Jacobian used
    (0–2 linear, 3–5 angular), ``exact`` = J⁻¹ was used (else the damped
    pseudo-inverse), ``singular`` = σ_min below the threshold."""

    qd: Array
    manipulability: float
    sigma_min: float
    singular: bool
    exact: bool
    rows: list[int]


@dataclass(frozen=True)
class RateTrack:
    """Resolved-rate integration: ``q``, ``qd`` (N, n), ``manipulability`` and
    ``singular`` per sample, samples where the damped inverse was used."""

    t: Array
    q: Array
    qd: Array
    manipulability: Array
    singular: NDArray[np.bool_]
    damped: list[int]
    rows: list[int]


def solution_from_dict(d: dict[str, Any]) -> IKSolution:
    r = d["residual"]
    return IKSolution(
        q=np.asarray(d["q"], dtype=float),
        success=bool(d["success"]),
        reason=str(d["reason"]),
        iterations=int(d["iterations"]),
        searches=int(d["searches"]),
        residual=(float(r["position"]), float(r["angle"])),
    )
