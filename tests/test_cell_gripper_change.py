"""Gripper change at a tool stand (textbook §12.2): the scene, the
payload, the tool-changer module of the net, the timing and the errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from robocell.cell import parse_cell, plan_cell
from robocell.cell.planner import _payload
from robocell.cell.report import render_html
from robocell.cell.scenes import Move, Operation
from robocell.errors import ModelError

CELL = Path(__file__).resolve().parents[1] / "examples/cells/gripper_change_cell.yaml"


@pytest.fixture(scope="module")
def change():
    return plan_cell(CELL)


def _with(text: str, **subs: str) -> str:
    for a, b in subs.items():
        assert a in text, a
        text = text.replace(a, b)
    return text


def test_changes_come_before_gripping_with_the_other_gripper(change):
    ops = change.cycle.operations
    labels = [(o.action, o.equipment, o.gripper) for o in ops]
    assert labels == [
        ("change", "TS", "G2"),
        ("unload", "TO2", "G2"),
        ("put", "H2", "G2"),
        ("unload", "TO1", "G2"),
        ("load", "TO2", "G2"),
        ("change", "TS", "G1"),
        ("take", "H1", "G1"),
        ("load", "TO1", "G1"),
    ]
    grippers = {g.id: g for g in change.loaded.cell.grippers}
    for o in ops:
        if o.action in ("take", "unload"):
            assert grippers[o.gripper].can_hold(o.item)
    # a change couples one gripper and puts the other down, empty
    assert [(o.replaces, o.gripper) for o in ops if o.action == "change"] == [("G1", "G2"), ("G2", "G1")]


def test_only_the_gripper_on_the_arm_is_payload(change):
    lc = change.loaded
    masses = {g.id: g.mass for g in lc.cell.grippers}
    for s in change.cycle.steps:
        if not isinstance(s, Move):
            continue
        ((g, held),) = s.holding
        part = (
            0.0
            if held is None
            else (lc.cell.part.blank_mass if held == "blank" else lc.cell.part.finished_mass)
        )
        assert _payload(lc, s).mass == pytest.approx(masses[g] + part)


def test_the_tool_changer_is_a_p_invariant_on_every_reachable_marking(change):
    cn = change.verification.cell_net
    assert change.verification.ok
    ids = cn.net.place_ids
    mk = cn.net.reachability().markings()
    mounted = mk[:, ids.index("G1_mounted")] + mk[:, ids.index("G2_mounted")]
    assert np.all(mounted == 1)
    # whenever a gripper holds a part, it is the one on the arm
    for g in ("G1", "G2"):
        holds = [i for i, p in enumerate(ids) if p.startswith(f"{g}_holds_")]
        busy = mk[:, holds].sum(axis=1) > 0
        assert np.all(mk[busy, ids.index(f"{g}_mounted")] == 1)


def test_change_time_is_in_the_robot_cycle(change):
    t = change.timing
    assert t.cycle_time == pytest.approx(t.cycle_time_simulated, rel=1e-9)
    changes = [s for s in change.cycle.steps if isinstance(s, Operation) and s.action == "change"]
    assert [s.duration for s in changes] == [3.0, 3.0]
    assert t.robot.busy == pytest.approx(sum(s.duration for s in change.cycle.steps))
    # the same cell with one gripper for everything: no stand visits, no changes
    plain = _with(
        CELL.read_text(),
        **{
            ", handles: [blank]}": "}",
            ", handles: [TO1, TO2]}": "}",
            "tool_changer: {station: TS, change_time: 3.0}\n": "",
        },
    )
    one = plan_cell(parse_cell(plain, "plain.yaml", CELL.parent))
    assert not any(o.action == "change" for o in one.cycle.operations)
    assert t.robot.busy >= one.timing.robot.busy + 2 * 3.0


def test_gripping_with_the_gripper_on_the_stand_is_a_deadlock_in_words():
    order = "[unload TO2 G2, put H2 G2, unload TO1 G2, load TO2 G2, take H1 G1, load TO1 G1]"
    text = _with(CELL.read_text(), **{"scene: one_gripper\n": f"scene: one_gripper\norder: {order}\n"})
    res = plan_cell(parse_cell(text, "nochange.yaml", CELL.parent))
    assert not res.verification.ok
    assert "gripper G1 is not on the arm" in " ".join(res.verification.messages)


def test_an_order_gripping_with_the_wrong_jaws_is_located():
    order = "[unload TO2, put H2, unload TO1, load TO2, take H1 G1, load TO1 G1]"
    text = _with(CELL.read_text(), **{"scene: one_gripper\n": f"scene: one_gripper\norder: {order}\n"})
    with pytest.raises(ModelError, match="gripper G1 does not hold the part from TO2") as info:
        plan_cell(parse_cell(text, "jaws.yaml", CELL.parent))
    assert info.value.path == "order"


def test_report_names_the_changes(change):
    page = render_html(change.to_dict())
    assert "change gripper at TS: put G1 down, couple G2" in page
    assert "could not be drawn" not in page
