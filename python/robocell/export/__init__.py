"""The planned cell cycle leaves robocell: timed joint targets (CSV, JSON), ROS
JointTrajectory messages and robot programs (URScript, RAPID, KRL) — docs/export.md.

Everything is read from the planned result (``result.json`` of ``robocell cell run``, or a
:func:`robocell.cell.plan_cell` result): the moves' joint laws and characteristic points,
the operations' times, the verified Petri net (the programs' order and handshakes,
:mod:`robocell.export.cycle`) and the robots' I/O (``robot.io`` in the cell file,
:mod:`robocell.cell.signals`). One file (or two for KRL) per robot, per move for ROS.

```python
from robocell.cell import plan_cell
from robocell.export import export_cell, program_texts, write_program
r = plan_cell("examples/cells/two_machine_cell.yaml")
write_program(r, "urscript", "out/cell.script")          # one robot: its program
export_cell(r, "rapid", "out/rapid")                     # every robot, every file
program_texts(r, "krl")["robocell_R1.src"]               # the text, nothing written
```

Nothing is overwritten: an existing file is refused unless ``force=True``.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path
from typing import Any

from robocell._boundary import guard
from robocell.errors import InputError
from robocell.export.cycle import CycleProgram, cycle_program, cycle_programs
from robocell.export.result import load_result, robot_ids

#: The export formats: timed joint targets, ROS messages, robot programs.
FORMATS = ("csv", "json", "ros", "urscript", "rapid", "krl")
LANGUAGES = ("urscript", "rapid", "krl")
DEFAULT_RATE = 100.0


def _check_format(fmt: str, allowed: tuple[str, ...] = FORMATS) -> str:
    if fmt not in allowed:
        raise InputError(f"unknown export format `{str(fmt)[:40]}`; use one of {', '.join(allowed)}")
    return fmt


def program_texts(result: Any, fmt: str, rate: float = DEFAULT_RATE) -> dict[str, str]:
    """File name → text of every file of format ``fmt`` for every robot of ``result``
    (a result directory, result.json, its dict or a plan_cell result); nothing written."""
    _check_format(fmt)
    d = load_result(result)
    out: dict[str, str] = {}
    for rid in robot_ids(d):
        out.update(_robot_texts(d, rid, fmt, rate))
    return out


def _robot_texts(
    d: dict[str, Any], rid: str, fmt: str, rate: float = DEFAULT_RATE, krl_name: str | None = None
) -> dict[str, str]:
    """File name → text of one robot's files of format ``fmt`` (``krl_name``: the KRL
    program's name, default its file stem)."""
    from robocell.export import joint_targets, krl, rapid, ros, urscript

    if fmt == "csv":
        return {f"{rid}.csv": joint_targets.to_csv(d, rid, rate)}
    if fmt == "json":
        return {f"{rid}.json": joint_targets.to_json(d, rid, rate)}
    if fmt == "ros":
        return ros.trajectories(d, rid, rate)
    prog = cycle_program(d, rid)
    stem = f"robocell_{rid}"
    if fmt == "urscript":
        return {f"{stem}.script": urscript.urscript(prog)}
    if fmt == "rapid":
        return {f"{stem}.mod": rapid.rapid(prog)}
    src, dat = krl.krl(prog) if krl_name is None else krl.krl(prog, name=krl_name)
    return {f"{stem}.src": src, f"{stem}.dat": dat}


def _one_robot(d: dict[str, Any], robot: str | None) -> str:
    """The robot a one-robot file is written for: ``robot``, or the cell's only one."""
    ids = robot_ids(d)
    if robot is None and len(ids) > 1:
        raise InputError(f"the cell has robots {', '.join(ids)}: give robot=… (or use export_cell)")
    rid = robot if robot is not None else ids[0]
    if rid not in ids:
        raise InputError(f"no robot `{str(rid)[:40]}` in the cell; its robots: {', '.join(ids)}")
    return rid


def _write(files: dict[Path, str], force: bool) -> list[Path]:
    existing = [p for p in files if p.exists()]
    if existing and not force:
        raise InputError(
            f"{existing[0]} exists; robocell does not overwrite it without --force (force=True)"
            + (f" ({len(existing)} files exist)" if len(existing) > 1 else "")
        )
    for p, text in files.items():
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")
    return list(files)


def export_cell(
    result: Any,
    fmt: str,
    out_dir: str | PathLike[str],
    rate: float = DEFAULT_RATE,
    force: bool = False,
) -> list[Path]:
    """Write every file of format ``fmt`` (:data:`FORMATS`) into ``out_dir``; returns the
    paths. Everything is generated before anything is written; an existing file is
    refused unless ``force``."""
    texts = program_texts(result, fmt, rate)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a directory; choose another --out")
    return _write({out / name: text for name, text in texts.items()}, force)


def write_program(
    result: Any, language: str, path: str | PathLike[str], robot: str | None = None, force: bool = False
) -> list[Path]:
    """Write one robot's program in ``language`` (urscript, rapid, krl) to ``path`` (KRL:
    ``path`` with .src and its .dat beside it). ``robot``: its id, needed when the cell
    has several. Returns the paths written."""
    _check_format(language, LANGUAGES)
    d = load_result(result)
    rid = _one_robot(d, robot)
    p = Path(path)
    if language == "krl":  # KUKA wants the program named as its files
        texts = _robot_texts(d, rid, "krl", krl_name=p.with_suffix("").name)
        files = {
            p.with_suffix(".src"): texts[f"robocell_{rid}.src"],
            p.with_suffix(".dat"): texts[f"robocell_{rid}.dat"],
        }
    else:
        files = {p: next(iter(_robot_texts(d, rid, language).values()))}
    return _write(files, force)


def write_joint_targets(
    result: Any,
    fmt: str,
    path: str | PathLike[str],
    rate: float = DEFAULT_RATE,
    robot: str | None = None,
    force: bool = False,
) -> Path:
    """Write one robot's timed joint targets (``csv`` or ``json``) at ``rate`` Hz."""
    _check_format(fmt, ("csv", "json"))
    d = load_result(result)
    rid = _one_robot(d, robot)
    text = next(iter(_robot_texts(d, rid, fmt, rate).values()))
    return _write({Path(path): text}, force)[0]


__all__ = [
    "FORMATS",
    "CycleProgram",
    "cycle_programs",
    "export_cell",
    "load_result",
    "program_texts",
    "write_joint_targets",
    "write_program",
]

guard(globals(), __all__)
