"""A candidate of the design search → the cell it describes.

A candidate is a set of values (robocell.design.space.decode, file units) written into a
copy of the file's validated :class:`~robocell.cell.description.Cell`
(``model_copy(update=…)``: the model is frozen, the copy shares everything the candidate
does not change) and wrapped in a :class:`LoadedCell` with the file's name and field
positions, so that whatever the planner reports about the candidate is still located in
the user's file.

:func:`check_design` is the cross-field check of the ``design:`` block (the equipment it
names exists, the robots it names — by ``robots[].id`` in a several-robot cell — exist,
the file's frames can take the values it varies, the scenes apply);
pydantic checks the block's structure when the cell file is read.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar

from robocell._reader import clip
from robocell.cell.description import Cell, Equipment, Frame, LoadedCell, RobotSpec
from robocell.design.space import Design, variables

#: The file's robot base rotation about Z when it gives none (angle units).
_NO_ROTATION = 0.0


def the_design(lc: LoadedCell) -> Design:
    """The cell's ``design:`` block, checked against the cell (located errors)."""
    d = getattr(lc.cell, "design", None)
    if d is None:
        raise lc.error(
            "", "the cell file has no `design:` block; add one to say what may vary (docs/design.md)"
        )
    check_design(lc, d)
    return d


def check_design(lc: LoadedCell, d: Design) -> None:
    """Cross-field rules of the ``design:`` block, each broken one a located error."""
    if lc.cell.robots is None:
        _check_one_robot(lc, d)
    else:
        _check_several_robots(lc, d)
    _check_equipment(lc, d)
    if d.scenes is not None:
        _check_scenes(lc, d.scenes)
    if d.grippers is not None:
        _check_gripper_sets(lc, d)
    if d.search.method == "cma" and not variables(d):
        raise lc.error(
            "design",
            "nothing varies: give `base` (`bases`), `equipment`, `robots` (`models`) or `scenes` "
            "ranges/choices",
        )


def _check_one_robot(lc: LoadedCell, d: Design) -> None:
    robot = lc.cell.the_robot
    if d.bases:
        raise lc.error(
            "design.bases", "this cell has one robot (`robot`); give the range of its base in `design.base`"
        )
    if d.models:
        raise lc.error(
            "design.models",
            "this cell has one robot (`robot`); give the models to choose among in `design.robots`",
        )
    if d.base is not None and d.base.rotation is not None and robot.base.rpy is not None:
        raise lc.error(
            "design.base.rotation",
            "the file gives `robot.base` as `rpy`; a rotation about Z needs `rotation`",
        )
    for k, m in enumerate(d.robots or []):
        _check_model(lc, f"design.robots[{k}]", m)


def _check_several_robots(lc: LoadedCell, d: Design) -> None:
    """Each robot's base and models are named by its id, once; the one-robot fields are refused."""
    robots = {r.id: r for r in lc.cell.robots or []}
    first = next(iter(robots))
    if d.base is not None:
        raise lc.error(
            "design.base",
            "this cell has several robots (`robots`); say whose base varies: "
            f"`bases: [{{id: {first}, x: [lo, hi], …}}]`",
        )
    if d.robots is not None:
        raise lc.error(
            "design.robots",
            "this cell has several robots (`robots`); choose each one's model: "
            f"`models: [{{id: {first}, choices: […]}}]`",
        )
    if d.grippers is not None:
        raise lc.error(
            "design.grippers",
            "gripper sets are searched for a one-robot cell only; here each robot takes its own "
            "`grippers` or the cell's",
        )
    for key, ids in (("bases", [b.id for b in d.bases]), ("models", [m.id for m in d.models])):
        for i, rid in enumerate(ids):
            p = f"design.{key}[{i}].id"
            if rid not in robots:
                raise lc.error(p, f"unknown robot `{rid}`; the cell's robots: {', '.join(robots)}")
            if rid in ids[:i]:
                raise lc.error(p, f"robot `{rid}` is named twice in `design.{key}`")
    for i, b in enumerate(d.bases):
        if b.rotation is not None and robots[b.id].base.rpy is not None:
            raise lc.error(
                f"design.bases[{i}].rotation",
                f"the file gives the base of robot {b.id} as `rpy`; a rotation about Z needs `rotation`",
            )
    for i, m in enumerate(d.models):
        for k, name in enumerate(m.choices):
            _check_model(lc, f"design.models[{i}].choices[{k}]", name)


def _check_model(lc: LoadedCell, path: str, model: str) -> None:
    """A model choice names a zoo robot or a robot file beside the cell file."""
    from robocell import models

    if Path(model).suffix:
        if not (lc.base_dir / model).is_file():
            raise lc.error(
                path, f"no robot file `{clip(model)}` (paths are relative to the cell file's folder)"
            )
    elif model not in models.names():
        raise lc.error(path, f"no robot `{clip(model)}` in the zoo; known: {', '.join(models.names())}")


def serving_robots(cell: Cell) -> dict[str, list[str]]:
    """Equipment id → the ids of the robots that serve it (every equipment: the one
    robot's, in a one-robot cell)."""
    if cell.robots is None:
        return {e.id: [cell.the_robot.id] for e in cell.equipment}
    return {e.id: [r.id for r in cell.robots if e.id in r.serves] for e in cell.equipment}


def _check_equipment(lc: LoadedCell, d: Design) -> None:
    c = lc.cell
    ids = {e.id: e for e in c.equipment}
    owners = serving_robots(c)
    seen: set[str] = set()
    for i, e in enumerate(d.equipment):
        p = f"design.equipment[{i}]"
        if e.id not in ids:
            raise lc.error(f"{p}.id", f"unknown equipment `{e.id}`; known: {', '.join(ids)}")
        if e.id in seen:
            raise lc.error(f"{p}.id", f"`{e.id}` is named twice in `design.equipment`")
        seen.add(e.id)
        turns = (
            e.orientation is not None or e.rotation is not None or (e.arc is not None and e.arc.face_center)
        )
        if turns and ids[e.id].frame.rpy is not None:
            raise lc.error(
                f"{p}.id", f"the frame of `{e.id}` is given as `rpy`; turning it about Z needs `rotation`"
            )
        if e.orientation is not None and len(owners[e.id]) != 1:
            who = " and ".join(owners[e.id]) or "no robot"
            raise lc.error(
                f"{p}.orientation",
                f"`{e.id}` is served by {who}; `orientation` is relative to its robot's axes (§12): "
                "give `rotation` (cell frame) instead",
            )


def _check_scenes(lc: LoadedCell, scenes: Sequence[str]) -> None:
    """Every scene applies to each robot that takes the cell's scene."""
    c = lc.cell
    if c.robots is None:
        takers = [("the cell", len(c.grippers), bool(c.storage))]
    else:
        takers = [
            (f"robot {r.id}", len(r.grippers or c.grippers), any(s in r.serves for s in c.storage))
            for r in c.robots
            if r.scene is None and r.order is None
        ]
        if not takers:
            raise lc.error(
                "design.scenes", "every robot has its own `scene` or `order`; no robot takes the cell's"
            )
    for k, s in enumerate(scenes):
        for who, n_grippers, storage in takers:
            if s == "two_grippers" and n_grippers != 2:
                where = "in `grippers`" if c.robots is None else f"({who} has {n_grippers})"
                raise lc.error(f"design.scenes[{k}]", f"the two_grippers scene needs two grippers {where}")
            if s == "one_gripper_storage" and not storage:
                where = "" if c.robots is None else f" among the equipment {who} serves"
                raise lc.error(
                    f"design.scenes[{k}]", f"the one_gripper_storage scene needs `storage` positions{where}"
                )


def _frame(f: Frame, xyz: tuple[float, float, float], rotation: float | None) -> Frame:
    upd: dict[str, Any] = {"xyz": xyz}
    if rotation is not None:
        upd["rotation"] = rotation
    return f.model_copy(update=upd)


def _check_gripper_sets(lc: LoadedCell, d: Design) -> None:
    """Gripper sets name the file's grippers, each once; the scenes can use every set."""
    c = lc.cell
    assert d.grippers is not None
    known = [g.id for g in c.grippers]
    if c.tool_changer is not None:
        raise lc.error(
            "design.grippers", "the grippers are changed at a tool stand; a gripper set cannot vary"
        )
    if c.order is not None:
        raise lc.error("design.grippers", "the cell has its own `order`, which names its grippers")
    scenes = set(d.scenes) if d.scenes is not None else {c.scene}
    for k, ids in enumerate(d.grippers):
        p = f"design.grippers[{k}]"
        for g in ids:
            if g not in known:
                raise lc.error(p, f"unknown gripper `{g}`; known: {', '.join(known)}")
        if len(set(ids)) != len(ids):
            raise lc.error(p, "a gripper is named twice in one set")
        if len(ids) == 1 and scenes <= {"two_grippers"}:
            raise lc.error(
                p, "the two_grippers scene needs two grippers; add `scenes` to choose among, or drop this set"
            )


def candidate_cell(cell: Cell, design: Design, values: dict[str, Any], fast: bool = False) -> Cell:
    """The cell of one candidate: ``cell`` with ``values`` (file units) written in.

    ``fast``: the first pass of the search — the IK branch of each robot's ``posture``
    and the file's motion family only (``branch: posture``, ``motion.variants: false``)."""
    upd: dict[str, Any] = {"design": None}
    if cell.robots is None:
        upd["robot"] = _candidate_robot(cell.the_robot, values, "base", "robot.model", fast)
        turned = {upd["robot"].id: upd["robot"].base.rotation}
    else:
        upd["robots"] = [
            _candidate_robot(r, values, f"{r.id}.base", f"{r.id}.model", fast) for r in cell.robots
        ]
        turned = {r.id: r.base.rotation for r in upd["robots"]}
    owners = serving_robots(cell)
    rotation_of = {eid: turned[ids[0]] for eid, ids in owners.items() if len(ids) == 1}
    upd["equipment"] = _candidate_equipment(cell, design, values, rotation_of)
    if "scene" in values:
        upd.update(scene=values["scene"], order=None)
    if "grippers" in values:  # a gripper set: the file's grippers it names, in the file's order
        ids = str(values["grippers"]).split("+")
        upd["grippers"] = [g for g in cell.grippers if g.id in ids]
    if fast:
        upd["motion"] = cell.motion.model_copy(update={"variants": False})
    return cell.model_copy(update=upd)


R = TypeVar("R", bound=RobotSpec)


def _candidate_robot(robot: R, values: dict[str, Any], base: str, model: str, fast: bool) -> R:
    """One robot with its candidate values: ``{base}.x`` … and ``model`` keys of ``values``."""
    bx, by, bz = robot.base.xyz
    xyz = (values.get(f"{base}.x", bx), values.get(f"{base}.y", by), values.get(f"{base}.z", bz))
    upd: dict[str, Any] = {
        "base": _frame(robot.base, xyz, values.get(f"{base}.rotation", robot.base.rotation))
    }
    if model in values and values[model] != robot.model:
        # another arm: the file's posture is the file's robot's (its joint count may differ)
        upd.update(model=values[model], posture=None)
    if fast:
        upd["branch"] = "posture"
    return robot.model_copy(update=upd)


def _candidate_equipment(
    cell: Cell, design: Design, values: dict[str, Any], rotation_of: dict[str, float | None]
) -> list[Equipment]:
    """The equipment with its candidate places and orientations; ``rotation_of``: the
    base rotation of the robot serving each piece (for ``orientation``, §12)."""
    spaces = {e.id: e for e in design.equipment}
    equipment: list[Equipment] = []
    for e in cell.equipment:
        s = spaces.get(e.id)
        if s is None:
            equipment.append(e)
            continue
        x, y, z = e.frame.xyz
        rot = e.frame.rotation
        x, y = values.get(f"equipment.{e.id}.x", x), values.get(f"equipment.{e.id}.y", y)
        if s.arc is not None and f"equipment.{e.id}.angle" in values:  # (the file as written has none)
            r = values.get(f"equipment.{e.id}.radius", s.arc.radius)
            a = float(values[f"equipment.{e.id}.angle"])
            a_rad = math.radians(a) if cell.units.angle == "deg" else a
            x = round(s.arc.center[0] + float(r) * math.cos(a_rad), 6)
            y = round(s.arc.center[1] + float(r) * math.sin(a_rad), 6)
            if s.arc.face_center:  # its +X toward the centre
                rot = a + (180.0 if cell.units.angle == "deg" else math.pi)
        if f"equipment.{e.id}.orientation" in values:  # §12: axes at 0/90/180/270° to the robot's
            robot_rot = rotation_of.get(e.id)
            rot = (robot_rot if robot_rot is not None else _NO_ROTATION) + float(
                values[f"equipment.{e.id}.orientation"]
            )
        rot = values.get(f"equipment.{e.id}.rotation", rot)
        equipment.append(e.model_copy(update={"frame": _frame(e.frame, (x, y, z), rot)}))
    return equipment


def robot_places(cell: Cell) -> list[dict[str, Any]]:
    """Each robot of a cell: ``id``, ``model``, base ``xyz`` and ``rotation`` (file units)."""
    robots = cell.robots if cell.robots is not None else [cell.the_robot]
    return [
        {"id": r.id, "model": r.model, "xyz": list(r.base.xyz), "rotation": r.base.rotation} for r in robots
    ]


def candidate_loaded(lc: LoadedCell, cell: Cell) -> LoadedCell:
    """A candidate cell with the file's name, field positions and directory, so the
    planner's messages stay located in the user's file."""
    out = LoadedCell(cell, lc.file, lc.marks, lc.base_dir, lc.remap)
    out.foreign_boxes = list(lc.foreign_boxes)
    return out
