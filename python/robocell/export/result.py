"""The planned cell the exporters read: ``result.json`` of ``robocell cell run`` (a result
directory or the file itself), or a :func:`robocell.cell.plan_cell` result in memory.

Export reads the result alone — it never re-plans the cell file — so what is exported is
what the report shows. The part of result.json the exporters use is checked against the
models below (docs/cell.md, "The result dict"; docs/export.md), each error located at
its line and field like a cell file's. A result the controller must not run is refused:
points out of reach or limits broken (``failures``), a logic that does not verify, a cycle
with no time.
"""

from __future__ import annotations

import json
from os import PathLike
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from robocell import _native
from robocell._reader import read_text
from robocell.errors import InputError, RobocellError

#: Top-level keys robocell added for export: a result.json without them is older.
NEW_KEYS = ("io",)


class _Open(BaseModel):
    """A part of result.json: the fields export reads, typed; any others allowed."""

    model_config = ConfigDict(extra="allow")


class RPoint(_Open):
    name: str
    q: list[float]
    xyz: list[float] = Field(min_length=3, max_length=3)


class RSamples(_Open):
    t: list[float] = Field(min_length=2)
    q: list[list[float]]
    qd: list[list[float]]
    qdd: list[list[float]]


class RLaw(_Open):
    kind: Literal["polynomial", "samples"]
    point_times: list[float] = Field(min_length=4, max_length=4)
    times: list[float] | None = None
    coefficients: list[list[list[float]]] | None = None


class RLimits(_Open):
    qd_max: list[float]
    qdd_max: list[float]
    qd_drive: list[float | None] | None = None
    qdd_drive: list[float | None] | None = None


class RMove(_Open):
    index: int
    robot: str = "R1"
    source: str
    target: str
    loaded: bool
    duration: float
    points: list[RPoint] = Field(min_length=4, max_length=4)
    samples: RSamples
    law: RLaw
    limits: RLimits


class ROperation(_Open):
    index: int
    action: str
    equipment: str
    gripper: str
    duration: float = Field(ge=0)


class RSignal(_Open):
    key: str
    direction: Literal["in", "out"]
    name: str
    index: int


class RIO(_Open):
    signals: list[RSignal]
    pulse: float = Field(0.2, gt=0)
    joint_sign: list[int]
    joint_offset: list[float]


class RBar(_Open):
    resource: str
    kind: str
    start: float
    end: float
    step: int | None = None


class RTiming(_Open):
    cycle_time: float | None = None
    gantt: list[RBar] = Field(default_factory=list)


class RPlace(_Open):
    id: str
    tokens: int = 0
    module: str | None = None


class RTransition(_Open):
    id: str
    inputs: dict[str, int]
    outputs: dict[str, int]
    reads: dict[str, int] = Field(default_factory=dict)
    step: int | None = None


class RPetri(_Open):
    verified: bool = False
    places: list[RPlace] = Field(default_factory=list)
    transitions: list[RTransition] = Field(default_factory=list)


class REquipment(_Open):
    id: str
    kind: str


class RLayout(_Open):
    equipment: list[REquipment]


class RRobot(_Open):
    id: str


class RCell(_Open):
    name: str = ""
    robots: list[RRobot] = Field(min_length=1)


class RFailure(_Open):
    what: str = ""
    where: str = ""
    reason: str = ""


class Result(_Open):
    """The part of result.json robocell.export reads."""

    cell: RCell
    layout: RLayout
    moves: list[RMove] = Field(min_length=1)
    operations: list[ROperation]
    petri: RPetri
    timing: RTiming
    joint_names: list[str]
    prismatic: list[bool]
    io: dict[str, RIO]
    failures: list[RFailure] = Field(default_factory=list)


def load_result(source: Any) -> dict[str, Any]:
    """The result dict of ``source``: a result directory, a result.json path, a result
    dict or a CellResult/LinkedResult; checked for what the exporters need."""
    if isinstance(source, dict):
        return check_result(source, "the result")
    if hasattr(source, "to_dict") and hasattr(source, "timing"):
        from robocell.cell.report import _jsonable

        return check_result(_jsonable(source.to_dict()), "the result")
    if not isinstance(source, (str, PathLike)):
        raise InputError(
            f"export: expected a result directory, a result.json path or a plan_cell result, "
            f"got {type(source).__name__}"
        )
    p = Path(source)
    file = p / "result.json" if p.is_dir() else p
    if not file.is_file():
        raise InputError(
            f"{p}: not a result directory (no result.json); give the --out directory of "
            "`robocell cell run CELL.yaml --out DIR`"
        )
    text, name = read_text(file, "result file")
    try:  # the located reader: line and column of every field, the hostile-input limits
        value, marks = _native.parse_document_located(text, name)
    except RobocellError:
        raise
    except ValueError as err:
        raise InputError(f"{name}: not valid JSON: {err}", file=name) from None
    data = json.loads(value)
    if not isinstance(data, dict):
        got = "a list" if isinstance(data, list) else "nothing" if data is None else "one value"
        raise InputError(
            f"{name}: a result file is a JSON object (cell, moves, petri …), got {got}", file=name
        )
    return check_result(data, name, marks)


def check_result(
    d: dict[str, Any], name: str, marks: dict[str, tuple[int, int]] | None = None
) -> dict[str, Any]:
    """``d`` if it is a complete, verified, timed plan; else an InputError saying why and
    where (``marks``: the field positions of the file, when read from one)."""
    from robocell.cell.description import _loc_path, located_error

    missing = [k for k in NEW_KEYS if k not in d]
    if missing and all(k in d for k in ("cell", "moves", "petri")):
        raise InputError(
            f"{name}: no `{missing[0]}`: an older robocell wrote this result; run `robocell cell run` again",
            file=name,
        )
    failures = d.get("failures")
    if isinstance(failures, list) and failures:
        f = failures[0] if isinstance(failures[0], dict) else {}
        raise InputError(
            f"{name}: the plan has {len(failures)} failure(s) — {f.get('what')} at {f.get('where')}: "
            f"{f.get('reason')}; fix the cell before exporting its programs",
            file=name,
        )
    petri = d.get("petri")
    if isinstance(petri, dict) and petri.get("verified") is False:
        why = (petri.get("deadlocks") or petri.get("messages") or ["not verified"])[0]
        raise InputError(f"{name}: the cell's logic does not verify ({why}); nothing is exported", file=name)
    try:
        Result.model_validate(d)
    except ValidationError as err:
        first = err.errors()[0]
        path = _loc_path(tuple(first["loc"]))
        msg = first["msg"] if first["type"] != "missing" else "missing"
        hint = "; it is not a result.json of `robocell cell run`"
        e = located_error(name, marks or {}, path, msg + hint)
        raise InputError(e.message, file=name, line=e.line, column=e.column, path=path) from None
    if d["timing"].get("cycle_time") is None or not d["timing"].get("gantt"):
        raise InputError(f"{name}: the cycle has no cycle time or timing diagram; nothing is exported")
    for rid in robot_ids(d):
        if rid not in d["io"]:
            raise InputError(f"{name}: at `io`: no signals of robot {rid}", file=name)
    return d


def robot_ids(d: dict[str, Any]) -> list[str]:
    """The robots of the result, in the order of the cell file."""
    return [r["id"] for r in d["cell"]["robots"]]


def station(d: dict[str, Any], rid: str) -> dict[str, Any]:
    """The one-robot result of robot ``rid`` (the result itself for a one-robot cell)."""
    for s in d.get("stations") or []:
        if s.get("robot") == rid:
            return s
    return d


__all__ = ["Result", "check_result", "load_result", "robot_ids", "station"]
