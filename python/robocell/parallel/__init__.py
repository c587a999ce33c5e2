"""Parallel n-pod (Gough–Stewart) platforms — textbook lecture 10.

A fixed base and a moving platform joined by ``n ≥ 3`` legs of variable length
between spherical joints. :class:`NPod` is the platform (immutable); its methods
solve the inverse problem (pose → leg lengths, batched), the direct problem
(leg lengths → pose, every assembly mode), the leg Jacobian, static leg forces,
leg laws along a motion with limit checks, and the constant-orientation workspace.

Conventions (SI: m, rad, s, N):

* Frames: ``O0`` the base frame (joint centres ``A_i``); ``OC`` the platform frame
  with origin at the gripper/tool centre (joint centres ``B_i``), axes parallel
  to ``O0`` in the initial pose.
* A pose is the position ``p`` of ``O_C`` in ``O0`` and the rotation ``R``
  (``base_from_platform``: columns are ``X_C, Y_C, Z_C`` in ``O0``); a platform
  point ``b`` is at ``p + R·b``.
* Orientation forms (``orientation=`` argument, pose rows ``[x, y, z, ...]``):

  ``"axis_angles"``  ``[x0^zC, y0^zC, x0^yC]`` — the textbook's angles between
  axes (Z_C to X_0, Z_C to Y_0, Y_C to X_0), each in [0, π], converted by the
  method of virtual rotations ``φy = asin(cos x0^zC)``,
  ``φx = asin(−cos y0^zC / cos φy)``, ``φz = asin(−cos x0^yC / cos φy)``,
  ``R = Rx(φx)·Ry(φy)·Rz(φz)``. Triples with no solution, at gimbal lock or out of
  range are reported, never answered with a wrong pose.

  ``"virtual"`` ``[φx, φy, φz]`` with ``R = Rx·Ry·Rz``; ``"rpy"``
  ``[roll, pitch, yaw]`` with ``R = Rz(yaw)·Ry(pitch)·Rx(roll)``; ``"zxz"``
  ``[α, β, γ]`` with ``R = Rz(α)·Rx(β)·Rz(γ)``; ``"quaternion"`` ``[w, x, y, z]``
  (normalised); ``"matrix"`` the 9 entries of ``R`` row by row.
* Twist ``[v, ω]``: velocity of ``O_C`` and angular velocity, both in ``O0``;
  ``q̇ = A·[v, ω]`` with rows ``A_i = [u_i, r_i × u_i]``, ``u_i`` the unit leg
  direction from ``A_i`` to ``B_i`` and ``r_i = R·B_i``.
* Wrench ``[F, M]``: external force and moment about ``O_C`` on the platform, in
  ``O0``; leg forces are positive in compression (the leg pushes the platform).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell import _native
from robocell.errors import ConvergenceError, InputError

FORMS = ("axis_angles", "virtual", "rpy", "zxz", "quaternion", "matrix")
_WIDTH = {"axis_angles": 6, "virtual": 6, "rpy": 6, "zxz": 6, "quaternion": 7, "matrix": 12}
_STATUS = {
    0: "ok",
    1: "non-finite angle",
    2: "angle outside [0, π]",
    3: "gimbal lock (Z_C parallel to X_0)",
    4: "no solution for φx (cos²x0^zC + cos²y0^zC > 1)",
    5: "no solution for φz (cos²x0^zC + cos²x0^yC > 1)",
    6: "invalid rotation matrix or quaternion",
    7: "non-finite position",
}

__all__ = [
    "FORMS",
    "NPod",
    "Pose",
    "IKResult",
    "FKSolution",
    "FKResult",
    "Track",
    "JacobianResult",
    "LegMotion",
    "Violation",
    "SingularityWarning",
    "Workspace",
    "rotation",
    "rotation_to_triple",
    "virtual_angles",
]


def _f64(a: ArrayLike, what: str) -> NDArray[np.float64]:
    try:
        arr = np.ascontiguousarray(np.asarray(a, dtype=np.float64))
    except (TypeError, ValueError) as err:
        raise InputError(f"{what} must be numeric: {err}") from None
    return arr


def _form(orientation: str) -> str:
    if orientation not in FORMS:
        raise InputError(f"unknown orientation form {orientation!r}; expected one of {', '.join(FORMS)}")
    return orientation


def rotation(form: str, values: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix ``base_from_platform`` (3, 3) of an orientation given in ``form``.

    ``values``: 3 angles (rad), 4 quaternion entries ``[w, x, y, z]`` or 9 matrix entries.
    """
    v = _f64(values, "orientation").reshape(-1)
    return np.asarray(_native.parallel_rotation(_form(form), [float(x) for x in v]))


def rotation_to_triple(rot: ArrayLike) -> NDArray[np.float64]:
    """The textbook triple ``[x0^zC, y0^zC, x0^yC]`` (rad) of a rotation (3, 3).

    Raises :class:`~robocell.errors.InputError` when the rotation lies outside the asin
    branch of the virtual rotations (``cos φx < 0`` or ``cos φz < 0``) or at gimbal lock,
    where the triple would describe a different orientation.
    """
    return np.asarray(_native.parallel_rotation_to_triple(_f64(rot, "rotation")))


def virtual_angles(triple: ArrayLike) -> NDArray[np.float64]:
    """Virtual rotation angles ``[φx, φy, φz]`` (rad) of a triple ``[x0^zC, y0^zC, x0^yC]`` (rad)."""
    t = _f64(triple, "triple").reshape(-1)
    if t.shape != (3,):
        raise InputError(f"triple has {t.size} values, expected 3")
    return np.asarray(_native.parallel_virtual_angles([float(x) for x in t]))


@dataclass(frozen=True)
class Pose:
    """Platform pose: ``position`` (3,) of O_C in O0 (m), ``rotation`` (3, 3) base_from_platform."""

    position: NDArray[np.float64]
    rotation: NDArray[np.float64] = field(default_factory=lambda: np.eye(3))

    @staticmethod
    def from_row(row: ArrayLike, orientation: str = "axis_angles") -> Pose:
        """A pose from a row ``[x, y, z, orientation...]`` (m, rad) in the given form."""
        r = _f64(row, "pose").reshape(-1)
        w = _WIDTH[_form(orientation)]
        if r.size != w:
            raise InputError(f"a {orientation!r} pose has {w} numbers (x, y, z + orientation), got {r.size}")
        return Pose(r[:3].copy(), rotation(orientation, r[3:]))

    def triple(self) -> NDArray[np.float64]:
        """Textbook angles ``[x0^zC, y0^zC, x0^yC]`` (rad); see :func:`rotation_to_triple`."""
        return rotation_to_triple(self.rotation)

    def row(self) -> NDArray[np.float64]:
        """``[x, y, z, R00, R01, …, R22]`` — the ``"matrix"`` pose row."""
        return np.concatenate(
            [np.asarray(self.position, float), np.asarray(self.rotation, float).reshape(-1)]
        )


def _se3_rows(value: Any) -> NDArray[np.float64] | None:
    """``matrix``-form rows (N, 12) of SE(3) values — :class:`robocell.Pose`, a spatialmath
    ``SE3`` or a list of them — or None for anything else (rows, a platform Pose)."""
    from robocell.spatial.pose import Pose as SE3Pose
    from robocell.spatial.pose import _is_se3, pose_array

    items = value if isinstance(value, list) and value else [value]
    if not all(isinstance(v, SE3Pose) or _is_se3(v) for v in items):
        return None
    a = pose_array(value).reshape(-1, 4, 4)
    return np.ascontiguousarray(np.concatenate([a[:, :3, 3], a[:, :3, :3].reshape(-1, 9)], axis=1))


def _pose(pose: Pose | ArrayLike, orientation: str) -> Pose:
    rows = _se3_rows(pose)
    if rows is not None and rows.shape[0] == 1:  # an SE(3) value: position and rotation
        return Pose(rows[0, :3].copy(), rows[0, 3:].reshape(3, 3).copy())
    if isinstance(pose, Pose):
        return Pose(_f64(pose.position, "position"), _f64(pose.rotation, "rotation"))
    return Pose.from_row(pose, orientation)


@dataclass(frozen=True)
class IKResult:
    """Inverse problem result.

    ``lengths`` (n,) or (N, n) leg lengths (m), NaN for a pose without solution;
    ``status`` () or (N,) codes (0 ok, see ``reasons``); ``within_limits`` bool, same
    shape as ``lengths``; ``reasons`` one message per pose.
    """

    lengths: NDArray[np.float64]
    status: NDArray[np.uint8]
    within_limits: NDArray[np.bool_]
    reasons: list[str]

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Whether each pose had a solution."""
        return np.asarray(self.status == 0)


@dataclass(frozen=True)
class FKSolution:
    """One assembly mode: ``pose``, ``residual`` max |leg error| (m), ``iterations``,
    ``converged``, ``condition`` number of the leg Jacobian, ``poor`` (not converged or
    near-singular)."""

    pose: Pose
    residual: float
    iterations: int
    converged: bool
    condition: float
    poor: bool


@dataclass(frozen=True)
class FKResult:
    """Direct problem: distinct ``solutions`` (nearest the home pose, or the guess, first),
    ``starts`` tried and ``failed_starts``."""

    solutions: list[FKSolution]
    starts: int
    failed_starts: int

    @property
    def pose(self) -> Pose:
        """The first solution's pose."""
        return self.solutions[0].pose


@dataclass(frozen=True)
class Track:
    """Continuation result: ``positions`` (T, 3), ``rotations`` (T, 3, 3), ``residuals`` (T,),
    ``conditions`` (T,), ``failed_at`` (first sample not converged, or None; the arrays stop
    there), ``near_singular`` sample indices where the branch may switch."""

    positions: NDArray[np.float64]
    rotations: NDArray[np.float64]
    residuals: NDArray[np.float64]
    conditions: NDArray[np.float64]
    failed_at: int | None
    near_singular: list[int]

    @property
    def complete(self) -> bool:
        """Whether every sample was tracked."""
        return self.failed_at is None


@dataclass(frozen=True)
class JacobianResult:
    """``leg_from_twist`` A (n, 6) with ``q̇ = A·[v, ω]``; ``twist_from_legs`` (6, n) its inverse
    (pseudo-inverse for n > 6; None when singular or n < 6); ``condition`` number of the
    homogeneous Jacobian (rotational columns divided by ``char_length``); ``determinant`` det A
    (n = 6, else NaN)."""

    leg_from_twist: NDArray[np.float64]
    twist_from_legs: NDArray[np.float64] | None
    condition: float
    determinant: float


@dataclass(frozen=True)
class Violation:
    """A leg outside a bound from ``t_start`` to ``t_end`` (s, interpolated): ``kind`` is
    ``min_length``, ``max_length``, ``base_cone`` or ``platform_cone``; ``limit`` and ``worst``
    in m (lengths) or rad (cones)."""

    leg: int
    kind: str
    limit: float
    t_start: float
    t_end: float
    worst: float
    t_worst: float


@dataclass(frozen=True)
class SingularityWarning:
    """Samples from ``t_start`` to ``t_end`` (s) with the condition number above the warning level."""

    t_start: float
    t_end: float
    worst_condition: float
    t_worst: float


@dataclass(frozen=True)
class LegMotion:
    """Leg laws along a motion: ``t`` (T,) s; ``q`` (T, n) m; ``qd`` (T, n) m/s; ``qdd`` (T, n)
    m/s² (finite differences, O(Δt²)); ``condition`` (T,); ``positions`` (T, 3) and
    ``rotations`` (T, 3, 3) of the platform; ``violations`` and ``singular`` warnings."""

    t: NDArray[np.float64]
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    qdd: NDArray[np.float64]
    condition: NDArray[np.float64]
    positions: NDArray[np.float64]
    rotations: NDArray[np.float64]
    violations: list[Violation]
    singular: list[SingularityWarning]
    limits: NDArray[np.float64]

    @property
    def ok(self) -> bool:
        """No limit violation along the motion."""
        return not self.violations

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (SI units)."""
        return {
            "samples": int(self.t.size),
            "duration_s": float(self.t[-1] - self.t[0]),
            "q_min_m": self.q.min(axis=0).tolist(),
            "q_max_m": self.q.max(axis=0).tolist(),
            "qd_max_abs_m_s": np.abs(self.qd).max(axis=0).tolist(),
            "qdd_max_abs_m_s2": np.abs(self.qdd).max(axis=0).tolist(),
            "condition_max": float(self.condition.max()),
            "violations": [v.__dict__ for v in self.violations],
            "singular": [s.__dict__ for s in self.singular],
        }

    def plot(self, path: str | os.PathLike[str]) -> None:
        """Plot q, q̇, q̈ and the condition number against time (SVG/PNG by extension)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
        n = self.q.shape[1]
        for i in range(n):
            axes[0].plot(self.t, self.q[:, i] * 1e3, label=f"leg {i}")
            axes[1].plot(self.t, self.qd[:, i] * 1e3)
            axes[2].plot(self.t, self.qdd[:, i] * 1e3)
        lo, hi = self.limits.min(axis=0)[0], self.limits.max(axis=0)[1]
        axes[0].axhline(lo * 1e3, color="k", ls="--", lw=0.8)
        axes[0].axhline(hi * 1e3, color="k", ls="--", lw=0.8)
        for v in self.violations:
            axes[0].axvspan(v.t_start, v.t_end, color="r", alpha=0.15)
        axes[0].set_ylabel("q, mm")
        axes[1].set_ylabel("q̇, mm/s")
        axes[2].set_ylabel("q̈, mm/s²")
        axes[3].semilogy(self.t, self.condition)
        axes[3].set_ylabel("condition")
        axes[3].set_xlabel("t, s")
        axes[0].legend(ncol=min(n, 6), fontsize="small")
        fig.tight_layout()
        fig.savefig(os.fspath(path))
        plt.close(fig)


@dataclass(frozen=True)
class Workspace:
    """Constant-orientation workspace on a grid: axes ``x`` (nx,), ``y`` (ny,), ``z`` (nz,) in m;
    ``codes`` (nx, ny, nz): 0 reachable, 1 a leg too short, 2 a leg too long, 3 a joint cone
    exceeded; ``rotation`` (3, 3) the fixed orientation."""

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    codes: NDArray[np.uint8]
    rotation: NDArray[np.float64]

    @property
    def reachable(self) -> NDArray[np.bool_]:
        """Boolean grid (nx, ny, nz) of reachable positions."""
        return np.asarray(self.codes == 0)

    @property
    def boundary(self) -> NDArray[np.bool_]:
        """Reachable grid points with an unreachable (or off-grid) 6-neighbour."""
        r = self.reachable
        p = np.pad(r, 1, constant_values=False)
        inner = (
            p[:-2, 1:-1, 1:-1]
            & p[2:, 1:-1, 1:-1]
            & p[1:-1, :-2, 1:-1]
            & p[1:-1, 2:, 1:-1]
            & p[1:-1, 1:-1, :-2]
            & p[1:-1, 1:-1, 2:]
        )
        return np.asarray(r & ~inner)

    @property
    def volume(self) -> float:
        """Approximate reachable volume (m³): reachable points × cell volume."""

        def step(a: NDArray[np.float64]) -> float:
            return float(a[1] - a[0]) if a.size > 1 else 1.0

        return float(self.reachable.sum()) * step(self.x) * step(self.y) * step(self.z)

    def plot_slices(
        self, path: str | os.PathLike[str], axis: str = "z", values: Sequence[float] | None = None
    ) -> None:
        """Plot slices of the reachable set normal to ``axis`` at ``values`` (m; default 4
        evenly spread grid values) into ``path`` (SVG/PNG by extension)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.colors import ListedColormap

        names = {"x": 0, "y": 1, "z": 2}
        if axis not in names:
            raise InputError(f"axis must be 'x', 'y' or 'z', got {axis!r}")
        k = names[axis]
        grids = [self.x, self.y, self.z]
        g = grids[k]
        if values is None:
            # Four slices spread over the part of the axis where something is reachable.
            others_axes = tuple(i for i in range(3) if i != k)
            occupied = np.flatnonzero(self.reachable.any(axis=others_axes))
            lo, hi = (int(occupied[0]), int(occupied[-1])) if occupied.size else (0, g.size - 1)
            idx = np.unique(np.linspace(lo, hi, min(4, hi - lo + 1)).round().astype(int))
        else:
            idx = np.array([int(np.abs(g - v).argmin()) for v in values])
        others = [i for i in range(3) if i != k]
        fig, axes = plt.subplots(1, len(idx), figsize=(4 * len(idx), 4), squeeze=False)
        cmap = ListedColormap(["#2a9d8f", "#e9c46a", "#e76f51", "#8d99ae"])
        for ax, i in zip(axes[0], idx, strict=True):
            sl = np.take(self.codes, i, axis=k)
            a, b = grids[others[0]], grids[others[1]]
            ax.pcolormesh(a * 1e3, b * 1e3, sl.T, cmap=cmap, vmin=-0.5, vmax=3.5, shading="nearest")
            ax.set_aspect("equal")
            ax.set_title(f"{axis} = {g[i] * 1e3:.1f} mm")
            ax.set_xlabel(f"{'xyz'[others[0]]}, mm")
            ax.set_ylabel(f"{'xyz'[others[1]]}, mm")
        fig.suptitle("workspace: green reachable, yellow leg too short, red too long, grey cone")
        fig.tight_layout()
        fig.savefig(os.fspath(path))
        plt.close(fig)


def _solution(d: dict[str, Any]) -> FKSolution:
    return FKSolution(
        pose=Pose(np.asarray(d["position"]), np.asarray(d["rotation"])),
        residual=float(d["residual"]),
        iterations=int(d["iterations"]),
        converged=bool(d["converged"]),
        condition=float(d["condition"]),
        poor=bool(d["poor"]),
    )


class NPod:
    """A parallel platform with ``n ≥ 3`` legs (immutable). Build it with :meth:`load`,
    :meth:`parse`, :meth:`gough_stewart`, :meth:`six_three`, :meth:`three_three`,
    :meth:`npod` or :meth:`from_arrays`."""

    def __init__(self, native: _native.ParallelNPod) -> None:
        self._n = native
        self._limits = np.asarray(native.limits)
        self._limits.setflags(write=False)

    # -- construction -----------------------------------------------------------------
    @staticmethod
    def load(path: str | os.PathLike[str]) -> NPod:
        """Read a platform file (YAML or JSON; see docs/parallel.md for the schema)."""
        return NPod(_native.ParallelNPod.load(os.fspath(path)))

    @staticmethod
    def parse(text: str, file: str = "<string>") -> NPod:
        """Parse platform text (YAML or JSON); ``file`` names it in error messages."""
        return NPod(_native.ParallelNPod.parse(text, file))

    @staticmethod
    def gough_stewart(
        base_radius: float,
        platform_radius: float,
        height: float,
        limits: tuple[float, float],
        base_spacing_deg: float = 20.0,
        platform_spacing_deg: float = 20.0,
    ) -> NPod:
        """6-6 Gough–Stewart platform: joints in three pairs on circles (m), pairs centred at
        0°/120°/240° (base) and 60°/180°/300° (platform), ``*_spacing_deg`` apart within a pair;
        home pose at ``height`` (m) above the base, parallel to it; leg ``limits`` (m)."""
        return NPod(
            _native.ParallelNPod.generate(
                "gough_stewart",
                base_radius,
                platform_radius,
                height,
                limits,
                base_spacing_deg,
                platform_spacing_deg,
            )
        )

    @staticmethod
    def six_three(
        base_radius: float,
        platform_radius: float,
        height: float,
        limits: tuple[float, float],
        base_spacing_deg: float = 20.0,
    ) -> NPod:
        """6-3 platform: the 6-6 base, platform joints merged in pairs at 60°/180°/300°."""
        return NPod(
            _native.ParallelNPod.generate(
                "six_three", base_radius, platform_radius, height, limits, base_spacing_deg
            )
        )

    @staticmethod
    def three_three(
        base_radius: float, platform_radius: float, height: float, limits: tuple[float, float]
    ) -> NPod:
        """3-3 octahedral platform: six legs meeting in pairs at 3 base and 3 platform joints."""
        return NPod(
            _native.ParallelNPod.generate("three_three", base_radius, platform_radius, height, limits)
        )

    @staticmethod
    def npod(
        legs: int,
        base_radius: float,
        platform_radius: float,
        height: float,
        limits: tuple[float, float],
        twist_deg: float = 20.0,
    ) -> NPod:
        """General n-pod: joints at 360°·i/n on both circles, platform joints twisted by ±``twist_deg``
        alternately."""
        return NPod(
            _native.ParallelNPod.generate(
                "npod", base_radius, platform_radius, height, limits, legs=legs, twist_deg=twist_deg
            )
        )

    @staticmethod
    def from_arrays(
        base: ArrayLike,
        platform: ArrayLike,
        limits: ArrayLike,
        home: Pose,
        name: str = "n-pod",
        cone: dict[str, Any] | None = None,
    ) -> NPod:
        """Build from arrays (SI): ``base`` (n, 3) A_i in O0, ``platform`` (n, 3) B_i in OC,
        ``limits`` (n, 2) [min, max] m, ``home`` pose; ``cone`` optional dict with ``base``,
        ``platform`` (max angles, rad), ``base_axis`` (O0, default +Z), ``platform_axis`` (OC,
        default −Z)."""
        c = None
        if cone is not None:
            c = (
                cone.get("base"),
                cone.get("platform"),
                list(cone.get("base_axis", (0.0, 0.0, 1.0))),
                list(cone.get("platform_axis", (0.0, 0.0, -1.0))),
            )
        return NPod(
            _native.ParallelNPod.from_arrays(
                name,
                _f64(base, "base"),
                _f64(platform, "platform"),
                _f64(limits, "limits"),
                _f64(home.position, "home position"),
                _f64(home.rotation, "home rotation"),
                c,
            )
        )

    # -- description ------------------------------------------------------------------
    @property
    def name(self) -> str:
        return self._n.name

    @property
    def legs(self) -> int:
        """Number of legs n."""
        return self._n.legs

    @property
    def base(self) -> NDArray[np.float64]:
        """Base joint centres A_i (n, 3) in O0, m."""
        return np.asarray(self._n.base)

    @property
    def platform(self) -> NDArray[np.float64]:
        """Platform joint centres B_i (n, 3) in OC, m."""
        return np.asarray(self._n.platform)

    @property
    def limits(self) -> NDArray[np.float64]:
        """Leg length limits (n, 2) [min, max], m (read-only)."""
        return self._limits

    @property
    def home(self) -> Pose:
        """Home pose."""
        return Pose(np.asarray(self._n.home_position), np.asarray(self._n.home_rotation))

    @property
    def char_length(self) -> float:
        """Characteristic length (mean |B_i|, m) used by the condition number."""
        return self._n.char_length

    def __repr__(self) -> str:
        return f"NPod({self.name!r}, legs={self.legs})"

    # -- inverse problem --------------------------------------------------------------
    def ik(self, poses: ArrayLike | Pose, orientation: str = "axis_angles", strict: bool = True) -> IKResult:
        """Leg lengths of one pose (row ``(w,)``, :class:`Pose`, or an SE(3) value: a
        :class:`robocell.Pose` / spatialmath ``SE3``, or a list of them) or a batch ``(N, w)`` of rows
        ``[x, y, z, orientation...]`` (m, rad) in the given form (w = 6, 7 for quaternion, 12
        for matrix). Batches run in parallel in Rust. With ``strict`` an
        :class:`~robocell.errors.InputError` names the first pose without solution; otherwise
        such poses get NaN lengths and a non-zero ``status``."""
        se3 = _se3_rows(poses)
        if se3 is not None:  # robocell.Pose / SE3 (one or a list)
            rows, form, single = se3, "matrix", not isinstance(poses, list)
        elif isinstance(poses, Pose):
            rows = poses.row()[None, :]
            form, single = "matrix", True
        else:
            form = _form(orientation)
            arr = _f64(poses, "poses")
            single = arr.ndim == 1
            rows = arr[None, :] if single else arr
            if rows.ndim != 2 or rows.shape[1] != _WIDTH[form]:
                raise InputError(
                    f"poses have shape {arr.shape}, expected ({_WIDTH[form]},) or (N, {_WIDTH[form]}) "
                    f"for the {form!r} form"
                )
        lengths, status = self._n.ik(np.ascontiguousarray(rows), form)
        lengths = np.asarray(lengths)
        status = np.asarray(status)
        bad = np.flatnonzero(status)
        reasons = ["ok"] * len(status)
        for j in bad.tolist():
            reasons[j] = self._n.explain([float(x) for x in rows[j]], form)
        if strict and bad.size:
            first = int(bad[0])
            where = "" if single else f"pose {first}: "
            raise InputError(f"{where}{reasons[first]}")
        lim = self._limits
        within = (lengths >= lim[:, 0] - 1e-12) & (lengths <= lim[:, 1] + 1e-12)
        if single:
            return IKResult(lengths[0], status[0], within[0], reasons)
        return IKResult(lengths, status, within, reasons)

    def joint_positions(
        self, pose: Pose | ArrayLike, orientation: str = "axis_angles"
    ) -> NDArray[np.float64]:
        """Platform joint centres B_i in O0 (n, 3): ``p + R·B_i``."""
        p = _pose(pose, orientation)
        return np.asarray(self._n.joint_positions(p.position, p.rotation))

    def textbook_joints(
        self, position: ArrayLike, triple: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """B_i in O0 (n, 3) by the literal textbook product W00·W01·W12·W23·W3i, and ``[φx, φy, φz]``."""
        p = _f64(position, "position").reshape(-1)
        t = _f64(triple, "triple").reshape(-1)
        if p.size != 3 or t.size != 3:
            raise InputError("position and triple need 3 values each")
        raw_pts, raw_phi = self._n.textbook_joints([float(x) for x in p], [float(x) for x in t])
        pts, phi = np.asarray(raw_pts, dtype=np.float64), np.asarray(raw_phi, dtype=np.float64)
        if np.all(np.isfinite(p)) and np.all(np.isfinite(t)) and not np.all(np.isfinite(pts)):
            # NaN is not an answer: the triple names no orientation (cos² sums above 1).
            raise InputError(f"no orientation has the angle triple {t.tolist()} rad; no joints")
        return pts, phi

    def cone_angles(self, pose: Pose | ArrayLike, orientation: str = "axis_angles") -> NDArray[np.float64]:
        """Angles (n, 2) rad between each leg and its [base, platform] joint axis."""
        p = _pose(pose, orientation)
        return np.asarray(self._n.cone_angles(p.position, p.rotation))

    # -- Jacobian, forces ---------------------------------------------------------------
    def jacobian(self, pose: Pose | ArrayLike, orientation: str = "axis_angles") -> JacobianResult:
        """Leg Jacobian at a pose (see :class:`JacobianResult` and the module conventions)."""
        p = _pose(pose, orientation)
        a, inv, cond, det = self._n.jacobian(p.position, p.rotation)
        return JacobianResult(
            np.asarray(a), None if inv is None else np.asarray(inv), float(cond), float(det)
        )

    def leg_forces(
        self, pose: Pose | ArrayLike, wrench: ArrayLike, orientation: str = "axis_angles"
    ) -> NDArray[np.float64]:
        """Leg forces (n,) N, positive in compression, balancing the external ``wrench``
        ``[Fx, Fy, Fz, Mx, My, Mz]`` (N, N·m) applied at O_C, in O0 (n ≥ 6; min-norm for n > 6)."""
        p = _pose(pose, orientation)
        return np.asarray(self._n.leg_forces(p.position, p.rotation, _f64(wrench, "wrench")))

    # -- direct problem ------------------------------------------------------------------
    def fk(
        self,
        lengths: ArrayLike,
        guess: Pose | None = None,
        tolerance: float = 1e-12,
        max_iterations: int = 60,
        condition_warning: float = 1e6,
    ) -> FKResult:
        """Pose(s) with the given leg lengths (n,) m, by Newton–Raphson to ``tolerance`` (m).

        With a ``guess`` one run from it; without, every distinct assembly mode from several
        starts (nearest the home pose first). Raises :class:`~robocell.errors.ConvergenceError`
        when no start converges."""
        q = _f64(lengths, "lengths").reshape(-1)
        if guess is None:
            d = self._n.fk(q, None, None, tolerance, max_iterations, condition_warning)
        else:
            d = self._n.fk(
                q,
                _f64(guess.position, "guess position"),
                _f64(guess.rotation, "guess rotation"),
                tolerance,
                max_iterations,
                condition_warning,
            )
        sols = [_solution(s) for s in d["solutions"] if s["converged"]]
        if not sols:
            worst = d["solutions"][0]["residual"] if d["solutions"] else float("nan")
            raise ConvergenceError(
                f"direct problem: no start of {d['starts']} converged to {tolerance:g} m "
                f"(residual {worst:.3e} m); the lengths may be unreachable"
            )
        return FKResult(sols, int(d["starts"]), int(d["failed_starts"]))

    def track(
        self, lengths: ArrayLike, start: Pose, tolerance: float = 1e-12, condition_warning: float = 1e6
    ) -> Track:
        """Continuation: follow the pose along leg lengths (T, n) m from the ``start`` pose."""
        d = self._n.fk_track(
            _f64(lengths, "lengths"),
            _f64(start.position, "start position"),
            _f64(start.rotation, "start rotation"),
            tolerance,
            60,
            condition_warning,
        )
        return Track(
            np.asarray(d["positions"]),
            np.asarray(d["rotations"]),
            np.asarray(d["residuals"]),
            np.asarray(d["conditions"]),
            d["failed_at"],
            list(d["near_singular"]),
        )

    # -- motion, workspace ------------------------------------------------------------------
    def _leg_motion(self, d: dict[str, Any]) -> LegMotion:
        return LegMotion(
            t=np.asarray(d["t"]),
            q=np.asarray(d["q"]),
            qd=np.asarray(d["qd"]),
            qdd=np.asarray(d["qdd"]),
            condition=np.asarray(d["condition"]),
            positions=np.asarray(d["positions"]),
            rotations=np.asarray(d["rotations"]),
            violations=[Violation(**v) for v in d["violations"]],
            singular=[SingularityWarning(**s) for s in d["singular"]],
            limits=self.limits,
        )

    def motion(
        self, t: ArrayLike, poses: ArrayLike, orientation: str = "axis_angles", condition_warning: float = 1e3
    ) -> LegMotion:
        """Leg laws along a time table: ``t`` (T,) s strictly increasing, ``poses`` (T, w) rows
        ``[x, y, z, orientation...]`` (m, rad); limit violations with their times; singularity
        warnings where the condition number exceeds ``condition_warning``."""
        return self._leg_motion(
            self._n.motion(_f64(t, "t"), _f64(poses, "poses"), _form(orientation), condition_warning)
        )

    def motion_file(self, path: str | os.PathLike[str], condition_warning: float = 1e3) -> LegMotion:
        """Leg laws along the motion of a motion file (time table or built-in quintic law)."""
        return self._leg_motion(self._n.motion_file(os.fspath(path), condition_warning))

    def workspace(
        self,
        rotation: ArrayLike | None = None,
        x: tuple[float, float, int] | None = None,
        y: tuple[float, float, int] | None = None,
        z: tuple[float, float, int] | None = None,
    ) -> Workspace:
        """Reachable positions of O_C for a fixed ``rotation`` (3, 3; default the home rotation)
        on a grid; each axis ``(min, max, count)`` in m (defaults: ±max leg length around the
        base centre in x, y; from the base plane up to the max leg length in z; 41 points)."""
        rot = self.home.rotation if rotation is None else _f64(rotation, "rotation")
        reach = float(self.limits[:, 1].max())
        c = self.base.mean(axis=0)
        up = 1.0 if self.home.position[2] >= c[2] else -1.0
        x = x or (c[0] - reach, c[0] + reach, 41)
        y = y or (c[1] - reach, c[1] + reach, 41)
        z = z or ((c[2], c[2] + reach, 41) if up > 0 else (c[2] - reach, c[2], 41))
        axes = []
        for a, nm in ((x, "x"), (y, "y"), (z, "z")):
            if len(a) != 3:
                raise InputError(f"workspace axis {nm} must be (min, max, count)")
            axes.append((float(a[0]), float(a[1]), int(a[2])))
        codes = np.asarray(self._n.workspace(rot, axes[0], axes[1], axes[2]))
        grids = [np.linspace(a[0], a[1], a[2]) if a[2] > 1 else np.array([a[0]]) for a in axes]
        return Workspace(grids[0], grids[1], grids[2], codes, np.asarray(rot))


from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
