"""Motion planning of the cell cycle (textbook §12.2 and §15).

For each robot move of the service cycle: the four characteristic points A_H, A_Y, A_П,
A_K (:mod:`robocell.cell.geometry`), inverse kinematics at each with one branch kept
around the cycle (every point is solved from the previous point's solution, starting
at the cell's preferred posture), a joint spline through the four joint vectors
(4-3-4 by default) scaled to the least time within the drives' velocity and
acceleration limits (times the cell's fractions), and the drive forces along it with
the gripper — and, when loaded, the part — as the payload. With
``motion.variants`` every family of :data:`FAMILIES` is planned and the best is chosen
by the cell's criterion; the comparison is kept for the report.

Failures are results: an unreachable point, a violated limit, an effort above the
drive's limit are collected with where and why; planning goes on for the rest.
"""

from __future__ import annotations

import copy
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell.cell.branches import BranchVariant, best_branch, best_key, compare_branches, rest_to_rest_time
from robocell.cell.collision import BoxSet, Collision, cell_boxes, first_collision, points_inside
from robocell.cell.description import ZONE_GROUPS, Direction, Equipment, Gripper, LoadedCell
from robocell.cell.geometry import StationPoints, direction, frame_pose, length_scale, station_points
from robocell.cell.scenes import Move, Operation, ServiceCycle
from robocell.cell.turns import JointLimits, TurnPlan, choose_turns, cycle_visits
from robocell.dynamics.results import Payload
from robocell.errors import ConvergenceError, RobocellError
from robocell.motion import CartesianPath, Spline
from robocell.robot import Robot

Array = NDArray[np.float64]

#: Spline families through four points compared as variants (§15), with their knot counts.
FAMILIES: dict[str, int] = {"4-3-4": 4, "3-5-3": 4, "5-2-4": 4, "4-2-5": 4, "7": 4, "3-3-3-3-3": 6}
#: FK of every planned point must reproduce it within this distance (0.01 mm).
POINT_TOLERANCE = 1e-5


@dataclass
class Failure:
    what: str
    where: str
    reason: str

    def to_dict(self) -> dict[str, str]:
        return {"what": self.what, "where": self.where, "reason": self.reason}


@dataclass
class PointSolution:
    name: str
    equipment: str
    pose: Array
    q: Array
    ok: bool
    error: float
    #: Solved off the cycle's branch: the pose has no solution on it inside the limits.
    off_branch: bool = False


@dataclass
class Variant:
    label: str
    spline: Spline | None
    t: Array
    q: Array
    qd: Array
    qdd: Array
    tau: Array
    tool_xyz: Array
    metrics: dict[str, float]
    #: The first point too close to an obstacle (robocell.cell.collision), None when clear.
    collision: Collision | None = None


@dataclass
class PlannedMove:
    index: int
    move: Move
    points: list[PointSolution]
    variants: list[Variant] = field(default_factory=list)
    chosen: Variant | None = None
    violations: list[str] = field(default_factory=list)
    #: The robot that makes the move (its ``id`` in the cell file).
    robot: str = "R1"
    #: Why the chosen variant was taken regardless of the criterion (``motion.departure:
    #: straight`` asks for the straight departure/approach), else None.
    forced_by: str | None = None

    @property
    def duration(self) -> float:
        return float(self.chosen.t[-1]) if self.chosen is not None else 0.0

    @property
    def turn(self) -> Array:
        """Per-joint motion A_H → A_K (rad / m): the sign says which way a joint turns."""
        if len(self.points) < 4:
            return np.zeros(0)
        return self.points[3].q - self.points[0].q


@dataclass
class CellPlan:
    robot: Robot
    cycle: ServiceCycle
    moves: list[PlannedMove]
    stations: dict[str, StationPoints]
    failures: list[Failure]
    warnings: list[str]
    vmax: Array
    amax: Array
    tau_max: Array
    phases_ms: dict[str, float]
    #: How each station's entry side was chosen (side grippers, §12.2 variants).
    notes: list[str] = field(default_factory=list)
    #: The closed-form IK branches compared around the cycle (robocell.cell.branches).
    branches: list[BranchVariant] = field(default_factory=list)
    #: The joint turns chosen around the cycle (robocell.cell.turns); None when a point failed.
    turns: TurnPlan | None = None
    #: What the cell file answered on purpose (a default it set), said once as information.
    info: list[str] = field(default_factory=list)


# ---- the robot placed in the cell ----------------------------------------------------
@dataclass
class _CellCache:
    """What every plan of one loaded cell shares: its placed robot, and the straight
    departure/approach motions already tracked (by their points and limits)."""

    spec: Any
    units: Any
    robot: Robot
    straight: dict[bytes, tuple[Array, Array, Array, Array]] = field(default_factory=dict)


#: Per loaded cell (dropped with it): planning a cycle on several branches and scenes
#: builds the robot once and tracks each straight segment once.
_CACHES: weakref.WeakKeyDictionary[LoadedCell, _CellCache] = weakref.WeakKeyDictionary()


def _cache(lc: LoadedCell) -> _CellCache:
    c = _CACHES.get(lc)
    if c is None or c.spec is not lc.cell.the_robot or c.units != lc.cell.units:
        c = _CellCache(lc.cell.the_robot, lc.cell.units, _placed_robot(lc))
        _CACHES[lc] = c
    return c


def cell_robot(lc: LoadedCell) -> Robot:
    """The robot with its base at the cell's ``robot.base`` and the gripper centre as tool
    (built once per loaded cell; a Robot is immutable)."""
    return _cache(lc).robot


def _placed_robot(lc: LoadedCell) -> Robot:
    spec = lc.cell.the_robot
    candidate = lc.base_dir / spec.model
    robot = Robot.load(
        candidate if candidate.suffix and candidate.exists() else spec.model,
        tip=spec.tip_link,
        base=spec.base_link,
        inertia_check=spec.inertia_check,
    )
    d = robot.to_dict()
    ru = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}[d.get("units", {}).get("length", "m")]

    def as_matrix(T: Array) -> dict[str, Any]:
        M = T.copy()
        M[:3, 3] /= ru
        return {"matrix": M.tolist()}

    base = frame_pose(spec.base, lc.cell.units) @ robot.base
    tool = robot.tool @ (frame_pose(spec.tool, lc.cell.units) if spec.tool else np.eye(4))
    d["base"], d["tool"] = as_matrix(base), as_matrix(tool)
    return robot._derived(d, name=f"{robot.name} in {lc.cell.name}")


def drive_limits(lc: LoadedCell, robot: Robot) -> tuple[Array, Array, Array, list[str], list[str]]:
    """Velocity and acceleration limits the cell may use (the drives' limits times the
    cell's fractions; the cell's defaults where the robot file gives none) and the
    effort limits (NaN where none), with the warnings (a default the cell file does not
    set is used) and information (a default the cell file sets on purpose is used)."""
    spec = lc.cell.the_robot
    warnings, info = [], []
    v, a = robot.velocity_limits.copy(), robot.acceleration_limits.copy()
    for name, arr, default, unit in (
        ("velocity", v, spec.default_velocity, "rad/s or m/s"),
        ("acceleration", a, spec.default_acceleration, "rad/s² or m/s²"),
    ):
        missing = np.where(np.isnan(arr))[0]
        if missing.size:
            joints = ", ".join(str(j + 1) for j in missing)
            if f"default_{name}" in spec.model_fields_set:
                info.append(
                    f"{robot.name}: joints {joints} take the cell's default_{name} = {default} {unit} "
                    f"(the robot file gives no {name} limits)"
                )
            else:
                warnings.append(
                    f"{robot.name}: joints {joints} have no {name} limit in the robot file; "
                    f"using the cell's default_{name} = {default} {unit} (set it in the cell file to say so)"
                )
            arr[missing] = default
    return v * spec.speed_fraction, a * spec.acceleration_fraction, robot.effort_limits, warnings, info


def posture(lc: LoadedCell, robot: Robot) -> Array:
    p = lc.cell.the_robot.posture
    if p is None:
        lim = np.where(np.isfinite(robot.qlim), robot.qlim, 0.0)
        return lim.mean(axis=1)
    if len(p) != robot.n:
        raise lc.error("robot.posture", f"posture has {len(p)} values, {robot.name} has {robot.n} joints")
    units = robot.to_dict().get("units", {})
    lu = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}[units.get("length", "m")]
    au = np.pi / 180 if units.get("angle", "rad") == "deg" else 1.0
    return np.array([v * (lu if pr else au) for v, pr in zip(p, robot.prismatic, strict=False)])


# ---- inverse kinematics at the characteristic points ---------------------------------
def preferred_branch(robot: Robot, q0: Array) -> int | None:
    """The closed-form branch (shoulder / elbow / wrist bits) the preferred posture is on,
    or None when the robot has no closed form."""
    try:
        a = robot.ikine_a(robot.fkine(q0))
    except RobocellError:
        return None
    if not len(a):
        return None
    k = int(np.argmin(np.linalg.norm(a.solutions - q0, axis=1)))
    return int(a.branches[k])


def solve_point(
    robot: Robot, name: str, eq: str, pose: Array, q_ref: Array, branch: int | None = None
) -> PointSolution:
    """IK of one characteristic point on ``branch`` (nearest ``q_ref`` when the pose has no
    solution on it; ``off_branch`` says so)."""
    off = False
    if branch is not None:
        try:
            off = robot.ikine_a(pose).branch(branch) is None
        except RobocellError:
            off = False  # no closed form: branches do not apply
    sol = robot.ikine(pose, q_ref, branch=None if off else branch)
    if not sol.success and branch is not None:
        sol = robot.ikine(pose, q_ref)
    err = float(np.linalg.norm(robot.fkine(sol.q)[:3, 3] - pose[:3, 3]))
    ok = bool(sol.success) and err <= POINT_TOLERANCE
    return PointSolution(name, eq, pose, sol.q, ok, err, off and ok)


def entry_candidates(eq: Equipment, gripper: Gripper) -> list[Direction]:
    """Entry sides to try for a station (§12.2 variants): the file's ``entry`` when given;
    for a side gripper every side the loading-zone group allows that is perpendicular to
    the removal direction; otherwise the front (+X)."""
    if eq.entry is not None:
        return [eq.entry]
    if gripper.type == "side" and eq.zone_group is not None:
        d = direction(eq.removal_direction())
        sides = [e for e in ZONE_GROUPS[eq.zone_group] if abs(float(direction(e) @ d)) < 1e-9]
        return sides or ["+X"]
    return ["+X"]


def entry_cost(criterion: str, path: Array, limits: tuple[Array, Array] | None) -> tuple[float, str]:
    """The cost of reaching a station along the joint ``path`` (rows: previous point,
    approach point, part point) by the cell's criterion, and its words: the
    rest-to-rest time estimate (``duration``, and ``path_length``/``peak_force``, which
    need planned motions), the joint travel or the number of moving joints."""
    dq = np.diff(path, axis=0)
    travel = np.abs(dq).sum(axis=0)
    if criterion == "joint_travel" or limits is None:
        return float(travel.sum()), f"joint travel {travel.sum():.2f}"
    if criterion == "moving_joints":
        n = float((travel > 1e-3).sum())
        return n + 1e-6 * float(travel.sum()), f"{n:.0f} moving joints"
    t = sum(rest_to_rest_time(d, *limits) for d in dq)
    return t, f"≈ {t:.2f} s from the previous point"


def _solve_station(
    robot: Robot,
    eq: Equipment,
    grip: Gripper,
    lc: LoadedCell,
    q_ref: Array,
    branch: int | None,
    limits: tuple[Array, Array] | None = None,
) -> tuple[StationPoints, PointSolution, PointSolution, list[str]] | None:
    """The entry side whose approach and part points are both reachable at the least
    cost (:func:`entry_cost`) from ``q_ref``; the notes say which sides were compared."""
    best = None
    notes = []
    for entry in entry_candidates(eq, grip):
        try:
            st = station_points(eq, grip, lc.cell.units, entry=entry)
        except ValueError as err:
            notes.append(f"entry {entry}: {err}")
            continue
        a = solve_point(robot, "approach", eq.id, st.approach, q_ref, branch)
        p = solve_point(robot, "part", eq.id, st.part, a.q if a.ok else q_ref, branch)
        if a.ok and p.ok:
            cost, words = entry_cost(lc.cell.criterion, np.array([q_ref, a.q, p.q]), limits)
        else:
            cost, words = float("inf"), "not reachable"
        notes.append(f"entry {entry}: {words}")
        if best is None or cost < best[0]:
            best = (cost, st, a, p)
    if best is None:
        return None
    return best[1], best[2], best[3], notes


def solve_stations(
    lc: LoadedCell,
    robot: Robot,
    cycle: ServiceCycle,
    q0: Array,
    failures: list[Failure],
    notes: list[str] | None = None,
    branch: int | None = None,
    limits: tuple[Array, Array] | None = None,
) -> tuple[dict[str, StationPoints], dict[tuple[str, str], PointSolution]]:
    """IK of every part and approach point, in cycle order, each seeded by the last, on
    ``branch`` (default: the branch of ``q0``); for a side gripper the entry side is
    chosen among those the loading zone allows, by the cell's criterion applied to the
    motion from the previous point (``limits`` = (vmax, amax) for the time estimate)."""
    stations: dict[str, StationPoints] = {}
    sols: dict[tuple[str, str], PointSolution] = {}
    q_ref = q0
    if branch is None:
        branch = preferred_branch(robot, q0)
    for op in cycle.operations:
        eq = lc.equipment(op.equipment)
        if eq.id in stations:
            continue
        grip = next(g for g in lc.cell.grippers if g.id == op.gripper)
        found = _solve_station(robot, eq, grip, lc, q_ref, branch, limits)
        if found is None:
            failures.append(
                Failure(
                    "gripper orientation", eq.id, "no entry side fits the gripper and the removal direction"
                )
            )
            continue
        st, a, p, station_notes = found
        stations[eq.id] = st
        sols[(eq.id, "approach")], sols[(eq.id, "part")] = a, p
        if notes is not None and len(station_notes) > 1:
            notes.append(f"{eq.id}: " + "; ".join(station_notes))
        for kind, sol in (("approach", a), ("part", p)):
            if sol.ok and sol.off_branch and notes is not None:
                notes.append(
                    f"branch flip: the {kind} point of {eq.id} has no solution on branch {branch} "
                    "inside the joint limits; it is solved on another one, so the arm reconfigures "
                    "within the cycle (robot.branch: best picks a branch that reaches every point)"
                )
            if sol.ok:
                q_ref = sol.q
                continue
            dist = float(np.linalg.norm(sol.pose[:3, 3] - robot.base[:3, 3]))
            label = "A_H/A_K" if kind == "part" else "A_Y/A_П"
            failures.append(
                Failure(
                    f"point {label} unreachable",
                    eq.id,
                    f"{kind} point at {np.round(sol.pose[:3, 3] * 1000, 1).tolist()} mm "
                    f"is {dist * 1000:.0f} mm from the robot base "
                    f"(the arm reaches at most {robot_reach(robot) * 1000:.0f} mm); "
                    f"IK stops {sol.error * 1000:.2f} mm away",
                )
            )
    return stations, sols


def robot_reach(robot: Robot, samples: int = 4096) -> float:
    """The arm's reach (m): the largest distance of the tool centre from the base origin
    over ``samples`` random configurations inside the joint limits (fixed seed; a lower
    bound of the true reach, close to it for this many samples)."""
    rng = np.random.default_rng(0)
    lim = np.where(np.isfinite(robot.qlim), robot.qlim, np.array([-np.pi, np.pi]))
    Q = rng.uniform(lim[:, 0], lim[:, 1], size=(samples, robot.n))
    p = robot.fkine(Q)[:, :3, 3] - robot.base[:3, 3]
    return float(np.linalg.norm(p, axis=1).max())


# ---- one move -------------------------------------------------------------------------
def _payload(lc: LoadedCell, move: Move) -> Payload:
    """The mounted grippers and the parts they hold, as one rigid body at the tool (kg, m)."""
    c = lc.cell
    ls = length_scale(c.units)
    mass, com = 0.0, np.zeros(3)
    on_arm = {g for g, _ in move.holding} if c.tool_changer else {g.id for g in c.grippers}
    for g in c.grippers:
        if g.id not in on_arm:
            continue  # waits on the tool stand
        mass += g.mass
        com += g.mass * np.asarray(g.com) * ls
    for _, held in move.holding:
        if held is not None:
            mass += c.part.blank_mass if held == "blank" else c.part.finished_mass
    return Payload(mass, com / mass if mass > 0 else com)


def _knot_times(qs: Array, vmax: Array, knots: int) -> Array:
    steps = np.abs(np.diff(qs, axis=0)) / vmax
    h = np.maximum(steps.max(axis=1) * 2.0, 0.05)
    if knots == 4:
        return np.concatenate([[0.0], np.cumsum(h)])
    # 3-3-3-3-3: the cruise (middle) is split in three equal pieces.
    hh = [h[0], h[1] / 3, h[1] / 3, h[1] / 3, h[2]]
    return np.concatenate([[0.0], np.cumsum(hh)])


#: Planned splines by (family, scaling mode, joint points, limits): a move that recurs in
#: the cycle (loaded and empty along the same path, or in another scene) is planned once.
_SPLINES: dict[tuple[str, str, bytes, bytes, bytes], Spline] = {}


def scaled_spline(family: str, qs: Array, vmax: Array, amax: Array, mode: str = "uniform") -> Spline:
    """The ``family`` spline through the joint points ``qs`` scaled to the least time within
    the limits; recurring moves come from a cache."""
    key = (family, mode, qs.tobytes(), vmax.tobytes(), amax.tobytes())
    spline = _SPLINES.get(key)
    if spline is None:
        times = _knot_times(qs, vmax, FAMILIES[family])
        spline = Spline.plan(family, times, qs).scale_to_limits(vmax, amax, mode=mode)
        if len(_SPLINES) > 4096:
            _SPLINES.clear()
        _SPLINES[key] = spline
    return spline


#: Least durations by (family, mode, move shape, limits), for bounds (see spline_duration).
_DURATIONS: dict[tuple[str, str, bytes, bytes, bytes], float] = {}


def spline_duration(family: str, qs: Array, vmax: Array, amax: Array, mode: str = "uniform") -> float:
    """The duration (s) of :func:`scaled_spline`. It depends only on the move's shape: each
    joint's displacements from the first point up to a common sign (the time scaling sees
    |q̇| and |q̈|), so IK branches that mirror joints (a wrist flip: q4 + π, −q5, q6 + π)
    share it, and a move is scaled once for all of them."""
    d = qs - qs[0]
    first = d[np.argmax(np.abs(d) > 1e-12, axis=0), np.arange(d.shape[1])]
    shape = np.round(d * np.where(first < 0, -1.0, 1.0), 12) + 0.0  # + 0.0: no −0 in the key
    key = (family, mode, shape.tobytes(), vmax.tobytes(), amax.tobytes())
    t = _DURATIONS.get(key)
    if t is None:
        t = scaled_spline(family, qs, vmax, amax, mode).duration
        if len(_DURATIONS) > 16384:
            _DURATIONS.clear()
        _DURATIONS[key] = t
    return t


def plan_variant(
    robot: Robot,
    family: str,
    qs: Array,
    vmax: Array,
    amax: Array,
    payload: Payload,
    samples: int,
    mode: str = "uniform",
) -> Variant:
    """One spline family through the four joint vectors, scaled to the least time within
    the limits (``uniform``: one factor for all segments; ``per_segment``: each segment
    its own, slower to compute, never longer)."""
    spline = scaled_spline(family, qs, vmax, amax, mode)
    t = np.linspace(0.0, spline.duration, samples)
    q, qd, qdd = spline.sample(t)
    return _variant(family, spline, robot, t, q, qd, qdd, payload)


def _rest_to_rest(qa: Array, qb: Array, vmax: Array, amax: Array) -> Spline:
    """A quintic from rest to rest (monotone in every joint, so it cannot wander),
    scaled to the least time within the limits."""
    h = max(float((np.abs(qb - qa) / vmax).max()) * 2.0, 0.05)
    return Spline.general([5], [0.0, h], [qa, qb]).scale_to_limits(vmax, amax)


def _line(
    robot: Robot,
    start: Array,
    end: Array,
    q0: Array,
    lc: LoadedCell,
    samples: int,
    limits: tuple[Array, Array],
) -> tuple[Array, ...]:
    """A straight cartesian segment (trapezoidal law along it within the cell's cartesian
    speed and acceleration) tracked by IK from q0; returns t, q, qd, qdd. Where the joints
    cannot follow that law within their limits ``(vmax, amax)`` the segment is slowed
    uniformly in time (same path, :func:`_slowed`)."""
    ls = length_scale(lc.cell.units)
    path = CartesianPath.line(start, end)
    cs = path.sample(
        max(samples // 4, 8),
        vmax=lc.cell.the_robot.cartesian_speed * ls,
        amax=lc.cell.the_robot.cartesian_acceleration * ls,
    )
    tr = robot.track(cs.poses, cs.t, q0, solutions=False)
    if not tr.success:
        raise ConvergenceError(f"the straight segment could not be tracked: {tr.jumps[:1] or 'IK failed'}")
    return _slowed(tr.t, tr.q, tr.qd, tr.qdd, *limits)


def _slowed(t: Array, q: Array, qd: Array, qdd: Array, vmax: Array, amax: Array) -> tuple[Array, ...]:
    """The motion q(t/k) on the same path, k = max(1, max |q̇ⱼ|/q̇maxⱼ, max √(|q̈ⱼ|/q̈maxⱼ)):
    the smallest uniform time scaling that brings every joint within its limits (velocity
    scales by 1/k, acceleration by 1/k²; a motion from rest to rest stays one)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        kv = np.nanmax(np.abs(qd) / vmax, initial=0.0)
        ka = np.sqrt(np.nanmax(np.abs(qdd) / amax, initial=0.0))
    k = max(1.0, float(kv), float(ka))
    if not np.isfinite(k) or k == 1.0:
        return t, q, qd, qdd
    return t * k, q, qd / k, qdd / k**2


def plan_straight(
    robot: Robot,
    points: list[PointSolution],
    vmax: Array,
    amax: Array,
    payload: Payload,
    lc: LoadedCell,
    samples: int,
) -> Variant:
    """§15 approach (3): straight cartesian departure A_H→A_Y and approach A_П→A_K tracked by
    IK, a rest-to-rest joint quintic between A_Y and A_П."""
    t, q, qd, qdd = straight_motion(robot, points, vmax, amax, lc, samples)
    return _variant("straight departure/approach", None, robot, t, q, qd, qdd, payload)


def straight_motion(
    robot: Robot, points: list[PointSolution], vmax: Array, amax: Array, lc: LoadedCell, samples: int
) -> tuple[Array, Array, Array, Array]:
    """t, q, q̇, q̈ of :func:`plan_straight`'s motion (no dynamics); tracked once per cell."""
    key = b"".join(
        [*(p.pose.tobytes() for p in points), points[0].q.tobytes(), points[2].q.tobytes()]
        + [vmax.tobytes(), amax.tobytes(), str(samples).encode()]
    )
    cache = _cache(lc).straight
    hit = cache.get(key)
    if hit is None:
        hit = cache[key] = _straight_motion(robot, points, vmax, amax, lc, samples)
    return hit


def _straight_motion(
    robot: Robot, points: list[PointSolution], vmax: Array, amax: Array, lc: LoadedCell, samples: int
) -> tuple[Array, Array, Array, Array]:
    t1, q1, qd1, qdd1 = _line(robot, points[0].pose, points[1].pose, points[0].q, lc, samples, (vmax, amax))
    cruise = _rest_to_rest(q1[-1], points[2].q, vmax, amax)
    tc = np.linspace(0.0, cruise.duration, samples // 2)
    q2, qd2, qdd2 = cruise.sample(tc)
    t3, q3, qd3, qdd3 = _line(robot, points[2].pose, points[3].pose, q2[-1], lc, samples, (vmax, amax))
    t = np.concatenate([t1, t1[-1] + tc[1:], t1[-1] + tc[-1] + t3[1:]])
    q = np.vstack([q1, q2[1:], q3[1:]])
    qd = np.vstack([qd1, qd2[1:], qd3[1:]])
    qdd = np.vstack([qdd1, qdd2[1:], qdd3[1:]])
    return t, q, qd, qdd


def _variant(
    label: str,
    spline: Spline | None,
    robot: Robot,
    t: Array,
    q: Array,
    qd: Array,
    qdd: Array,
    payload: Payload,
) -> Variant:
    tau = robot.rne(q, qd, qdd, payload=payload)
    xyz = robot.fkine(q)[:, :3, 3]
    travel = np.abs(np.diff(q, axis=0)).sum(axis=0)
    metrics = {
        "duration": float(t[-1]),
        "path_length": float(np.linalg.norm(np.diff(xyz, axis=0), axis=1).sum()),
        "joint_travel": float(travel.sum()),
        "moving_joints": float((travel > 1e-3).sum()),
    }
    return Variant(label, spline, t, q, qd, qdd, tau, xyz, metrics)


def _force_ratio(v: Variant, tau_max: Array) -> float:
    ok = np.isfinite(tau_max) & (tau_max > 0)
    if not ok.any():
        return float("nan")
    return float((np.abs(v.tau[:, ok]) / tau_max[ok]).max())


def within_limits(v: Variant, robot: Robot, vmax: Array, amax: Array) -> bool:
    """Inside the joint position limits everywhere, and inside the velocity and
    acceleration limits (splines are scaled exactly; tracked straight segments are
    checked on their central-difference rates)."""
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    tol = 1 + 1e-6
    return bool(
        np.all(v.q >= lo - 1e-9)
        and np.all(v.q <= hi + 1e-9)
        and np.all(np.abs(v.qd) <= vmax * tol)
        and np.all(np.abs(v.qdd) <= amax * tol)
    )


def choose(
    variants: list[Variant],
    criterion: str,
    robot: Robot,
    vmax: Array,
    amax: Array,
    check: Callable[[Variant], None] | None = None,
) -> Variant:
    """The best variant by the criterion among those inside the joint limits (a spline
    may wander outside them between knots); ties and NaNs fall back to duration. With
    ``check`` (the collision check) the variants are checked in that order and the first
    one inside the limits and clear of the obstacles wins — the others are not checked —
    or, when none is clear, the best one (its collision is then a failure)."""
    key = "peak_force_ratio" if criterion == "peak_force" else criterion

    def score(v: Variant) -> tuple[bool, float, float]:
        val = v.metrics.get(key, float("nan"))
        return (
            not within_limits(v, robot, vmax, amax),
            val if np.isfinite(val) else float("inf"),
            v.metrics["duration"],
        )

    ordered = sorted(variants, key=score)
    if check is None:
        return ordered[0]
    for v in ordered:
        if "collision_free" not in v.metrics:  # checked once, also when a fallback chooses again
            check(v)
        if v.collision is None and within_limits(v, robot, vmax, amax):
            return v
    return ordered[0]


def move_points(
    move: Move, sols: dict[tuple[str, str], PointSolution], joint_points: Array | None = None
) -> tuple[list[PointSolution], str]:
    """The four characteristic points A_H, A_Y, A_П, A_K of a move (with the cycle's turns
    when ``joint_points`` (4, n) are given), and what is missing ("" when none is)."""
    keys = [
        (move.source, "part", "A_H"),
        (move.source, "approach", "A_Y"),
        (move.target, "approach", "A_П"),
        (move.target, "part", "A_K"),
    ]
    points: list[PointSolution] = []
    for k, (eq, kind, name) in enumerate(keys):
        s = sols.get((eq, kind))
        if s is None:
            return points, f"no IK solution at {name} of {eq}"
        q = s.q if joint_points is None else joint_points[k]
        points.append(PointSolution(name, eq, s.pose, q, s.ok, s.error))
    return points, ""


def move_families(lc: LoadedCell) -> list[str]:
    """The spline families a move is planned with: the file's, and every family with
    ``motion.variants``."""
    spec = lc.cell.motion
    families = list(FAMILIES) if spec.variants else [spec.family]
    if spec.family not in families:
        families.insert(0, spec.family)
    return families


def move_duration_bound(
    lc: LoadedCell, robot: Robot, points: list[PointSolution], vmax: Array, amax: Array
) -> float:
    """A lower bound (s) of the duration :func:`plan_move` gives a move through ``points``:
    the shortest of its variants before any collision, limit-wandering or drive-force
    check — each family scaled per segment (never longer than uniformly, and what the
    refinement of the chosen family gives), and the straight departure/approach when it
    is compared. Those checks can only make the chosen variant slower. With
    ``motion.departure: straight`` the move is the straight variant: its duration exactly
    (or, when it cannot be tracked, the splines' bound: the move is then planned as one)."""
    spec = lc.cell.motion
    if spec.departure == "straight":
        try:
            return float(straight_motion(robot, points, vmax, amax, lc, spec.samples)[0][-1])
        except RobocellError:
            pass
    qs = np.array([p.q for p in points])
    best = float("inf")
    for fam in move_families(lc):
        try:
            best = min(best, spline_duration(fam, qs, vmax, amax, "per_segment"))
        except RobocellError:
            continue
    if spec.variants:
        try:
            best = min(best, float(straight_motion(robot, points, vmax, amax, lc, spec.samples)[0][-1]))
        except RobocellError:
            pass
    return best


def plan_move(
    lc: LoadedCell,
    robot: Robot,
    index: int,
    move: Move,
    sols: dict[tuple[str, str], PointSolution],
    limits: tuple[Array, Array, Array],
    boxes: BoxSet | None = None,
    joint_points: Array | None = None,
) -> PlannedMove:
    """Plan one move through its four characteristic points; ``joint_points`` (4, n) are
    their joint values with the cycle's turns (robocell.cell.turns), default the IK's."""
    vmax, amax, tau_max = limits
    points, missing = move_points(move, sols, joint_points)
    if missing:
        return PlannedMove(index, move, points, violations=[missing])
    pm = PlannedMove(index, move, points)
    if not all(p.ok for p in points):
        pm.violations.append("a characteristic point is unreachable; the move is not planned")
        return pm
    qs = np.array([p.q for p in points])
    spec = lc.cell.motion
    families = move_families(lc)
    payload = _payload(lc, move)
    check = _collision_check(lc, robot, move, points, boxes or BoxSet([]))
    checked = check if boxes is not None and len(boxes) else None
    # every family scaled per segment (never longer than uniformly); the uniform scalings
    # join the comparison only when no per-segment one is inside the limits and clear
    pm.variants += _family_variants(pm, robot, families, qs, limits, payload, spec.samples, "per_segment")
    forced = spec.departure == "straight"
    straight = None
    if spec.variants or forced:
        try:
            straight = plan_straight(robot, points, vmax, amax, payload, lc, spec.samples)
            straight.metrics["peak_force_ratio"] = _force_ratio(straight, tau_max)
            pm.variants.append(straight)
        except RobocellError as err:
            # asked for, its failure fails the move (planned as the best spline, to show);
            # only compared, it is simply not among the variants
            if forced:
                pm.violations.append(f"straight departure/approach (motion.departure: straight): {err}")
    if not pm.variants:
        return pm
    if forced and straight is not None:
        return _take_straight(pm, straight, robot, limits, checked)
    best = choose(pm.variants, lc.cell.criterion, robot, vmax, amax, checked)
    if best.collision is not None or not within_limits(best, robot, vmax, amax):
        pm.variants += _family_variants(pm, robot, families, qs, limits, payload, spec.samples, "uniform")
        best = choose(pm.variants, lc.cell.criterion, robot, vmax, amax, checked)
    pm.chosen = best
    pm.violations += limit_violations(best, robot, vmax, amax, tau_max)
    return pm


def _take_straight(
    pm: PlannedMove,
    straight: Variant,
    robot: Robot,
    limits: tuple[Array, Array, Array],
    check: Callable[[Variant], None] | None,
) -> PlannedMove:
    """The move as the straight departure/approach the file asks for (§15 approach (3):
    the gripper leaves and enters along the approach direction), whatever the criterion
    says of the splines compared beside it; a collision or a limit it breaks fails the
    move."""
    vmax, amax, tau_max = limits
    if check is not None:
        check(straight)
    pm.chosen, pm.forced_by = straight, "motion.departure: straight"
    pm.violations += limit_violations(straight, robot, vmax, amax, tau_max)  # collision included
    return pm


def _family_variants(
    pm: PlannedMove,
    robot: Robot,
    families: list[str],
    qs: Array,
    limits: tuple[Array, Array, Array],
    payload: Payload,
    samples: int,
    mode: str,
) -> list[Variant]:
    """One variant per spline family with the given time scaling, labelled with it; a
    family that cannot be planned through the points is a violation of the move."""
    vmax, amax, tau_max = limits
    out = []
    for fam in families:
        try:
            v = plan_variant(robot, fam, qs, vmax, amax, payload, samples, mode=mode)
        except RobocellError as err:
            if mode == "per_segment":
                pm.violations.append(f"family {fam}: {err}")
            continue
        v.label = f"{fam} ({mode.replace('_', '-')} time scaling)"
        v.metrics["peak_force_ratio"] = _force_ratio(v, tau_max)
        out.append(v)
    return out


def _collision_check(
    lc: LoadedCell, robot: Robot, move: Move, points: list[PointSolution], boxes: BoxSet
) -> Callable[[Variant], None]:
    """A function that sets ``variant.collision`` and its ``collision_free`` metric (1 or
    0; absent on variants never checked) for the obstacle boxes, with the move's
    clearance, carried part and station zones."""
    ls = length_scale(lc.cell.units)
    size = lc.cell.part.size
    part = 0.5 * max(size) * ls if (move.loaded and size) else 0.0
    zones = [
        (points[i].pose[:3, 3], float(np.linalg.norm(points[j].pose[:3, 3] - points[i].pose[:3, 3])))
        for i, j in ((0, 1), (3, 2))
    ]
    clearance = lc.cell.the_robot.clearance * ls

    def check(v: Variant) -> None:
        v.collision = first_collision(robot, v.t, v.q, v.tool_xyz, boxes, clearance, part, zones)
        v.metrics["collision_free"] = float(v.collision is None)

    return check


def limit_violations(v: Variant, robot: Robot, vmax: Array, amax: Array, tau_max: Array) -> list[str]:
    """Every limit the chosen motion breaks, with joint, time and value (and the first
    obstacle it comes too close to)."""
    out = [f"collision: {v.collision.words()}"] if v.collision is not None else []
    for j in range(robot.n):
        for name, x, lim in (("velocity", v.qd[:, j], vmax[j]), ("acceleration", v.qdd[:, j], amax[j])):
            k = int(np.argmax(np.abs(x)))
            if abs(x[k]) > lim * (1 + 1e-6):
                out.append(
                    f"joint {j + 1} {name} {abs(x[k]):.3f} exceeds its limit {lim:.3f} at t = {v.t[k]:.3f} s"
                )
        lo, hi = robot.qlim[j]
        if v.q[:, j].min() < lo - 1e-9 or v.q[:, j].max() > hi + 1e-9:
            k = int(np.argmax(np.maximum(lo - v.q[:, j], v.q[:, j] - hi)))
            out.append(f"joint {j + 1} leaves its limits at t = {v.t[k]:.3f} s (q = {v.q[k, j]:.4f})")
        if np.isfinite(tau_max[j]):
            k = int(np.argmax(np.abs(v.tau[:, j])))
            if abs(v.tau[k, j]) > tau_max[j]:
                out.append(
                    f"joint {j + 1} drive force {abs(v.tau[k, j]):.1f} exceeds its limit {tau_max[j]:.1f} "
                    f"at t = {v.t[k]:.3f} s"
                )
    return out


# ---- the whole cycle ------------------------------------------------------------------
@dataclass
class _Setup:
    """What every move of a cycle planned on one branch shares: the robot, its drive
    limits, the characteristic points solved on the branch and the joint turns."""

    robot: Robot
    vmax: Array
    amax: Array
    tau_max: Array
    warnings: list[str]
    info: list[str]
    stations: dict[str, StationPoints]
    sols: dict[tuple[str, str], PointSolution]
    failures: list[Failure]
    notes: list[str]
    branches: list[BranchVariant]
    turn_plan: TurnPlan | None
    joint_points: list[Array] | None


def _setup(
    lc: LoadedCell,
    cycle: ServiceCycle,
    branch: int | None,
    turns: str,
    branches: list[BranchVariant] | None,
) -> _Setup:
    robot = cell_robot(lc)
    vmax, amax, tau_max, warnings, info = drive_limits(lc, robot)
    failures: list[Failure] = []
    notes: list[str] = []
    q0 = posture(lc, robot)
    preferred = preferred_branch(robot, q0)
    rule = lc.cell.the_robot.branch
    solved = None
    if branches is None and rule == "posture" and not lc.compare:
        branches = []  # the branch is fixed and nobody reads the comparison
    if branches is None:
        solved = stations, sols = solve_stations(
            lc, robot, cycle, q0, failures, notes, preferred, (vmax, amax)
        )
        branches = compare_branches(robot, cycle, stations, q0, vmax, amax, preferred, lc.cell.criterion)
    else:
        branches = copy.deepcopy(branches)
    best = best_branch(branches, lc.cell.criterion)
    chosen = branch if branch is not None else (best.branch if rule == "best" and best else preferred)
    if solved is None or chosen != preferred:
        failures, notes = [], []
        stations, sols = solve_stations(lc, robot, cycle, q0, failures, notes, chosen, (vmax, amax))
    for b in branches:
        b.chosen = b.branch == chosen
    if rule == "posture" and best is not None and best.branch != chosen:
        used = next((b for b in branches if b.chosen and b.reachable), None)
        if used is not None:
            key = best_key(lc.cell.criterion)
            notes.append(
                f"IK branches: {best.label} is better by {key} ({best.metrics[key]:.2f} vs "
                f"{used.metrics[key]:.2f} for the posture's {used.label}); set robot.branch: best to use it"
            )
    lim = JointLimits(robot.qlim, ~np.asarray(robot.prismatic, dtype=bool), vmax, amax)
    turn_plan, joint_points = (
        plan_turns(cycle, sols, lim, lc.cell.criterion) if turns == "cycle" else (None, None)
    )
    notes += turn_plan.notes if turn_plan is not None else []
    return _Setup(
        robot,
        vmax,
        amax,
        tau_max,
        warnings,
        info,
        stations,
        sols,
        failures,
        notes,
        branches,
        turn_plan,
        joint_points,
    )


def plan_cycle(
    lc: LoadedCell,
    cycle: ServiceCycle,
    branch: int | None = None,
    turns: str = "cycle",
    branches: list[BranchVariant] | None = None,
) -> CellPlan:
    """Plan every move of a service cycle; failures and warnings are collected. The IK
    branch is ``branch`` when given, else the file's ``robot.branch`` rule (``best``: the
    best branch by the cell's criterion estimate; ``posture``: the posture's branch).
    ``turns="cycle"`` chooses every joint's turns around the closed cycle
    (robocell.cell.turns); ``"ik"`` takes the joint values as the IK gives them (for
    comparison: revolute angles in (−π, π], the long ways wherever they fall).
    ``branches``: the branch comparison of this cycle when already made (it does not
    depend on the branch planned)."""
    phases: dict[str, float] = {}
    t0 = time.perf_counter()
    su = _setup(lc, cycle, branch, turns, branches)
    phases["ik"] = (time.perf_counter() - t0) * 1e3
    boxes = cell_boxes(lc)
    inside = points_inside(boxes, [(eq, k, sol.pose[:3, 3]) for (eq, k), sol in su.sols.items()])
    failures = su.failures + [Failure("point inside an obstacle", eq, msg) for eq, msg in inside]
    t1 = time.perf_counter()
    steps = [(i, s) for i, s in enumerate(cycle.steps) if isinstance(s, Move)]
    limits = (su.vmax, su.amax, su.tau_max)
    jp = su.joint_points
    moves = [
        plan_move(lc, su.robot, i, s, su.sols, limits, boxes, jp[k] if jp else None)
        for k, (i, s) in enumerate(steps)
    ]
    phases["motion_and_dynamics"] = (time.perf_counter() - t1) * 1e3
    for pm in moves:
        pm.robot = lc.cell.the_robot.id
        for v in pm.violations:
            failures.append(Failure("move", f"move {pm.index} {pm.move.label}", v))
    return CellPlan(
        su.robot,
        cycle,
        moves,
        su.stations,
        failures,
        su.warnings,
        su.vmax,
        su.amax,
        su.tau_max,
        phases,
        su.notes,
        su.branches,
        su.turn_plan,
        su.info,
    )


def move_bounds(
    lc: LoadedCell, cycle: ServiceCycle, branch: int, branches: list[BranchVariant]
) -> dict[int, float] | None:
    """A lower bound (s) of every move's planned duration on ``branch``, by step index
    (:func:`move_duration_bound`); None when a point is unreachable on it (the plan then
    fails, which no bound can rank)."""
    su = _setup(lc, cycle, branch, "cycle", branches)
    if su.failures:
        return None
    out = {}
    jp = su.joint_points
    steps = [(i, s) for i, s in enumerate(cycle.steps) if isinstance(s, Move)]
    for k, (i, s) in enumerate(steps):
        points, missing = move_points(s, su.sols, jp[k] if jp else None)
        if missing or not all(p.ok for p in points):
            return None
        out[i] = move_duration_bound(lc, su.robot, points, su.vmax, su.amax)
    return out


def plan_turns(
    cycle: ServiceCycle, sols: dict[tuple[str, str], PointSolution], lim: JointLimits, criterion: str
) -> tuple[TurnPlan | None, list[Array] | None]:
    """The joint turns of every visit chosen around the closed cycle, and each move's four
    joint vectors (A_H, A_Y, A_П, A_K) with them; (None, None) when a point has no solution."""
    moves = cycle.moves
    if not moves or any(not (s.ok) for s in sols.values()):
        return None, None
    names = [m.source for m in moves]
    if any(m.target != moves[(k + 1) % len(moves)].source for k, m in enumerate(moves)):
        return None, None
    if any((n, k) not in sols for n in names for k in ("approach", "part")):
        return None, None
    visits = cycle_visits(names, {key: s.q for key, s in sols.items()}, lim)
    plan = choose_turns(visits, lim, criterion)
    out = []
    for k in range(len(moves)):
        a0, p0 = plan.visit_q(visits, k)
        a1, p1 = plan.visit_q(visits, (k + 1) % len(moves))
        out.append(np.array([p0, a0, a1, p1]))
    return plan, out


def step_durations(lc: LoadedCell, plan: CellPlan) -> dict[int, float]:
    """Duration of every step of the cycle: planned moves, and gripper close/open times
    for the operations (take/unload close the gripper, put/load open it)."""
    out: dict[int, float] = {pm.index: pm.duration for pm in plan.moves}
    out.update(operation_durations(lc, plan.cycle))
    return out


def operation_durations(lc: LoadedCell, cycle: ServiceCycle) -> dict[int, float]:
    """Duration (s) of every gripper operation of the cycle by step index: the gripper's
    close time for take/unload, its open time for put/load, the tool changer's change time."""
    grippers = {g.id: g for g in lc.cell.grippers}
    out: dict[int, float] = {}
    for i, s in enumerate(cycle.steps):
        if isinstance(s, Operation):
            g = grippers[s.gripper]
            if s.action == "change":
                assert lc.cell.tool_changer is not None
                out[i] = lc.cell.tool_changer.change_time
            else:
                out[i] = g.close_time if s.action in ("take", "unload") else g.open_time
    return out
