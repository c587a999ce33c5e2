"""The cell file (docs/cell.md): one schema, YAML or JSON, errors located like the robot files.

The schema is these pydantic models (``schema/cell.schema.json`` is generated from them).
Files are parsed by the Rust document reader, which records the line and column of every
field path; a validation error is reported at the position of its path, with pydantic's
description of what would be valid.

Frames and units (textbook §12): the **cell frame** is the inertial frame of the layout (Z up).
Each piece of equipment has its frame: Z up, X toward its front face, Y from machine j
toward machine j+1 along the process. Lengths are in the file's ``units.length``, angles
in ``units.angle`` (default mm and deg), masses kg, times s. Internally everything is SI.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from os import PathLike
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError, model_validator

from robocell import _native
from robocell._reader import clip, read_text
from robocell.cell.signals import RobotIO, check_io
from robocell.design.space import Design
from robocell.errors import ModelError

Direction = Literal["+X", "-X", "+Y", "-Y", "+Z", "-Z"]
Kind = Literal[
    "input_store", "output_store", "machine", "transfer_table", "storage", "conveyor", "tool_stand"
]
Scene = Literal["one_gripper", "one_gripper_storage", "two_grippers", "auto", "optimal"]
Criterion = Literal["duration", "path_length", "joint_travel", "moving_joints", "peak_force"]

#: Removal/setting direction by machine type (§12.2): along X for furnaces, paint booths and
#: hot-forging presses, along Y for lathes, along Z for vertical mills, surface grinders and
#: packing into containers (stores).
DEFAULT_REMOVAL: dict[str, Direction] = {
    "lathe": "+Y",
    "furnace": "+X",
    "paint_booth": "+X",
    "forging_press": "+X",
    "vertical_mill": "+Z",
    "grinder": "+Z",
    "generic": "+Z",
    "store": "+Z",
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Units(_Strict):
    length: Literal["mm", "cm", "m"] = "mm"
    angle: Literal["deg", "rad"] = "deg"


class Frame(_Strict):
    """A frame in the cell: origin ``xyz`` (length units) and either ``rotation`` about Z
    (angle units; 0/90/180/270 recommended by §12, any allowed) or full ``rpy``
    (Rz(yaw)·Ry(pitch)·Rx(roll))."""

    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: float | None = None
    rpy: tuple[float, float, float] | None = None

    @model_validator(mode="after")
    def _one_rotation(self) -> Frame:
        if self.rotation is not None and self.rpy is not None:
            raise ValueError("give either `rotation` (about Z) or `rpy`, not both")
        return self


class RobotSpec(_Strict):
    """The robot: a zoo name or a robot file (path relative to the cell file)."""

    #: The robot's name in results, Gantt rows and messages (``robot R1``); a cell with
    #: several robots names each one in ``robots[].id``.
    id: str = "R1"
    model: str
    #: A URDF ``model`` (.urdf/.xacro): the links its chain ends at and starts from
    #: (default: the longest actuated chain from the root; docs/robot-file.md).
    tip_link: str | None = None
    base_link: str | None = None
    #: Link inertias that break I1 + I2 ≥ I3: ``warn`` (load with a warning) or ``strict``
    #: (refuse); default: the robot file's own setting (``warn``).
    inertia_check: Literal["warn", "strict"] | None = None
    base: Frame = Frame()
    #: Flange → gripper centre (TCP), length/angle units; added to the robot's own tool.
    tool: Frame | None = None
    #: Fractions of the drives' velocity and acceleration limits the cell may use.
    speed_fraction: float = Field(1.0, gt=0, le=1)
    acceleration_fraction: float = Field(1.0, gt=0, le=1)
    #: Preferred posture (robot file units: angle unit for revolute, length for prismatic):
    #: IK picks the branch nearest to it, and keeps it around the cycle.
    posture: list[float] | None = None
    #: IK branch around the cycle: ``best`` (default) takes the branch best by the cell's
    #: criterion — the branches whose estimates are within 10 % of the best are planned in
    #: full and the one with the shortest planned cycle is kept; ``posture`` keeps the
    #: closed-form branch of ``posture`` (the comparison is reported either way;
    #: robocell.cell.branches).
    branch: Literal["posture", "best"] = "best"
    #: Cartesian speed and acceleration of the straight departure/approach segments (length/s, /s²).
    cartesian_speed: float = Field(250.0, gt=0)
    cartesian_acceleration: float = Field(1000.0, gt=0)
    #: Least distance (length units) the tool centre and the arm's skeleton (the segments
    #: between its joint frames) keep from every obstacle box; a carried part adds half its size.
    clearance: float = Field(20.0, ge=0)
    #: Default velocity / acceleration for joints whose file gives no limits (rad/s, rad/s²; m/s, m/s²).
    default_velocity: float = Field(1.0, gt=0)
    default_acceleration: float = Field(2.0, gt=0)
    #: The robot's digital I/O in the exported programs (robocell.cell.signals; defaults
    #: when absent): gripper outputs, machine and transfer-position inputs.
    io: RobotIO | None = None


class Gripper(_Strict):
    id: str
    #: ``end``: the part is taken along the gripper axis; ``side``: perpendicular to it (§12.2).
    type: Literal["side", "end"] = "end"
    open_time: float = Field(0.5, ge=0)
    close_time: float = Field(0.5, ge=0)
    mass: float = Field(1.0, ge=0)
    #: Centre of mass in the tool frame (length units).
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    #: The part stages this gripper can hold: ``blank`` and/or machine ids (the part as it
    #: leaves that machine). Default: every stage. With a ``tool_changer`` the robot
    #: changes to a gripper that handles the next part it must grip.
    handles: list[str] | None = None

    def can_hold(self, item: str) -> bool:
        """Whether this gripper holds the part at stage ``item`` ("blank" or a machine id)."""
        return self.handles is None or item in self.handles


class ToolChanger(_Strict):
    """A gripper change (textbook §12.2): the grippers wait on a tool stand and one at a time is on
    the arm; the robot changes gripper at the stand, empty, whenever the next part it
    must grip needs another one. The grippers share the cell's ``robot.tool`` frame."""

    #: Equipment id of the stand (kind ``tool_stand``).
    station: str
    #: Time of one change (put the gripper down, couple the other), s.
    change_time: float = Field(4.0, ge=0)


class Part(_Strict):
    blank_mass: float = Field(1.0, ge=0)
    finished_mass: float = Field(1.0, ge=0)
    #: Bounding box (length units), for clearances.
    size: tuple[float, float, float] | None = None


class Obstacle(_Strict):
    """An axis-aligned box the robot must keep clear of: corners ``min`` and ``max`` in
    the equipment's frame (``equipment[].obstacles``) or the cell frame (``obstacles``),
    length units. Describe a machine's body without its work zone (the column, the
    enclosure walls), fences, pillars — the part points must lie outside every box."""

    name: str | None = None
    min: tuple[float, float, float]
    max: tuple[float, float, float]
    #: The box's own frame in the containing frame (default: the containing frame), for a
    #: box turned with respect to it; ``min``/``max`` are in this frame.
    frame: Frame | None = None

    @model_validator(mode="after")
    def _ordered(self) -> Obstacle:
        if any(a >= b for a, b in zip(self.min, self.max, strict=True)):
            raise ValueError("every coordinate of `min` must be below the one of `max`")
        return self


class Equipment(_Strict):
    id: str
    kind: Kind
    #: Machine type, sets the default removal direction (§12.2).
    machine: Literal[
        "lathe", "vertical_mill", "grinder", "furnace", "paint_booth", "forging_press", "generic"
    ] = "generic"
    name: str | None = None
    frame: Frame = Frame()
    #: The part's pick/place point in the equipment frame (length units).
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    #: Direction (equipment frame) the part moves when removed; setting is the reverse.
    removal: Direction | None = None
    #: Side of the work zone the gripper enters from (equipment frame); default +X (the front).
    entry: Direction | None = None
    #: Loading-zone group 10 … 120 (§14.4, table 14.1), checked against ``entry``.
    zone_group: int | None = None
    #: Distance from the part point to the departure/approach point (length units).
    safe_distance: float = Field(100.0, gt=0)
    processing_time: float = Field(0.0, ge=0)
    #: A device of the machine that unloads it when it has machined the part (a catcher,
    #: a chute, a conveyor end; textbook fig. 16.6): the robot only loads it, and the part
    #: leaves the cell through it (the last machine of the route; the cell's ``output``
    #: may name the machine itself).
    unloader: Literal["catcher", "chute", "conveyor"] | None = None
    #: A device that loads the machine itself (a bar feeder, §12.1 example 1.2): the robot
    #: only unloads it (the first machine of the route; ``input`` may name it).
    loader: Literal["bar_feeder", "conveyor", "magazine"] | None = None
    #: Time of the machine's own unloading or loading device (s).
    device_time: float = Field(0.0, ge=0)
    capacity: int = Field(1, ge=1)
    #: Boxes of the equipment's body (its frame) the robot must keep clear of.
    obstacles: list[Obstacle] = Field(default_factory=list)

    def removal_direction(self) -> Direction:
        if self.removal is not None:
            return self.removal
        if self.kind == "machine":
            return DEFAULT_REMOVAL[self.machine]
        return DEFAULT_REMOVAL["store"]


class MotionSpec(_Strict):
    #: Joint-spline family through the four characteristic points (any of robocell.motion).
    family: str = "4-3-4"
    #: ``spline``: one joint spline through A_H, A_Y, A_П, A_K (with ``variants`` the
    #: straight departure/approach is compared beside the splines by the criterion);
    #: ``straight``: every move is the straight cartesian departure/approach tracked by IK
    #: with a joint cruise between A_Y and A_П, whatever the criterion says of the splines
    #: (a move it cannot make fails with the reason).
    departure: Literal["spline", "straight"] = "spline"
    #: Compare the variants of §12.2 and choose the best by ``criterion``.
    variants: bool = True
    samples: int = Field(60, ge=10, le=2000)


class CellRobot(RobotSpec):
    """One robot of a cell with several robots (``robots:``): the robot fields plus its
    ``id``, the equipment group it serves, and optionally its own grippers, scene and
    service order. Two consecutive robots along the route share one transfer position
    (equipment of kind ``transfer_table`` in both groups): the first puts the part there,
    the second takes it."""

    id: str
    #: Equipment ids this robot serves: its machines, stores, storage positions and the
    #: transfer position(s) it shares with its neighbours along the route.
    serves: list[str] = Field(min_length=2)
    #: The robot's grippers; default: the cell's ``grippers``.
    grippers: list[Gripper] | None = Field(None, min_length=1, max_length=2)
    #: The robot's service scene; default: the cell's ``scene``.
    scene: Scene | None = None
    #: The robot's own service order (see ``Cell.order``).
    order: list[str] | None = None


class Cell(_Strict):
    name: str
    description: str = ""
    units: Units = Units()
    #: The robot of a one-robot cell (give either ``robot`` or ``robots``).
    robot: RobotSpec | None = None
    #: Several robots, each serving its equipment group, linked by transfer positions
    #: (at least two; give either ``robot`` or ``robots``).
    robots: list[CellRobot] | None = Field(None, min_length=2)
    grippers: list[Gripper] = Field(default_factory=lambda: [Gripper(id="G1")], min_length=1, max_length=2)
    part: Part = Part()
    equipment: list[Equipment] = Field(min_length=2)
    #: Machines in process order.
    route: list[str] = Field(min_length=1)
    input: str
    output: str
    #: Boxes in the cell frame the robot must keep clear of (fences, pillars, conveyors' frames).
    obstacles: list[Obstacle] = Field(default_factory=list)
    #: Height of the floor in the cell frame (length units): the tool and the arm keep the
    #: clearance above it. None: no floor check.
    floor: float | None = None
    #: A gripper change at a tool stand (one gripper on the arm at a time).
    tool_changer: ToolChanger | None = None
    #: Intermediate storage positions used by the ``one_gripper_storage`` scene.
    storage: list[str] = Field(default_factory=list)
    #: The service scene: one of the textbook's three, ``auto`` (the fastest of them that
    #: works) or ``optimal`` (the best service order by robotic-cell scheduling on the
    #: cell's own travel times, robocell.cell.service_order).
    scene: Scene = "auto"
    #: A service order of your own, overriding the scene: operations such as
    #: ``"take H1"``, ``"load TO1"``, ``"unload TO1 [G2]"`` (optional gripper), in cycle order.
    #: The logic is verified like any scene; an order that blocks is reported with its deadlock.
    order: list[str] | None = None
    motion: MotionSpec = MotionSpec()
    criterion: Criterion = "duration"
    #: Number of cycles shown in the timing diagram.
    cycles_shown: int = Field(2, ge=1, le=10)
    #: What the layout design search may vary (robocell.design, docs/design.md); planning
    #: the cell itself ignores it.
    design: Design | None = None
    # What a take from ``input`` grips: "blank" for an input store; for the station of a
    # robot fed through a transfer position, the last machine before it (the part from
    # TO1). Set by robocell.cell.stations when it splits a several-robot cell.
    _incoming: str = PrivateAttr(default="blank")

    @model_validator(mode="after")
    def _one_robot_field(self) -> Cell:
        if (self.robot is None) == (self.robots is None):
            raise ValueError(
                "give either `robot` (one robot) or `robots` (several robots), not both or neither"
            )
        return self

    @property
    def incoming(self) -> str:
        """The item a take from ``input`` grips ("blank", or the machine the part left)."""
        return self._incoming

    @property
    def the_robot(self) -> RobotSpec:
        """The robot of a one-robot cell (a several-robot cell is planned station by
        station, each station a one-robot cell)."""
        if self.robot is None:
            raise ModelError("this cell has several robots (`robots`); plan it with robocell.cell.plan_cell")
        return self.robot


ZONE_GROUPS: dict[int, tuple[Direction, ...]] = {
    # Reconstructed from §14.4: the printed table 14.1 is a set of pictures. The text fixes
    # group 10 (open on all sides), 30 (top, front and the sides), 60 (front and top) and
    # that access narrows with the number down to one axis from one side (100–120). +X is
    # the front face, ±Y the sides, +Z the top, −X the back.
    10: ("+X", "-X", "+Y", "-Y", "+Z"),
    20: ("+X", "-X", "+Z", "+Y"),
    30: ("+X", "+Y", "-Y", "+Z"),
    40: ("+X", "+Y", "-Y"),
    50: ("+X", "-X", "+Z"),
    60: ("+X", "+Z"),
    70: ("+Y", "+Z"),
    80: ("+X", "+Y"),
    90: ("+X", "-X"),
    100: ("+X",),
    110: ("+Z",),
    120: ("+Y",),
}


class LoadedCell:
    """A validated cell description with its file name and field positions."""

    def __init__(
        self,
        cell: Cell,
        file: str,
        marks: dict[str, tuple[int, int]],
        base_dir: Path,
        remap: Callable[[str], str] | None = None,
    ) -> None:
        self.cell = cell
        self.file = file
        self.marks = marks
        self.base_dir = base_dir
        #: Field path of this cell → field path in the file (identity for a file's own
        #: cell; a station of a several-robot cell maps ``robot`` → ``robots[1]`` …).
        self.remap = remap or (lambda path: path)
        #: Obstacle boxes of equipment outside this cell's equipment list that its robot
        #: must still avoid (a station of a several-robot cell: the other robots' equipment),
        #: as robocell.cell.collision.Box.
        self.foreign_boxes: list[Any] = []
        #: Plan the alternatives the report compares: every IK branch around the cycle even
        #: when ``robot.branch: posture`` fixes it, and every applicable service scene.
        #: False plans only what the result needs (the layout search's first pass).
        self.compare = True

    def error(self, path: str, message: str) -> ModelError:
        """A ModelError located at a field path (nearest enclosing path with a position)."""
        return located_error(self.file, self.marks, self.remap(path), message)

    def equipment(self, eid: str) -> Equipment:
        for e in self.cell.equipment:
            if e.id == eid:
                return e
        raise self.error("equipment", f"no equipment `{eid}`")


def located_error(file: str, marks: dict[str, tuple[int, int]], path: str, message: str) -> ModelError:
    p = path
    pos = None
    while True:
        if p in marks:
            pos = marks[p]
            break
        cut = max(p.rfind("."), p.rfind("["))
        if cut <= 0:
            pos = marks.get(p) if p else None
            break
        p = p[:cut]
    where = f"{file}:{pos[0]}:{pos[1]}" if pos else file
    at = f"at `{path}`: " if path else ""
    return ModelError(
        f"{where}: {at}{message}",
        file=file,
        line=pos[0] if pos else None,
        column=pos[1] if pos else None,
        path=path,
    )


def _loc_path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif isinstance(part, str) and not part.startswith("function-") and part not in ("tagged-union",):
            out += f".{part}" if out else part
    return out


def parse_cell(text: str, file: str, base_dir: Path | None = None) -> LoadedCell:
    """Parse and validate cell YAML/JSON text (structure and cross-references)."""
    value_json, marks = _native.parse_document_located(text, file)
    data = json.loads(value_json)
    if not isinstance(data, dict):
        got = "a list" if isinstance(data, list) else "one value"
        got = "nothing (the file is empty)" if data is None else got
        what = "a mapping of fields (name, robot, equipment, route …)"
        raise located_error(file, marks, "", f"a cell file must be {what}, got {got}")
    try:
        cell = Cell.model_validate(data)
    except ValidationError as err:
        first = err.errors()[0]
        path = _loc_path(tuple(first["loc"]))
        msg = first["msg"]
        if first["type"] == "extra_forbidden":
            parent = path.rsplit(".", 1)[0] if "." in path else ""
            model = _model_at(parent)
            valid = ", ".join(model.model_fields) if model else ""
            msg = f"unknown field `{path.rsplit('.', 1)[-1]}`" + (f"; valid fields: {valid}" if valid else "")
        elif "input" in first and first["type"] not in ("missing",):
            msg = f"{msg} (got {json.dumps(first['input'])[:60]})"
        raise located_error(file, marks, path, msg) from None
    loaded = LoadedCell(cell, file, marks, base_dir or Path("."))
    check_references(loaded)
    return loaded


def _model_at(path: str) -> type[BaseModel] | None:
    model: type[BaseModel] | None = Cell
    for part in [p for p in path.replace("]", "").replace("[", ".").split(".") if p]:
        if part.isdigit() or model is None:
            continue
        field = model.model_fields.get(part)
        if field is None:
            return None
        cand = [a for a in _leaf_types(field.annotation) if isinstance(a, type) and issubclass(a, BaseModel)]
        model = cand[0] if cand else None
    return model


def _leaf_types(ann: Any) -> list[Any]:
    """The types inside an annotation (``list[CellRobot] | None`` → CellRobot, NoneType)."""
    args = getattr(ann, "__args__", ())
    return [ann] if not args else [t for a in args for t in _leaf_types(a)]


def load_cell(path: str | PathLike[str]) -> LoadedCell:
    """Read and validate a cell file."""
    p = Path(path)
    text, name = read_text(p, "cell file")
    return parse_cell(text, name, p.parent)


def check_references(lc: LoadedCell) -> None:
    """Cross-field rules: unique ids, the route names machines, the stores exist, the
    gripper count fits the scene, the entry side fits the loading-zone group."""
    c = lc.cell
    ids: dict[str, int] = {}
    for i, e in enumerate(c.equipment):
        if e.id in ids:
            raise lc.error(
                f"equipment[{i}].id", f"duplicate equipment id `{e.id}` (first at equipment[{ids[e.id]}])"
            )
        ids[e.id] = i
    _check_places(lc)
    _check_robot_models(lc)
    known = ", ".join(ids)
    for k, m in enumerate(c.route):
        if m not in ids:
            raise lc.error(f"route[{k}]", f"the route names unknown equipment `{m}`; known: {known}")
        if c.equipment[ids[m]].kind != "machine":
            raise lc.error(f"route[{k}]", f"`{m}` is a {c.equipment[ids[m]].kind}, the route lists machines")
    if len(set(c.route)) != len(c.route):
        raise lc.error("route", "a machine appears twice in the route")
    _check_devices(lc)
    for key, kind in (("input", "input_store"), ("output", "output_store")):
        eid = getattr(c, key)
        if eid not in ids:
            raise lc.error(key, f"unknown equipment `{eid}`; known: {known}")
        e = c.equipment[ids[eid]]
        if (key == "output" and e.unloader) or (key == "input" and e.loader):
            continue  # the part leaves through (enters by) the machine's own device
        if e.kind not in (kind, "conveyor", "transfer_table"):
            raise lc.error(
                key,
                f"`{eid}` is a {c.equipment[ids[eid]].kind}; "
                f"`{key}` must be an {kind}, conveyor or transfer table",
            )
    for k, s in enumerate(c.storage):
        if s not in ids or c.equipment[ids[s]].kind != "storage":
            raise lc.error(f"storage[{k}]", f"`{s}` is not a storage position of the equipment list")
    if c.robots is not None:
        # Grippers and scenes are the stations' business (robocell.cell.stations checks
        # each robot's equipment group as a one-robot cell).
        _check_zone_groups(lc)
        from robocell.cell.stations import split_stations

        split_stations(lc)
        return
    if c.scene == "two_grippers" and len(c.grippers) != 2:
        raise lc.error("scene", "the two_grippers scene needs two grippers in `grippers`")
    if c.scene == "one_gripper_storage" and not c.storage:
        raise lc.error("scene", "the one_gripper_storage scene needs `storage` positions")
    _check_grippers(lc, ids)
    _check_zone_groups(lc)
    check_io(lc)


def _check_devices(lc: LoadedCell) -> None:
    """A machine's own unloader serves the last machine of the route (the part leaves the
    cell through it), a loader the first; only machines have them."""
    c = lc.cell
    for i, e in enumerate(c.equipment):
        for key, where, pos in (("unloader", "last", -1), ("loader", "first", 0)):
            if getattr(e, key) is None:
                continue
            if e.kind != "machine":
                raise lc.error(f"equipment[{i}].{key}", f"`{e.id}` is a {e.kind}; only machines have a {key}")
            if c.route and c.route[pos] != e.id:
                raise lc.error(
                    f"equipment[{i}].{key}",
                    f"`{e.id}` has {'an' if key == 'unloader' else 'a'} {key}, so it must be the "
                    f"{where} machine of the route (the part {'leaves' if pos else 'enters'} "
                    f"the cell through it); the route is {', '.join(c.route)}",
                )


def _check_places(lc: LoadedCell) -> None:
    """Two pieces of equipment cannot stand at the same place (same frame origin)."""
    seen: dict[tuple[float, float, float], int] = {}
    for i, e in enumerate(lc.cell.equipment):
        key = tuple(round(v, 9) for v in e.frame.xyz)
        if key in seen:
            j = seen[key]
            raise lc.error(
                f"equipment[{i}].frame.xyz",
                f"`{e.id}` stands at the same place as `{lc.cell.equipment[j].id}` (equipment[{j}]); "
                "every piece of equipment needs its own place",
            )
        seen[key] = i  # type: ignore[index]


def _check_robot_models(lc: LoadedCell) -> None:
    """Each robot's ``model`` names a zoo robot or a robot file beside the cell file."""
    from robocell import models

    specs = [("robot", lc.cell.robot)] if lc.cell.robot is not None else []
    specs += [(f"robots[{i}]", r) for i, r in enumerate(lc.cell.robots or [])]
    for where, spec in specs:
        if spec is None:
            continue
        model = spec.model
        if Path(model).suffix:
            if not (lc.base_dir / model).is_file():
                raise lc.error(
                    f"{where}.model",
                    f"no robot file `{clip(model)}` (paths are relative to the cell file's folder)",
                )
        elif model not in models.names():
            known = ", ".join(models.names())
            raise lc.error(f"{where}.model", f"no robot `{clip(model)}` in the zoo; known: {known}")


def _check_grippers(lc: LoadedCell, ids: dict[str, int]) -> None:
    """Gripper ids are unique, every part stage is held by some gripper (by the one on
    the arm when there is no tool changer), the tool changer's stand exists."""
    c = lc.cell
    seen: set[str] = set()
    for k, g in enumerate(c.grippers):
        if g.id in seen:
            raise lc.error(f"grippers[{k}].id", f"duplicate gripper id `{g.id}`")
        seen.add(g.id)
    stages = [c.incoming, *c.route]
    words = {s: ("the blank" if s == "blank" else f"the part from {s}") for s in stages}
    for k, g in enumerate(c.grippers):
        for j, h in enumerate(g.handles or []):
            if h not in stages:
                raise lc.error(
                    f"grippers[{k}].handles[{j}]",
                    f"unknown part stage `{h}`; the stages are {', '.join(stages)} "
                    "(blank, then each route machine)",
                )
    tc = c.tool_changer
    if tc is None:
        if any(g.handles is not None for g in c.grippers) and c.scene != "two_grippers":
            g = c.grippers[0]
            missing = [s for s in stages if not g.can_hold(s)]
            if missing:
                raise lc.error(
                    "grippers[0].handles",
                    f"gripper {g.id} does not hold {words[missing[0]]} and the cell has no `tool_changer`; "
                    "add one, or let the gripper handle every stage",
                )
        return
    if tc.station not in ids or c.equipment[ids[tc.station]].kind != "tool_stand":
        raise lc.error("tool_changer.station", f"`{tc.station}` is not a tool_stand of the equipment list")
    if c.scene == "two_grippers":
        raise lc.error(
            "tool_changer", "a tool changer works with the one-gripper scenes (one gripper on the arm)"
        )
    for s in stages:
        if not any(g.can_hold(s) for g in c.grippers):
            raise lc.error(
                "grippers", f"no gripper handles {words[s]}; add its stage to some gripper's `handles`"
            )


def _check_zone_groups(lc: LoadedCell) -> None:
    for i, e in enumerate(lc.cell.equipment):
        if e.zone_group is not None:
            if e.zone_group not in ZONE_GROUPS:
                raise lc.error(
                    f"equipment[{i}].zone_group",
                    f"loading-zone group must be one of {sorted(ZONE_GROUPS)}, got {e.zone_group}",
                )
            entry = e.entry or "+X"
            allowed = ZONE_GROUPS[e.zone_group]
            if entry not in allowed:
                raise lc.error(
                    f"equipment[{i}].entry",
                    f"entry from {entry} is impossible for loading-zone group "
                    f"{e.zone_group} of `{e.id}`; it can be entered from {', '.join(allowed)}",
                )
