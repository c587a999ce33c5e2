"""Typed results of the dynamics capability: payloads, simulations and drive forces."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from os import PathLike
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell.errors import InputError

Array = NDArray[np.float64]


def _inertia_matrix(value: ArrayLike) -> Array:
    a = np.asarray(value, dtype=float).reshape(-1)
    if a.size == 9:
        m = a.reshape(3, 3)
    elif a.size == 6:  # Ixx, Iyy, Izz, Ixy, Iyz, Ixz (the robot-file order)
        ixx, iyy, izz, ixy, iyz, ixz = a
        m = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    elif a.size == 3:
        m = np.diag(a)
    elif a.size == 1:
        m = np.eye(3) * a[0]
    else:
        raise InputError(
            "payload inertia must be 3×3, [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] or a diagonal [ixx, iyy, izz], "
            f"got {a.size} values"
        )
    if not np.all(np.isfinite(m)):
        raise InputError("payload inertia must be finite")
    scale = max(1.0, float(np.abs(m).max()))
    if np.abs(m - m.T).max() > 1e-12 * scale:
        raise InputError("payload inertia must be symmetric")
    # A rigid body's principal moments are ≥ 0 and obey the triangle inequality
    # I1 + I2 ≥ I3 (each moment is a sum of two second moments of the mass).
    moments = np.linalg.eigvalsh(m)
    tol = 1e-9 * scale
    if moments[0] < -tol:
        raise InputError(
            f"payload inertia has a negative principal moment ({moments[0]:.6g} kg·m²); "
            "moments of inertia are ≥ 0"
        )
    if moments[0] + moments[1] < moments[2] - tol:
        raise InputError(
            "payload inertia is not a rigid body's: principal moments "
            f"{', '.join(f'{v:.6g}' for v in moments)} "
            "break I1 + I2 ≥ I3"
        )
    return m


@dataclass(frozen=True)
class Payload:
    """A rigid body carried at the tool (gripper + part).

    ``mass`` in kg; ``com`` (3,) in m in the TOOL frame; ``inertia`` (3, 3) in kg·m²
    about the centre of mass, tool-frame axes.
    """

    mass: float
    com: Array = field(default_factory=lambda: np.zeros(3))
    inertia: Array = field(default_factory=lambda: np.zeros((3, 3)))

    def __post_init__(self) -> None:
        mass = float(self.mass)
        if not np.isfinite(mass) or mass < 0:
            raise InputError(f"payload mass must be finite and ≥ 0 kg, got {self.mass}")
        com = np.asarray(self.com, dtype=float).reshape(-1)
        if com.size != 3 or not np.all(np.isfinite(com)):
            raise InputError(f"payload com must be 3 finite values (m, tool frame), got {self.com!r}")
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "com", com)
        object.__setattr__(self, "inertia", _inertia_matrix(self.inertia))

    @classmethod
    def coerce(cls, value: Payload | dict[str, Any] | None) -> Payload | None:
        """A Payload from a Payload, a dict ``{mass, com, inertia}`` or None."""
        if value is None or isinstance(value, Payload):
            return value
        if isinstance(value, dict):
            unknown = set(value) - {"mass", "com", "inertia"}
            if unknown:
                raise InputError(f"payload has unknown keys {sorted(unknown)}; expected mass, com, inertia")
            if "mass" not in value:
                raise InputError("payload needs a mass (kg)")
            return cls(value["mass"], value.get("com", np.zeros(3)), value.get("inertia", np.zeros((3, 3))))
        raise InputError(
            f"payload must be a Payload or a dict {{mass, com, inertia}}, got {type(value).__name__}"
        )

    def native(self) -> tuple[float, list[float], list[float]]:
        return (self.mass, [float(v) for v in self.com], [float(v) for v in self.inertia.reshape(-1)])

    def to_dict(self) -> dict[str, Any]:
        return {"mass": self.mass, "com": self.com.tolist(), "inertia": self.inertia.tolist()}


@dataclass(frozen=True)
class LimitEvent:
    """A joint reached a limit at time ``t`` (s): ``joint`` (0-based), ``bound``
    ("lower"/"upper"), the ``limit`` value (rad or m) and the joint speed ``qd`` there."""

    t: float
    joint: int
    bound: str
    limit: float
    qd: float


@dataclass(frozen=True)
class FdynResult:
    """A simulated motion, one row per accepted integration step.

    ``t`` (M,) s; ``q``, ``qd``, ``qdd``, ``tau`` (M, n) in rad, rad/s, rad/s², N·m
    (m, m/s, m/s², N for prismatic joints). ``status`` is "completed",
    "limit_reached", "max_steps" or "step_too_small".
    """

    t: Array
    q: Array
    qd: Array
    qdd: Array
    tau: Array
    events: list[LimitEvent]
    status: str
    accepted: int
    rejected: int
    evaluations: int

    @property
    def completed(self) -> bool:
        return self.status == "completed"

    @classmethod
    def from_native(cls, d: dict[str, Any]) -> FdynResult:
        return cls(
            t=d["t"],
            q=d["q"],
            qd=d["qd"],
            qdd=d["qdd"],
            tau=d["tau"],
            events=[LimitEvent(**e) for e in d["events"]],
            status=d["status"],
            accepted=d["accepted"],
            rejected=d["rejected"],
            evaluations=d["evaluations"],
        )

    def __repr__(self) -> str:
        return (
            f"FdynResult(status={self.status!r}, t=[{self.t[0]:g}, {self.t[-1]:g}] s, "
            f"{len(self.t)} samples, {len(self.events)} limit events)"
        )


@dataclass(frozen=True)
class Violation:
    """``joint`` (0-based) needs more than its effort ``limit`` from ``t_start`` to
    ``t_end`` (s, sample times); the largest |F| there is ``peak`` at ``t_peak``."""

    joint: int
    t_start: float
    t_end: float
    peak: float
    t_peak: float
    limit: float

    def describe(self, names: Sequence[str] | None = None) -> str:
        name = names[self.joint] if names else f"joint {self.joint + 1}"
        return (
            f"{name}: |F| = {self.peak:.4g} > {self.limit:.4g} at t = {self.t_peak:.4g} s "
            f"(over the limit from {self.t_start:.4g} s to {self.t_end:.4g} s)"
        )


@dataclass(frozen=True)
class DriveForces:
    """Drive forces F_i(t) along a motion (textbook fig. 9.2) and their statistics.

    Arrays: ``t`` (N,) s; ``q``, ``qd``, ``qdd``, ``tau`` (N, n) (``tau`` in N·m or N);
    ``power`` (N, n) W = F·q̇. Per joint (n,): ``peak`` |F| and ``t_peak``, ``rms``,
    net mechanical ``work`` ∫P dt and ``work_positive`` ∫max(P, 0) dt in J, the effort
    ``limit`` (inf where the robot file gives none). ``violations`` lists every interval
    over a limit; ``ok`` is True when there is none.
    """

    t: Array
    q: Array
    qd: Array
    qdd: Array
    tau: Array
    power: Array
    peak: Array
    t_peak: Array
    rms: Array
    work: Array
    work_positive: Array
    limit: Array
    violations: list[Violation]
    joint_names: list[str]
    prismatic: list[bool]
    payload: Payload | None = None

    @property
    def ok(self) -> bool:
        return not self.violations

    @property
    def utilisation(self) -> Array:
        """peak / limit per joint (0 where no limit)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(np.isfinite(self.limit), self.peak / self.limit, 0.0)
        return u

    def to_dict(self, samples: bool = False) -> dict[str, Any]:
        """JSON-ready summary (SI); with ``samples`` also the time series."""

        def lim(v: float) -> float | None:
            return float(v) if np.isfinite(v) else None

        joints = []
        for j, name in enumerate(self.joint_names):
            joints.append(
                {
                    "name": name,
                    "unit": "N" if self.prismatic[j] else "N*m",
                    "peak": float(self.peak[j]),
                    "t_peak": float(self.t_peak[j]),
                    "rms": float(self.rms[j]),
                    "limit": lim(self.limit[j]),
                    "utilisation": float(self.utilisation[j]),
                    "work_J": float(self.work[j]),
                    "work_positive_J": float(self.work_positive[j]),
                    "peak_power_W": float(np.abs(self.power[:, j]).max()),
                }
            )
        out: dict[str, Any] = {
            "ok": self.ok,
            "duration_s": float(self.t[-1] - self.t[0]),
            "samples": int(len(self.t)),
            "payload": self.payload.to_dict() if self.payload else None,
            "joints": joints,
            "violations": [{**v.__dict__, "joint_name": self.joint_names[v.joint]} for v in self.violations],
        }
        if samples:
            out["t"] = self.t.tolist()
            out["tau"] = self.tau.tolist()
            out["power"] = self.power.tolist()
        return out

    def table(self) -> str:
        """A plain-text table of peak, RMS, limit and work per joint."""
        head = ("joint", "unit", "peak", "t_peak s", "rms", "limit", "use %", "work J", "+work J")
        widths = (10, 5, 11, 9, 11, 9, 7, 11, 10)
        lines = [
            "".join(
                f"{h:<{w}}" if i < 2 else f"{h:>{w}}"
                for i, (h, w) in enumerate(zip(head, widths, strict=True))
            )
        ]
        for j, name in enumerate(self.joint_names):
            cells = (
                name,
                "N" if self.prismatic[j] else "N·m",
                f"{self.peak[j]:.4g}",
                f"{self.t_peak[j]:.3f}",
                f"{self.rms[j]:.4g}",
                f"{self.limit[j]:.4g}" if np.isfinite(self.limit[j]) else "—",
                f"{100 * self.utilisation[j]:.1f}" if np.isfinite(self.limit[j]) else "—",
                f"{self.work[j]:.4g}",
                f"{self.work_positive[j]:.4g}",
            )
            lines.append(
                "".join(
                    f"{c:<{w}}" if i < 2 else f"{c:>{w}}"
                    for i, (c, w) in enumerate(zip(cells, widths, strict=True))
                )
            )
        if self.violations:
            lines.append("effort limit exceeded:")
            lines.extend("  " + v.describe(self.joint_names) for v in self.violations)
        else:
            lines.append("all drive forces within their effort limits")
        return "\n".join(lines)

    def plot(self, out: str | PathLike[str] | None = None, title: str | None = None) -> Any:
        """F_i(t) per joint with ±limit lines (the textbook's fig. 9.2); saves SVG/PNG
        when ``out`` is given. Returns the matplotlib figure."""
        from robocell.dynamics.plot import plot_drive_forces

        return plot_drive_forces(self, out=out, title=title)
