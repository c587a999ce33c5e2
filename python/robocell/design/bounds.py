"""Cheap tests of a candidate before its full plan (robocell.design.search).

Each one is a necessary condition, so a candidate it rejects could not have worked:

* **reach from geometry** — every part point and departure/approach point of the cycle
  must lie within the arm's reach of the base. The reach used is an *upper* bound: the
  sum over the chain of the largest distance between consecutive frame origins as each
  joint turns (``link_transform`` sampled over a full turn of that joint, + 0.1 %), plus
  the tool offset. (robocell.cell.planner.robot_reach is a sampled *lower* bound of the
  reach and would reject reachable layouts.)
* **footprints** — the equipment bodies (``equipment[].obstacles``) of two machines must
  not overlap (seen from above, and in height), and the robot base must not stand inside
  one (separating-axis test of convex polygons).
* **regions** — a ``polygon`` of the ``design:`` block: the robot base (or the
  equipment's frame origin) must stand inside it (the search draws inside its bounding
  box; the distance outside ranks the misses). A ``two_grippers`` scene needs a gripper
  set of two.
* **the operator's side** (§14.7) — ``design.equipment[].operator_side`` keeps that side
  of the equipment free: the robot base must not stand in the half plane beyond it.
* **travel-time lower bound** — a move passes through its four characteristic points
  A_H, A_Y, A_П, A_K (§12.2), so its tool path is at least the polyline through them;
  the tool's speed is at most Σ_i q̇_max,i · ρ_i (ρ_i the largest distance of the tool
  from joint i's axis, bounded like the reach; q̇_max,i for a prismatic joint). The
  robot's circuit is at least Σ (move bounds) + the gripper times, and each machine's
  circuit at least its processing time plus its load and unload (timed Petri net of
  docs/cell.md: the cycle time is the maximum circuit mean). A candidate whose bound is
  not below the best cycle time found so far cannot be better and is not planned.

In a cell with several robots (``robots:``) each robot is tested with the points of its
own station (robocell.cell.stations: the equipment it serves), its own arm and the
operator's sides of the equipment it serves; the footprints are the whole cell's (no
two bodies overlap, no robot base stands inside any body); the cycle-time bound is the
largest station's, since the cell's cycle is at least each station's own (the stations
are joined by buffers at the transfer positions, robocell.cell.linked). A rejection
names the robot.

Units: SI (m, s).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from robocell.cell.description import LoadedCell
from robocell.cell.geometry import direction, frame_pose, length_scale, station_points
from robocell.cell.planner import cell_robot, drive_limits
from robocell.cell.scenes import Move, Operation, service_cycle


@dataclass
class ArmBounds:
    """Reach and speed bounds of one arm, in its own base frame (SI)."""

    #: Upper bound of the distance of the tool centre from the base origin (m).
    reach: float
    #: Upper bound of the tool centre's speed (m/s) within the cell's velocity limits.
    tool_speed: float


def arm_bounds(lc: LoadedCell) -> ArmBounds:
    """The reach and tool-speed upper bounds of the cell's robot (base pose irrelevant)."""
    robot = cell_robot(lc)
    vmax, _, _, _, _ = drive_limits(lc, robot)
    n = robot.n
    lim = np.where(np.isfinite(robot.qlim), robot.qlim, np.array([-np.pi, np.pi]))
    q0 = np.zeros(n)
    seg = np.zeros(n)
    angles = np.linspace(-np.pi, np.pi, 721)
    for i in range(n):  # frame i → frame i+1 depends on q_{i+1} only (index i here)
        if robot.prismatic[i]:
            q = np.zeros(n)
            best = 0.0
            for v in (lim[i, 0], lim[i, 1], 0.0):
                q[i] = v
                best = max(best, float(np.linalg.norm(robot.link_transform(q, i, i + 1)[:3, 3])))
            seg[i] = best
        else:
            best = 0.0
            q = np.zeros(n)
            for a in angles:
                q[i] = a
                best = max(best, float(np.linalg.norm(robot.link_transform(q, i, i + 1)[:3, 3])))
            seg[i] = best
    tool = float(np.linalg.norm(robot.tool[:3, 3]))
    margin = 1.001
    reach = (float(seg.sum()) + tool) * margin
    # ρ_i: distance from a point of joint i's axis to the tool ≤ |axis point − o_i| + Σ_{k≥i} seg_k + tool
    axes = robot.joint_frames(q0)
    frames = robot.fkine_all(q0)
    speed = 0.0
    for i in range(n):
        if robot.prismatic[i]:
            speed += float(vmax[i])
            continue
        off = float(np.linalg.norm(frames[i + 1][:3, 3] - axes[i][:3, 3]))
        rho = (off + float(seg[i + 1 :].sum()) + tool) * margin
        speed += float(vmax[i]) * rho
    return ArmBounds(reach, speed)


@dataclass
class Screening:
    """What the cheap tests found: ``feasible`` False with the ``reasons`` (sentences), and
    ``violation`` how far outside (m; ranks infeasible candidates for the optimiser);
    ``cycle_lower_bound`` (s) when feasible."""

    feasible: bool
    reasons: list[str] = field(default_factory=list)
    violation: float = 0.0
    cycle_lower_bound: float = 0.0


def _polygon(box: object) -> tuple[np.ndarray, tuple[float, float]]:
    lo, hi, pose = box.lo, box.hi, box.pose  # type: ignore[attr-defined]
    c = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    w = c @ pose[:3, :3].T + pose[:3, 3]
    ring = w[[0, 2, 6, 4], :2]
    return ring, (float(w[:, 2].min()), float(w[:, 2].max()))


def _separated(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test of two convex polygons (k, 2) — True when they do not overlap
    (touching counts as apart)."""
    for poly in (a, b):
        for k in range(len(poly)):
            e = poly[(k + 1) % len(poly)] - poly[k]
            nrm = np.array([-e[1], e[0]])
            pa, pb = a @ nrm, b @ nrm
            if pa.max() <= pb.min() + 1e-12 or pb.max() <= pa.min() + 1e-12:
                return True
    return False


def _inside(poly: np.ndarray, p: np.ndarray) -> bool:
    s = []
    for k in range(len(poly)):
        e, d = poly[(k + 1) % len(poly)] - poly[k], p - poly[k]
        s.append(float(e[0] * d[1] - e[1] * d[0]))
    return all(x > 0 for x in s) or all(x < 0 for x in s)


def outside_distance(poly: np.ndarray, p: np.ndarray) -> float:
    """0 when the point ``p`` (2,) lies in the simple polygon ``poly`` (k, 2) (on its edge
    counts as inside), else its distance to the polygon's boundary (same units)."""
    a, b = poly, np.roll(poly, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    dist = float(np.linalg.norm(a + t[:, None] * ab - p, axis=1).min())
    if dist <= 1e-12:
        return 0.0
    # even-odd rule: a ray to +x crosses the boundary an odd number of times from inside
    up = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x = a[:, 0] + (p[1] - a[:, 1]) * ab[:, 0] / ab[:, 1]
    return 0.0 if int(np.count_nonzero(up & (x > p[0]))) % 2 == 1 else dist


@dataclass
class RobotScreen:
    """One robot as the cheap tests see it: ``loaded`` its one-robot cell (a station of a
    several-robot cell, robocell.cell.stations), ``arm`` its bounds, ``scene`` the scene it
    runs, ``region`` the polygon its base must stand in (file length units), ``sides``
    the operator's sides of the equipment it serves, ``name`` how messages name it
    (``""`` in a one-robot cell, else its id)."""

    loaded: LoadedCell
    arm: ArmBounds
    scene: str
    region: list[tuple[float, float]] | None = None
    sides: Mapping[str, str] = field(default_factory=dict)
    name: str = ""

    @property
    def base_words(self) -> str:
        return f"the base of robot {self.name}" if self.name else "the robot base"


def screen(
    lc: LoadedCell,
    arm: ArmBounds,
    operator_sides: Mapping[str, str],
    scene: str,
    regions: Mapping[str, list[tuple[float, float]]] | None = None,
) -> Screening:
    """Run the cheap tests on a one-robot candidate cell (module docstring); ``regions``:
    the polygons (file length units) the robot base (``"base"``) or an equipment's frame
    origin (its id) must stand in."""
    regions = dict(regions or {})
    base = regions.pop("base", None)
    return screen_robots(lc, [RobotScreen(lc, arm, scene, base, operator_sides)], regions)


def screen_robots(
    lc: LoadedCell,
    robots: list[RobotScreen],
    regions: Mapping[str, list[tuple[float, float]]] | None = None,
) -> Screening:
    """Run the cheap tests on a candidate cell with one or several robots: each robot
    with the points of the equipment it serves (reach, operator's sides, its region, its
    cycle bound), the whole cell's footprints (no two bodies overlap, no robot base
    inside a body); ``regions``: the polygons equipment frame origins must stand in.
    The cycle-time bound is the largest robot's bound: the cycle of a several-robot
    cell is at least every station's own (robocell.cell.linked)."""
    c = lc.cell
    ls = length_scale(c.units)
    reasons: list[str] = []
    violation = 0.0
    for eid, poly in (regions or {}).items():
        d = outside_distance(
            np.asarray(poly, dtype=float) * ls, frame_pose(lc.equipment(eid).frame, c.units)[:2, 3]
        )
        if d > 0:
            reasons.append(f"{eid} stands {d / ls:.0f} {c.units.length} outside its region (design polygon)")
            violation += d
    bounds = []
    for r in robots:
        why, v, bound = _screen_robot(r, ls)
        reasons += why
        violation += v
        bounds.append(bound)
    why, v = _footprints(lc, [(r.base_words, _base_origin(r)) for r in robots])
    reasons += why
    violation += v
    if reasons:
        return Screening(False, reasons, violation)
    return Screening(True, [], 0.0, max(bounds))


def _base_origin(r: RobotScreen) -> np.ndarray:
    c = r.loaded.cell
    return frame_pose(c.the_robot.base, c.units)[:3, 3]


def _screen_robot(r: RobotScreen, ls: float) -> tuple[list[str], float, float]:
    """One robot's tests: its region, its gripper set, the reach of the points it
    serves, the operator's sides; its reasons, violation (m) and cycle bound (s)."""
    lc, c = r.loaded, r.loaded.cell
    o = _base_origin(r)
    unit = c.units.length
    reasons: list[str] = []
    violation = 0.0
    if r.region is not None:
        d = outside_distance(np.asarray(r.region, dtype=float) * ls, o[:2])
        if d > 0:
            reasons.append(f"{r.base_words} stands {d / ls:.0f} {unit} outside its region (design polygon)")
            violation += d
    if r.scene == "two_grippers" and len(c.grippers) < 2:
        reasons.append("the two_grippers scene needs two grippers; this gripper set has one")
        return reasons, violation + 0.1, 0.0
    g = c.grippers[0]
    pts = {}
    for e in c.equipment:
        sp = station_points(e, g, c.units)
        pts[e.id] = (sp.part[:3, 3], sp.approach[:3, 3])
    scenes = _scenes(lc, r.scene)
    served = {m.source for s in scenes for m in service_cycle(c, s).moves} if scenes else set(pts)
    whose = "its base" if r.name else "the robot base"
    for eid in sorted(served):
        for name, p in zip(("part point", "approach point"), pts[eid], strict=True):
            d = float(np.linalg.norm(p - o))
            if d > r.arm.reach:
                reasons.append(
                    f"{f'robot {r.name}: ' if r.name else ''}the {name} of {eid} is {d / ls:.0f} {unit} "
                    f"from {whose}, beyond the arm's reach (≤ {r.arm.reach / ls:.0f} {unit})"
                )
                violation += d - r.arm.reach
    for eid, side in r.sides.items():
        E = frame_pose(lc.equipment(eid).frame, c.units)
        side_cell = (E[:3, :3] @ direction(side))[:2]  # type: ignore[arg-type,operator]
        beyond = float(np.dot(o[:2] - E[:2, 3], side_cell))
        if beyond > 0:
            reasons.append(f"{r.base_words} stands on the operator's side ({side}) of {eid}")
            violation += beyond
    if reasons or not scenes:
        return reasons, violation, 0.0
    return reasons, violation, min(_cycle_bound(lc, r.arm, s, pts) for s in scenes)


def _footprints(lc: LoadedCell, bases: list[tuple[str, np.ndarray]]) -> tuple[list[str], float]:
    """No two equipment bodies overlap; no robot base (words, origin) stands inside one."""
    from robocell.cell.collision import equipment_boxes

    c = lc.cell
    reasons: list[str] = []
    violation = 0.0
    polys = {e.id: [_polygon(b) for b in equipment_boxes(c, [e])] for e in c.equipment}
    ids = [e.id for e in c.equipment]
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            for pa, za in polys[a]:
                for pb, zb in polys[b]:
                    if za[1] > zb[0] and zb[1] > za[0] and not _separated(pa, pb):
                        reasons.append(f"the bodies of {a} and {b} overlap")
                        violation += 0.1
        for words, o in bases:
            for pa, za in polys[a]:
                if za[0] <= o[2] <= za[1] and _inside(pa, o[:2]):
                    reasons.append(f"{words} stands inside the body of {a}")
                    violation += 0.1
    return reasons, violation


def _scenes(lc: LoadedCell, scene: str) -> list[str]:
    from robocell.cell.run import applicable_scenes

    if scene == "optimal" or (lc.cell.order is not None and scene in ("auto", "custom")):
        return []  # an order of its own or the optimiser's: no fixed cycle to bound
    return applicable_scenes(lc) if scene == "auto" else [scene]


def _cycle_bound(
    lc: LoadedCell, arm: ArmBounds, scene: str, pts: dict[str, tuple[np.ndarray, np.ndarray]]
) -> float:
    c = lc.cell
    cycle = service_cycle(c, scene)
    grippers = {g.id: g for g in c.grippers}
    robot = 0.0
    op_time: dict[str, float] = {}
    for s in cycle.steps:
        if isinstance(s, Move):
            (ph, ay), (pk, ap) = pts[s.source], pts[s.target]
            length = (
                float(np.linalg.norm(ay - ph))
                + float(np.linalg.norm(ap - ay))
                + float(np.linalg.norm(pk - ap))
            )
            robot += length / arm.tool_speed
        elif isinstance(s, Operation):
            gr = grippers[s.gripper]
            t = gr.close_time if s.action in ("take", "unload") else gr.open_time
            if s.action == "change" and c.tool_changer is not None:
                t = c.tool_changer.change_time
            robot += t
            op_time[s.equipment] = op_time.get(s.equipment, 0.0) + t
    machines = [
        e.processing_time + op_time.get(e.id, 0.0)
        for e in c.equipment
        if e.kind == "machine" and e.capacity == 1 and e.unloader is None and e.loader is None
    ]
    return max([robot, *machines])
