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


def screen(
    lc: LoadedCell,
    arm: ArmBounds,
    operator_sides: Mapping[str, str],
    scene: str,
    regions: Mapping[str, list[tuple[float, float]]] | None = None,
) -> Screening:
    """Run the cheap tests on a candidate cell (module docstring); ``regions``: the
    polygons (file length units) the robot base (``"base"``) or an equipment's frame
    origin (its id) must stand in."""
    from robocell.cell.collision import equipment_boxes

    c = lc.cell
    ls = length_scale(c.units)
    base = frame_pose(c.the_robot.base, c.units)
    o = base[:3, 3]
    reasons: list[str] = []
    violation = 0.0
    for who, poly in (regions or {}).items():
        at = o if who == "base" else frame_pose(lc.equipment(who).frame, c.units)[:3, 3]
        d = outside_distance(np.asarray(poly, dtype=float) * ls, at[:2])
        if d > 0:
            what = "the robot base" if who == "base" else who
            reasons.append(f"{what} stands {d / ls:.0f} {c.units.length} outside its region (design polygon)")
            violation += d
    if scene == "two_grippers" and len(c.grippers) < 2:
        reasons.append("the two_grippers scene needs two grippers; this gripper set has one")
        return Screening(False, reasons, violation + 0.1)
    g = c.grippers[0]
    pts = {}
    for e in c.equipment:
        sp = station_points(e, g, c.units)
        pts[e.id] = (sp.part[:3, 3], sp.approach[:3, 3])
    scenes = _scenes(lc, scene)
    served = {m.source for s in scenes for m in service_cycle(c, s).moves} if scenes else set(pts)
    for eid in sorted(served):
        for name, p in zip(("part point", "approach point"), pts[eid], strict=True):
            d = float(np.linalg.norm(p - o))
            if d > arm.reach:
                reasons.append(
                    f"the {name} of {eid} is {d / ls:.0f} {c.units.length} from the robot base, "
                    f"beyond the arm's reach (≤ {arm.reach / ls:.0f} {c.units.length})"
                )
                violation += d - arm.reach
    polys = {e.id: [_polygon(b) for b in equipment_boxes(c, [e])] for e in c.equipment}
    ids = [e.id for e in c.equipment]
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            for pa, za in polys[a]:
                for pb, zb in polys[b]:
                    if za[1] > zb[0] and zb[1] > za[0] and not _separated(pa, pb):
                        reasons.append(f"the bodies of {a} and {b} overlap")
                        violation += 0.1
        for pa, za in polys[a]:
            if za[0] <= o[2] <= za[1] and _inside(pa, o[:2]):
                reasons.append(f"the robot base stands inside the body of {a}")
                violation += 0.1
    for eid, side in operator_sides.items():
        E = frame_pose(lc.equipment(eid).frame, c.units)
        side_cell = (E[:3, :3] @ direction(side))[:2]  # type: ignore[arg-type,operator]
        beyond = float(np.dot(o[:2] - E[:2, 3], side_cell))
        if beyond > 0:
            reasons.append(f"the robot base stands on the operator's side ({side}) of {eid}")
            violation += beyond
    if reasons:
        return Screening(False, reasons, violation)
    return Screening(True, [], 0.0, min(_cycle_bound(lc, arm, s, pts) for s in scenes) if scenes else 0.0)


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
