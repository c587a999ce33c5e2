"""The ``design:`` block of a cell file and the encoding of its candidates.

The block says what may vary in the layout (the textbook's variants of §11–§12: the
robot's place — each robot's in a cell with several (``bases``) —, each machine's place
and orientation — axes at 0°, 90°, 180° or 270° to the robot's, §12 —, the robot model
(each robot's: ``models``), the service scene), which secondary criteria form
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


def _simple_polygon(pts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """A region of the floor: ≥ 3 vertices, non-zero area, no edge crossing another."""
    if len(pts) < 3:
        raise ValueError(f"a polygon needs at least 3 vertices [x, y], got {len(pts)}")
    edges = [(pts[k], pts[(k + 1) % len(pts)]) for k in range(len(pts))]
    for i, a in enumerate(edges):
        for j in range(i + 2, len(edges)):
            if i == 0 and j == len(edges) - 1:
                continue  # the first and last edges share a vertex
            if _cross(a, edges[j]):
                raise ValueError(f"the polygon's edges {i + 1} and {j + 1} cross; give its vertices in order")
    nxt = pts[1:] + pts[:1]
    area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, nxt, strict=True))
    if abs(area) <= 1e-12:
        raise ValueError("the polygon has no area (its vertices lie on one line)")
    return pts


def _cross(a: tuple[tuple[float, float], ...], b: tuple[tuple[float, float], ...]) -> bool:
    def orient(p: tuple[float, float], q: tuple[float, float], r: tuple[float, float]) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    d1, d2 = orient(b[0], b[1], a[0]), orient(b[0], b[1], a[1])
    d3, d4 = orient(a[0], a[1], b[0]), orient(a[0], a[1], b[1])
    return d1 * d2 < 0 and d3 * d4 < 0


#: A simple polygon of the floor, vertices ``[x, y]`` in order (cell frame, length units).
Polygon = Annotated[list[tuple[float, float]], AfterValidator(_simple_polygon)]


def bounding_box(poly: list[tuple[float, float]]) -> tuple[Range, Range]:
    """The x and y ranges of a polygon's vertices."""
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    return (min(xs), max(xs)), (min(ys), max(ys))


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
    #: A region of the floor instead of the ``x``/``y`` box: the base stands inside it.
    polygon: Polygon | None = None

    @model_validator(mode="after")
    def _box_or_polygon(self) -> BaseSpace:
        if self.polygon is not None and (self.x is not None or self.y is not None):
            raise ValueError("give the base's region either as `x`/`y` ranges or as a `polygon`, not both")
        return self


class RobotBaseSpace(BaseSpace):
    """Where one robot of a several-robot cell may stand: ``id`` (one of the cell's
    ``robots[].id``) and the fields of ``design.base``."""

    id: str


class RobotModels(_Strict):
    """The models one robot of a several-robot cell may be: ``id`` (one of the cell's
    ``robots[].id``) and ``choices`` (zoo names or robot files relative to the cell file)."""

    id: str
    choices: list[str] = Field(min_length=1)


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
    #: A region of the floor its frame's origin stays inside, instead of ``x``/``y``/``arc``.
    polygon: Polygon | None = None
    orientation: list[float] | None = Field(None, min_length=1)
    rotation: Range | None = None
    operator_side: Direction | None = None

    @model_validator(mode="after")
    def _one_of_each(self) -> EquipmentSpace:
        places = [self.arc is not None, self.x is not None or self.y is not None, self.polygon is not None]
        if sum(places) > 1:
            raise ValueError("give the place as `x`/`y` ranges, an `arc` or a `polygon`: only one of them")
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

    #: Where the robot of a one-robot cell (``robot:``) may stand.
    base: BaseSpace | None = None
    #: Where each robot of a several-robot cell (``robots:``) may stand, by robot id.
    bases: list[RobotBaseSpace] = Field(default_factory=list)
    equipment: list[EquipmentSpace] = Field(default_factory=list)
    #: Robot models to choose among (zoo names or robot files relative to the cell file),
    #: for a one-robot cell.
    robots: list[str] | None = Field(None, min_length=1)
    #: The models each robot of a several-robot cell may be, by robot id.
    models: list[RobotModels] = Field(default_factory=list)
    #: Service scenes to choose among (each must apply to the cell; `optimal`: the
    #: service-order optimiser's order for the candidate's layout).
    scenes: list[SceneName] | None = Field(None, min_length=1)
    #: Gripper sets to choose among: each one or two ids of the file's `grippers`.
    grippers: list[Annotated[list[str], Field(min_length=1, max_length=2)]] | None = Field(None, min_length=1)
    objective: ObjectiveSpec = Field(default_factory=ObjectiveSpec)
    search: SearchSpec = Field(default_factory=SearchSpec)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Variable:
    """One coordinate of the search space: ``path`` in the ``design:`` block (for
    messages), ``target`` what it sets (``base.x``, ``R2.base.y``, ``equipment.TO1.rotation`` …),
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
    """The coordinates of the search space, in a fixed order (the base, or each robot's
    base in the block's order, equipment in the block's order, robot model or each
    robot's model, scene, gripper set). A robot of a several-robot cell names its
    variables by its id: ``R1.base.x``, ``R1.model``."""
    out: list[Variable] = []
    if design.base is not None:
        out += _base_variables("design.base", "base", design.base)
    for i, b in enumerate(design.bases):
        out += _base_variables(f"design.bases[{i}]", f"{b.id}.base", b)
    out += _equipment_variables(design)
    if design.robots is not None:
        out.append(Variable("design.robots", "robot.model", choices=tuple(design.robots)))
    for i, m in enumerate(design.models):
        out.append(Variable(f"design.models[{i}].choices", f"{m.id}.model", choices=tuple(m.choices)))
    if design.scenes is not None:
        out.append(Variable("design.scenes", "scene", choices=tuple(design.scenes)))
    if design.grippers is not None:
        sets = tuple(gripper_set(s) for s in design.grippers)
        out.append(Variable("design.grippers", "grippers", choices=sets))
    return out


def _base_variables(path: str, target: str, base: BaseSpace) -> list[Variable]:
    out = _polygon_box(f"{path}.polygon", target, base.polygon)
    for key in ("x", "y", "z", "rotation"):
        r = getattr(base, key)
        if r is not None:
            out.append(Variable(f"{path}.{key}", f"{target}.{key}", r[0], r[1]))
    return out


def _equipment_variables(design: Design) -> list[Variable]:
    out: list[Variable] = []
    for i, e in enumerate(design.equipment):
        p = f"design.equipment[{i}]"
        out += _polygon_box(f"{p}.polygon", f"equipment.{e.id}", e.polygon)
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
    return out


def gripper_set(ids: list[str]) -> str:
    """A gripper set as one value (``G1`` or ``G1+G2``): a candidate's values stay plain text."""
    return "+".join(ids)


def _polygon_box(path: str, target: str, poly: list[tuple[float, float]] | None) -> list[Variable]:
    """A polygon region is searched over its bounding box; a candidate outside the
    polygon is infeasible (robocell.design.bounds), ranked by its distance to it."""
    if poly is None:
        return []
    (x0, x1), (y0, y1) = bounding_box(poly)
    return [Variable(path, f"{target}.x", x0, x1), Variable(path, f"{target}.y", y0, y1)]


def decode(vs: list[Variable], u: Any) -> dict[str, Any]:
    """A point of the unit cube → the candidate's values {target: value} (file units)."""
    return {v.target: v.value(x) for v, x in zip(vs, u, strict=True)}


def candidate_key(values: dict[str, Any]) -> str:
    """One text per distinct candidate (its values in a fixed order)."""
    return ";".join(f"{k}={values[k]!r}" for k in sorted(values))


def grid_points(vs: list[Variable], n: int) -> list[list[float]]:
    """Every combination of the variables' grid points, in a fixed order."""
    return [list(p) for p in itertools.product(*(v.grid(n) for v in vs))]
