"""The ``design:`` block of a cell file and the encoding of its candidates.

The block says what may vary in the layout (the textbook's variants of §11–§12: the
robot's place, each machine's place and orientation — axes at 0°, 90°, 180° or 270° to
the robot's, §12 —, the robot model, the service scene), which secondary criteria form
the Pareto front, and how the search runs. Lengths and angles are in the cell file's
``units``; :func:`decode` turns a point of the unit cube into the values of one
candidate (still in file units: the candidate cell is a copy of the file's cell with
these values written in, robocell.design.candidate).

Encoding: every variable is one coordinate u ∈ [0, 1] of the search space — a range
``[lo, hi]`` maps to lo + u·(hi − lo), a list of k choices to choice ⌊u·k⌋ (clipped);
the optimiser (robocell.design.search) works in the cube, so its step sizes are the
same for every variable.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, model_validator

Direction = Literal["+X", "-X", "+Y", "-Y", "+Z", "-Z"]
SceneName = Literal["one_gripper", "one_gripper_storage", "two_grippers", "optimal"]
Secondary = Literal["footprint_area", "energy", "peak_force", "joint_travel"]


def _ordered(r: tuple[float, float]) -> tuple[float, float]:
    if not r[0] < r[1]:
        raise ValueError(f"a range [lo, hi] needs lo < hi, got [{r[0]}, {r[1]}]")
    return r


#: ``[lo, hi]`` in the file's units, lo < hi.
Range = Annotated[tuple[float, float], AfterValidator(_ordered)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class BaseSpace(_Strict):
    """Where the robot base may stand: ``x``, ``y`` (cell frame, length units) inside a box
    of the floor, ``z`` (a pedestal's height), ``rotation`` about Z (angle units). A field
    left out keeps the file's value."""

    x: Range | None = None
    y: Range | None = None
    z: Range | None = None
    rotation: Range | None = None


class Arc(_Strict):
    """A place on an arc of the layout scheme (§11.2, figs. 11.5–11.9: equipment on a
    circle about the robot): ``center`` (cell frame, length units), ``radius`` (a number
    or a range) and ``angle`` (a range, angle units, from the cell's +X axis). With
    ``face_center`` the equipment's front (+X of its frame) faces the centre."""

    center: tuple[float, float] = (0.0, 0.0)
    radius: float | Range
    angle: Range
    face_center: bool = True

    @model_validator(mode="after")
    def _positive(self) -> Arc:
        r = self.radius if isinstance(self.radius, tuple) else (self.radius, self.radius)
        if r[0] <= 0:
            raise ValueError("`radius` must be positive")
        return self


class EquipmentSpace(_Strict):
    """How one piece of equipment may vary: its place — ``x``/``y`` ranges (cell frame,
    length units) or an ``arc`` — and its orientation — ``orientation``, choices of the
    angle between its X axis and the robot's (angle units, §12: 0, 90, 180, 270), or
    ``rotation``, a free range about Z (cell frame). ``operator_side`` keeps a side of the
    equipment (its frame's direction) free for the operator (§14.7): the robot base must
    not stand on that side of it."""

    id: str
    x: Range | None = None
    y: Range | None = None
    arc: Arc | None = None
    orientation: list[float] | None = Field(None, min_length=1)
    rotation: Range | None = None
    operator_side: Direction | None = None

    @model_validator(mode="after")
    def _one_of_each(self) -> EquipmentSpace:
        if self.arc is not None and (self.x is not None or self.y is not None):
            raise ValueError("give the place either as `x`/`y` ranges or as an `arc`, not both")
        if self.orientation is not None and self.rotation is not None:
            raise ValueError(
                "give either `orientation` (choices relative to the robot) or `rotation`, not both"
            )
        if self.arc is not None and self.arc.face_center and (self.orientation or self.rotation):
            raise ValueError(
                "an `arc` with `face_center` sets the orientation; drop `orientation`/`rotation`"
            )
        return self


class ObjectiveSpec(_Strict):
    """The objective: the cycle time of the planned, verified cell (s) is always first;
    ``pareto`` names the secondary criteria of the Pareto front — ``footprint_area`` (m²,
    the convex hull of the robot base, the part points and the equipment bodies seen from
    above), ``energy`` (J per cycle, Σ_j ∫|τ_j·q̇_j| dt: drives that do not recover
    energy), ``peak_force`` (largest drive force / its limit), ``joint_travel`` (rad/m per
    cycle, Σ over moves and joints of |Δq|)."""

    pareto: list[Secondary] = ["energy", "footprint_area"]


class SearchSpec(_Strict):
    """How the search runs: ``method`` ``cma`` (CMA-ES in the unit cube, the `cma`
    library, seeded) or ``grid`` (every combination: ``grid`` points per range, every
    choice); ``budget`` distinct candidates at most; ``population`` per CMA generation
    (default: cma's 4 + ⌊3 ln d⌋); ``top`` candidates re-planned in full at the end;
    ``fast_first``: the first pass plans each candidate on the posture's IK branch with
    the file's motion family only (no variants), the top ones are re-planned as the file
    says."""

    method: Literal["cma", "grid"] = "cma"
    budget: int = Field(200, ge=1)
    seed: int = Field(1, ge=0)
    population: int | None = Field(None, ge=2)
    grid: int = Field(5, ge=2, le=101)
    top: int = Field(5, ge=1)
    fast_first: bool = True
    #: Wall-time bound (s) of the first pass; None: no bound.
    wall_time: float | None = Field(None, gt=0)


class Design(_Strict):
    """The ``design:`` block of a cell file (robocell.design; docs/design.md)."""

    base: BaseSpace | None = None
    equipment: list[EquipmentSpace] = Field(default_factory=list)
    #: Robot models to choose among (zoo names or robot files relative to the cell file).
    robots: list[str] | None = Field(None, min_length=1)
    #: Service scenes to choose among (each must apply to the cell; `optimal`: the
    #: service-order optimiser's order for the candidate's layout).
    scenes: list[SceneName] | None = Field(None, min_length=1)
    objective: ObjectiveSpec = Field(default_factory=ObjectiveSpec)
    search: SearchSpec = Field(default_factory=SearchSpec)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Variable:
    """One coordinate of the search space: ``path`` in the ``design:`` block (for
    messages), ``target`` what it sets (``base.x``, ``equipment.TO1.rotation`` …),
    ``lo``/``hi`` for a range or ``choices``."""

    path: str
    target: str
    lo: float = 0.0
    hi: float = 0.0
    choices: tuple[Any, ...] | None = None

    def value(self, u: float) -> Any:
        u = min(max(float(u), 0.0), 1.0)
        if self.choices is not None:
            return self.choices[min(int(u * len(self.choices)), len(self.choices) - 1)]
        # rounded to 1e-6 of the file unit, so that a candidate has one key
        return round(self.lo + u * (self.hi - self.lo), 6)

    def grid(self, n: int) -> list[float]:
        """Cube coordinates of the grid: n points from lo to hi, or one per choice."""
        if self.choices is not None:
            k = len(self.choices)
            return [(i + 0.5) / k for i in range(k)]
        return [i / (n - 1) for i in range(n)]


def variables(design: Design) -> list[Variable]:
    """The coordinates of the search space, in a fixed order (base, equipment in the
    block's order, robot model, scene)."""
    out: list[Variable] = []
    if design.base is not None:
        for key in ("x", "y", "z", "rotation"):
            r = getattr(design.base, key)
            if r is not None:
                out.append(Variable(f"design.base.{key}", f"base.{key}", r[0], r[1]))
    for i, e in enumerate(design.equipment):
        p = f"design.equipment[{i}]"
        for key in ("x", "y", "rotation"):
            r = getattr(e, key)
            if r is not None:
                out.append(Variable(f"{p}.{key}", f"equipment.{e.id}.{key}", r[0], r[1]))
        if e.orientation is not None:
            out.append(
                Variable(f"{p}.orientation", f"equipment.{e.id}.orientation", choices=tuple(e.orientation))
            )
        if e.arc is not None:
            if isinstance(e.arc.radius, tuple):
                out.append(Variable(f"{p}.arc.radius", f"equipment.{e.id}.radius", *e.arc.radius))
            out.append(Variable(f"{p}.arc.angle", f"equipment.{e.id}.angle", *e.arc.angle))
    if design.robots is not None:
        out.append(Variable("design.robots", "robot.model", choices=tuple(design.robots)))
    if design.scenes is not None:
        out.append(Variable("design.scenes", "scene", choices=tuple(design.scenes)))
    return out


def decode(vs: list[Variable], u: Any) -> dict[str, Any]:
    """A point of the unit cube → the candidate's values {target: value} (file units)."""
    return {v.target: v.value(x) for v, x in zip(vs, u, strict=True)}


def candidate_key(values: dict[str, Any]) -> str:
    """One text per distinct candidate (its values in a fixed order)."""
    return ";".join(f"{k}={values[k]!r}" for k in sorted(values))


def grid_points(vs: list[Variable], n: int) -> list[list[float]]:
    """Every combination of the variables' grid points, in a fixed order."""
    return [list(p) for p in itertools.product(*(v.grid(n) for v in vs))]
