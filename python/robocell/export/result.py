"""The planned cell the exporters read: ``result.json`` of ``robocell cell run`` (a result
directory or the file itself), or a :func:`robocell.cell.plan_cell` result in memory.

Export reads the result alone — it never re-plans the cell file — so what is exported is
what the report shows. A result the controller must not run is refused: points out of
reach or limits broken (``failures``), a logic that does not verify, a cycle with no time.
"""

from __future__ import annotations

import json
from os import PathLike
from pathlib import Path
from typing import Any

from robocell._reader import read_text
from robocell.errors import InputError

#: Keys result.json must have for an export.
REQUIRED = ("cell", "moves", "operations", "petri", "timing", "joint_names", "prismatic", "io")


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
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise InputError(f"{name}:{err.lineno}:{err.colno}: not valid JSON: {err.msg}", file=name) from None
    if not isinstance(data, dict):
        raise InputError(f"{name}: a result file is a JSON object (cell, moves, petri …)", file=name)
    return check_result(data, name)


def check_result(d: dict[str, Any], name: str) -> dict[str, Any]:
    """``d`` if it is a complete, verified, timed plan; else an InputError saying why."""
    missing = [k for k in REQUIRED if k not in d]
    if missing:
        raise InputError(
            f"{name}: missing `{missing[0]}`; it is not a result.json of `robocell cell run` "
            "(or an older robocell wrote it — run the cell again)",
            file=name,
        )
    failures = d.get("failures") or []
    if failures:
        f = failures[0]
        raise InputError(
            f"{name}: the plan has {len(failures)} failure(s) — {f.get('what')} at {f.get('where')}: "
            f"{f.get('reason')}; fix the cell before exporting its programs",
            file=name,
        )
    if not d["petri"].get("verified", False):
        why = (d["petri"].get("deadlocks") or d["petri"].get("messages") or ["not verified"])[0]
        raise InputError(f"{name}: the cell's logic does not verify ({why}); nothing is exported", file=name)
    if not isinstance(d["timing"].get("cycle_time"), (int, float)) or not d["timing"].get("gantt"):
        raise InputError(f"{name}: the cycle has no cycle time or timing diagram; nothing is exported")
    return d


def robot_ids(d: dict[str, Any]) -> list[str]:
    """The robots of the result, in the order of the cell file."""
    robots = d["cell"].get("robots") or [{"id": m.get("robot", "R1")} for m in d["moves"][:1]]
    return [r["id"] for r in robots]


def station(d: dict[str, Any], rid: str) -> dict[str, Any]:
    """The one-robot result of robot ``rid`` (the result itself for a one-robot cell)."""
    for s in d.get("stations") or []:
        if s.get("robot") == rid:
            return s
    return d


__all__ = ["check_result", "load_result", "robot_ids", "station"]
