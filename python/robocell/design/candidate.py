"""A candidate of the design search → the cell it describes.

A candidate is a set of values (robocell.design.space.decode, file units) written into a
copy of the file's validated :class:`~robocell.cell.description.Cell`
(``model_copy(update=…)``: the model is frozen, the copy shares everything the candidate
does not change) and wrapped in a :class:`LoadedCell` with the file's name and field
positions, so that whatever the planner reports about the candidate is still located in
the user's file.

:func:`check_design` is the cross-field check of the ``design:`` block (the equipment it
names exists, the file's frames can take the values it varies, the scenes apply);
pydantic checks the block's structure when the cell file is read.
"""

from __future__ import annotations

import math
from typing import Any

from robocell.cell.description import Cell, Equipment, Frame, LoadedCell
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
    c = lc.cell
    if c.robots is not None:
        raise lc.error("design", "the design search places one robot; this cell has several (`robots`)")
    robot = c.the_robot
    if d.base is not None and d.base.rotation is not None and robot.base.rpy is not None:
        raise lc.error(
            "design.base.rotation",
            "the file gives `robot.base` as `rpy`; a rotation about Z needs `rotation`",
        )
    ids = {e.id: e for e in c.equipment}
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
    if d.scenes is not None:
        for k, s in enumerate(d.scenes):
            if s == "two_grippers" and len(c.grippers) != 2:
                raise lc.error(
                    f"design.scenes[{k}]", "the two_grippers scene needs two grippers in `grippers`"
                )
            if s == "one_gripper_storage" and not c.storage:
                raise lc.error(
                    f"design.scenes[{k}]", "the one_gripper_storage scene needs `storage` positions"
                )
    if d.grippers is not None:
        _check_gripper_sets(lc, d)
    if d.search.method == "cma" and not variables(d):
        raise lc.error(
            "design", "nothing varies: give `base`, `equipment`, `robots` or `scenes` ranges/choices"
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

    ``fast``: the first pass of the search — the IK branch of ``robot.posture`` and the
    file's motion family only (``robot.branch: posture``, ``motion.variants: false``)."""
    robot = cell.the_robot
    bx, by, bz = robot.base.xyz
    base_xyz = (values.get("base.x", bx), values.get("base.y", by), values.get("base.z", bz))
    base_rot = values.get("base.rotation", robot.base.rotation)
    robot_upd: dict[str, Any] = {"base": _frame(robot.base, base_xyz, base_rot)}
    if "robot.model" in values and values["robot.model"] != robot.model:
        # another arm: the file's posture is the file's robot's (its joint count may differ)
        robot_upd.update(model=values["robot.model"], posture=None)
    if fast:
        robot_upd["branch"] = "posture"
    rot_of_robot = base_rot if base_rot is not None else _NO_ROTATION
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
            rot = rot_of_robot + float(values[f"equipment.{e.id}.orientation"])
        rot = values.get(f"equipment.{e.id}.rotation", rot)
        equipment.append(e.model_copy(update={"frame": _frame(e.frame, (x, y, z), rot)}))
    upd: dict[str, Any] = {
        "robot": robot.model_copy(update=robot_upd),
        "equipment": equipment,
        "design": None,
    }
    if "scene" in values:
        upd.update(scene=values["scene"], order=None)
    if "grippers" in values:  # a gripper set: the file's grippers it names, in the file's order
        ids = str(values["grippers"]).split("+")
        upd["grippers"] = [g for g in cell.grippers if g.id in ids]
    if fast:
        upd["motion"] = cell.motion.model_copy(update={"variants": False})
    return cell.model_copy(update=upd)


def candidate_loaded(lc: LoadedCell, cell: Cell) -> LoadedCell:
    """A candidate cell with the file's name, field positions and directory, so the
    planner's messages stay located in the user's file."""
    out = LoadedCell(cell, lc.file, lc.marks, lc.base_dir, lc.remap)
    out.foreign_boxes = list(lc.foreign_boxes)
    return out
