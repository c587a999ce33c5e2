"""The 3D scene of a robot or of a planned cell, as data the viewer page draws.

A scene is a JSON-able dict (built here, drawn by ``viewer.js`` with Meshcat's three.js
viewer, see ``docs/view.md``)::

    {"title": str,
     "objects": [{"path": "/cell/…", "object": three.js object JSON}],   # Meshcat `set_object`
     "robots": [{"id", "chain": chain_dict(robot), "links": [[path, …] per frame 0 … n+1]}],
     "labels": [{"text", "xyz": [x, y, z], "kind"}],                      # cell frame, m
     "tracks": {robot id: [{"start", "end", "move", "t": [s], "q": [[rad|m]]}]},
     "rest":   {robot id: [q]},                                           # shown before the first move
     "duration": s, "events": [{"robot", "time", "xyz", "text"}]}

Robot geometry follows the chain (the textbook's pair table, §5.1, drawn as in
:mod:`robocell.plot.robot`): a cylinder along every joint axis (z of frame i−1 after
``pre_i``, the axis frame) and links as capsules along the DH offsets — from the axis
frame's origin along its z by the link's offset d, then to the next joint's origin (the
common normal a). Everything attached to frame i moves with world_from_frame_i, which the
page recomputes from the joint values at every time (module :mod:`robocell.view.chain`).

Time: the cycle is played as the Gantt chart shows it (``timing.gantt``): each robot row's
moving segment with step k plays move k's samples from its start; between moves the robot
holds the pose the last move ended in (the operations at the equipment happen at rest).
"""

from __future__ import annotations

import re
import uuid as _uuid
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from robocell.view.chain import chain_dict

Array = np.ndarray

#: Colours (0xRRGGBB) of the scene; loaded/empty as the report's plan view.
LOADED = 0xE8590C
EMPTY = 0x1971C2
ROBOT = 0xF08C00
JOINT = 0x343A40
BODY = 0xADB5BD
FLOOR = 0xDEE2E6
HIT = 0xE03131
POINT_NAMES = {"A_H": "A_Н", "A_Y": "A_У", "A_P": "A_П", "A_K": "A_К"}


# ---------------------------------------------------------------------------- three.js JSON


def _col_major(T: Array) -> list[float]:
    """A 4×4 pose as three.js's column-major element list."""
    return [float(x) for x in np.asarray(T, dtype=float).T.reshape(-1)]


def _uid() -> str:
    return str(_uuid.uuid4())


def _mesh(geometry: dict[str, Any], colour: int, T: Array, opacity: float = 1.0) -> dict[str, Any]:
    """A three.js ``Mesh`` (ObjectLoader JSON, format 4.5) with a Lambert material."""
    g, m = _uid(), _uid()
    mat: dict[str, Any] = {"uuid": m, "type": "MeshLambertMaterial", "color": colour}
    if opacity < 1.0:
        mat.update({"transparent": True, "opacity": opacity, "depthWrite": False})
    return {
        "metadata": {"version": 4.5, "type": "Object"},
        "geometries": [{"uuid": g, **geometry}],
        "materials": [mat],
        "object": {"uuid": _uid(), "type": "Mesh", "geometry": g, "material": m, "matrix": _col_major(T)},
    }


def _line(points: Array, colour: int, kind: str = "Line") -> dict[str, Any]:
    g, m = _uid(), _uid()
    return {
        "metadata": {"version": 4.5, "type": "Object"},
        "geometries": [
            {
                "uuid": g,
                "type": "BufferGeometry",
                "data": {
                    "attributes": {
                        "position": {
                            "itemSize": 3,
                            "type": "Float32Array",
                            "array": [round(float(x), 6) for x in np.asarray(points).reshape(-1)],
                            "normalized": False,
                        }
                    }
                },
            }
        ],
        "materials": [{"uuid": m, "type": "LineBasicMaterial", "color": colour, "linewidth": 2}],
        "object": {
            "uuid": _uid(),
            "type": kind,
            "geometry": g,
            "material": m,
            "matrix": _col_major(np.eye(4)),
        },
    }


def _frame_between(a: Array, b: Array) -> tuple[Array, float]:
    """A pose whose origin is the midpoint of a–b and whose Y axis points from a to b
    (three.js cylinders stand along Y), and the distance |b − a|."""
    d = np.asarray(b, float) - np.asarray(a, float)
    L = float(np.linalg.norm(d))
    T = np.eye(4)
    T[:3, 3] = (np.asarray(a, float) + np.asarray(b, float)) / 2
    if L < 1e-12:
        return T, 0.0
    y = d / L
    helper = np.array([1.0, 0.0, 0.0]) if abs(y[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    x = np.cross(y, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    T[:3, :3] = np.column_stack([x, y, z])
    return T, L


def cylinder(a: Any, b: Any, radius: float, colour: int, opacity: float = 1.0) -> dict[str, Any] | None:
    """A cylinder from point a to point b (in its parent's frame), or None if a = b."""
    T, L = _frame_between(np.asarray(a), np.asarray(b))
    if L < 1e-9:
        return None
    geo = {
        "type": "CylinderGeometry",
        "radiusTop": radius,
        "radiusBottom": radius,
        "height": L,
        "radialSegments": 20,
    }
    return _mesh(geo, colour, T, opacity)


def sphere(c: Any, radius: float, colour: int, opacity: float = 1.0) -> dict[str, Any]:
    T = np.eye(4)
    T[:3, 3] = np.asarray(c, float)
    geo = {"type": "SphereGeometry", "radius": radius, "widthSegments": 16, "heightSegments": 12}
    return _mesh(geo, colour, T, opacity)


def box(lo: Any, hi: Any, colour: int, pose: Array | None = None, opacity: float = 1.0) -> dict[str, Any]:
    """An axis-aligned box [lo, hi] in the frame ``pose`` (identity: the parent's frame)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    T = np.eye(4)
    T[:3, 3] = (lo + hi) / 2
    if pose is not None:
        T = np.asarray(pose, float) @ T
    size = np.maximum(hi - lo, 1e-4)
    geo = {"type": "BoxGeometry", "width": size[0], "height": size[1], "depth": size[2]}
    return _mesh(geo, colour, T, opacity)


def capsule(a: Any, b: Any, radius: float, colour: int) -> list[dict[str, Any]]:
    """A capsule a–b: a cylinder and a sphere at each end (three.js r132 has no capsule)."""
    out = [sphere(a, radius, colour), sphere(b, radius, colour)]
    c = cylinder(a, b, radius, colour)
    return ([c] if c else []) + out


# ---------------------------------------------------------------------------- the robot


def link_size(chain: Mapping[str, Any]) -> float:
    """A drawing radius (m) for the arm's links: 4 % of the chain's total offset length,
    kept within 12 … 60 mm."""
    total = sum(float(np.linalg.norm(np.asarray(p)[:3, 3])) for p in chain["post"] + chain["pre"])
    return float(min(max(0.04 * total, 0.012), 0.06))


def robot_geometry(chain: Mapping[str, Any], colour: int = ROBOT) -> list[list[dict[str, Any]]]:
    """Three.js objects attached to each frame 0 … n and to the tool (index n+1), in that
    frame's coordinates (module docstring)."""
    n = int(chain["n"])
    r = link_size(chain)
    frames: list[list[dict[str, Any]]] = [[] for _ in range(n + 2)]
    # Frame 0 (the base): a pedestal up to the first joint's axis frame, and that axis.
    pre0 = np.asarray(chain["pre"][0]) if n else np.eye(4)
    frames[0] += [box([-1.6 * r, -1.6 * r, 0.0], [1.6 * r, 1.6 * r, 0.6 * r], JOINT)]
    frames[0] += _offset_link(np.eye(4), pre0, r, colour)
    for i in range(n):
        # Frame i+1 moves with joint i+1: its axis frame is (post_{i+1})⁻¹ in it.
        post = np.asarray(chain["post"][i])
        axis_in_frame = np.linalg.inv(post)
        ax_origin, ax_z = axis_in_frame[:3, 3], axis_in_frame[:3, 2]
        c = cylinder(ax_origin - ax_z * 1.3 * r, ax_origin + ax_z * 1.3 * r, 1.15 * r, JOINT)
        if c:
            frames[i + 1].append(c)
        # The link from this joint's axis to the next joint's axis frame (or the flange).
        nxt = np.asarray(chain["pre"][i + 1]) if i + 1 < n else np.eye(4)
        frames[i + 1] += _offset_link(axis_in_frame, nxt, 0.85 * r, colour)
    # The tool: a gripper body from the flange to the tool centre, and two jaws.
    tool = np.asarray(chain["tool"])
    tip = tool[:3, 3]
    frames[n + 1] += [sphere([0, 0, 0], 0.5 * r, 0x495057)]
    tool_in_tool = np.linalg.inv(tool)
    flange = tool_in_tool[:3, 3]
    c = cylinder(flange, [0.0, 0.0, 0.0], 0.45 * r, 0x495057)
    if c and float(np.linalg.norm(tip)) > 1e-6:
        frames[n + 1].append(c)
    frames[n + 1] += [
        box([-0.9 * r, -0.25 * r, -0.2 * r], [-0.5 * r, 0.25 * r, 0.9 * r], 0x495057),
        box([0.5 * r, -0.25 * r, -0.2 * r], [0.9 * r, 0.25 * r, 0.9 * r], 0x495057),
    ]
    return frames


def _offset_link(start: Array, end: Array, r: float, colour: int) -> list[dict[str, Any]]:
    """Capsules from ``start``'s origin along its z to the foot of ``end``'s origin, then
    to ``end``'s origin (the DH offsets d along z, then a along the common normal)."""
    o, z = start[:3, 3], start[:3, 2]
    p = end[:3, 3]
    d = float((p - o) @ z)
    foot = o + d * z
    out: list[dict[str, Any]] = []
    if abs(d) > 1e-6:
        out += capsule(o, foot, r, colour)
    if float(np.linalg.norm(p - foot)) > 1e-6:
        out += capsule(foot, p, r, colour)
    return out


# ---------------------------------------------------------------------------- scenes


def _robot_entry(
    rid: str, chain: Mapping[str, Any], visuals: Sequence[Sequence[dict[str, Any]]] | None = None
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    geo = robot_geometry(chain)
    if visuals is not None:  # the URDF's own visuals on frames 0 … n; the gripper stays
        geo = [list(v) for v in visuals] + [geo[-1]]
    prefix = f"/robots/{rid or 'robot'}"
    links, objects = [], []
    for k, objs in enumerate(geo):
        path = f"{prefix}/frame_{k}" if k <= int(chain["n"]) else f"{prefix}/tool"
        links.append(path)
        for j, o in enumerate(objs):
            objects.append({"path": f"{path}/g{j}", "object": o})
    return {"id": rid, "chain": dict(chain), "links": links}, objects


def robot_scene(robot: Any, q: Any = None, title: str | None = None, urdf: Any = None) -> dict[str, Any]:
    """The scene of one robot standing at ``q`` (rad / m; default zeros) on the floor
    (module docstring). With ``urdf`` (the path of the URDF the robot was loaded from)
    the links are drawn from its visuals — meshes (STL, Collada), boxes, cylinders,
    spheres — instead of the capsules (:mod:`robocell.view.urdf_meshes`); what could not be
    drawn is listed under ``"skipped"``."""
    chain = chain_dict(robot)
    q0 = np.zeros(robot.n) if q is None else np.asarray(q, dtype=float)
    if q0.shape != (robot.n,):
        from robocell.errors import InputError

        raise InputError(f"q has {q0.size} values, {robot.name} has {robot.n} joints")
    skipped: list[str] = []
    visuals = None
    if urdf is not None:
        from robocell.view.urdf_meshes import urdf_visuals

        uv = urdf_visuals(urdf, robot.n, robot.joint_names)
        visuals, skipped = uv.frames, uv.skipped
    entry, objects = _robot_entry("robot", chain, visuals)
    # The extent: the frames at q, and the base ± the offsets' total length.
    frames = robot.fkine_all(q0)[:, :3, 3]
    reach = link_size(chain) / 0.04
    b = np.asarray(chain["base"])[:3, 3]
    lo = np.minimum(frames.min(axis=0), b - [0.6 * reach, 0.6 * reach, 0.0])
    hi = np.maximum(frames.max(axis=0), b + [0.6 * reach, 0.6 * reach, 0.6 * reach])
    floor = [lo[0] - 0.2, lo[1] - 0.2, min(lo[2], 0.0) - 0.004], [hi[0] + 0.2, hi[1] + 0.2, min(lo[2], 0.0)]
    objects.insert(0, {"path": "/cell/floor", "object": box(*floor, FLOOR)})
    return {
        "title": title or f"{robot.name}",
        "objects": objects,
        "robots": [entry],
        "labels": [],
        "tracks": {"robot": []},
        "rest": {"robot": q0.tolist()},
        "duration": 0.0,
        "events": [],
        "extent": [lo.tolist(), hi.tolist()],
        "skipped": skipped,
    }


def _arr(x: Any, ndim: int) -> Array | None:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None
    return a if a.ndim == ndim and a.size else None


def _axes(T: Array, length: float, r: float) -> list[dict[str, Any]]:
    o = T[:3, 3]
    out = []
    for k, c in ((0, 0xE03131), (1, 0x2F9E44), (2, 0x1971C2)):
        cyl = cylinder(o, o + T[:3, k] * length, r, c)
        if cyl:
            out.append(cyl)
    return out


_COLLISION = re.compile(r"at t = ([-+0-9.eE]+) s \(point \[([^\]]+)\] mm\)")


def move_number(moves: Sequence[Mapping[str, Any]]) -> dict[tuple[str, Any], int]:
    """(robot id, move index) → the move's number 1 … n as the report's summary counts
    the moves (in the order of the result's ``moves`` list)."""
    return {(str(m.get("robot") or ""), m.get("index")): k + 1 for k, m in enumerate(moves)}


def cell_scene(result: Mapping[str, Any]) -> dict[str, Any]:
    """The scene of a planned cell from its result dict (``CellResult.to_dict()``, schema
    in ``docs/cell.md``): robots from ``layout.robot(s).chain``, equipment frames, part
    and approach points, obstacle boxes, the floor, every move's tool path (orange with a
    part, blue empty) with its number, and the cycle's tracks from ``timing.gantt``.

    A robot without ``chain`` (a result written before the viewer existed) is left out;
    everything else is still drawn."""
    layout = result.get("layout") or {}
    moves = [m for m in result.get("moves") or [] if isinstance(m, Mapping)]
    robots_in = list(layout.get("robots") or ([layout["robot"]] if layout.get("robot") else []))
    objects: list[dict[str, Any]] = []
    labels: list[dict[str, Any]] = []
    robots: list[dict[str, Any]] = []
    size = 0.05
    for rb in robots_in:
        chain = rb.get("chain")
        if not chain:
            continue
        rid = str(rb.get("id") or "")
        visuals = rb.get("visuals")  # a URDF robot's own visuals (robocell.view.urdf_meshes)
        entry, objs = _robot_entry(rid, chain, visuals if isinstance(visuals, list) else None)
        robots.append(entry)
        objects += objs
        size = max(size, link_size(chain))
        base = np.asarray(chain["base"], float)
        labels.append(
            {"text": rid or str(rb.get("name") or "robot"), "xyz": base[:3, 3].tolist(), "kind": "robot"}
        )

    # Extent of the cell: equipment, robots, paths.
    pts: list[Array] = []
    for e in layout.get("equipment") or []:
        F = _arr(e.get("frame"), 2)
        if F is None or F.shape != (4, 4):
            continue
        eid = str(e.get("id", "?"))
        objects += [
            {"path": f"/cell/equipment/{eid}/axis{k}", "object": o}
            for k, o in enumerate(_axes(F, 2.5 * size, 0.12 * size))
        ]
        labels.append({"text": eid, "xyz": F[:3, 3].tolist(), "kind": "equipment"})
        pts.append(F[:3, 3])
        p = _arr(e.get("point"), 1)
        if p is not None and p.size == 3:
            objects.append(
                {"path": f"/cell/equipment/{eid}/point", "object": sphere(p, 0.35 * size, 0x212529)}
            )
            pts.append(p)
            if not layout.get("obstacles"):
                # No bodies in the cell file: a stand under the part point shows where the
                # equipment is (translucent; not an obstacle the planner checked).
                lo = np.array([p[0] - 2 * size, p[1] - 2 * size, 0.0])
                hi = np.array([p[0] + 2 * size, p[1] + 2 * size, max(p[2] - 0.6 * size, 0.01)])
                objects.append(
                    {"path": f"/cell/equipment/{eid}/stand", "object": box(lo, hi, BODY, opacity=0.45)}
                )
        a = _arr(e.get("approach"), 1)
        if a is not None and a.size == 3:
            objects.append(
                {"path": f"/cell/equipment/{eid}/approach", "object": sphere(a, 0.25 * size, 0xFFFFFF, 0.9)}
            )
    for k, ob in enumerate(layout.get("obstacles") or []):
        ring = _arr(ob.get("footprint"), 2)
        z = _arr(ob.get("z"), 1)
        if ring is None or ring.shape != (4, 2) or z is None or z.size != 2:
            continue
        # The footprint is the bottom face in order around it, (lo, lo) → (lo, hi) → (hi, hi)
        # → (hi, lo) of the box's own x, y: a box in its own (right-handed) frame.
        ex = ring[3] - ring[0]
        ey = ring[1] - ring[0]
        T = np.eye(4)
        lx, ly = float(np.linalg.norm(ex)), float(np.linalg.norm(ey))
        if lx < 1e-9 or ly < 1e-9:
            continue
        T[:2, 0], T[:2, 1] = ex / lx, ey / ly
        T[:3, 2] = np.cross(T[:3, 0], T[:3, 1])
        T[:2, 3], T[2, 3] = ring[0], z[0]
        objects.append(
            {"path": f"/cell/obstacles/o{k}", "object": box([0, 0, 0], [lx, ly, z[1] - z[0]], BODY, T, 0.4)}
        )
        labels.append(
            {
                "text": str(ob.get("name", "obstacle")),
                "xyz": [*(ring.mean(axis=0)), float(z[1])],
                "kind": "obstacle",
            }
        )
        pts += [np.array([*ring.min(axis=0), z[0]]), np.array([*ring.max(axis=0), z[1]])]

    numbers = move_number(moves)
    named: set[tuple[str, str]] = set()
    events: list[dict[str, Any]] = []
    for m in moves:
        rid = str(m.get("robot") or "")
        num = numbers[(rid, m.get("index"))]
        xyz = _arr((m.get("samples") or {}).get("tool_xyz"), 2)
        if xyz is not None and xyz.shape[1] == 3:
            objects.append(
                {
                    "path": f"/cell/paths/{rid or 'robot'}/move_{num}",
                    "object": _line(xyz, LOADED if m.get("loaded") else EMPTY),
                }
            )
            labels.append(
                {
                    "text": str(num),
                    "xyz": xyz[len(xyz) // 2].tolist(),
                    "kind": "loaded" if m.get("loaded") else "empty",
                }
            )
            pts += [xyz.min(axis=0), xyz.max(axis=0)]
        for p in m.get("points") or []:
            name, eq = str(p.get("name", "")), str(p.get("equipment", ""))
            x = _arr(p.get("xyz"), 1)
            if x is None or x.size != 3 or (name, eq) in named:
                continue
            named.add((name, eq))
            labels.append({"text": f"{POINT_NAMES.get(name, name)} {eq}", "xyz": x.tolist(), "kind": "point"})
        for v in m.get("violations") or []:
            hit = _COLLISION.search(str(v))
            if hit:
                try:
                    at = float(hit.group(1))
                    where = [float(c) / 1000.0 for c in hit.group(2).split(",")]
                except ValueError:
                    continue
                events.append({"robot": rid, "move": num, "at": at, "xyz": where, "text": str(v)})
                objects.append(
                    {"path": f"/cell/events/e{len(events)}", "object": sphere(where, 0.8 * size, HIT, 0.5)}
                )

    if pts:
        P = np.vstack(pts)
        lo, hi = P.min(axis=0), P.max(axis=0)
    else:
        lo, hi = np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 1.0])
    for rb in robots:
        b = np.asarray(rb["chain"]["base"])[:3, 3]
        lo, hi = np.minimum(lo, b - 0.3), np.maximum(hi, b + 0.3)
    pad = 0.15 * float(max(hi[0] - lo[0], hi[1] - lo[1], 0.5))
    floor_z = min(0.0, float(lo[2]))
    objects.insert(
        0,
        {
            "path": "/cell/floor",
            "object": box(
                [lo[0] - pad, lo[1] - pad, floor_z - 0.004], [hi[0] + pad, hi[1] + pad, floor_z], FLOOR
            ),
        },
    )

    tracks, rest, duration = _tracks(result, moves, robots, numbers)
    for ev in events:
        start = next(
            (s["start"] for s in tracks.get(ev["robot"] or "robot", []) if s["move"] == ev["move"]), None
        )
        ev["time"] = None if start is None else start + ev["at"]
    cell = result.get("cell") or {}
    return {
        "title": str(cell.get("name") or "robotic cell"),
        "objects": objects,
        "robots": robots,
        "labels": labels,
        "tracks": tracks,
        "rest": rest,
        "duration": duration,
        "events": events,
        "extent": [lo.tolist(), hi.tolist()],
    }


def _tracks(
    result: Mapping[str, Any],
    moves: Sequence[Mapping[str, Any]],
    robots: Sequence[Mapping[str, Any]],
    numbers: Mapping[tuple[str, Any], int],
) -> tuple[dict[str, list[dict[str, Any]]], dict[str, list[float]], float]:
    """Each robot's moves placed on the Gantt chart's time axis (module docstring); a
    cell without a Gantt chart plays its moves back to back."""
    gantt = [g for g in (result.get("timing") or {}).get("gantt") or [] if isinstance(g, Mapping)]
    by_key = {(str(m.get("robot") or ""), m.get("index")): m for m in moves}
    tracks: dict[str, list[dict[str, Any]]] = {}
    rest: dict[str, list[float]] = {}
    duration = 0.0
    for rb in robots:
        rid = str(rb["id"] or "")
        key = rid or "robot"
        resource = f"robot {rid}" if rid else "robot"
        segs: list[dict[str, Any]] = []
        rows = [
            g
            for g in gantt
            if str(g.get("resource")) == resource and str(g.get("kind", "")).startswith("moving")
        ]
        if not rows and not gantt:  # back to back
            t = 0.0
            rows = []
            for m in moves:
                ts = (m.get("samples") or {}).get("t") or [0.0]
                d = float(m.get("duration") or ts[-1] or 0.0)
                if str(m.get("robot") or "") == rid and d > 0:
                    rows.append({"start": t, "end": t + d, "step": m.get("index")})
                    t += d
        for g in rows:
            found = by_key.get((rid, g.get("step")))
            if found is None:
                continue
            m = found
            s = m.get("samples")
            if not s or not s.get("t") or not s.get("q"):
                continue
            try:
                start, end = float(g["start"]), float(g["end"])
            except (KeyError, TypeError, ValueError):
                continue
            segs.append(
                {
                    "start": start,
                    "end": end,
                    "move": numbers[(rid, m.get("index"))],
                    "t": [float(x) for x in s["t"]],
                    "q": [[float(v) for v in row] for row in s["q"]],
                }
            )
            duration = max(duration, end)
        segs.sort(key=lambda x: x["start"])
        tracks[key] = segs
        if segs:
            rest[key] = list(segs[0]["q"][0])
        else:
            first = next((m for m in moves if str(m.get("robot") or "") == rid and m.get("points")), None)
            q = first["points"][0].get("q") if first else None
            rest[key] = [float(v) for v in q] if q else [0.0] * int(rb["chain"]["n"])
    for g in gantt:
        try:
            duration = max(duration, float(g["end"]))
        except (KeyError, TypeError, ValueError):
            pass
    return tracks, rest, duration


def pose_at(scene: Mapping[str, Any], robot: str, t: float) -> Array:
    """The joint values (rad / m) the page shows for ``robot`` at time ``t`` — the same
    rule as ``viewer.js`` (``qAt``): inside a move, linear interpolation between its two
    samples around t − start; between moves, the last move's end; before the first, its
    start."""
    segs = scene["tracks"].get(robot) or []
    q = np.asarray(scene["rest"][robot], float)
    for s in segs:
        if t < s["start"]:
            break
        tt = np.asarray(s["t"])
        Q = np.asarray(s["q"])
        local = t - s["start"]
        if local >= tt[-1]:
            q = Q[-1]
            continue
        k = int(np.searchsorted(tt, local, side="right")) - 1
        k = max(0, min(k, len(tt) - 2))
        w = (local - tt[k]) / (tt[k + 1] - tt[k]) if tt[k + 1] > tt[k] else 0.0
        return Q[k] + w * (Q[k + 1] - Q[k])
    return q


__all__ = ["cell_scene", "robot_scene", "robot_geometry", "pose_at", "move_number"]
