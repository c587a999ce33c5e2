"""robocell.export (docs/export.md): the planned cycle as joint targets, ROS trajectories and
robot programs, checked against the plan itself.

- Joint targets: rows at exactly k / rate, one cycle; where the robot rests after a move
  its joints are at the move's A_K and the robot's FK puts the tool at the planned point
  (1e-9 m); inside a move they equal the planned spline evaluated by the Rust core.
- Programs: each language is read back by tests/program_parsers.py; the joint targets are
  the moves' A_Y, A_П, A_K in order, the speeds respect every joint's limit and take the
  planned time, and the I/O sequence is the one the verified net implies, derived here
  from the net's arcs, in the order of the timed net's own simulation.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from robocell.cell import plan_cell
from robocell.cell.report import _jsonable
from robocell.cli import main
from robocell.errors import InputError, RobocellError
from robocell.export import FORMATS, export_cell, program_texts, write_joint_targets, write_program
from robocell.petri import Net

from tests.conftest import ROOT
from tests.program_parsers import Program, _fold_pulses, parse_krl, parse_rapid, parse_urscript

#: The demo, two robots with a transfer table, two grippers over five machines (URScript
#: configurable I/O), a lathe emptied by its own catcher, a gripper change at a tool stand.
CELLS = ("two_machine_cell", "two_robot_cell", "group_cell", "lathe_cell", "gripper_change_cell")


@pytest.fixture(scope="module")
def planned() -> dict[str, tuple[Any, dict[str, Any]]]:
    out = {}
    for name in CELLS:
        r = plan_cell(ROOT / "examples" / "cells" / f"{name}.yaml")
        out[name] = (r, _jsonable(r.to_dict()))
    return out


@pytest.fixture(scope="module")
def result_dirs(planned, tmp_path_factory) -> dict[str, Path]:
    out = {}
    for name, (_, d) in planned.items():
        p = tmp_path_factory.mktemp(name)
        (p / "result.json").write_text(json.dumps(d), encoding="utf-8")
        out[name] = p
    return out


def _robots(r: Any) -> dict[str, Any]:
    """Robot id → its one-robot result (plan, robot model)."""
    return r.robots


def _point(m: dict[str, Any], name: str) -> dict[str, Any]:
    return next(p for p in m["points"] if p["name"] == name)


# ---- joint targets --------------------------------------------------------------------
@pytest.mark.parametrize("name", CELLS)
@pytest.mark.parametrize("rate", [10.0, 125.0])
def test_joint_targets_replay_to_the_planned_points(planned, name: str, rate: float) -> None:
    r, d = planned[name]
    T = d["timing"]["cycle_time"]
    texts = program_texts(d, "csv", rate)
    jtexts = program_texts(d, "json", rate)
    for rid, one in _robots(r).items():
        rows = list(csv.reader(io.StringIO(texts[f"{rid}.csv"])))
        head, body = rows[0], rows[1:]
        n = one.plan.robot.n
        assert head[0] == "t" and head[1 : 1 + n] == [f"q.{j}" for j in one.plan.robot.joint_names]
        t = np.array([float(x[0]) for x in body])
        q = np.array([[float(v) for v in x[1 : 1 + n]] for x in body])
        # rates respected: t = k / rate over one cycle, monotone
        assert len(t) == math.ceil(T * rate - 1e-9) and t[-1] < T
        np.testing.assert_allclose(t, np.arange(len(t)) / rate, rtol=0, atol=1e-12)
        assert np.all(np.diff(t) > 0)
        doc = json.loads(jtexts[f"{rid}.json"])
        np.testing.assert_allclose(doc["q"], q, rtol=0, atol=1e-15)
        plan_moves = {pm.index: pm for pm in one.plan.moves}
        checked_rest = checked_move = 0
        starts = sorted(m["start"] for m in doc["moves"])
        for jm in doc["moves"]:
            pm = plan_moves[jm["index"]]
            # the exact points are the plan's, at the spline's knots
            for p, pp in zip(jm["points"], pm.points, strict=True):
                np.testing.assert_allclose(p["q"], pp.q, atol=1e-15)
            # rows where the robot rests after the move (until the next one starts, or the
            # end of the window): at A_K, and FK puts the tool there
            nxt = min([x for x in starts if x > jm["start"] + 1e-9] or [T])
            rest = (t > jm["end"] + 1e-9) & (t < nxt - 1e-9)
            for qi in q[rest]:
                np.testing.assert_allclose(qi, pm.points[3].q, rtol=0, atol=1e-12)
                xyz = one.plan.robot.fkine(qi)[:3, 3]
                np.testing.assert_allclose(xyz, pm.points[3].pose[:3, 3], rtol=0, atol=1e-9)
                checked_rest += 1
            # rows inside the move: the planned law, evaluated independently by the core
            inside = (t > jm["start"]) & (t < jm["end"]) & (t >= 0)
            if pm.chosen.spline is not None and inside.any():
                want, _, _ = pm.chosen.spline.sample(t[inside] - jm["start"])
                np.testing.assert_allclose(q[inside], want, rtol=0, atol=1e-9)
                checked_move += int(inside.sum())
            elif inside.any():  # a tracked motion: near the chord of its samples
                v = pm.chosen
                local = t[inside] - jm["start"]
                k = np.clip(np.searchsorted(v.t, local) - 1, 0, len(v.t) - 2)
                h = (v.t[k + 1] - v.t[k])[:, None]
                bound = h**2 / 8 * np.maximum(np.abs(v.qdd[k]), np.abs(v.qdd[k + 1])) * 2 + 1e-9
                chord = np.array([np.interp(local, v.t, v.q[:, j]) for j in range(n)]).T
                assert np.all(np.abs(q[inside] - chord) <= bound)
                checked_move += int(inside.sum())
        assert checked_rest >= 1 and (checked_move >= 1 or rate < 100)


def test_a_sampled_law_is_exact_at_its_samples() -> None:
    from robocell.export.law import MoveLaw

    # a move whose chosen motion is the straight departure/approach (known only at its
    # samples): the demo's first move with that variant kept instead of its spline
    r = plan_cell(ROOT / "examples" / "cells" / "two_machine_cell.yaml")
    pm = r.plan.moves[0]
    pm.chosen = next(v for v in pm.variants if v.label.startswith("straight"))
    d = _jsonable(r.to_dict())
    m = d["moves"][0]
    assert m["law"]["kind"] == "samples"
    law = MoveLaw.from_move(m, "move")
    s = m["samples"]
    q, qd, qdd = law.sample(np.asarray(s["t"]))
    np.testing.assert_allclose(q, s["q"], atol=1e-12)
    np.testing.assert_allclose(qd, s["qd"], atol=1e-9)
    np.testing.assert_allclose(qdd, s["qdd"], atol=1e-6)
    # and continuous across them: just before and just after an interior sample agree
    ti = np.asarray(s["t"][1:-1])
    left, right = law.sample(ti - 1e-9)[0], law.sample(ti + 1e-9)[0]
    np.testing.assert_allclose(left, right, atol=1e-7)


def test_polynomial_law_matches_random_times(planned) -> None:
    """Randomised: the law read from result.json against the planned spline."""
    from robocell.export.law import MoveLaw

    r, d = planned["two_machine_cell"]
    rng = np.random.default_rng(7)
    for pm, m in zip(r.plan.moves, [x for x in d["moves"]], strict=True):
        if pm.chosen.spline is None:
            continue
        law = MoveLaw.from_move(m, "move")
        ts = rng.uniform(0, pm.duration, 50)
        for a, b in zip(law.sample(ts), pm.chosen.spline.sample(ts), strict=True):
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-8)


# ---- ROS ------------------------------------------------------------------------------
def test_ros_messages_are_the_moves(planned) -> None:
    r, d = planned["two_machine_cell"]
    texts = program_texts(d, "ros", 50.0)
    moves = [m for m in d["moves"]]
    assert len(texts) == len(moves)
    for (fname, text), m in zip(texts.items(), moves, strict=True):
        assert fname.startswith(f"R1_move{m['index']:02d}_")
        assert text.endswith("\n---\n")
        msg = yaml.safe_load(text.removesuffix("---\n"))
        assert msg["joint_names"] == d["joint_names"]
        assert msg["header"]["frame_id"] == ""
        pts = msg["points"]
        times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in pts]
        assert times[0] == 0 and all(b > a for a, b in zip(times, times[1:], strict=False))
        assert abs(times[-1] - m["duration"]) < 1e-9
        np.testing.assert_allclose(np.diff(times[:-1]), 1 / 50.0, atol=1e-9)
        np.testing.assert_allclose(pts[0]["positions"], _point(m, "A_H")["q"], atol=1e-12)
        np.testing.assert_allclose(pts[-1]["positions"], _point(m, "A_K")["q"], atol=1e-12)
        np.testing.assert_allclose(pts[-1]["velocities"], 0, atol=1e-9)
        assert all(p["effort"] == [] for p in pts)


# ---- the programs ---------------------------------------------------------------------
def _module(places: dict[str, Any], pid: str) -> str:
    return str(places[pid].get("module") or "")


def expected_cycle(d: dict[str, Any], rid: str) -> tuple[list[str], list[tuple[Any, ...]], list[list[float]]]:
    """(the robot's transitions in its circuit, the I/O events the net implies, the joint
    targets) — derived here from the net's arcs and the plan, apart from robocell.export."""
    one = len(d["cell"]["robots"]) == 1
    pre = "" if one else f"{rid}."
    net = d["petri"]
    places = {p["id"]: p for p in net["places"]}
    kinds = {e["id"]: e["kind"] for e in d["layout"]["equipment"]}
    sig = {s["key"]: s for s in d["io"][rid]["signals"]}
    moves = {m["index"]: m for m in d["moves"] if m["robot"] == rid}
    ops = {o["index"]: o for o in d["operations"] if o.get("robot", rid) == rid}
    step_of = {}
    for t in net["transitions"]:
        for p in t["inputs"]:
            if p.startswith(f"{pre}robot_"):
                step_of[p] = t
    order, p = [], f"{pre}robot_0"
    while True:
        t = step_of[p]
        order.append(t)
        p = next(x for x in t["outputs"] if x.startswith(f"{pre}robot_"))
        if p == f"{pre}robot_0":
            break
    events: list[tuple[Any, ...]] = []
    targets: list[list[float]] = []
    for t in order:
        for pid in [*t["inputs"], *t["reads"]]:
            mod = _module(places, pid)
            if mod.endswith(" zone"):
                eq = mod.removesuffix(" zone")
                events += [("set", sig[f"{eq}.request"], True), ("wait", sig[f"{eq}.granted"])]
            elif mod in kinds:
                state = {"blank": "ready", "room": "ready"}.get(pid[len(mod) + 1 :], pid[len(mod) + 1 :])
                if f"{mod}.{state}" in sig:
                    events.append(("wait", sig[f"{mod}.{state}"]))
        k = t["step"]
        if k in moves:
            targets += [_point(moves[k], n)["q"] for n in ("A_Y", "A_П", "A_K")]
            events.append(("move",))
        else:
            op = ops[k]
            if op["action"] == "change":  # the tool changer uncouples, the stand presents the other
                release = sig[f"{op['equipment']}.release"]
                events += [("set", release, True), ("dwell", op["duration"]), ("set", release, False)]
            else:
                events.append(("set", sig[f"{op['gripper']}.close"], op["action"] in ("take", "unload")))
                events.append(("dwell", op["duration"]))
        for pid in t["outputs"]:
            mod = _module(places, pid)
            if mod.endswith(" zone") and pid not in t["inputs"]:
                events.append(("set", sig[f"{mod.removesuffix(' zone')}.request"], False))
            elif mod in kinds and pid.endswith("_working"):
                events.append(("pulse", sig[f"{mod}.start"]))
    return [t["id"] for t in order], _zone_last(events), targets


def _zone_last(events: list[tuple[Any, ...]]) -> list[tuple[Any, ...]]:
    """Within a step's waits, the zone request and grant come after the other conditions."""
    out: list[tuple[Any, ...]] = []
    i = 0
    while i < len(events):
        if events[i][0] == "set" and events[i][2] and events[i][1]["key"].endswith(".request"):
            j = i + 2
            while j < len(events) and events[j][0] == "wait":
                j += 1
            out += events[i + 2 : j] + events[i : i + 2]
            i = j
            continue
        out.append(events[i])
        i += 1
    return out


def simulated_order(d: dict[str, Any], rid: str) -> list[str]:
    """The robot's transitions in the order the timed net fires them, one period from the
    first firing of its step 0 in the periodic regime (robocell.petri's simulation)."""
    net = Net.from_dict(d["petri"]["net"])
    run = net.simulate_timed(max_firings=20_000)
    pre = "" if len(d["cell"]["robots"]) == 1 else f"{rid}."
    steps = {
        t["id"] for t in d["petri"]["transitions"] if t.get("step") is not None and t["id"].startswith(pre)
    }
    fired = [f.transition for f in run.trace if f.transition in steps]
    first = next(t["id"] for t in d["petri"]["transitions"] if t["id"] in steps and t["step"] == 0)
    k = len(fired) // 2
    while fired[k] != first:
        k += 1
    return fired[k : k + len(steps)]


def _as(events: list[tuple[Any, ...]], key: str) -> list[tuple[Any, ...]]:
    """The expected events with signals as a language names them (``index`` or ``name``)."""
    out = []
    for e in events:
        if e[0] in ("set", "wait", "pulse"):
            s = e[1]
            ref = s["name"] if key == "name" else (("in" if s["direction"] == "in" else "out"), s["index"])
            out.append((e[0], ref, *e[2:]))
        else:
            out.append(e)
    return out


def _moves_in(loop: list[tuple[Any, ...]]) -> list[tuple[Any, ...]]:
    return [e for e in loop if e[0] == "move"]


def _collapse(expected: list[tuple[Any, ...]]) -> list[tuple[Any, ...]]:
    return [("dwell", round(e[1], 3)) if e[0] == "dwell" else e for e in expected]


def _collapse_parsed(loop: list[tuple[Any, ...]]) -> list[tuple[Any, ...]]:
    out: list[tuple[Any, ...]] = []
    run = 0
    for e in loop:
        if e[0] == "move":
            run += 1
            if run == 1:
                out.append(("move",))
            if run == 3:
                run = 0
            continue
        run = 0
        out.append(("dwell", round(e[1], 3)) if e[0] == "dwell" else e)
    return out


def _to_rad(q: list[float], prismatic: list[bool]) -> np.ndarray:
    return np.array([v / 1000.0 if pr else math.radians(v) for v, pr in zip(q, prismatic, strict=True)])


@pytest.mark.parametrize("name", CELLS)
@pytest.mark.parametrize("language", ["urscript", "rapid", "krl"])
def test_programs_follow_the_plan_and_the_verified_net(planned, name: str, language: str) -> None:
    r, d = planned[name]
    texts = program_texts(d, language)
    for rid, one in _robots(r).items():
        stem = f"robocell_{rid}"
        prismatic = one.plan.robot.prismatic
        if language == "urscript":
            prog = parse_urscript(texts[f"{stem}.script"])
            ref, to_si = "index", lambda q: np.asarray(q)
        elif language == "rapid":
            prog = parse_rapid(texts[f"{stem}.mod"])
            ref, to_si = "name", lambda q, pr=prismatic: _to_rad(q, pr)
        else:
            prog = parse_krl(texts[f"{stem}.src"], texts[f"{stem}.dat"])
            ref, to_si = "index", lambda q, pr=prismatic: _to_rad(q, pr)
        assert prog.name == stem
        order, events, targets = expected_cycle(d, rid)
        # the program's order is the net's verified firing order
        assert order == simulated_order(d, rid)
        want = _collapse(_as(events, ref))
        if language == "urscript":  # no pulse instruction: on, sleep, off reads as a pulse
            want = _fold_pulses(Program(stem, [], want)).loop
        assert _collapse_parsed(prog.loop) == want
        moves = _moves_in(prog.loop)
        assert len(moves) == len(targets)
        for mv, q in zip(moves, targets, strict=True):
            np.testing.assert_allclose(to_si(mv[1]), q, rtol=0, atol=2e-8)
        # the start: the last move's A_K, every gripper as μ0 has it (open)
        start = _moves_in(prog.setup)
        assert len(start) == 1
        np.testing.assert_allclose(to_si(start[0][1]), targets[-1], atol=2e-8)
        _check_speeds(language, moves, targets, one, d, rid)


def _trapezoid(x: float, v: float, a: float) -> float:
    return x / v + v / a if x >= v * v / a else 2 * math.sqrt(x / a)


def _check_speeds(language: str, moves, targets, one, d, rid) -> None:
    """Every joint inside its limit; each move takes the planned time between its points,
    or its least time when the plan flies through faster."""
    plan = one.plan
    vmax, amax = plan.vmax, plan.amax
    at = [t for pm in plan.moves for t in np.diff(_jsonable_point_times(d, rid, pm.index))]
    prev = np.asarray(targets[-1])
    for mv, q, planned in zip(moves, targets, at, strict=True):
        dq = np.abs(np.asarray(q) - prev)
        prev = np.asarray(q)
        lead = int(np.argmax(dq))
        scale = dq / dq[lead]
        if language == "urscript":
            a, v, t = mv[2]["a"], mv[2]["v"], mv[2]["t"]
            assert np.all(v * scale <= vmax * (1 + 1e-5)) and np.all(a * scale <= amax * (1 + 1e-5))
            assert abs(_trapezoid(dq[lead], v, a) - t) < 1e-4 * max(t, 1)
            assert t >= planned - 1e-5
        elif language == "rapid":
            assert mv[2]["T"] >= planned - 1e-4
            assert 1.0 <= mv[2]["speed"][0] <= 7000.0
        else:
            ref_v = np.where(np.isfinite(plan.robot.velocity_limits), plan.robot.velocity_limits, vmax)
            vel = np.array([mv[2]["vel"][j + 1] for j in range(len(q))])
            assert np.all(vel <= 100) and np.all(vel >= 1)
            # never faster than the plan's limit (rounded down; 1 % for axes that hardly move)
            assert np.all((vel <= 100 * vmax / ref_v + 1e-9) | (vel == 1))


def _jsonable_point_times(d, rid, index) -> list[float]:
    m = next(m for m in d["moves"] if m["robot"] == rid and m["index"] == index)
    return m["law"]["point_times"]


def test_io_block_names_and_numbers_reach_the_programs(tmp_path) -> None:
    src = (ROOT / "examples/cells/two_machine_cell.yaml").read_text(encoding="utf-8")
    io_block = (
        "  io:\n"
        "    outputs: {G1.close: {name: doGripClose, index: 5}, G1.open: 6}\n"
        "    inputs: {TO1.done: {name: diMill1Done, index: 9}, H1.ready: 2}\n"
        "    joint_sign: [-1, 1, 1, 1, 1, 1]\n"
        "    joint_offset: [90, 0, 0, 0, 0, 0]\n"
    )
    src = src.replace("  default_acceleration: 8", io_block + "  default_acceleration: 8", 1)
    cell = tmp_path / "cell.yaml"
    cell.write_text(src, encoding="utf-8")
    r = plan_cell(cell)
    d = _jsonable(r.to_dict())
    rapid = parse_rapid(program_texts(d, "rapid")["robocell_R1.mod"])
    names = {e[1] for e in rapid.loop if e[0] in ("set", "wait")}
    assert {"doGripClose", "do_G1_open", "diMill1Done", "di_H1_ready"} <= names
    ur = parse_urscript(program_texts(d, "urscript")["robocell_R1.script"])
    assert ("wait", ("in", 9)) in ur.loop and ("set", ("out", 5), True) in ur.loop
    assert ("set", ("out", 6), True) in ur.loop  # the second valve opens the gripper
    # controller joint 1 = −q1 + 90°
    first = _moves_in(rapid.loop)[0][1]
    q = _point(d["moves"][0], "A_Y")["q"]
    assert abs(first[0] - (90 - math.degrees(q[0]))) < 1e-5
    np.testing.assert_allclose(first[1:], np.degrees(q[1:]), atol=1e-5)


# ---- files, CLI, bad input ------------------------------------------------------------
def test_cli_writes_every_format_and_never_overwrites(result_dirs, capsys) -> None:
    res = result_dirs["two_robot_cell"]
    for fmt in FORMATS:
        assert main(["cell", "export", str(res), "--format", fmt, "--rate", "20"]) == 0
    written = sorted(p.name for p in (res / "export-krl").iterdir())
    assert written == ["robocell_R1.dat", "robocell_R1.src", "robocell_R2.dat", "robocell_R2.src"]
    assert sorted(p.name for p in (res / "export-urscript").iterdir()) == [
        "robocell_R1.script",
        "robocell_R2.script",
    ]
    capsys.readouterr()
    assert main(["cell", "export", str(res), "--format", "csv"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "exists; robocell does not overwrite it without --force" in err[0]
    assert main(["cell", "export", str(res), "--format", "csv", "--force"]) == 0


def test_cli_refuses_what_is_not_a_result(tmp_path, capsys) -> None:
    assert main(["cell", "export", str(tmp_path), "--format", "urscript"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a result directory (no result.json)" in err[0]
    assert main(["cell", "export", str(tmp_path), "--format", "urscript", "--rate", "0"]) == 2


def test_python_writers(planned, tmp_path) -> None:
    r, _ = planned["two_machine_cell"]
    paths = write_program(r, "krl", tmp_path / "cell")
    assert [p.name for p in paths] == ["cell.src", "cell.dat"]
    # KUKA wants the program named as its files
    src, dat = (p.read_text(encoding="utf-8") for p in paths)
    assert parse_krl(src, dat).name == "cell"
    with pytest.raises(InputError, match="not a KRL name"):
        write_program(r, "krl", tmp_path / "my cell")
    with pytest.raises(InputError, match="exists"):
        write_program(r, "krl", tmp_path / "cell")
    p = write_joint_targets(r, "csv", tmp_path / "q.csv", rate=5)
    assert p.read_text(encoding="utf-8").startswith("t,q.shoulder_pan")
    assert len(export_cell(r, "ros", tmp_path / "ros")) == len(r.plan.moves)
    two, _ = planned["two_robot_cell"]
    with pytest.raises(InputError, match="robots R1, R2"):
        write_program(two, "urscript", tmp_path / "x.script")
    assert write_program(two, "urscript", tmp_path / "r2.script", robot="R2")[0].is_file()
    for bad in (
        lambda: write_program(r, "gcode", tmp_path / "y"),
        lambda: write_joint_targets(r, "csv", tmp_path / "z.csv", rate=-1),
        lambda: write_program(two, "rapid", tmp_path / "w.mod", robot="R9"),
        lambda: program_texts(42, "csv"),
    ):
        with pytest.raises(RobocellError):
            bad()


def test_urscript_refuses_a_number_it_cannot_address(planned) -> None:
    _, d = planned["two_machine_cell"]
    d = json.loads(json.dumps(d))
    d["io"]["R1"]["signals"][0]["index"] = 16
    with pytest.raises(InputError, match="standard digital I/O 0–7 and configurable 8–15"):
        program_texts(d, "urscript")


def test_io_defaults_fill_the_free_numbers_in_table_order(tmp_path) -> None:
    from robocell.cell import load_cell
    from robocell.cell.signals import resolve_io

    src = (ROOT / "examples/cells/two_machine_cell.yaml").read_text(encoding="utf-8")
    plain = {
        s.key: (s.name, s.index)
        for s in resolve_io(load_cell(ROOT / "examples/cells/two_machine_cell.yaml").cell)
    }
    assert plain == {
        "TO1.done": ("di_TO1_done", 1),
        "TO1.free": ("di_TO1_free", 2),
        "TO2.done": ("di_TO2_done", 3),
        "TO2.free": ("di_TO2_free", 4),
        "G1.close": ("do_G1_close", 1),
        "TO1.start": ("do_TO1_start", 2),
        "TO2.start": ("do_TO2_start", 3),
    }
    # a number the file takes is skipped by the defaults; a name alone keeps its default number
    block = "  io: {inputs: {TO2.done: 1, TO1.free: diMill1Free}}\n"
    cell = tmp_path / "cell.yaml"
    cell.write_text(
        src.replace("  default_acceleration: 8", block + "  default_acceleration: 8", 1), encoding="utf-8"
    )
    got = {s.key: (s.name, s.index) for s in resolve_io(load_cell(cell).cell) if s.direction == "in"}
    assert got == {
        "TO1.done": ("di_TO1_done", 2),
        "TO1.free": ("diMill1Free", 3),
        "TO2.done": ("di_TO2_done", 1),
        "TO2.free": ("di_TO2_free", 4),
    }


def test_a_one_cycle_timing_window_exports_the_same_targets(planned, tmp_path) -> None:
    """With ``cycles_shown: 1`` the timing diagram's bars are cut at the window's ends; the
    joint targets are those of the two-cycle window."""
    src = (ROOT / "examples/cells/two_robot_cell.yaml").read_text(encoding="utf-8")
    cell = tmp_path / "cell.yaml"
    cell.write_text(src + "\ncycles_shown: 1\n", encoding="utf-8")
    one = program_texts(plan_cell(cell), "csv", 20.0)
    two = program_texts(planned["two_robot_cell"][1], "csv", 20.0)
    for rid in ("R1", "R2"):
        a = np.array(
            [[float(v) for v in row[:-1]] for row in list(csv.reader(io.StringIO(one[f"{rid}.csv"])))[1:]]
        )
        b = np.array(
            [[float(v) for v in row[:-1]] for row in list(csv.reader(io.StringIO(two[f"{rid}.csv"])))[1:]]
        )
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)


def test_each_language_refuses_a_robot_it_cannot_drive(planned) -> None:
    """URScript drives 6R arms only; RAPID and KRL at most six axes."""
    from robocell.export import krl, rapid, urscript
    from robocell.export.cycle import cycle_programs

    prog = cycle_programs(planned["two_machine_cell"][1])["R1"]
    prog.prismatic = [False] * 5 + [True]
    with pytest.raises(InputError, match="six revolute joints"):
        urscript.urscript(prog)
    seven = cycle_programs(planned["two_machine_cell"][1])["R1"]
    seven.start = (*seven.start, 0.0)
    seven.prismatic, seven.joint_sign, seven.joint_offset = [False] * 7, [1] * 7, [0.0] * 7
    with pytest.raises(InputError, match="robax has 6"):
        rapid.rapid(seven)
    with pytest.raises(InputError, match="A1…A6"):
        krl.krl(seven)


def test_a_malformed_result_is_located_at_its_line_and_field(result_dirs, tmp_path, capsys) -> None:
    text = (result_dirs["two_machine_cell"] / "result.json").read_text(encoding="utf-8")
    d = json.loads(text)
    d["moves"][2]["law"]["kind"] = "spline"
    bad = tmp_path / "result.json"
    bad.write_text(json.dumps(d, indent=1), encoding="utf-8")
    line = next(i for i, s in enumerate(bad.read_text().splitlines(), 1) if '"spline"' in s)
    assert main(["cell", "export", str(tmp_path), "--format", "urscript"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert f"result.json:{line}:" in err[0] and "at `moves[2].law.kind`" in err[0], err[0]
    assert "'polynomial' or 'samples'" in err[0]


@pytest.mark.parametrize("name", CELLS)
def test_programs_respect_each_elements_own_states(planned, name: str) -> None:
    """Independent of the net: read back, each program drives every element through its
    own state machine, around the cycle — a machine is started only right after the robot
    waited for it to be free, and started at most once before it is waited on again; a
    gripper closes and opens in turn; a zone is requested, granted, and released before it
    is requested again."""
    r, d = planned[name]
    texts = program_texts(d, "urscript")
    for rid in r.robots:
        key = {
            (("in" if s["direction"] == "in" else "out"), s["index"]): s["key"]
            for s in d["io"][rid]["signals"]
        }
        loop = parse_urscript(texts[f"robocell_{rid}.script"]).loop
        events = [
            (e[0], key[e[1]], e[2] if e[0] == "set" else None)
            for e in loop
            if e[0] in ("set", "wait", "pulse")
        ]
        elements = {k.split(".")[0] for _, k, _ in events}
        for el in elements:
            seq = [(kind, k.split(".")[1], v) for kind, k, v in events if k.split(".")[0] == el]
            n = len(seq)
            for i, (kind, sig, v) in enumerate(seq):
                before, after = seq[(i - 1) % n], seq[(i + 1) % n]
                if kind == "pulse" and sig == "start":  # a machine start
                    assert before == ("wait", "free", None), (rid, el, seq)
                    assert after[0] == "wait", (rid, el, seq)
                if kind == "set" and sig == "close":  # one valve: on and off alternate
                    assert after[1] != "close" or after[2] != v, (rid, el, seq)
                if kind == "set" and sig == "request" and v:
                    assert after == ("wait", "granted", None), (rid, el, seq)
                    later = [x for x in seq[i + 1 :] + seq[:i] if x[1] == "request"]
                    assert later[0] == ("set", "request", False), (rid, el, seq)


def test_krl_says_when_a_move_is_slower_than_it_can_express(planned) -> None:
    """A leading axis below 1 % of its limit cannot be written in KRL (integer %): the move
    gets 1 % and the program's header says it is faster than planned."""
    from robocell.export import krl
    from robocell.export.cycle import cycle_programs

    prog = cycle_programs(planned["two_machine_cell"][1])["R1"]
    src, _ = krl.krl(prog)
    assert "faster than planned" not in src
    prog.vdrive = [v * 1000 if v is not None else None for v in prog.vdrive]  # a huge drive limit
    src, _ = krl.krl(prog)
    body = parse_krl(src, krl.krl(prog)[1])
    assert src.count("faster than planned") == len(_moves_in(body.loop))
    assert all(set(m[2]["vel"].values()) == {1} for m in _moves_in(body.loop))


@pytest.mark.parametrize("name", ["two_machine_cell", "two_robot_cell"])
def test_the_json_export_carries_the_cycle_program(planned, name: str) -> None:
    _, d = planned[name]
    texts = program_texts(d, "json", 10.0)
    for rid in d["io"]:
        prog = json.loads(texts[f"{rid}.json"])["program"]
        order, events, targets = expected_cycle(d, rid)
        assert [s["transition"] for s in prog["steps"]] == order
        items = [x for s in prog["steps"] for x in s["items"]]
        moves = [x for x in items if x["kind"] == "move"]
        np.testing.assert_allclose([m["q"] for m in moves], targets, atol=1e-15)
        io_events = [
            (x["kind"], x["signal"], x.get("value")) for x in items if x["kind"] in ("set", "wait", "pulse")
        ]
        want = [
            (e[0], e[1]["key"], e[2] if e[0] == "set" else None)
            for e in events
            if e[0] in ("set", "wait", "pulse")
        ]
        assert io_events == want
