"""Cells with several robots linked by transfer positions (textbook §13.1):
stations from the robots' groups, the joined net and its verification, the cycle time
(max-plus = simulation = the slowest station or transfer), the report and the CLI."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from robocell.cell import parse_cell, plan_cell
from robocell.cell.linked import LinkedResult, linked_net, verify_linked
from robocell.cell.logic import cell_net
from robocell.cell.stations import split_stations
from robocell.errors import ModelError

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples/cells/two_robot_cell.yaml"


@pytest.fixture(scope="module")
def two_robots() -> LinkedResult:
    res = plan_cell(EXAMPLE)
    assert isinstance(res, LinkedResult)
    return res


def _variant(text: str, **subs: str) -> LinkedResult:
    for old, new in subs.items():
        assert old in text, old
        text = text.replace(old, new)
    res = plan_cell(parse_cell(text, "variant.yaml", EXAMPLE.parent))
    assert isinstance(res, LinkedResult)
    return res


def test_stations_follow_the_route(two_robots):
    st = two_robots.stations
    assert [s.robot_id for s in st] == ["R1", "R2"]
    assert [s.cell.route for s in st] == [["TO1"], ["TO2", "TO3"]]
    assert (st[0].cell.input, st[0].cell.output) == ("H1", "T1")
    assert (st[1].cell.input, st[1].cell.output) == ("T1", "H2")
    # downstream, a take from the transfer grips the part from TO1, not a blank
    assert st[1].cell.incoming == "TO1"
    takes = [op for op in two_robots.results[1].cycle.operations if op.action == "take"]
    assert [op.item for op in takes] == ["TO1"]


def test_the_cell_works_and_every_point_is_reached(two_robots):
    assert two_robots.ok, two_robots.verification.messages
    for r in two_robots.results:
        assert not r.plan.failures
        errors = [p.error for pm in r.plan.moves for p in pm.points]
        assert errors and max(errors) < 1e-5  # m: 0.01 mm


def test_transfer_is_a_bounded_buffer_on_every_reachable_marking(two_robots):
    cn = two_robots.net.cell_net
    ids = cn.net.place_ids
    free, holds = ids.index("T1_free"), ids.index("T1_holds")
    g = cn.net.reachability()
    assert g.complete
    mk = g.markings()
    assert np.all(mk[:, free] + mk[:, holds] == 1)  # capacity 1
    # every module (robot, gripper, machine, transfer) is a P-invariant with one token
    invs = two_robots.verification.p_invariants
    assert two_robots.verification.covered_by_p_invariants
    for inv in invs:
        cols = [ids.index(p) for p in inv.weights]
        w = np.array([inv.weights[p] for p in inv.weights])
        assert np.all(mk[:, cols] @ w == inv.value), inv.words


def test_joined_net_projects_onto_each_station_net(two_robots):
    """Every reachable marking of the joined net, restricted to one robot's places (its
    robot, grippers and machines), is reachable in that station's own net: joining at
    the transfer only removes behaviour, it never invents a state of a station."""
    ln = two_robots.net
    whole = ln.cell_net.net
    mk = whole.reachability().markings()
    ids = whole.place_ids
    for st, scn in zip(ln.stations, ln.station_nets, strict=True):
        own = scn.net
        keep = [
            p
            for p in own.place_ids
            if not (scn.places[p].kind == "store" and scn.places[p].module in ln.transfers)
        ]
        cols_whole = [
            ids.index(p if scn.places[p].kind not in ("robot", "gripper") else f"{st.robot_id}.{p}")
            for p in keep
        ]
        own_mk = own.reachability().markings()[:, [own.place_ids.index(p) for p in keep]]
        own_set = {tuple(r) for r in own_mk.tolist()}
        projected = {tuple(r) for r in mk[:, cols_whole].tolist()}
        assert projected <= own_set
        assert len(projected) > 1


def test_cycle_time_is_the_slowest_station_here(two_robots):
    t = two_robots.timing
    assert t is not None and t.method == "simulation"  # the zone interlock: not an event graph
    assert two_robots.net.cell_net.event_graph().is_marked_graph is False
    alone = [r.timing.cycle_time for r in two_robots.results]
    ops = [s.duration for r in two_robots.results for s in r.cycle.operations if s.equipment == "T1"]
    bound = max([*alone, sum(ops)])
    # never below the stations' own cycle times; here R1's machine TO1 (40 s machining
    # plus R1's steps around it) sets the pace and the interlock costs nothing
    assert t.cycle_time >= bound * (1 - 1e-12)
    assert t.cycle_time == pytest.approx(bound, rel=1e-9)
    assert t.bottleneck == "TO1"
    assert t.parts_per_cycle == 1
    assert t.throughput_per_hour == pytest.approx(3600 / t.cycle_time)
    for rid, rt in t.robots.items():
        assert rt.busy + rt.waiting == pytest.approx(t.cycle_time)
        assert 0 < rt.utilization <= 1, rid


def test_a_slower_downstream_station_sets_the_pace():
    slow = _variant(EXAMPLE.read_text(), **{"processing_time: 30}": "processing_time: 90}"})
    t = slow.timing
    assert t is not None
    r2 = slow.results[1].timing.cycle_time
    assert t.cycle_time == pytest.approx(r2, rel=1e-9)
    assert t.bottleneck == "TO2"


def test_robots_never_share_a_transfer_zone(two_robots):
    ln = two_robots.net
    assert ln.zone_invariants == {"T1": True}
    mk = ln.cell_net.net.reachability().markings()
    assert ln.exclusive(mk) == {"T1": True}
    ids = ln.cell_net.net.place_ids
    inside = [sum(mk[:, ids.index(p)] for p in ln.in_zone["T1"] if p.startswith(r)) for r in ("R1.", "R2.")]
    assert np.any(inside[0] > 0) and np.any(inside[1] > 0)  # each robot does enter
    assert not np.any((inside[0] > 0) & (inside[1] > 0))
    # and in time: the intervals each robot spends in the zone never overlap
    run = ln.cell_net.net.simulate_timed(400.0, 100_000, False)
    spans = {}
    for r in ("R1", "R2"):
        ins = [f for f in run.trace if f.transition.startswith(f"{r}.move_") and f.transition.endswith("_T1")]
        outs = [f for f in run.trace if f.transition.startswith(f"{r}.move_T1_")]
        spans[r] = [(a.start, b.end) for a, b in zip(ins, outs, strict=False)]
    assert spans["R1"] and spans["R2"]
    for a0, a1 in spans["R1"]:
        for b0, b1 in spans["R2"]:
            assert a1 <= b0 + 1e-9 or b1 <= a0 + 1e-9, (a0, a1, b0, b1)


def test_a_larger_transfer_buffer_keeps_the_invariant():
    big = _variant(EXAMPLE.read_text(), **{"zone_group: 10, capacity: 1}": "zone_group: 10, capacity: 3}"})
    cn = big.net.cell_net
    mk = cn.net.reachability().markings()
    ids = cn.net.place_ids
    s = mk[:, ids.index("T1_free")] + mk[:, ids.index("T1_holds")]
    assert np.all(s == 3)
    assert big.verification.ok
    assert big.timing is not None


def test_gantt_has_every_robot_machine_and_the_transfer(two_robots):
    g = two_robots.timing.gantt
    rows = {s.resource for s in g}
    assert rows == {"robot R1", "robot R2", "TO1", "TO2", "TO3", "T1"}
    window = two_robots.timing.gantt_window[1] - two_robots.timing.gantt_window[0]
    for res in rows:
        segs = sorted((s for s in g if s.resource == res), key=lambda s: s.start)
        # each row tiles the window without gaps or overlaps
        assert segs[0].start == pytest.approx(0, abs=1e-9)
        assert segs[-1].end == pytest.approx(window, rel=1e-9)
        for a, b in zip(segs, segs[1:], strict=False):
            assert b.start == pytest.approx(a.end, abs=1e-6), (res, a, b)


def test_station_deadlock_is_reported_in_the_cell_words():
    # R2 follows the part forward (take, load TO2, unload TO2, load TO3 …) with every
    # machine loaded: it deadlocks at once, and the joined net says which robot and why.
    text = EXAMPLE.read_text().replace(
        "    serves: [T1, TO2, TO3, H2]",
        "    serves: [T1, TO2, TO3, H2]\n"
        "    order: [take T1, load TO2, unload TO2, load TO3, unload TO3, put H2]",
    )
    lc = parse_cell(text, "deadlock.yaml", EXAMPLE.parent)
    res = plan_cell(lc)
    assert isinstance(res, LinkedResult)
    assert not res.ok and not res.verification.ok
    assert res.timing is None and res.timing_error
    words = " ".join(res.verification.messages)
    assert "robot R2" in words and "TO2 is occupied" in words


def test_linked_net_needs_a_cycle_per_station(two_robots):
    from robocell.errors import InputError

    with pytest.raises(InputError):
        linked_net(two_robots.loaded.cell, two_robots.stations, [two_robots.results[0].cycle])


def test_joined_net_equals_hand_built_composition(two_robots):
    """The joined net's reachability graph has as many states as the synchronised product
    of the two station nets' graphs under the buffer (parts on T1) and the zone interlock
    (who is inside T1's zone) — explored here independently of the joined net."""
    ln = two_robots.net
    graphs = [scn.net.reachability() for scn in ln.station_nets]

    def role(k: int, tid: str) -> str | None:
        """What station k's transition does at T1: put/take, enter/leave the zone."""
        i = ln.station_nets[k].step_of.get(tid)
        if i is None:
            return None
        s = ln.cycles[k].steps[i]
        if getattr(s, "equipment", None) == "T1":
            return s.action
        if getattr(s, "target", None) == "T1":
            return "enter"
        if getattr(s, "source", None) == "T1":
            return "leave"
        return None

    start = (0, 0, 1, None)  # (state of R1's net, state of R2's net, parts on T1, robot in the zone)
    seen, todo = {start}, [start]
    while todo:
        a, b, parts, inside = todo.pop()
        for k, state in ((0, a), (1, b)):
            for tid, nxt in graphs[k].successors(state):
                r, p, who = role(k, tid), parts, inside
                if r == "put":
                    p += 1
                elif r == "take":
                    p -= 1
                elif r == "enter":
                    if who is not None or (k == 0 and parts >= 1) or (k == 1 and parts < 1):
                        continue
                    who = k
                elif r == "leave":
                    who = None
                n = (nxt, b, p, who) if k == 0 else (a, nxt, p, who)
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
    assert verify_linked(ln).states == len(seen)


def test_robot_and_robots_together_is_an_error():
    text = EXAMPLE.read_text().replace("robots:\n", "robot: {model: ur5}\nrobots:\n", 1)
    with pytest.raises(ModelError, match="either `robot`"):
        parse_cell(text, "both.yaml", EXAMPLE.parent)


def test_route_leaving_a_group_and_coming_back_is_located():
    text = EXAMPLE.read_text().replace("route: [TO1, TO2, TO3]", "route: [TO2, TO1, TO3]")
    with pytest.raises(ModelError, match="leaves robot R2's group and comes back") as info:
        parse_cell(text, "back.yaml", EXAMPLE.parent)
    assert info.value.path == "route[2]"


def test_station_errors_point_into_the_file():
    # A station's posture error (robot → robots[1]) is located at robots[1].posture.
    text = EXAMPLE.read_text().replace("posture: [180, -90, 90, -90, -90, 0]", "posture: [180, -90, 90]")
    lc = parse_cell(text, "posture.yaml", EXAMPLE.parent)
    with pytest.raises(ModelError) as info:
        plan_cell(lc)
    assert info.value.path == "robots[1].posture"
    assert (
        info.value.line
        == text.splitlines().index(next(x for x in text.splitlines() if "posture: [180" in x)) + 1
    )


def test_split_is_repeatable(two_robots):
    again = split_stations(two_robots.loaded)
    assert [s.cell.model_dump() for s in again] == [s.cell.model_dump() for s in two_robots.stations]
    assert cell_net(again[0].cell, two_robots.results[0].cycle).net.place_ids == (
        two_robots.net.station_nets[0].net.place_ids
    )


def test_result_json_and_report(two_robots, tmp_path):
    from robocell.cell.report import write_report

    d = two_robots.to_dict()
    assert [s["robot"] for s in d["stations"]] == ["R1", "R2"]
    assert {m["robot"] for m in d["moves"]} == {"R1", "R2"}
    assert [r["id"] for r in d["layout"]["robots"]] == ["R1", "R2"]
    assert d["timing"]["cycle_time"] == pytest.approx(two_robots.timing.cycle_time)
    assert [s["robot"] for s in d["timing"]["stations"]] == ["R1", "R2"]
    json.dumps(d)  # JSON-ready
    index = write_report(d, tmp_path / "rep")
    page = index.read_text()
    for sid in ("summary", "layout", "moves", "joints", "forces", "variants", "petri", "timing", "warnings"):
        assert f'<section id="{sid}">' in page
    assert "could not be drawn" not in page
    assert page.count("<h3>Robot R1</h3>") == 4 and page.count("<h3>Robot R2</h3>") == 4
    assert "Stations (one robot each" in page
    assert re.search(r"T1_holds", page)


def test_cli_check_and_run(tmp_path, capsys):
    from robocell.cli import main

    assert main(["cell", "check", str(EXAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "robot R1 (one_gripper): TO1" in out and "robot R2 (one_gripper): TO2, TO3" in out
    assert main(["cell", "run", str(EXAMPLE), "--out", str(tmp_path / "r"), "--quiet"]) == 0
    assert (tmp_path / "r" / "index.html").exists()
    data = json.loads((tmp_path / "r" / "result.json").read_text())
    assert data["petri"]["verified"] is True
