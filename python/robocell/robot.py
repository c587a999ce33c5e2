"""The serial robot model (docs/robot-file.md, docs/kinematics.md).

A :class:`Robot` is built from its kinematic pair (DH) table — a YAML/JSON robot file,
a dict of the same schema, a zoo name or a URDF — and is immutable. All quantities are
SI: joint values in rad (revolute) or m (prismatic), lengths in m, transforms as (4, 4)
numpy arrays ``world_from_tool`` where "world" is the frame the robot's ``base`` is
given in (frame 0 when there is no base).

Capabilities beyond kinematics come as mixins: inverse kinematics
(:class:`robocell.ik.api.IKMethods`) and dynamics
(:class:`robocell.dynamics.api.DynamicsMethods`).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell import _native
from robocell import configs as _configs
from robocell.dynamics.api import DynamicsMethods
from robocell.errors import InputError, ModelWarning
from robocell.ik.api import IKMethods
from robocell.spatial.pose import Pose, pose_array

Array = NDArray[np.float64]

ANGLE_CONVENTIONS = ("zxz", "zyz", "rpy")
INERTIA_CHECKS = ("warn", "strict")
#: File name endings read as URDF (``.xacro`` is expanded by the ``xacro`` package first).
URDF_SUFFIXES = (".urdf", ".xacro")


def _vector(q: ArrayLike, n: int, what: str = "q") -> Array:
    a = np.ascontiguousarray(q, dtype=np.float64)
    if a.ndim != 1 or a.shape[0] != n:
        raise InputError(f"{what} must have shape ({n},), got {a.shape}")
    return a


class Robot(IKMethods, DynamicsMethods):
    """An immutable serial manipulator.

    Build one with :meth:`load` (file path or zoo name), :meth:`from_dict` or
    :meth:`robocell.models.load`.
    """

    __slots__ = ("_native", "_configs", "_notes")

    def __init__(
        self,
        native: _native.Robot,
        configs: _configs.Configs | None = None,
        notes: Sequence[str] | None = None,
    ) -> None:
        self._native = native
        self._configs = configs if configs is not None else _configs.empty(native.name)
        self._notes = tuple(native.notes if notes is None else notes)

    # ---- construction -------------------------------------------------------------
    @classmethod
    def load(
        cls,
        path: str | PathLike[str],
        tip: str | None = None,
        base: str | None = None,
        inertia_check: str | None = None,
    ) -> Robot:
        """Load a robot file (.yaml, .yml, .json), a URDF (.urdf, .xacro) or a zoo robot by name.

        ``tip``/``base`` (URDF only): the links the chain runs between (default: from the
        root along the longest actuated chain; docs/robot-file.md). ``inertia_check``:
        ``"warn"`` loads link inertias that break the triangle inequality of principal
        moments with a :class:`~robocell.errors.ModelWarning`, ``"strict"`` refuses them;
        default: the file's ``inertia_check`` (default ``warn``). Every warning is also in
        :attr:`notes`.
        """
        _check_inertia_check(inertia_check)
        p = Path(path)
        if not p.suffix and not p.exists():
            from robocell import models

            p = models.path(str(path))
        if p.name.lower().endswith(URDF_SUFFIXES):
            from robocell.urdf import load_urdf

            return load_urdf(p, tip=tip, base=base, inertia_check=inertia_check)
        from robocell.urdf.reference import load_reference, names_urdf

        if names_urdf(p):
            return load_reference(p, tip=tip, base=base, inertia_check=inertia_check)
        if tip is not None or base is not None:
            raise InputError(
                f"tip=/base= choose the chain of a URDF (.urdf, .xacro); `{p.name}` is a robot file "
                "whose table is already one chain"
            )
        return cls._announced(*_configs.read_file(str(p), inertia_check))

    @classmethod
    def from_dict(
        cls, description: dict[str, Any], name: str = "<dict>", inertia_check: str | None = None
    ) -> Robot:
        """Build from a dict with the robot-file schema (see docs/robot-file.md);
        ``inertia_check`` as in :meth:`load`."""
        _check_inertia_check(inertia_check)
        return cls._announced(*_configs.from_dict(description, name, inertia_check))

    @classmethod
    def from_text(cls, text: str, name: str = "<text>", inertia_check: str | None = None) -> Robot:
        """Build from robot-file YAML or JSON text; ``inertia_check`` as in :meth:`load`."""
        _check_inertia_check(inertia_check)
        return cls._announced(*_configs.parse_text(text, name, inertia_check))

    @classmethod
    def _announced(cls, native: _native.Robot, configs: _configs.Configs | None = None) -> Robot:
        for note in native.notes:
            warnings.warn(ModelWarning(note), stacklevel=4)
        return cls(native, configs)

    def _derived(self, description: dict[str, Any], name: str) -> Robot:
        """A robot made from this one's description (placed in a cell …): same notes,
        not announced again."""
        native, configs = _configs.from_dict(description, name)
        return Robot(native, configs, self._notes)

    @property
    def notes(self) -> list[str]:
        """What loading accepted but a user should know, one located line each: link
        inertias that break the triangle inequality (``inertia_check: warn``), URDF joints
        held at q = 0 and links lumped or dropped, where the default URDF chain stopped.
        Each was issued as a :class:`~robocell.errors.ModelWarning` when the robot loaded."""
        return list(self._notes)

    def to_dict(self) -> dict[str, Any]:
        """The description in file units; ``Robot.from_dict(r.to_dict())`` is the same robot."""
        result: dict[str, Any] = json.loads(self._native.to_json())
        if self._configs:
            result[_configs.FIELD] = _configs.in_units(self._configs, result.get("units", {}), self.prismatic)
        return result

    def convert(self, to: str) -> Robot:
        """The same robot written in the other DH convention (``"standard"``/``"modified"``).

        FK of the tool is identical; the link frames differ (see docs/robot-file.md).
        """
        native = _native.Robot.parse(self._native.convert(to), f"{self.name} ({to})")
        return Robot(native, _configs.carried(self._configs, native.name), self._notes)

    # ---- properties ---------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of joints."""
        return self._native.n

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def description(self) -> str:
        return self._native.description

    @property
    def source(self) -> str | None:
        """Where the parameters come from."""
        return self._native.source

    @property
    def convention(self) -> str:
        """``standard``, ``modified`` or ``general``."""
        return self._native.convention

    @property
    def scheme(self) -> str:
        """Joint letters base to tip, e.g. ``RRPRRR``."""
        return self._native.scheme

    @property
    def joint_names(self) -> list[str]:
        return self._native.joint_names

    @property
    def prismatic(self) -> list[bool]:
        """Per joint, whether it is prismatic (q in m) rather than revolute (q in rad)."""
        return self._native.prismatic

    @property
    def qlim(self) -> Array:
        """Joint limits, shape (n, 2): [q_min, q_max] in rad or m (±inf if none)."""
        return self._native.qlim

    @property
    def velocity_limits(self) -> Array:
        """Largest |q̇| per joint (rad/s or m/s), NaN where the file gives none."""
        return self._native.drive_limits[:, 0]

    @property
    def acceleration_limits(self) -> Array:
        """Largest |q̈| per joint (rad/s² or m/s²), NaN where none."""
        return self._native.drive_limits[:, 1]

    @property
    def effort_limits(self) -> Array:
        """Largest |drive force| per joint (N·m or N), NaN where none."""
        return self._native.drive_limits[:, 2]

    @property
    def gravity(self) -> Array:
        """Gravitational acceleration in the base frame, m/s²."""
        return np.array(self._native.gravity)

    @property
    def base(self) -> Array:
        """world_from_base (4, 4)."""
        return self._native.base

    @property
    def tool(self) -> Array:
        """frame_n_from_tool (4, 4)."""
        return self._native.tool

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {self.scheme}, {self.convention} DH, n={self.n})"

    # ---- forward kinematics ------------------------------------------------------
    def fkine(self, q: ArrayLike) -> Array:
        """world_from_tool: (4, 4) for q of shape (n,), (N, 4, 4) for Q of shape (N, n).

        Batches run in Rust across threads with the GIL released.
        """
        a = np.ascontiguousarray(q, dtype=np.float64)
        if a.ndim == 1:  # length and finiteness are checked in Rust
            return self._native.fkine(a)
        if a.ndim == 2:
            return self._native.fkine_batch(a)
        raise InputError(f"q must have shape ({self.n},) or (N, {self.n}), got {a.shape}")

    def fkine_all(self, q: ArrayLike) -> Array:
        """The n+1 frames world_from_frame_i, i = 0 … n, shape (n+1, 4, 4) (no tool)."""
        return self._native.fkine_all(_vector(q, self.n))

    def joint_frames(self, q: ArrayLike) -> Array:
        """World pose of each joint's axis frame after its motion, (n, 4, 4); z = joint axis."""
        return self._native.joint_frames(_vector(q, self.n))

    def link_transform(self, q: ArrayLike, k: int, m: int) -> Array:
        """T_km: frame m expressed in frame k (0 ≤ k, m ≤ n), (4, 4)."""
        return self._native.link_transform(_vector(q, self.n), k, m)

    def point_on_link(self, q: ArrayLike, link: int, point: ArrayLike) -> Array:
        """World coordinates (m) of a point given in the frame of ``link`` (0 = base)."""
        return np.array(self._native.point_on_link(_vector(q, self.n), link, list(np.asarray(point, float))))

    @staticmethod
    def orientation(T: ArrayLike, convention: str = "zxz") -> tuple[Array, bool]:
        """Three angles (rad) of the rotation in T and whether the set is singular.

        ``zxz``: (ψ, θ, φ) with R = Rz(ψ)Rx(θ)Rz(φ) (the textbook's Euler angles, §4.3);
        ``zyz``: (φ, θ, ψ) with R = Rz(φ)Ry(θ)Rz(ψ); ``rpy``: (roll, pitch, yaw) with
        R = Rz(yaw)Ry(pitch)Rx(roll). At a singular set only the sum/difference of the
        outer angles is defined; the third is set to 0.
        """
        angles, singular = _native.euler_from_matrix(pose_array(T), convention)
        return np.array(angles), singular

    @staticmethod
    def direction_angles(T: ArrayLike) -> Array:
        """The §4.2 direction angles (x^z, y^z, x^y) = arccos(a13, a23, a12), rad.

        ``T`` must be a rigid transform (else an arccos argument can leave [−1, 1] and
        the angle would be NaN): the same check as the IK entry points."""
        from robocell.ik.api import _rigid

        t = _rigid(pose_array(T))
        if t.shape != (4, 4):
            raise InputError(f"T must have shape (4, 4), got {t.shape}")
        return np.array(_native.direction_angles_of(t))

    @staticmethod
    def super_diagonal(T: ArrayLike) -> Array:
        """The six super-diagonal elements (a12, a13, a14, a23, a24, a34) of a transform (§4.2)."""
        t = pose_array(T)
        if t.shape != (4, 4):
            raise InputError(f"T must have shape (4, 4), got {t.shape}")
        return np.array([t[0, 1], t[0, 2], t[0, 3], t[1, 2], t[1, 3], t[2, 3]])

    # ---- velocities ---------------------------------------------------------------
    def jacob0(self, q: ArrayLike) -> Array:
        """Geometric Jacobian in the world frame: (6, n), or (N, 6, n) for Q (N, n).

        Rows 0–2: linear velocity of the tool point; rows 3–5: angular velocity.
        """
        a = np.ascontiguousarray(q, dtype=np.float64)
        if a.ndim == 1:  # length and finiteness are checked in Rust
            return self._native.jacob0(a)
        if a.ndim == 2:
            return self._native.jacob0_batch(a)
        raise InputError(f"q must have shape ({self.n},) or (N, {self.n}), got {a.shape}")

    def jacobe(self, q: ArrayLike) -> Array:
        """Geometric Jacobian with velocities on the tool frame's axes, (6, n)."""
        return self._native.jacobe(_vector(q, self.n))

    def manipulability(self, q: ArrayLike) -> float:
        """Yoshikawa's measure sqrt(det(J Jᵀ)) (n ≥ 6) or sqrt(det(Jᵀ J)) (n < 6)."""
        return self._native.manipulability(_vector(q, self.n))

    def point_velocity(
        self, q: ArrayLike, qd: ArrayLike, link: int, point: ArrayLike = (0, 0, 0)
    ) -> tuple[Array, Array]:
        """(v, ω), world frame, of a point fixed to ``link`` (given in its frame, m)."""
        v, w = self._native.point_velocity(
            _vector(q, self.n), _vector(qd, self.n, "qd"), link, list(np.asarray(point, float))
        )
        return np.array(v), np.array(w)

    def tdot(self, q: ArrayLike, qd: ArrayLike) -> tuple[Array, float]:
        """The textbook's Ṫ_0n (eq. 7.1, differentiation matrices Ω), (4, 4), and speed V (m/s)."""
        return self._native.tdot(_vector(q, self.n), _vector(qd, self.n, "qd"))

    # ---- structure ----------------------------------------------------------------
    def structure(self) -> dict[str, Any]:
        """Structure analysis (textbook lecture 2): DOF, scheme, coordinate-system class, axis relations,
        §2.4 spatial-motion conditions, wrist scheme."""
        result: dict[str, Any] = self._native.structure()
        return result

    def plot(self, q: ArrayLike | None = None, ax: Any = None, out: str | PathLike[str] | None = None) -> Any:
        """Draw the arm as a 3-D stick figure with every DH frame's axes labelled."""
        from robocell.plot.robot import plot_robot

        return plot_robot(self, q, ax=ax, out=out)

    def view(self, q: ArrayLike | None = None, urdf: str | PathLike[str] | None = None) -> Any:
        """The arm in the interactive 3D viewer at joint values ``q`` (rad / m; default
        zeros): a :class:`robocell.view.ViewDisplay` that Jupyter shows inline and whose
        ``save(path)`` writes a self-contained page (docs/view.md). ``urdf``: the URDF this
        robot was loaded from, to draw its visual meshes instead of capsules."""
        from robocell.view import ViewDisplay, robot_scene

        if urdf is not None and not Path(urdf).is_file():
            raise InputError(f"urdf: no file `{str(urdf)[:80]}` (the URDF this robot was loaded from)")
        return ViewDisplay(robot_scene(self, None if q is None else _vector(q, self.n), urdf=urdf))

    # ---- Robotics Toolbox habits (docs/rtb.md) ------------------------------------
    @property
    def configs(self) -> _configs.Configs:
        """Named joint configurations from the robot file's ``configs:`` (SI, rad / m):
        ``robot.configs["qr"]``; the zoo carries the Robotics Toolbox names (qz, qr, qs,
        qn) where they fit inside the joint limits. Empty when the file has none."""
        return self._configs

    def fkine_pose(self, q: ArrayLike) -> Pose | list[Pose]:
        """world_from_tool as a :class:`robocell.Pose` for q (n,), a list of them for Q
        (N, n). :meth:`fkine` stays the array form (one (N, 4, 4) block for batches)."""
        a = np.ascontiguousarray(q, dtype=np.float64)
        if a.ndim not in (1, 2):
            raise InputError(f"q must have shape ({self.n},) or (N, {self.n}), got {a.shape}")
        # the compiled calls directly: this method is already behind the boundary guard
        T = self._native.fkine(a) if a.ndim == 1 else self._native.fkine_batch(a)
        if T.ndim == 2:
            return Pose._trusted(T)
        return [Pose._trusted(m) for m in T]

    @classmethod
    def from_dh(
        cls,
        rows: Any,
        convention: str = "standard",
        *,
        qlim: ArrayLike | None = None,
        offset: ArrayLike | None = None,
        units: dict[str, str] | None = None,
        base: Any = None,
        tool: Any = None,
        name: str = "dh",
        joint_names: list[str] | None = None,
        configs: dict[str, ArrayLike] | None = None,
    ) -> Robot:
        """A robot from its DH rows written in code (Robotics Toolbox's ``DHRobot``).

        Each row is ``(theta, d, a, alpha)`` with the string ``"q"`` in place of the
        joint variable: ``theta = "q"`` for a revolute joint, ``d = "q"`` for a
        prismatic one. ``convention="standard"``: T = Rz(θ)·Tz(d)·Tx(a)·Rx(α);
        ``"modified"`` (Craig): a and α are a_(i−1), α_(i−1), T = Rx(α)·Tx(a)·Rz(θ)·Tz(d).
        ``qlim`` (n, 2), ``offset`` (n,) and ``configs`` are in ``units``
        (default ``{"length": "m", "angle": "rad"}``; ``"deg"``, ``"mm"``, ``"cm"``
        allowed); ``base`` / ``tool``: a Pose or (4, 4) array (SI). Details in
        docs/kinematics.md."""
        from robocell.dh import description_from_dh

        d = description_from_dh(
            rows,
            convention,
            qlim=qlim,
            offset=offset,
            units=units,
            base=None if base is None else pose_array(base),
            tool=None if tool is None else pose_array(tool),
            name=name,
            joint_names=joint_names,
            configs=configs,
        )
        return cls.from_dict(d, name)

    @property
    def reach(self) -> float:
        """An upper bound (m) of the distance from the base frame's origin to the tool
        point: Σ|a_i| + Σ|S_i| of the DH rows (joint origins' |xyz| for general joints),
        the largest prismatic stroke and offset, and the tool's translation — RTB's
        ``robot.reach``. No pose farther than this from the base origin is reachable."""
        from robocell.dh import length_scale

        d = self.to_dict()
        scale = length_scale(d.get("units", {}))
        total = 0.0
        for joint, prismatic in zip(d["joints"], self.prismatic, strict=True):
            if "xyz" in joint:
                total += float(np.linalg.norm(joint["xyz"]))
            for key in ("a", "s"):
                v = joint.get(key)
                if isinstance(v, (int, float)):
                    total += abs(float(v))
            if prismatic:
                lim = joint.get("limits") or [0.0, 0.0]
                total += max(abs(float(lim[0])), abs(float(lim[1]))) + abs(float(joint.get("offset") or 0.0))
        return total * scale + float(np.linalg.norm(self.tool[:3, 3]))

    def with_base(self, base: Any) -> Robot:
        """The same robot mounted at ``base`` (world_from_base, a Pose or (4, 4), SI)
        — RTB's ``robot.base = SE3(...)`` for an immutable robot."""
        return self._with_transform("base", base)

    def with_tool(self, tool: Any) -> Robot:
        """The same robot with the tool frame ``tool`` (frame_n_from_tool, a Pose or
        (4, 4), SI) — RTB's ``robot.tool = SE3(...)``."""
        return self._with_transform("tool", tool)

    def _with_transform(self, field: str, T: Any) -> Robot:
        from robocell.dh import transform_field

        m = Pose(T).A
        d = self.to_dict()
        d[field] = transform_field(m, d.get("units", {}))
        return Robot.from_dict(d, self.name)


def _check_inertia_check(value: str | None) -> None:
    if value is not None and value not in INERTIA_CHECKS:
        raise InputError(f'inertia_check="{value}" is not one of "warn", "strict"')


__all__ = ["Robot"]
