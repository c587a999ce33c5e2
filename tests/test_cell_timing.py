"""Cell cycle timing (robocell.cell.timing): hand-computed cycle times, max-plus equals
simulation, utilization and idle sums, Gantt data, the scene comparison."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from robocell.cell import load_cell, service_cycle
from robocell.cell.description import Cell, Equipment, Gripper
from robocell.cell.logic import custom_cycle, forward_cycle
from robocell.cell.scenes import Move, ServiceCycle, with_durations
from robocell.cell.timing import KINDS, compare_scenes, time_cycle
from robocell.errors import InputError, LimitError

ROOT = Path(__file__).resolve().parent.parent
MOVE_S, OP_S = 2.0, 1.0


def uniform(c: ServiceCycle) -> ServiceCycle:
    """Every move 2 s, every operation 1 s."""
    return with_durations(c, {i: MOVE_S if isinstance(s, Move) else OP_S for i, s in enumerate(c.steps)})


def with_processing(c: Cell, **times: float) -> Cell:
    eq = [e.model_copy(update={"processing_time": times[e.id]}) if e.id in times else e for e in c.equipment]
    return c.model_copy(update={"equipment": eq})


def full_cell(c: Cell) -> Cell:
    s = Equipment(id="S", kind="storage", name="storage next to TO1")
    return c.model_copy(
        update={
            "equipment": [*c.equipment, s],
            "storage": ["S"],
            "grippers": [Gripper(id="G1"), Gripper(id="G2")],
        }
    )


@pytest.fixture(scope="module")
def two_machine() -> Cell:
    return load_cell(ROOT / "examples/cells/two_machine_cell.yaml").cell  # TO1 40 s, TO2 30 s


# One gripper, reverse order: 6 operations (1 s) and 6 moves (2 s): robot circuit R = 18 s.
# Machine circuit of TO1: P1 + load + unload + the robot's steps from unload TO1 to load
# TO1 (move, load TO2, move, take H1, move = 8 s) = P1 + 10; of TO2 likewise P2 + 10.


def test_machine_bound_cycle(two_machine: Cell) -> None:
    t = time_cycle(two_machine, uniform(service_cycle(two_machine, "one_gripper")))
    assert t.method == "max-plus"
    assert t.cycle_time == pytest.approx(50.0) and t.cycle_time_simulated == pytest.approx(50.0)
    assert t.circuits == pytest.approx({"robot": 18.0, "TO1": 50.0, "TO2": 40.0})
    assert t.bottleneck == "TO1"
    assert t.throughput_per_hour == pytest.approx(72.0)
    r = t.robot
    assert (r.busy, r.moving_loaded, r.moving_empty, r.working_in_zone) == pytest.approx((18, 6, 6, 6))
    assert r.waiting == pytest.approx(32.0) and r.utilization == pytest.approx(0.36)
    assert t.machines["TO1"].idle == pytest.approx(10.0) and t.machines["TO1"].utilization == pytest.approx(
        0.8
    )
    assert t.machines["TO2"].idle == pytest.approx(20.0)


def test_robot_bound_cycle(two_machine: Cell) -> None:
    c = with_processing(two_machine, TO1=5.0, TO2=8.0)
    t = time_cycle(c, uniform(service_cycle(c, "one_gripper")))
    assert t.cycle_time == pytest.approx(18.0) and t.bottleneck == "robot"
    assert t.robot.waiting == pytest.approx(0.0) and t.robot.utilization == pytest.approx(1.0)
    assert t.machines["TO2"].idle == pytest.approx(10.0)
    assert t.throughput_per_hour == pytest.approx(200.0)


def test_two_grippers_swap_at_the_machine(two_machine: Cell) -> None:
    # take, swap at TO1, swap at TO2, put: 6 ops + 4 moves = 14 s; TO1's circuit is only
    # P1 + unload + load = 42 s (the robot waits at TO1 with the blank ready).
    c = full_cell(two_machine)
    t = time_cycle(c, uniform(service_cycle(c, "two_grippers")))
    assert t.cycle_time == pytest.approx(42.0) and t.bottleneck == "TO1"
    assert t.circuits["robot"] == pytest.approx(14.0) and t.circuits["TO2"] == pytest.approx(32.0)
    assert t.machines["TO1"].idle == pytest.approx(2.0)


def test_storage_scene(two_machine: Cell) -> None:
    # 8 ops + 8 moves = 24 s robot circuit; machines as in one_gripper (P + 10).
    c = full_cell(two_machine)
    t = time_cycle(c, uniform(service_cycle(c, "one_gripper_storage")))
    assert t.circuits["robot"] == pytest.approx(24.0)
    assert t.cycle_time == pytest.approx(50.0)
    c5 = with_processing(c, TO1=5.0, TO2=5.0)
    assert time_cycle(c5, uniform(service_cycle(c5, "one_gripper_storage"))).cycle_time == pytest.approx(24.0)


def test_serial_order_adds_the_processing_times(two_machine: Cell) -> None:
    # Following the part with only empty machines: the robot waits for each machining in
    # turn, T = robot (6 ops + 4 moves = 14 s) + 40 + 30.
    t = time_cycle(two_machine, uniform(forward_cycle(two_machine)), initial="consistent")
    assert t.cycle_time == pytest.approx(84.0) and t.cycle_time_simulated == pytest.approx(84.0)
    assert t.bottleneck is None  # a circuit through both machines and the robot sets it


def test_lathe_cell(two_machine: Cell) -> None:
    lathe = load_cell(ROOT / "examples/cells/lathe_cell.yaml").cell
    t = time_cycle(lathe, uniform(service_cycle(lathe, "one_gripper")))
    # take T, move, load L, move back: R = 4 s; the catcher unloads L (2 s), so the
    # machine's circuit load 1 + machining 60 + catcher 2 = 63 s sets the cycle
    assert t.cycle_time == pytest.approx(63.0) and t.machines["L"].idle == pytest.approx(3.0)
    assert t.circuits["L"] == pytest.approx(63.0) and t.bottleneck == "L"
    assert t.parts_per_cycle == 1


@settings(derandomize=True, max_examples=25, deadline=None)
@given(
    st.lists(st.floats(0.1, 9.0), min_size=12, max_size=12),
    st.floats(0.0, 60.0),
    st.floats(0.0, 60.0),
)
def test_max_plus_equals_simulation(durations: list[float], p1: float, p2: float) -> None:
    c = with_processing(load_cell(ROOT / "examples/cells/two_machine_cell.yaml").cell, TO1=p1, TO2=p2)
    cy = with_durations(service_cycle(c, "one_gripper"), dict(enumerate(durations)))
    t = time_cycle(c, cy)
    assert t.method == "max-plus" and not t.warnings
    assert t.cycle_time == pytest.approx(t.cycle_time_simulated, rel=1e-9)
    # one robot, one gripper: T = max(robot circuit, machine circuits)
    assert t.cycle_time == pytest.approx(max(t.circuits.values()), rel=1e-9)


@pytest.mark.parametrize("scene", ["one_gripper", "one_gripper_storage", "two_grippers"])
def test_gantt_tiles_the_cycles(two_machine: Cell, scene: str) -> None:
    c = full_cell(two_machine)
    t = time_cycle(c, uniform(service_cycle(c, scene)), cycles_shown=2)
    span = 2 * t.cycle_time
    assert t.gantt_window[1] - t.gantt_window[0] == pytest.approx(span)
    for res in ["robot", "TO1", "TO2"]:
        segs = t.segments(res)
        assert segs[0].start == pytest.approx(0.0) and segs[-1].end == pytest.approx(span)
        for a, b in zip(segs, segs[1:], strict=False):
            assert b.start == pytest.approx(a.end)  # no gap, no overlap
        assert all(s.kind in KINDS and s.label for s in segs)
    robot = t.segments("robot")

    def total(kind: str, res: str = "robot") -> float:
        return sum(s.duration for s in t.segments(res) if s.kind == kind)

    assert total("waiting") == pytest.approx(2 * t.robot.waiting)
    assert total("moving_loaded") == pytest.approx(2 * t.robot.moving_loaded)
    assert total("moving_empty") == pytest.approx(2 * t.robot.moving_empty)
    assert total("working_in_zone") == pytest.approx(2 * t.robot.working_in_zone)
    for m in ("TO1", "TO2"):
        assert total("machining", m) == pytest.approx(2 * t.machines[m].processing)
        assert total("idle", m) == pytest.approx(2 * t.machines[m].idle)
    assert robot[0].kind == "working_in_zone" and robot[0].step == 0
    # utilization sums: busy + waiting = cycle time, for the robot and each machine
    assert t.robot.busy + t.robot.waiting == pytest.approx(t.cycle_time)
    for mt in t.machines.values():
        assert mt.processing + mt.idle == pytest.approx(t.cycle_time)


def test_gantt_labels(two_machine: Cell) -> None:
    t = time_cycle(two_machine, uniform(service_cycle(two_machine, "one_gripper")), cycles_shown=1)
    robot = t.segments("robot")
    waits = [s for s in robot if s.kind == "waiting"]
    assert [(s.start, s.end) for s in waits] == [(6.0, 16.0), (28.0, 50.0)]
    assert waits[0].label == "waits at TO1 until it can unload it"
    assert robot[1].label == "TO2 → H2 with the part from TO2" and robot[3].label == "H2 → TO1 empty"
    to1 = t.segments("TO1")
    assert [(s.kind, s.start, s.end) for s in to1 if s.kind == "machining"] == [
        ("machining", 0.0, 16.0),
        ("machining", 26.0, 50.0),
    ]
    assert any(s.label == "empty, waiting for a part" for s in to1)


def test_compare_scenes(two_machine: Cell) -> None:
    rows = compare_scenes(full_cell(two_machine), uniform)
    assert [r.scene for r in rows] == ["one_gripper", "one_gripper_storage", "two_grippers"]
    assert all(r.ok for r in rows)
    assert [r.cycle_time for r in rows] == pytest.approx([50.0, 50.0, 42.0])
    assert rows[2].machine_idle["TO1"] == pytest.approx(2.0)
    assert rows[0].robot_utilization == pytest.approx(18 / 50)
    json.dumps([r.to_dict() for r in rows])

    plain = compare_scenes(two_machine, uniform)
    assert [r.applicable for r in plain] == [True, False, False]
    assert "no intermediate storage" in (plain[1].reason or "")
    assert "one gripper" in (plain[2].reason or "")
    assert plain[1].to_dict()["ok"] is False


def test_timing_to_dict_is_json(two_machine: Cell) -> None:
    d = json.loads(
        json.dumps(time_cycle(two_machine, uniform(service_cycle(two_machine, "one_gripper"))).to_dict())
    )
    assert d["cycle_time"] == pytest.approx(50.0)
    assert d["utilization"] == pytest.approx({"robot": 0.36, "TO1": 0.8, "TO2": 0.6})
    assert d["idle"] == pytest.approx({"robot": 32.0, "TO1": 10.0, "TO2": 20.0})
    assert {g["kind"] for g in d["gantt"]} <= set(KINDS)


def test_deadlocking_cycle_cannot_be_timed(two_machine: Cell) -> None:
    with pytest.raises(LimitError, match="the robot holds the blank at TO1 while TO1 is occupied"):
        time_cycle(two_machine, uniform(forward_cycle(two_machine)))
    rows = compare_scenes(two_machine, lambda c: uniform(forward_cycle(two_machine)))
    assert rows[0].verified is False and "does not work" in (rows[0].reason or "")


def test_zero_durations_are_refused(two_machine: Cell) -> None:
    with pytest.raises(InputError, match="zero duration"):
        time_cycle(two_machine, service_cycle(two_machine, "one_gripper"))
    with pytest.raises(InputError, match="cycles_shown"):
        time_cycle(two_machine, uniform(service_cycle(two_machine, "one_gripper")), cycles_shown=0)


def test_custom_order_with_a_repeated_machine_is_simulated(two_machine: Cell) -> None:
    # Serving TO1 twice per cycle is not an event graph: the simulation gives the time.
    order = ["take H1", "load TO1", "unload TO1", "put H2", "take H1", "load TO1", "unload TO1", "put H2"]
    c = two_machine.model_copy(update={"route": ["TO1"]})
    t = time_cycle(c, uniform(custom_cycle(c, order)), initial="consistent")
    assert t.method == "simulation"
    # per robot round: 2 × (take, move, load, wait 40 s, unload, move, put, move) = 2 × (4 + 6 + 40)
    assert t.cycle_time == pytest.approx(100.0) and t.parts_per_cycle == 2
    assert t.throughput_per_hour == pytest.approx(72.0)


def test_the_net_itself_gives_the_cycle_time(two_machine: Cell) -> None:
    from robocell.cell.logic import cell_net

    cn = cell_net(two_machine, uniform(service_cycle(two_machine, "one_gripper")))
    full = cn.net.cycle_time()  # gripper state machines: not an event graph → simulation
    eg = cn.event_graph().cycle_time()  # without the implicit gripper places → max-plus
    assert (full.method, eg.method) == ("simulation", "max-plus")
    assert full.cycle_time == pytest.approx(50.0) and eg.cycle_time == pytest.approx(50.0)
