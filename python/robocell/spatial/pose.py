"""A rigid-body pose value: :class:`Pose`, an element of SE(3).

The habits of spatialmath-python's ``SE3`` (Corke, *Robotics, Vision and Control*, 3rd
ed., §2.3) over robocell's one representation, the (4, 4) homogeneous matrix

    A = [[R, t], [0 0 0 1]],  R ∈ SO(3), t in m,

read as ``a_from_b``: it maps coordinates in frame b to frame a (``world_from_tool`` for
what ``Robot.fkine`` returns). Composition is the matrix product, ``(a_from_b @
b_from_c) = a_from_c``; the inverse is ``[[Rᵀ, −Rᵀt], [0, 1]]``.

Angles (rad unless ``unit="deg"``) use robocell's conventions, the same as ``robocell
fk`` and spatialmath's defaults:

- ``rpy()``: (roll, pitch, yaw) with R = Rz(yaw)·Ry(pitch)·Rx(roll) (spatialmath
  ``order="zyx"``), pitch in [−π/2, π/2];
- ``eul()``: (φ, θ, ψ) with R = Rz(φ)·Ry(θ)·Rz(ψ) (ZYZ), θ in [0, π];
  ``eul("zxz")``: the textbook's (ψ, θ, φ) with R = Rz(ψ)·Rx(θ)·Rz(φ) (§4.3).

At a singular set (pitch = ±π/2, θ = 0 or π) only the sum/difference of the outer
angles is defined; roll (``rpy``) and φ (``zyz``) are then set to 0, as spatialmath
does (and φ, the third angle, for the textbook's ``zxz``).

spatialmath's ``SE3 * pose`` gives a Pose; ``SE3 @ pose`` is refused by spatialmath
itself — convert with ``Pose(se3)`` or ``pose.to_se3()`` there.

Every robocell entry point that takes a 4×4 pose accepts a :class:`Pose` (numpy reads
one through ``__array__``) and, where batches are taken, a sequence of poses or a
multi-valued spatialmath ``SE3``; :func:`pose_array` is that one conversion.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell import _native
from robocell.errors import ArgumentTypeError, InputError

Array = NDArray[np.float64]

#: How far a rotation block may be from orthonormal, ‖RᵀR − I‖max (the IK entry points' bound).
RIGID_TOLERANCE = 1e-6

_EULER = {"zyz": "zyz", "zxz": "zxz"}


def _is_se3(value: Any) -> bool:
    """A spatialmath SE3 (or SO3/SE2 …) without importing spatialmath."""
    return type(value).__module__.startswith("spatialmath") and hasattr(value, "A")


def pose_array(value: Any) -> Array:
    """``value`` as a float64 array: a :class:`Pose` → (4, 4); a spatialmath ``SE3`` →
    (4, 4) when it holds one value, (N, 4, 4) when it holds N; a sequence of poses →
    (N, 4, 4); any other array-like unchanged in shape. Shape and rigidity are left to
    the caller (each entry point says what it takes)."""
    if isinstance(value, Pose):
        return value.A
    if _is_se3(value):
        return _se3_array(value)
    if isinstance(value, (list, tuple)) and value and any(_is_se3(v) for v in value):
        return np.ascontiguousarray([_se3_array(v) if _is_se3(v) else v for v in value], dtype=np.float64)
    return np.ascontiguousarray(value, dtype=np.float64)


def _se3_array(value: Any) -> Array:
    a = value.A
    if isinstance(a, list):
        return np.ascontiguousarray(np.stack(a), dtype=np.float64)
    return np.ascontiguousarray(a, dtype=np.float64)


def check_rigid(a: Array, what: str = "T") -> Array:
    """``a`` (4, 4) or (N, 4, 4) when every matrix is a rigid transform: finite, last row
    [0 0 0 1], an orthonormal rotation block with det +1 (else an InputError naming the
    matrix and what is wrong)."""
    if a.ndim < 2 or a.shape[-2:] != (4, 4):
        raise InputError(f"{what} must have shape (4, 4) or (N, 4, 4), got {a.shape}")
    if a.ndim == 2 and _is_rigid_4x4(a.tolist()):
        return a  # one matrix, the common case: plain floats are ~10x cheaper than the batch test
    batch = a.reshape(-1, 4, 4)
    r = batch[:, :3, :3]
    row_err = np.abs(batch[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(axis=1)
    with np.errstate(invalid="ignore"):  # a non-finite matrix is refused below, in words
        orth_err = np.abs(np.swapaxes(r, 1, 2) @ r - np.eye(3)).max(axis=(1, 2))
        det = np.linalg.det(r)
    bad = ~np.isfinite(batch).all(axis=(1, 2)) | (row_err > 1e-9) | (orth_err > RIGID_TOLERANCE) | (det < 0)
    if bad.any():  # the first bad matrix, in words (vectorised test, scalar message)
        k = int(np.argmax(bad))
        m = batch[k]
        name = what if a.ndim == 2 else f"{what}[{k}]"
        if not np.all(np.isfinite(m)):
            raise InputError(f"{name} has a value that is not finite")
        if row_err[k] > 1e-9:
            raise InputError(
                f"{name} is not a rigid transform: its last row must be [0, 0, 0, 1], got {m[3].tolist()}"
            )
        raise InputError(
            f"{name} is not a rigid transform: its rotation block is not orthonormal with det +1 "
            f"(‖RᵀR − I‖ = {orth_err[k]:.3g}, det = {det[k]:.6g})"
        )
    return a


def _is_rigid_4x4(m: list[list[float]]) -> bool:
    """The test of :func:`check_rigid` on one matrix, as plain floats (no message)."""
    if not all(math.isfinite(x) for row in m for x in row):
        return False
    if max(abs(m[3][0]), abs(m[3][1]), abs(m[3][2]), abs(m[3][3] - 1.0)) > 1e-9:
        return False
    c = [(m[0][j], m[1][j], m[2][j]) for j in range(3)]  # the rotation block's columns
    for i in range(3):
        for j in range(i, 3):
            d = c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2]
            if abs(d - (1.0 if i == j else 0.0)) > RIGID_TOLERANCE:
                return False
    # det R = c0 · (c1 × c2)
    det = (
        c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1])
        - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0])
        + c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0])
    )
    return det >= 0.0


def _unit_scale(unit: str) -> float:
    if unit == "rad":
        return 1.0
    if unit == "deg":
        return math.pi / 180.0
    raise InputError(f"unit = {unit!r}; use 'rad' or 'deg'")


def _three(values: ArrayLike, what: str) -> list[float]:
    v = np.asarray(values, dtype=np.float64).ravel()
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InputError(f"{what} must be three finite numbers, got {np.asarray(values).tolist()!r}")
    return [float(x) for x in v]


def _so3_log(r: Array) -> Array:
    """The rotation vector ω·θ of R (axis times angle, θ ∈ [0, π])."""
    c = max(-1.0, min(1.0, (float(np.trace(r)) - 1.0) / 2.0))
    theta = math.acos(c)
    if theta < 1e-9:
        return np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / 2.0
    if math.pi - theta < 1e-6:
        # near π: the axis from the symmetric part, R + I = 2 ω ωᵀ (sign fixed by the largest entry)
        m = (r + np.eye(3)) / 2.0
        k = int(np.argmax(np.diag(m)))
        w = m[:, k] / math.sqrt(max(m[k, k], 1e-300))
        return w / np.linalg.norm(w) * theta
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2.0 * math.sin(theta))
    return w * theta


def _so3_exp(w: Array) -> Array:
    """Rodrigues' formula: R = I + sin θ [ω]× + (1 − cos θ) [ω]×²."""
    theta = float(np.linalg.norm(w))
    if theta < 1e-12:
        return np.eye(3)
    k = w / theta
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(theta) * kx + (1.0 - math.cos(theta)) * (kx @ kx)


class Pose:
    """A rigid transform a_from_b (SE(3)), immutable; SI (m, rad).

    Build from a (4, 4) array, another Pose or a spatialmath ``SE3`` (``Pose()`` is the
    identity), or with :meth:`Trans`, :meth:`Rx`, :meth:`Ry`, :meth:`Rz`, :meth:`RPY`,
    :meth:`Eul`, :meth:`Rt`. ``p.A`` is the 4×4 matrix, ``p.t`` the translation (m),
    ``p.R`` the rotation; ``p1 @ p2`` (or ``p1 * p2``) composes, ``p @ point``
    transforms a point (3,) or points (3, N) as spatialmath does, ``p.inv()`` inverts.
    """

    __slots__ = ("_A",)
    #: ``array @ pose`` defers to :meth:`__rmatmul__` (a Pose, not a bare array).
    __array_ufunc__ = None

    def __init__(self, A: Any = None) -> None:
        if A is None:
            a = np.eye(4)
        else:
            a = pose_array(A).copy()
            if a.shape != (4, 4):
                raise InputError(f"a Pose is one (4, 4) transform, got shape {a.shape}")
            check_rigid(a, "the pose")
        a.setflags(write=False)
        self._A = a

    # ---- construction ------------------------------------------------------------
    @classmethod
    def Rt(cls, R: ArrayLike, t: ArrayLike = (0.0, 0.0, 0.0)) -> Pose:
        """From a rotation matrix (3, 3) and a translation (3,) in m."""
        r = np.asarray(R, dtype=np.float64)
        if r.shape != (3, 3):
            raise InputError(f"R must have shape (3, 3), got {r.shape}")
        a = np.eye(4)
        a[:3, :3] = r
        a[:3, 3] = _three(t, "t")
        return cls(a)

    @classmethod
    def Trans(cls, x: float | ArrayLike, y: float = 0.0, z: float = 0.0) -> Pose:
        """A pure translation (m): ``Trans(x, y, z)`` or ``Trans([x, y, z])``."""
        t = _three(x, "Trans") if np.ndim(x) > 0 else _three([float(x), y, z], "Trans")  # type: ignore[arg-type]
        a = np.eye(4)
        a[:3, 3] = t
        return cls(a)

    @classmethod
    def Rx(cls, angle: float, unit: str = "rad") -> Pose:
        """A rotation about x by ``angle``."""
        return cls.RPY([angle, 0.0, 0.0], unit=unit)

    @classmethod
    def Ry(cls, angle: float, unit: str = "rad") -> Pose:
        """A rotation about y by ``angle``."""
        return cls.RPY([0.0, angle, 0.0], unit=unit)

    @classmethod
    def Rz(cls, angle: float, unit: str = "rad") -> Pose:
        """A rotation about z by ``angle``."""
        return cls.RPY([0.0, 0.0, angle], unit=unit)

    @classmethod
    def RPY(cls, angles: ArrayLike, unit: str = "rad", t: ArrayLike = (0.0, 0.0, 0.0)) -> Pose:
        """R = Rz(yaw)·Ry(pitch)·Rx(roll) from (roll, pitch, yaw), translation ``t`` (m)."""
        s = _unit_scale(unit)
        r = _native.euler_to_matrix([v * s for v in _three(angles, "angles")], "rpy")
        return cls.Rt(r, t)

    @classmethod
    def Eul(
        cls, angles: ArrayLike, unit: str = "rad", t: ArrayLike = (0.0, 0.0, 0.0), convention: str = "zyz"
    ) -> Pose:
        """From Euler angles: ``zyz`` (φ, θ, ψ), R = Rz(φ)·Ry(θ)·Rz(ψ) (default), or the
        textbook's ``zxz`` (ψ, θ, φ), R = Rz(ψ)·Rx(θ)·Rz(φ); translation ``t`` (m)."""
        conv = _euler(convention)
        s = _unit_scale(unit)
        r = _native.euler_to_matrix([v * s for v in _three(angles, "angles")], conv)
        return cls.Rt(r, t)

    @classmethod
    def from_se3(cls, se3: Any) -> Pose:
        """From a spatialmath ``SE3`` holding one value."""
        if not _is_se3(se3):
            raise ArgumentTypeError(f"expected a spatialmath SE3, got {type(se3).__name__}")
        return cls(se3)

    # ---- read-out ----------------------------------------------------------------
    @property
    def A(self) -> Array:
        """The (4, 4) homogeneous matrix (read-only)."""
        return self._A

    @property
    def R(self) -> Array:
        """The rotation matrix (3, 3)."""
        return self._A[:3, :3]

    @property
    def t(self) -> Array:
        """The translation (3,), m."""
        return self._A[:3, 3]

    def rpy(self, unit: str = "rad") -> Array:
        """(roll, pitch, yaw) with R = Rz(yaw)·Ry(pitch)·Rx(roll), pitch ∈ [−π/2, π/2]."""
        angles, _ = _native.euler_from_matrix(self._A, "rpy")
        return np.array(angles) / _unit_scale(unit)

    def eul(self, convention: str = "zyz", unit: str = "rad") -> Array:
        """Euler angles: ``zyz`` (φ, θ, ψ) with θ ∈ [0, π] (spatialmath's ``eul()``), or
        the textbook's ``zxz`` (ψ, θ, φ)."""
        angles, _ = _native.euler_from_matrix(self._A, _euler(convention))
        return np.array(angles) / _unit_scale(unit)

    def angvec(self) -> tuple[float, Array]:
        """(θ, axis): the rotation as an angle θ ∈ [0, π] (rad) about a unit axis."""
        w = _so3_log(self.R)
        theta = float(np.linalg.norm(w))
        return theta, (w / theta if theta > 0 else np.array([0.0, 0.0, 1.0]))

    # ---- algebra -----------------------------------------------------------------
    def inv(self) -> Pose:
        """The inverse b_from_a = [[Rᵀ, −Rᵀt], [0, 1]]."""
        a = np.eye(4)
        a[:3, :3] = self.R.T
        a[:3, 3] = -self.R.T @ self.t
        return Pose._trusted(a)

    def interp(self, other: Pose | ArrayLike, s: float) -> Pose:
        """The pose a fraction ``s`` ∈ [0, 1] of the way to ``other``: translation on the
        straight line, rotation by SLERP (the geodesic R₀·exp(s·log(R₀ᵀR₁)))."""
        end = other if isinstance(other, Pose) else Pose(other)
        f = float(s)
        if not (0.0 <= f <= 1.0):
            raise InputError(f"s = {s!r} must be in [0, 1]")
        a = np.eye(4)
        a[:3, :3] = self.R @ _so3_exp(f * _so3_log(self.R.T @ end.R))
        a[:3, 3] = (1.0 - f) * self.t + f * end.t
        return Pose._trusted(a)

    def __matmul__(self, other: Any) -> Any:
        if isinstance(other, Pose):
            return Pose._trusted(self._A @ other._A)
        if _is_se3(other):
            return Pose._trusted(self._A @ Pose(other)._A)
        p = np.asarray(other, dtype=np.float64)
        if p.shape == (3,):
            return self.R @ p + self.t
        if p.ndim == 2 and p.shape[0] == 3:
            return self.R @ p + self.t[:, None]
        if p.shape == (4, 4):
            return Pose._trusted(self._A @ check_rigid(p.copy(), "the right operand"))
        raise InputError(
            f"a Pose composes with a Pose or a (4, 4) transform and maps a point (3,) or points "
            f"(3, N); got shape {p.shape}"
        )

    __mul__ = __matmul__

    def __rmatmul__(self, other: Any) -> Pose:
        p = np.asarray(other, dtype=np.float64)
        if p.shape != (4, 4):
            raise InputError(f"only a (4, 4) transform composes with a Pose from the left, got {p.shape}")
        return Pose._trusted(check_rigid(p.copy(), "the left operand") @ self._A)

    __rmul__ = __rmatmul__

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Pose):
            return NotImplemented
        return bool(np.array_equal(self._A, other._A))

    def __hash__(self) -> int:
        return hash(self._A.tobytes())

    def allclose(self, other: Pose | ArrayLike, atol: float = 1e-9) -> bool:
        """Whether every matrix element is within ``atol`` (≥ 0) of ``other``'s."""
        if not (math.isfinite(atol) and atol >= 0):
            raise InputError(f"atol = {atol!r} must be a finite number ≥ 0")
        return bool(np.allclose(self._A, pose_array(other), rtol=0.0, atol=atol))

    # ---- interop -----------------------------------------------------------------
    def __array__(self, dtype: Any = None, copy: Any = None) -> Array:
        return np.array(self._A, dtype=dtype)  # a copy: callers may write into it

    def to_se3(self) -> Any:
        """The spatialmath ``SE3`` of the same matrix (needs ``spatialmath-python``,
        the ``rtb`` extra)."""
        try:
            from spatialmath import SE3
        except ImportError as err:
            raise InputError("Pose.to_se3 needs spatialmath-python: pip install 'robocell[rtb]'") from err
        return SE3(np.array(self._A), check=False)

    # ---- printing ----------------------------------------------------------------
    def __repr__(self) -> str:
        def shown(v: float) -> str:  # round-off below 1e-12 (and -0) printed as 0
            return f"{(0.0 if abs(v) < 1e-12 else v) + 0.0:.6g}"

        t = ", ".join(shown(v) for v in self.t)
        rpy = ", ".join(shown(v) for v in self.rpy("deg"))
        return f"Pose(t=[{t}] m, rpy=[{rpy}] deg)"

    def __str__(self) -> str:
        rows = ["  [" + " ".join(f"{v:>10.6f}" for v in row) + " ]" for row in self._A]
        return "\n".join(rows)

    @classmethod
    def _trusted(cls, a: Array) -> Pose:
        """A Pose of a matrix robocell computed itself (rigid by construction)."""
        p = cls.__new__(cls)
        a = np.ascontiguousarray(a, dtype=np.float64)
        a.setflags(write=False)
        p._A = a
        return p


def _euler(convention: str) -> str:
    if convention not in _EULER:
        raise InputError(
            f"convention = {convention!r}; use 'zyz' (spatialmath's eul) or 'zxz' (textbook §4.3)"
        )
    return _EULER[convention]


def poses(values: Any) -> list[Pose]:
    """A list of :class:`Pose` from (N, 4, 4) matrices, a multi-valued SE3 or a sequence."""
    if isinstance(values, Pose):
        return [values]
    a = pose_array(values if _is_se3(values) or isinstance(values, np.ndarray) else list(values))
    if a.shape == (4, 4):
        a = a[None]
    check_rigid(a, "poses")
    return [Pose._trusted(m) for m in a]


__all__ = ["Pose", "pose_array", "poses"]
