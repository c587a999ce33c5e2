"""The cell pipeline: cell file → plan → verification → timing → report.

``plan_cell`` does the work and returns a :class:`CellResult`; ``run_cell`` also writes
the report directory. Every stage reports its wall time in ``phases_ms``; the planner's
failures (unreachable points, violated limits) and the verification's deadlocks are
results, not exceptions — only an invalid cell file raises.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robocell.cell import logic, timing
from robocell.cell.branch_choice import plan_best_branch
from robocell.cell.classification import Classification, classify
from robocell.cell.collision import Box, cell_boxes
from robocell.cell.description import LoadedCell, load_cell
from robocell.cell.geometry import frame_pose, length_scale
from robocell.cell.planner import CellPlan, PlannedMove, posture, robot_reach
from robocell.cell.rejection import rejection_reason
from robocell.cell.scenes import SCENES, Operation, ServiceCycle, service_cycle
from robocell.cell.signals import io_dict
from robocell.errors import RobocellError
from robocell.view.chain import view_robot

Progress = Callable[[str], None]

if TYPE_CHECKING:
    from robocell.cell.linked import LinkedResult
    from robocell.cell.service_order import ServiceOrder


def _quiet(_: str) -> None:
    pass


def stderr_progress(message: str) -> None:
    print(f"robocell: {message}", file=sys.stderr, flush=True)


@dataclass
class CellResult:
    loaded: LoadedCell
    scene: str
    plan: CellPlan
    cycle: ServiceCycle
    verification: Any
    timing: Any
    scenes: list[Any] = field(default_factory=list)
    phases_ms: dict[str, float] = field(default_factory=dict)
    #: Structure, layout scheme and production situation (§11.2, §12.1).
    classification: Classification | None = None
    #: The optimal service order and how the cell as written compares (scene ``optimal``,
    #: ``cell run``'s report, ``cell optimize``; robocell.cell.service_order).
    service_order: ServiceOrder | None = None

    @property
    def ok(self) -> bool:
        """Planned without failures, logic verified, and a cycle time found."""
        return (
            not self.plan.failures
            and bool(getattr(self.verification, "ok", False))
            and self.timing is not None
        )

    # One shape with the several-robot result (robocell.cell.linked.LinkedResult): a
    # script written for one kind of cell reads the other.
    @property
    def robots(self) -> dict[str, CellResult]:
        """Robot id → its one-robot result (here: this result, under the robot's id)."""
        return {self.loaded.cell.the_robot.id: self}

    @property
    def moves(self) -> list[PlannedMove]:
        """Every planned move of the cycle; ``move.robot`` names its robot."""
        return list(self.plan.moves)

    @property
    def cell_net(self) -> Any:
        """The verified Petri net of the cell (robocell.cell.logic.CellNet; ``.net`` is the Net)."""
        return getattr(self.verification, "cell_net", None)

    def to_dict(self) -> dict[str, Any]:
        return result_dict(self)

    def __repr__(self) -> str:
        t = f"{self.timing.cycle_time:.2f} s" if self.timing is not None else "no cycle time"
        ok = "ok" if self.ok else "not ok"
        return f"<CellResult {self.loaded.cell.name!r}: scene {self.scene}, {t}, {ok}>"

    def __str__(self) -> str:
        from robocell.cell.summary import summary_lines

        return "\n".join(summary_lines(self.to_dict()))

    def _repr_html_(self) -> str:
        """Jupyter: the cell's 3D view with its cycle played back (docs/view.md)."""
        from robocell.view import ViewDisplay, cell_scene

        return ViewDisplay(cell_scene(self.to_dict()))._repr_html_()


def applicable_scenes(lc: LoadedCell) -> list[str]:
    c = lc.cell
    out = ["one_gripper"]
    if c.storage:
        out.append("one_gripper_storage")
    if len(c.grippers) == 2 and c.tool_changer is None:
        out.append("two_grippers")
    return out


def _base_cycle(lc: LoadedCell, scene: str) -> ServiceCycle:
    if scene == "custom":
        assert lc.cell.order is not None
        try:
            return logic.custom_cycle(lc.cell, lc.cell.order)
        except (ValueError, RobocellError) as err:
            raise lc.error("order", str(err)) from None
    return service_cycle(lc.cell, scene)


#: Bound (s) of the service-order search that ``cell run`` adds to every report.
REPORT_SEARCH_SECONDS = 2.0


def _plan_scene(lc: LoadedCell, scene: str, full: bool = True) -> tuple[CellPlan, ServiceCycle]:
    cycle = _base_cycle(lc, scene)
    return plan_best_branch(lc, cycle, full)


def plan_cell(
    cell: str | PathLike[str] | LoadedCell,
    scene: str | None = None,
    progress: Progress = _quiet,
    service_order: bool | None = None,
    max_seconds: float = 10.0,
) -> CellResult | LinkedResult:
    """Plan, verify and time a cell; ``scene`` overrides the file's (``auto`` picks the
    fastest scene that works, ``optimal`` searches the service order). Every applicable
    scene is planned and compared. ``service_order=True`` also searches the optimal
    service order when the scene is another one (for the comparison; default: only for
    ``optimal``), within ``max_seconds``.

    A cell with several robots (``robots:``) is planned station by station and verified
    and timed as a whole: the result is a :class:`robocell.cell.linked.LinkedResult`."""
    t0 = time.perf_counter()
    lc = cell if isinstance(cell, LoadedCell) else load_cell(cell)
    read_ms = (time.perf_counter() - t0) * 1e3
    if lc.cell.robots is not None:
        from robocell.cell.linked import plan_linked

        linked = plan_linked(lc, scene, progress)
        linked.phases_ms = {"read": read_ms, **linked.phases_ms}
        return linked
    res = plan_one_robot(lc, scene, progress, service_order, max_seconds)
    res.phases_ms = {"read": read_ms, **res.phases_ms}
    if res.timing is not None:  # the Gantt row of a robot is "robot <id>" in every result
        res.timing = res.timing.renamed(f"robot {lc.cell.the_robot.id}")
    return res


def plan_one_robot(
    lc: LoadedCell,
    scene: str | None = None,
    progress: Progress = _quiet,
    service_order: bool | None = None,
    max_seconds: float = 10.0,
) -> CellResult:
    """The one-robot pipeline of :func:`plan_cell` (also each station of a several-robot cell)."""
    phases: dict[str, float] = {}
    wanted = "custom" if (scene is None and lc.cell.order) else (scene or lc.cell.scene)
    if wanted not in (*SCENES, "auto", "custom", "optimal"):
        raise lc.error("scene", f"unknown scene `{wanted}`; use one of {', '.join(SCENES)}, auto or optimal")
    planned: dict[str, tuple[CellPlan, ServiceCycle]] = {}
    t1 = time.perf_counter()
    scenes = applicable_scenes(lc) if lc.compare or wanted not in SCENES else [wanted]
    for s in scenes + (["custom"] if wanted == "custom" else []):
        progress(f"planning the {s} scene: IK at the characteristic points, joint splines, drive forces")
        # the scene the cell runs (any of them for auto) is planned on every near branch;
        # the others, shown for comparison, on the best-estimate branch
        planned[s] = _plan_scene(lc, s, full=wanted in (s, "auto"))
    phases["plan"] = (time.perf_counter() - t1) * 1e3
    t2 = time.perf_counter()
    progress("verifying and timing every scene (Petri net reachability, max-plus cycle time)")
    results = timing.compare_scenes(lc.cell, lambda c: _durations_for(lc, planned, c), only=scenes)
    if wanted == "custom":
        results.append(_custom_result(lc, planned["custom"][1]))
    phases["verify_and_time"] = (time.perf_counter() - t2) * 1e3
    so = None
    if wanted == "optimal" or (service_order and lc.cell.tool_changer is None):
        from robocell.cell.service_order import optimize_order

        t3 = time.perf_counter()
        branch = next((b.branch for b in planned["one_gripper"][0].branches if b.chosen), None)
        so, best = optimize_order(lc, branch, progress, max_seconds, known=planned)
        if best is not None:
            planned["optimal"] = (best.plan, best.cycle)
            results.append(best.result)
        phases["service_order"] = (time.perf_counter() - t3) * 1e3
        phases.update({f"service_order.{k}": v for k, v in so.travel.phases_ms.items()})
        if so.textbook_scene is not None:  # the optimum is that scene, planned already
            so.cycle_time = next((r.cycle_time for r in results if r.scene == so.textbook_scene), None)
        if so.textbook_scene is not None and wanted == "optimal":
            wanted = so.textbook_scene
            planned[wanted][0].info.append(
                f"service order: the textbook scene {wanted} is the optimal order of this layout "
                f"({so.estimate:.2f} s on the travel times; lower bound {so.lower_bound:.2f} s)"
            )
    if wanted == "optimal" and "optimal" not in planned:
        wanted = "auto"  # nothing found: the fastest textbook scene (the reason is in service_order)
    chosen = _fastest(results) if wanted == "auto" else wanted
    if chosen == "optimal":
        chosen = _optimal_or_textbook(results, planned)
    row = next(x for x in results if x.scene == chosen)
    plan, cycle = planned[chosen]
    ver = row.verification if row.verification is not None else logic.verify(lc.cell, cycle)
    phases.update({f"plan.{k}": v for k, v in plan.phases_ms.items()})
    kind = classify(lc, plan.robot, posture(lc, plan.robot))
    return CellResult(lc, chosen, plan, cycle, ver, row.timing, results, phases, kind, so)


def _custom_result(lc: LoadedCell, cycle: ServiceCycle) -> timing.SceneResult:
    """Verification (and timing, if it works) of the cell's own service order."""
    v = logic.verify(lc.cell, cycle)
    if not v.ok:
        why = v.deadlocks[0].explanation if v.deadlocks else "; ".join(v.messages)
        return timing.SceneResult(
            "custom", True, f"the cycle does not work: {why}", False, None, None, None, {}, None, v
        )
    t = timing.time_cycle(lc.cell, cycle)
    return timing.SceneResult(
        "custom",
        True,
        None,
        True,
        t.cycle_time,
        t.throughput_per_hour,
        t.robot.utilization,
        {m: mt.idle for m, mt in t.machines.items()},
        t,
        v,
    )


def _durations_for(
    lc: LoadedCell, planned: dict[str, tuple[CellPlan, ServiceCycle]], cycle: ServiceCycle
) -> ServiceCycle:
    """The cycle of a scene with its planned durations (planning it if not done yet)."""
    if cycle.scene not in planned:
        planned[cycle.scene] = _plan_scene(lc, cycle.scene)
    return planned[cycle.scene][1]


def _optimal_or_textbook(results: list[timing.SceneResult], planned: dict[str, Any]) -> str:
    """``optimal``, unless a textbook scene (a member of the searched set, planned from
    another starting operation) planned faster: then that scene, said in an info line."""
    opt = next(r for r in results if r.scene == "optimal")
    book = _fastest(results)
    row = next((r for r in results if r.scene == book and r.ok), None)
    if row is None or row.cycle_time is None or opt.cycle_time is None or opt.cycle_time <= row.cycle_time:
        return "optimal"
    planned[book][0].info.append(
        f"service order: the textbook scene {book} is the optimal order here and planned "
        f"{opt.cycle_time - row.cycle_time:.3f} s faster than the same cycle started elsewhere; it is kept"
    )
    return book


def _fastest(results: list[timing.SceneResult]) -> str:
    """The fastest of the textbook scenes that works (``scene: auto``)."""
    ok = [r for r in results if r.ok and r.cycle_time is not None and r.scene in SCENES]
    if not ok:
        return "one_gripper"
    return min(ok, key=lambda r: float(r.cycle_time or 0.0)).scene


def run_cell(
    path: str | PathLike[str],
    out_dir: str | PathLike[str],
    force: bool = False,
    scene: str | None = None,
    progress: Progress = stderr_progress,
) -> tuple[CellResult | LinkedResult, Path]:
    """Plan, verify, time and write ``out_dir/index.html`` and ``out_dir/result.json``
    (a :class:`LinkedResult` for a cell of several robots)."""
    from robocell.cell.report import write_report

    check_out_dir(Path(out_dir), force)
    result = plan_cell(path, scene, progress, service_order=True, max_seconds=REPORT_SEARCH_SECONDS)
    progress("writing the report")
    t = time.perf_counter()
    data = result.to_dict()
    index = write_report(data, Path(out_dir), force=force, progress=progress)
    result.phases_ms["report"] = (time.perf_counter() - t) * 1e3
    return result, index


def check_out_dir(out: Path, force: bool) -> None:
    """Refuse a non-empty report directory without ``force`` — before any work is done, so
    nothing the user wrote is overwritten."""
    from robocell.errors import InputError

    if out.exists() and not out.is_dir():
        raise InputError(f"{out} exists and is not a directory; choose another --out")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise InputError(f"{out} is not empty; robocell does not overwrite it without --force")


# ---- result.json ----------------------------------------------------------------------
def _list(a: Any) -> Any:
    return np.asarray(a).tolist()


def result_dict(r: CellResult) -> dict[str, Any]:
    """``result.json``: the same keys as a several-robot cell's
    (robocell.cell.linked.linked_result_dict), with its one robot under its id."""
    lc, plan = r.loaded, r.plan
    c = lc.cell
    robot = plan.robot
    rid = c.the_robot.id
    layout = _layout(r)
    layout["robots"] = [{"id": rid, **layout["robot"]}]
    return {
        "cell": {
            "name": c.name,
            "description": c.description,
            "file": lc.file,
            "scene": r.scene,
            "criterion": c.criterion,
            "robot": robot.name,
            "robots": [{"id": rid, "model": robot.name, "scene": r.scene}],
            "transfers": [],
        },
        "classification": r.classification.to_dict() if r.classification else None,
        "layout": layout,
        "moves": [
            {**_move(pm, plan, _equipment_frames(lc), c.criterion), "robot": pm.robot} for pm in plan.moves
        ],
        "joint_names": robot.joint_names,
        "prismatic": robot.prismatic,
        "operations": [
            {
                "index": i,
                "action": s.action,
                "equipment": s.equipment,
                "gripper": s.gripper,
                "duration": s.duration,
            }
            for i, s in enumerate(r.cycle.steps)
            if isinstance(s, Operation)
        ],
        "fitness": fitness(r),
        "petri": {
            **(r.verification.to_dict() if hasattr(r.verification, "to_dict") else {}),
            "transfer_zones_exclusive": {},
        },
        "timing": _timing_dict(r, rid),
        "branches": [b.to_dict() for b in plan.branches],
        "service_order": service_order_dict(r),
        "warnings": plan.warnings,
        "notes": plan.notes,
        "info": plan.info,
        "failures": [f.to_dict() for f in plan.failures],
        "phases_ms": r.phases_ms,
        "stations": [],
        # each robot's digital I/O for the exported programs (robocell.cell.signals)
        "io": {rid: io_dict(lc, list(robot.prismatic))},
    }


def service_order_dict(r: CellResult) -> dict[str, Any] | None:
    """The optimal service order against the cell as written and the textbook scenes."""
    so = r.service_order
    if so is None:
        return None
    rows = {x.scene: x.cycle_time for x in r.scenes}
    written: str = r.loaded.cell.scene if not r.loaded.cell.order else "custom"
    if written in ("auto", "optimal"):  # compare with the best textbook scene
        written = _fastest(r.scenes)
    as_written = rows.get(written)
    best = so.cycle_time
    saving = (as_written - best) if (as_written is not None and best is not None) else None
    return {
        **so.to_dict(),
        "as_written": {"scene": written, "cycle_time": as_written},
        "scenes_planned": {k: v for k, v in rows.items() if k != "optimal"},
        "saving": saving,
        "saving_percent": 100.0 * saving / as_written if saving is not None and as_written else None,
    }


def _timing_dict(r: CellResult, rid: str) -> dict[str, Any]:
    """The timing keys of a several-robot cell: ``robots`` by id (no separate ``robot``),
    ``station_cycle_times``, the scene comparison."""
    t = r.timing.to_dict() if r.timing is not None else {"error": "the cycle could not be timed"}
    robot = t.pop("robot", None)
    ct = t.get("cycle_time")
    return {
        **t,
        "robots": {rid: robot} if robot is not None else {},
        "station_cycle_times": {rid: ct} if ct is not None else {},
        "stations": [
            {
                "robot": rid,
                "scene": r.scene,
                "machines": list(r.loaded.cell.route),
                "takes_from": r.loaded.cell.input,
                "puts_into": r.loaded.cell.output,
                "cycle_time_alone": ct,
            }
        ],
        "scenes": [s.to_dict() for s in r.scenes],
    }


def _layout(r: CellResult) -> dict[str, Any]:
    lc, plan = r.loaded, r.plan
    eqs = []
    for e in lc.cell.equipment:
        st = plan.stations.get(e.id)
        ls = length_scale(lc.cell.units)
        E = frame_pose(e.frame, lc.cell.units)
        point = st.part[:3, 3] if st else (E @ np.append(np.asarray(e.point) * ls, 1))[:3]
        eqs.append(
            {
                "id": e.id,
                "kind": e.kind,
                "name": e.name or e.id,
                "frame": _list(E),
                "point": _list(point),
                "approach": _list(st.approach[:3, 3]) if st else None,
                "removal": e.removal_direction(),
                "entry": e.entry or "+X",
                "zone_group": e.zone_group,
                "processing_time": e.processing_time,
            }
        )
    return {
        "equipment": eqs,
        "robot": {
            "name": plan.robot.name,
            "base": _list(plan.robot.base),
            "reach": robot_reach(plan.robot),
            **view_robot(plan.robot, urdf=_urdf_file(lc)),
        },
        "obstacles": [_footprint(b) for b in cell_boxes(lc).boxes if b.name != "the floor"],
    }


def _urdf_file(lc: LoadedCell) -> Path | None:
    """The URDF the cell's robot was loaded from (its visuals are drawn in the 3D view), or None."""
    from robocell.robot import URDF_SUFFIXES

    candidate = lc.base_dir / lc.cell.the_robot.model
    return candidate if candidate.name.lower().endswith(URDF_SUFFIXES) and candidate.is_file() else None


def _footprint(b: Box) -> dict[str, Any]:
    """An obstacle box as its name, height range and XY footprint (cell frame, m)."""
    lo, hi = b.lo, b.hi
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    world = corners @ b.pose[:3, :3].T + b.pose[:3, 3]
    ring = world[[0, 2, 6, 4], :2]  # bottom face, in order around it
    return {
        "name": b.name,
        "footprint": _list(ring),
        "z": [float(world[:, 2].min()), float(world[:, 2].max())],
    }


def _equipment_frames(lc: LoadedCell) -> dict[str, Any]:
    """Equipment id → its frame in the cell frame (4, 4), SI."""
    return {e.id: frame_pose(e.frame, lc.cell.units) for e in lc.cell.equipment}


def _in_frame(frame: Any, xyz: Any) -> list[float]:
    """A cell-frame point expressed in ``frame`` (4, 4)."""
    return _list(frame[:3, :3].T @ (np.asarray(xyz) - frame[:3, 3]))


def _move(pm: Any, plan: CellPlan, frames: dict[str, Any], criterion: str = "duration") -> dict[str, Any]:
    v = pm.chosen
    samples = {}
    if v is not None:
        samples = {
            "t": _list(v.t),
            "q": _list(v.q),
            "qd": _list(v.qd),
            "qdd": _list(v.qdd),
            "tau": _list(v.tau),
            "tool_xyz": _list(v.tool_xyz),
        }
    finite = lambda a: [None if not np.isfinite(x) else float(x) for x in a]  # noqa: E731
    return {
        "index": pm.index,
        "source": pm.move.source,
        "target": pm.move.target,
        "loaded": pm.move.loaded,
        "gripper": ",".join(g for g, h in pm.move.holding if h) or pm.move.holding[0][0],
        "duration": pm.duration,
        # per-joint motion A_H → A_K (rad / m): which way and how far each joint turns
        "turn": _list(pm.turn),
        "variant": v.label if v else None,
        "points": [
            {
                "name": p.name,
                "equipment": p.equipment,
                "xyz": _list(p.pose[:3, 3]),
                # the same point in its equipment's frame and in the robot's base frame
                "xyz_equipment": _in_frame(frames[p.equipment], p.pose[:3, 3])
                if p.equipment in frames
                else None,
                "xyz_robot": _in_frame(plan.robot.base, p.pose[:3, 3]),
                "q": _list(p.q),
                "fk_error": p.error,
            }
            for p in pm.points
        ],
        "samples": samples,
        # the joint law itself, to sample the move at any rate (robocell.export)
        "law": _law(v, pm.points) if v is not None else None,
        "limits": {
            "q_min": finite(plan.robot.qlim[:, 0]),
            "q_max": finite(plan.robot.qlim[:, 1]),
            "qd_max": _list(plan.vmax),
            "qdd_max": _list(plan.amax),
            "tau_max": finite(plan.tau_max),
            # the robot file's drive limits (the cell's are these times its fractions)
            "qd_drive": finite(plan.robot.velocity_limits),
            "qdd_drive": finite(plan.robot.acceleration_limits),
        },
        "peak_tau": _list(np.abs(v.tau).max(axis=0)) if v else [],
        "rms_tau": _list(np.sqrt((v.tau**2).mean(axis=0))) if v else [],
        "violations": pm.violations,
        "variants": [
            {
                "label": x.label,
                **{k: (None if not np.isfinite(val) else val) for k, val in x.metrics.items()},
                "chosen": x is v,
                "rejected": (
                    f"not straight: {pm.forced_by} asks for the straight departure/approach"
                    if pm.forced_by and x is not v
                    else rejection_reason(x, v, criterion, plan.robot, plan.vmax, plan.amax)
                ),
            }
            for x in pm.variants
        ],
    }


def _law(v: Any, points: list[Any]) -> dict[str, Any]:
    """A move's joint law: ``polynomial`` — the spline's knot ``times`` (s) and per segment
    and joint the coefficients in local time s = t − t_m (lowest power first, rad or m);
    ``samples`` — a tracked motion known at its samples only (interpolate them: quintic
    Hermite on q, q̇, q̈). ``point_times``: when the move passes A_H, A_Y, A_П, A_K (s)."""
    q = np.asarray(v.q)
    if v.spline is not None:
        times, values = np.asarray(v.spline.times), np.asarray(v.spline.knots)
    else:
        times, values = np.asarray(v.t), q
    at, k = [], 0
    for p in points:  # each point at the first knot (sample) nearest it after the last one
        d = np.linalg.norm(values[k:] - np.asarray(p.q), axis=1)
        k += int(np.argmin(d))
        at.append(float(times[k]))
    law: dict[str, Any] = {"kind": "samples", "point_times": at}
    if v.spline is not None:
        law = {
            "kind": "polynomial",
            "times": _list(times),
            "coefficients": [_list(c) for c in v.spline.coefficients()],
            "point_times": at,
        }
    return law


def fitness(r: CellResult) -> dict[str, Any]:
    """§14.5: does the robot fit the cell — reach, payload (drive forces when loaded), speed."""
    plan = r.plan
    msgs = []
    unreachable = [f for f in plan.failures if f.what.startswith("point")]
    msgs.append(
        "reach: every characteristic point is reachable"
        if not unreachable
        else f"reach: {len(unreachable)} point(s) out of reach"
    )
    ratios = [x.metrics.get("peak_force_ratio", float("nan")) for pm in plan.moves for x in [pm.chosen] if x]
    finite = [x for x in ratios if np.isfinite(x)]
    if finite:
        worst = max(finite)
        msgs.append(
            f"payload: peak drive force {worst * 100:.0f}% of the effort limit"
            + (" — too heavy" if worst > 1 else "")
        )
    else:
        msgs.append("payload: the robot file gives no effort limits; drive forces not checked")
    over = [f for f in plan.failures if "leaves its limits" in f.reason]
    msgs.append(
        "speed: every move within the joint velocity/acceleration limits"
        if not over
        else f"limits: {len(over)} violation(s)"
    )
    ok = not unreachable and not over and (not finite or max(finite) <= 1)
    return {"ok": ok, "messages": msgs}
