"""Cells with several robots: the split into stations, each robot with its
equipment group, linked by transfer positions (textbook §13 — a line of cells).

A cell file with ``robots:`` describes a line of **stations**. Robot k serves its
equipment group (``robots[k].serves``); the machines of the route in that group must be
consecutive along the route, so the robots are ordered by the route. Two consecutive
stations share exactly one **transfer position** (equipment of kind ``transfer_table``
in both groups): the upstream robot puts the part there as into its output store, the
downstream robot takes it as from its input store. The first station takes from the
cell's ``input``, the last puts into its ``output``.

Each station is then an ordinary one-robot cell — its own robot, grippers, scene and
service order — planned by the one-robot planner. :mod:`robocell.cell.linked` joins the
stations' timed nets at the transfer positions to verify and time the whole line.

Errors are located in the original file: a station's field paths are mapped back
(``robot`` → ``robots[1]``, ``equipment[0]`` of the station → the file's index …).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from robocell.cell.collision import equipment_boxes
from robocell.cell.description import Cell, CellRobot, Equipment, LoadedCell, RobotSpec, check_references


@dataclass(frozen=True)
class Station:
    """One robot's part of a several-robot cell.

    ``loaded`` is the station as a one-robot cell (its ``input``/``output`` are the
    transfer positions it shares with its neighbours, or the cell's stores);
    ``takes_from`` / ``puts_into`` name those transfer positions (None at the ends)."""

    index: int
    robot_id: str
    loaded: LoadedCell
    takes_from: str | None
    puts_into: str | None

    @property
    def cell(self) -> Cell:
        return self.loaded.cell


def split_stations(lc: LoadedCell) -> list[Station]:
    """Check a several-robot cell and split it into its stations, in route order.

    Raises a located :class:`~robocell.errors.ModelError` when the groups do not form a
    line: a route machine served by no robot or by two, a robot serving no machine, a
    robot's machines not consecutive in the route, neighbours without exactly one shared
    transfer position, anything but a transfer position shared."""
    c = lc.cell
    robots = c.robots or []
    eq = {e.id: e for e in c.equipment}
    _check_groups(lc, robots, eq)
    order = _route_order(lc, robots)
    transfers = _transfers(lc, robots, order, eq)
    stations = []
    for k, i in enumerate(order):
        r = robots[i]
        take = transfers[k - 1] if k > 0 else None
        put = transfers[k] if k < len(order) - 1 else None
        sub = _station_cell(c, r, take, put)
        if k > 0:
            upstream = [m for m in c.route if m in robots[order[k - 1]].serves]
            sub._incoming = upstream[-1]  # a take from the transfer grips the part from there
        loaded = LoadedCell(sub, lc.file, lc.marks, lc.base_dir, _remap(lc, i, r, sub, take, put))
        # the robot must also keep clear of the other robots' equipment
        loaded.foreign_boxes = equipment_boxes(c, [e for e in c.equipment if e.id not in r.serves])
        loaded.compare = lc.compare  # a station plans the comparisons its cell asks for
        check_references(loaded)
        stations.append(Station(k, r.id, loaded, take, put))
    return stations


def _check_groups(lc: LoadedCell, robots: list[CellRobot], eq: dict[str, Equipment]) -> None:
    seen: dict[str, int] = {}
    for i, r in enumerate(robots):
        if r.id in seen:
            raise lc.error(f"robots[{i}].id", f"duplicate robot id `{r.id}` (first at robots[{seen[r.id]}])")
        seen[r.id] = i
        for k, e in enumerate(r.serves):
            if e not in eq:
                raise lc.error(f"robots[{i}].serves[{k}]", f"unknown equipment `{e}`; known: {', '.join(eq)}")
            if e in r.serves[:k]:
                raise lc.error(f"robots[{i}].serves[{k}]", f"`{e}` is listed twice")
    for k, m in enumerate(lc.cell.route):
        owners = [r.id for r in robots if m in r.serves]
        if not owners:
            raise lc.error(
                f"route[{k}]", f"machine `{m}` is served by no robot; add it to one robot's `serves`"
            )
        if len(owners) > 1:
            raise lc.error(
                f"route[{k}]",
                f"machine `{m}` is in the groups of {' and '.join(owners)}; a machine belongs to one robot",
            )
    for i, r in enumerate(robots):
        if not any(m in r.serves for m in lc.cell.route):
            raise lc.error(
                f"robots[{i}].serves",
                f"robot `{r.id}` serves no machine of the route; every robot serves at least one",
            )
    for k, s in enumerate(lc.cell.storage):
        if not any(s in r.serves for r in robots):
            raise lc.error(f"storage[{k}]", f"storage position `{s}` is served by no robot")


def _route_order(lc: LoadedCell, robots: list[CellRobot]) -> list[int]:
    """Robot indices in route order; each robot's machines must be consecutive."""
    route = lc.cell.route
    owner = [next(i for i, r in enumerate(robots) if m in r.serves) for m in route]
    order: list[int] = []
    for k, i in enumerate(owner):
        if order and order[-1] == i:
            continue
        if i in order:
            who = ", ".join(f"{m} by {robots[o].id}" for m, o in zip(route, owner, strict=True))
            raise lc.error(
                f"route[{k}]",
                f"the route leaves robot {robots[i].id}'s group and comes back ({who}); "
                "each robot serves consecutive machines of the route",
            )
        order.append(i)
    first, last = robots[order[0]], robots[order[-1]]
    for key, r, i in (("input", first, order[0]), ("output", last, order[-1])):
        eid = getattr(lc.cell, key)
        if eid not in r.serves:
            where = "first" if key == "input" else "last"
            raise lc.error(
                f"robots[{i}].serves",
                f"the {where} robot along the route, {r.id}, must serve the cell's {key} `{eid}`",
            )
    return order


def _transfers(
    lc: LoadedCell, robots: list[CellRobot], order: list[int], eq: dict[str, Equipment]
) -> list[str]:
    """The transfer position between each pair of consecutive stations."""
    out = []
    for a, b in zip(order, order[1:], strict=False):
        ra, rb = robots[a], robots[b]
        shared = [e for e in rb.serves if e in ra.serves]
        wrong = [e for e in shared if eq[e].kind != "transfer_table"]
        if wrong:
            raise lc.error(
                f"robots[{b}].serves",
                f"`{wrong[0]}` ({eq[wrong[0]].kind}) is in the groups of {ra.id} and {rb.id}; "
                "robots share only transfer positions (kind transfer_table)",
            )
        if len(shared) != 1:
            what = "no" if not shared else f"{len(shared)} ({', '.join(shared)})"
            raise lc.error(
                f"robots[{b}].serves",
                f"robots {ra.id} and {rb.id} are consecutive along the route and share {what} "
                "transfer positions; they must share exactly one (equipment of kind transfer_table "
                "in both `serves` lists)",
            )
        out.append(shared[0])
    neighbours = {frozenset(p) for p in zip(order, order[1:], strict=False)}
    for i, r in enumerate(robots):
        for j, s in enumerate(robots):
            if j <= i or frozenset((i, j)) in neighbours:
                continue
            both = [e for e in s.serves if e in r.serves]
            if both:
                raise lc.error(
                    f"robots[{j}].serves",
                    f"`{both[0]}` is in the groups of {r.id} and {s.id}, which are not neighbours "
                    "along the route; only consecutive robots share a transfer position",
                )
    return out


def _station_cell(c: Cell, r: CellRobot, take: str | None, put: str | None) -> Cell:
    spec = RobotSpec(**{k: getattr(r, k) for k in RobotSpec.model_fields})
    return Cell(
        name=f"{c.name} — robot {r.id}",
        description=c.description,
        units=c.units,
        robot=spec,
        grippers=r.grippers or c.grippers,
        part=c.part,
        equipment=[e for e in c.equipment if e.id in r.serves],
        route=[m for m in c.route if m in r.serves],
        input=take or c.input,
        output=put or c.output,
        storage=[s for s in c.storage if s in r.serves],
        obstacles=c.obstacles,
        floor=c.floor,
        scene=r.scene or c.scene,
        order=r.order,
        motion=c.motion,
        criterion=c.criterion,
        cycles_shown=c.cycles_shown,
    )


def _remap(
    lc: LoadedCell, i: int, r: CellRobot, sub: Cell, take: str | None, put: str | None
) -> Callable[[str], str]:
    """Station field path → the file's field path."""
    eq_index = {e.id: k for k, e in enumerate(lc.cell.equipment)}
    route_index = {m: k for k, m in enumerate(lc.cell.route)}
    own = {"grippers": r.grippers, "scene": r.scene, "order": r.order}

    def remap(path: str) -> str:
        m = re.match(r"([a-z_]+)(?:\[(\d+)\])?(.*)", path)
        if m is None:
            return path
        head, idx, rest = m.group(1), m.group(2), m.group(3)
        if head == "robot":
            return f"robots[{i}]{path[5:]}"
        if head in own and own[head] is not None:
            return f"robots[{i}].{path}"
        if head == "equipment" and idx is not None:
            return f"equipment[{eq_index[sub.equipment[int(idx)].id]}]{rest}"
        if head == "route" and idx is not None:
            return f"route[{route_index[sub.route[int(idx)]]}]{rest}"
        if (head == "input" and take) or (head == "output" and put):
            return f"robots[{i}].serves"
        if head == "storage":
            return "storage"
        return path

    return remap


__all__ = ["Station", "split_stations"]
