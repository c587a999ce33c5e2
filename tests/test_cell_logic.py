"""The generated cell net (robocell.cell.logic): textbook equivalence, verification,
deadlock witnesses in the cell's words."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from robocell.cell import load_cell, service_cycle
from robocell.cell.description import Cell, Equipment, Gripper
from robocell.cell.logic import cell_net, custom_cycle, forward_cycle, held_before_steps, verify
from robocell.errors import InputError
from robocell.petri import Net, isomorphic

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def two_machine() -> Cell:
    return load_cell(ROOT / "examples/cells/two_machine_cell.yaml").cell


@pytest.fixture(scope="module")
def lathe() -> Cell:
    return load_cell(ROOT / "examples/cells/lathe_cell.yaml").cell


def full_cell(c: Cell) -> Cell:
    """The two-machine cell with an intermediate storage position S and two grippers."""
    s = Equipment(id="S", kind="storage", name="storage next to TO1")
    return c.model_copy(
        update={
            "equipment": [*c.equipment, s],
            "storage": ["S"],
            "grippers": [Gripper(id="G1"), Gripper(id="G2")],
        }
    )


# ---- textbook equivalence ---------------------------------------------------------------


def test_two_machine_logic_net_is_the_textbook_multi_position_net(two_machine: Cell) -> None:
    cn = cell_net(two_machine, service_cycle(two_machine, "one_gripper"), detail="logic")
    book = Net.load(ROOT / "examples/nets/multi_position_cell.yaml")
    iso = isomorphic(cn.net, book)
    assert iso is not None
    # the reachability graph is one 6-cycle, like table 16.3
    g = cn.net.reachability()
    assert (g.num_states, g.num_edges) == (6, 6)


def test_two_machine_logic_net_renaming_respects_the_cycle_order(two_machine: Cell) -> None:
    # Firing the textbook's cycle t1 t2 t5 t6 t3 t4 under the renaming is the scene's cycle.
    cn = cell_net(two_machine, service_cycle(two_machine, "one_gripper"), detail="logic")
    book = Net.load(ROOT / "examples/nets/multi_position_cell.yaml")
    iso = isomorphic(cn.net, book)
    assert iso is not None
    ops = [f"{o.action}_{o.equipment}" for o in cn.cycle.operations]
    renamed = [iso.transitions[t] for t in ops]
    # the scene starts by unloading TO2 (t5): rotate the textbook's sequence to start there
    textbook = ["t1", "t2", "t5", "t6", "t3", "t4"]
    k = textbook.index(renamed[0])
    assert renamed == textbook[k:] + textbook[:k]


def test_textbook_start_gives_the_textbook_renaming(two_machine: Cell) -> None:
    # Started where the textbook starts (robot free at H1, TO1 free, TO2 working: μ0 of
    # fig. 16.10), the isomorphism maps every operation to the textbook's transition of
    # the same meaning.
    order = ["take H1", "load TO1", "unload TO2", "put H2", "unload TO1", "load TO2"]
    cn = cell_net(two_machine, custom_cycle(two_machine, order), detail="logic", initial="consistent")
    m0 = dict(zip(cn.net.place_ids, cn.net.initial_marking.tolist(), strict=True))
    assert (m0["TO1_free"], m0["TO1_working"], m0["TO2_free"], m0["TO2_working"]) == (1, 0, 0, 1)
    iso = isomorphic(cn.net, Net.load(ROOT / "examples/nets/multi_position_cell.yaml"))
    assert iso is not None
    assert iso.transitions == {
        "take_H1": "t1",
        "load_TO1": "t2",
        "unload_TO1": "t3",
        "load_TO2": "t4",
        "unload_TO2": "t5",
        "put_H2": "t6",
    }


def test_lathe_textbook_detail_is_the_single_position_net(lathe: Cell) -> None:
    cn = cell_net(lathe, service_cycle(lathe, "one_gripper"), detail="textbook")
    book = Net.load(ROOT / "examples/nets/single_position_cell.yaml")
    iso = isomorphic(cn.net, book)
    assert iso is not None
    assert iso.places is not None  # even μ0 agrees place by place
    assert iso.transitions["grip_T"] == "t1" and iso.transitions["feed_T"] == "t5"
    assert cn.net.reachability().num_states == 10


def test_lathe_logic_net_is_coarser_than_fig_16_8(lathe: Cell) -> None:
    # At the level of robot operations the lathe cell is a 4-state cycle: the textbook's
    # single-position net models table feed, chuck and gripper events as well.
    cn = cell_net(lathe, service_cycle(lathe, "one_gripper"), detail="logic")
    assert cn.net.reachability().num_states == 4
    assert isomorphic(cn.net, Net.load(ROOT / "examples/nets/single_position_cell.yaml")) is None


def test_textbook_detail_needs_a_single_machine(two_machine: Cell) -> None:
    with pytest.raises(InputError, match="single-position"):
        cell_net(two_machine, service_cycle(two_machine, "one_gripper"), detail="textbook")


# ---- structure ----------------------------------------------------------------------------


def test_every_place_and_transition_is_named_and_described(two_machine: Cell) -> None:
    cn = cell_net(two_machine, service_cycle(two_machine, "one_gripper"))
    for p in cn.net.places:
        assert p.description and p.id in cn.places
    for t in cn.net.transitions:
        assert t.description
        assert t.id in cn.step_of or t.id in cn.machining
    words = {t.id: t.description for t in cn.net.transitions}
    assert words["load_TO2"] == "load the part from TO1 into TO2"
    assert words["machining_TO1"].startswith("TO1 machines")
    assert cn.places["TO2_done"].description.startswith("TO2 done")
    # one transition per step, in order
    assert [cn.step_of[t] for t in cn.net.transition_ids if t in cn.step_of] == list(
        range(len(cn.cycle.steps))
    )


def test_timed_net_without_gripper_places_is_an_event_graph(two_machine: Cell) -> None:
    for scene in ("one_gripper",):
        cn = cell_net(two_machine, service_cycle(two_machine, scene))
        assert not cn.net.is_marked_graph  # the gripper module is a state machine
        assert cn.event_graph().is_marked_graph
    c = full_cell(two_machine)
    for scene in ("one_gripper_storage", "two_grippers"):
        assert cell_net(c, service_cycle(c, scene)).event_graph().is_marked_graph


def test_initial_marking_is_the_full_cell(two_machine: Cell) -> None:
    cn = cell_net(two_machine, service_cycle(two_machine, "one_gripper"))
    m0 = dict(zip(cn.net.place_ids, cn.net.initial_marking.tolist(), strict=True))
    assert m0["robot_0"] == 1 and m0["TO1_working"] == 1 and m0["TO2_working"] == 1
    assert m0["TO1_free"] == 0 and m0["G1_free"] == 1 and m0["H1_blank"] == 1
    assert sum(v for p, v in m0.items() if p.startswith("robot_")) == 1


def test_held_items_follow_the_part(two_machine: Cell) -> None:
    cy = service_cycle(two_machine, "one_gripper")
    held = held_before_steps(cy)
    # before step 5 (move TO1 → TO2) the gripper holds the part that left TO1
    assert held[5] == {"G1": "TO1"} and held[0] == {"G1": None} and held[9] == {"G1": "blank"}


# ---- verification -------------------------------------------------------------------------


@pytest.mark.parametrize("scene", ["one_gripper", "one_gripper_storage", "two_grippers"])
def test_the_three_scenes_verify(two_machine: Cell, scene: str) -> None:
    c = full_cell(two_machine)
    v = verify(c, service_cycle(c, scene))
    assert v.ok and v.deadlock_free and v.live and v.bounded and v.reversible and v.home_marking
    assert v.deadlocks == [] and v.dead_transitions == []
    assert v.covered_by_p_invariants and v.safe


def test_p_invariants_are_the_modules(two_machine: Cell) -> None:
    v = verify(two_machine, service_cycle(two_machine, "one_gripper"))
    by_module = {p.module: p for p in v.p_invariants if p.module is not None}
    assert set(by_module) >= {"robot", "G1", "TO1", "TO2", "H1", "H2"}
    assert by_module["TO1"].weights == {"TO1_free": 1, "TO1_working": 1, "TO1_done": 1}
    assert by_module["TO1"].value == 1
    assert by_module["robot"].value == 1 and len(by_module["robot"].weights) == 12
    assert by_module["TO1"].words.endswith("= 1") and "TO1 working" in by_module["TO1"].words
    # every reachable marking satisfies every invariant
    cn = v.cell_net
    assert cn is not None
    marks = cn.net.reachability().markings()
    ids = cn.net.place_ids
    for inv in v.p_invariants:
        y = np.array([inv.weights.get(p, 0) for p in ids])
        assert np.all(marks @ y == inv.value)


def test_forward_order_deadlocks_with_its_witness_in_words(two_machine: Cell) -> None:
    v = verify(two_machine, forward_cycle(two_machine))
    assert not v.ok and not v.deadlock_free and v.deadlock_count == 1
    w = v.deadlocks[0]
    assert "the robot holds the blank at TO1 while TO1 is occupied" in w.explanation
    assert "cannot load the blank into TO1" in w.explanation
    assert w.sequence_words[:2] == [
        "take the blank from H1",
        "move loaded from H1 to TO1 (holding the blank)",
    ]
    # the sequence really leads to a dead marking of the generated net
    cn = v.cell_net
    assert cn is not None
    m = cn.net.fire_sequence(w.sequence)[-1]
    assert cn.net.enabled(m) == []
    assert any(msg.startswith("deadlock after take the blank from H1") for msg in v.messages)


def test_part_from_to1_blocked_by_occupied_to2(two_machine: Cell) -> None:
    order = ["unload TO1", "load TO2", "unload TO2", "put H2", "take H1", "load TO1"]
    v = verify(two_machine, custom_cycle(two_machine, order))
    assert not v.ok
    assert "the robot holds the part from TO1 at TO2 while TO2 is occupied" in v.deadlocks[0].explanation
    assert "unload TO1: grip the part from TO1" in v.deadlocks[0].sequence_words
    # the same order with only the machines its first operation needs loaded works
    # (one part at a time: slow but correct)
    assert verify(two_machine, custom_cycle(two_machine, order), initial="consistent").ok


def test_gripper_conflict_is_reported(two_machine: Cell) -> None:
    v = verify(two_machine, custom_cycle(two_machine, ["take H1", "unload TO2", "put H2", "load TO1"]))
    assert not v.ok
    assert "gripper G1 is not free (G1 holds the blank)" in v.deadlocks[0].explanation


def test_verification_to_dict_is_json_and_carries_the_net(two_machine: Cell) -> None:
    v = verify(two_machine, forward_cycle(two_machine))
    d = json.loads(json.dumps(v.to_dict()))
    assert d["verified"] is False and d["analysis"]["deadlock_free"] is False
    assert d["deadlocks"][0].startswith("deadlock after")
    assert {a["source"] for a in d["arcs"]} >= {"robot_0"}
    assert len(d["places"]) == len(v.cell_net.net.places)  # type: ignore[union-attr]
    cn = cell_net(two_machine, service_cycle(two_machine, "one_gripper"))
    assert json.loads(json.dumps(cn.to_dict()))["step_of"]["unload_TO2"] == 0


# ---- bad input ----------------------------------------------------------------------------


def test_bad_orders_and_options(two_machine: Cell) -> None:
    with pytest.raises(InputError, match="unknown equipment `TO9`"):
        custom_cycle(two_machine, ["take H1", "load TO9"])
    with pytest.raises(InputError, match=r"order\[0\]"):
        custom_cycle(two_machine, ["grab H1"])
    with pytest.raises(InputError, match="unknown gripper `G7`"):
        custom_cycle(two_machine, ["take H1 G7"])
    with pytest.raises(InputError, match="unknown detail"):
        cell_net(two_machine, service_cycle(two_machine, "one_gripper"), detail="fine")  # type: ignore[arg-type]
    from robocell.cell.scenes import with_durations

    bad = with_durations(service_cycle(two_machine, "one_gripper"), {3: -1.0})
    with pytest.raises(InputError, match=r"step 3 \(empty H2→TO1\) has duration -1.0"):
        cell_net(two_machine, bad)
    nan = with_durations(service_cycle(two_machine, "one_gripper"), {0: float("nan")})
    with pytest.raises(InputError, match="step 0"):
        verify(two_machine, nan)


def test_textbook_detail_verifies_like_table_16_2(lathe: Cell) -> None:
    v = verify(lathe, service_cycle(lathe, "one_gripper"), detail="textbook")
    assert v.ok and v.states == 10 and v.covered_by_p_invariants
    # the robot circuit of fig. 16.8: gripper closed, forward stroke, chuck clamped,
    # gripper open, return stroke (P4 + P5 + P6 + P8 + P9 = 1)
    robot = {"G1_closed", "forward_stroke", "L_clamped", "G1_open", "return_stroke"}
    assert any(set(p.weights) == robot and p.value == 1 for p in v.p_invariants)


def test_large_cell_uses_module_invariants(two_machine: Cell) -> None:
    # six machines, two grippers: the modules cover every place, no Farkas blow-up
    ms = [Equipment(id=f"M{k + 1}", kind="machine", processing_time=30.0 + 5 * k) for k in range(6)]
    eq = [e for e in two_machine.equipment if e.kind != "machine"] + ms
    grippers = [Gripper(id="G1"), Gripper(id="G2")]
    c = two_machine.model_copy(update={"equipment": eq, "route": [m.id for m in ms], "grippers": grippers})
    v = verify(c, service_cycle(c, "two_grippers"))
    assert v.ok and v.states == 1216 and v.covered_by_p_invariants
    assert len(v.p_invariants) == 1 + 2 + 6 + 2  # robot, grippers, machines, stores


# ---- a machine unloaded by its own catcher (fig. 16.6) ---------------------------------


def test_the_lathe_is_only_loaded_by_the_robot_its_catcher_unloads_it(lathe: Cell) -> None:
    cycle = service_cycle(lathe, "one_gripper")
    assert [(op.action, op.equipment) for op in cycle.operations] == [("take", "T"), ("load", "L")]
    cn = cell_net(lathe, cycle, detail="timed")
    [catcher] = [t for t in cn.net.transitions if t.id == "catcher_L"]
    assert catcher.delay == pytest.approx(2.0)
    assert verify(lathe, cycle, net=cn).ok


def test_the_lathe_cycle_time_is_the_machine_circuit(lathe: Cell) -> None:
    from robocell.cell.scenes import with_durations
    from robocell.cell.timing import time_cycle

    cycle = service_cycle(lathe, "one_gripper")
    timed = with_durations(cycle, {i: 1.0 for i in range(len(cycle.steps))})
    t = time_cycle(lathe, timed)
    # load (1 s) → machining 60 s → catcher 2 s → free; the robot's 4 s circuit waits
    assert t.cycle_time == pytest.approx(63.0)


def test_fig_16_8_needs_a_machine_with_a_catcher(lathe: Cell) -> None:
    plain = lathe.model_copy(
        update={
            "equipment": [e.model_copy(update={"unloader": None}) for e in lathe.equipment],
        }
    )
    with pytest.raises(InputError, match="catcher"):
        cell_net(plain, service_cycle(lathe, "one_gripper"), detail="textbook")
