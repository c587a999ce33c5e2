"""Interface tests of robocell.petri: textbook tables, classic nets checked against an
independent Python BFS, invariants on every reachable marking, timing, PNML, isomorphism."""

from __future__ import annotations

import json
from collections import deque
from pathlib import Path

import numpy as np
import pytest
from robocell.errors import InputError, ModelError
from robocell.petri import Net, isomorphic

ROOT = Path(__file__).resolve().parents[1]
NETS = ROOT / "examples" / "nets"
REF = ROOT / "reference" / "petri"


def python_bfs(net: Net) -> tuple[set[tuple[int, ...]], int, int]:
    """Independent reachability by the textbook rule (16.1) over integer tuples:
    (markings, edges, dead markings). Plain arcs only."""
    ts = net.transitions
    ids = net.place_ids
    idx = {p: i for i, p in enumerate(ids)}
    m0 = tuple(int(v) for v in net.initial_marking)
    seen = {m0}
    q = deque([m0])
    edges = dead = 0
    while q:
        m = q.popleft()
        fired = False
        for t in ts:
            if all(m[idx[p]] >= w for p, w in t.inputs.items()):
                n = list(m)
                for p, w in t.inputs.items():
                    n[idx[p]] -= w
                for p, w in t.outputs.items():
                    n[idx[p]] += w
                nt = tuple(n)
                edges += 1
                fired = True
                if nt not in seen:
                    seen.add(nt)
                    q.append(nt)
        dead += not fired
    return seen, edges, dead


@pytest.mark.parametrize(
    ("net_file", "table"),
    [("single_position_cell.yaml", "table16_2.json"), ("multi_position_cell.yaml", "table16_3.json")],
)
def test_textbook_tables_row_by_row(net_file: str, table: str) -> None:
    net = Net.load(NETS / net_file)
    ref = json.loads((REF / table).read_text(encoding="utf-8"))
    assert net.place_ids == ref["places"]
    steps = [r["fired"] for r in ref["rows"][1:]]
    t = net.marking_table(steps)
    assert len(t.rows) == len(ref["rows"])
    for (fired, m), r in zip(t.rows, ref["rows"], strict=True):
        assert fired == r.get("fired", [])
        assert m.tolist() == r["tokens"]
    assert "μ6" in t.text


def test_multi_position_cell_properties_and_cycle() -> None:
    net = Net.load(NETS / "multi_position_cell.yaml")
    assert net.initial_marking.tolist() == [1, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 1]
    ms = net.fire_sequence(["t1", "t2", "t5", "t6", "t3", "t4"])
    assert (ms[-1] == ms[0]).all()  # μ6 = μ0: "no dead markings, the model works"
    a = net.analyze()
    assert (a.states, a.edges, a.deadlock_count) == (6, 6, 0)
    assert a.live and a.reversible and a.home_marking and a.safe
    m = net.matrices()
    assert m.C.shape == (6, 12)
    assert (m.C == m.H - m.F).all()
    assert m.F[0].tolist() == [1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]


def test_fig16_4_weighted_firing_and_error_names_places() -> None:
    net = Net.load(NETS / "fig16_4_weighted.yaml")
    m1 = net.fire("t1")
    assert m1.tolist() == [1, 2, 2]
    assert net.enabled(m1) == []
    with pytest.raises(InputError, match="p2 has 2, needs 3"):
        net.fire("t1", m1)
    with pytest.raises(InputError, match="unknown transition `t9`"):
        net.fire("t9")
    with pytest.raises(InputError, match="marking has shape"):
        net.fire("t1", [1, 2])


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_philosophers_match_independent_bfs(n: int) -> None:
    net = Net.classic("philosophers", n)
    seen, edges, dead = python_bfs(net)
    g = net.reachability()
    assert g.complete
    assert (g.num_states, g.num_edges) == (len(seen), edges)
    p = g.properties()
    assert p.deadlock_count == dead == 1
    assert p.deadlocks[0].sequence == [f"takeleft{i}" for i in range(n)]
    assert p.live is False
    assert all(g.find(list(m)) is not None for m in list(seen)[:50])


@pytest.mark.parametrize("net_file", ["single_position_cell.yaml", "multi_position_cell.yaml"])
def test_textbook_nets_match_independent_bfs(net_file: str) -> None:
    net = Net.load(NETS / net_file)
    seen, edges, dead = python_bfs(net)
    g = net.reachability(strategy="dfs")
    assert (g.num_states, g.num_edges, g.properties().deadlock_count) == (len(seen), edges, dead)
    assert {tuple(m) for m in g.markings().tolist()} == seen


@pytest.mark.parametrize("kind,n", [("philosophers", 4), ("mutex", 3), ("buffer", 3), ("cell", 3)])
def test_p_invariants_hold_on_every_reachable_marking(kind: str, n: int) -> None:
    net = Net.classic(kind, n)
    g = net.reachability()
    ms = g.markings()
    c = net.matrices().C
    invs = net.p_invariants()
    assert invs
    for inv in invs + net.p_invariant_basis():
        y = np.array([inv.weights.get(p, 0) for p in net.place_ids])
        assert not (c @ y).any()
        sums = ms @ y
        assert (sums == sums[0]).all()
    for x in net.t_invariants():
        v = np.array([x.weights.get(t, 0) for t in net.transition_ids])
        assert not (c.T @ v).any()


def test_mutex_and_buffer() -> None:
    a = Net.classic("mutex", 3).analyze()
    assert a.states == 4 and a.live and a.safe
    b = Net.classic("buffer", 3).analyze()
    assert b.states == 16 and b.bounds["full"] == 3 and b.safe is False


def test_builder_unbounded_coverability_and_limits() -> None:
    net = Net("producer")
    net.add_place("idle", 1)
    net.add_place("busy")
    net.add_place("out")
    net.add_transition("start", inputs={"idle": 1}, outputs={"busy": 1})
    net.add_transition("finish", inputs={"busy": 1}, outputs={"idle": 1, "out": 2})
    cov = net.coverability()
    assert cov.bounds == {"idle": 1, "busy": 1, "out": None}
    assert not cov.bounded
    assert cov.pumping[0].place == "out" and cov.pumping[0].pump == ["start", "finish"]
    g = net.reachability(max_states=40)
    assert not g.complete and g.stopped_by == "max_states = 40"
    a = net.analyze(max_states=40)
    assert a.bounded is False and a.bounds["out"] is None and a.live is None


def test_progress_callback_can_stop() -> None:
    calls = []

    def stop(d: dict[str, float]) -> bool:
        calls.append(d["states"])
        return False

    g = Net.classic("philosophers", 13).reachability(progress=stop)
    assert calls and not g.complete and g.stopped_by == "interrupted"


def test_timed_cycle_time_max_plus_and_simulation() -> None:
    net = Net.load(NETS / "multi_position_cell.yaml")
    ct = net.cycle_time()
    assert ct.method == "max-plus"
    assert ct.cycle_time == pytest.approx(16.0)
    assert ct.simulated == pytest.approx(16.0)
    run = net.simulate_timed(horizon=100.0)
    delays = {t.id: t.delay for t in net.transitions}
    assert all(f.end - f.start == pytest.approx(delays[f.transition]) for f in run.trace)
    assert [f.transition for f in run.trace[:6]] == ["t1", "t2", "t5", "t6", "t3", "t4"]
    # Robot is never idle: one operation runs at every instant.
    assert sum(run.periodic.transition_busy.values()) == pytest.approx(1.0)


def test_cell_utilization_by_simulation() -> None:
    # One robot, two machines: load 1 s, process 5 s, unload 1 s (not an event graph).
    net = Net.classic("cell", 2, load_s=1.0, process_s=5.0, unload_s=1.0)
    ct = net.cycle_time()
    assert ct.method == "simulation"
    per = ct.periodic
    assert per is not None
    # Each machine: load 1 + process 5 + unload 1 = 7 s per part with no waiting.
    assert per.period / per.firings["finish0"] == pytest.approx(7.0)
    util = net.utilization(["idle0"])
    assert 0.0 < util["idle0"] <= 1.0


def test_pnml_round_trip_and_dialects(tmp_path: Path) -> None:
    for f in ["single_position_cell.yaml", "multi_position_cell.yaml", "fig16_4_weighted.yaml"]:
        a = Net.load(NETS / f)
        out = tmp_path / (f + ".pnml")
        a.save(out)
        b = Net.load(out)
        c = Net.from_pnml(b.to_pnml())
        assert b.to_dict() == c.to_dict()
        assert b.places == a.places and b.transitions == a.transitions
    pipe = Net.load(NETS / "pnml" / "mutex_pipe_dialect.pnml")
    assert pipe.analyze().states == 3
    mcc = Net.load(NETS / "pnml" / "philosophers3_mcc_dialect.pnml")
    assert mcc.analyze().deadlock_count == 1


def test_isomorphism_of_renamed_cell() -> None:
    a = Net.load(NETS / "multi_position_cell.yaml")
    b = Net("cell_from_planner")
    rename = {p: f"place_{p}" for p in a.place_ids}
    for p in reversed(a.places):
        b.add_place(rename[p.id], p.tokens)
    for t in a.transitions:
        b.add_transition(
            "op_" + t.id,
            inputs={rename[k]: v for k, v in t.inputs.items()},
            outputs={rename[k]: v for k, v in t.outputs.items()},
        )
    iso = isomorphic(a, b)
    assert iso is not None
    assert iso.transitions == {t: "op_" + t for t in a.transition_ids}
    assert iso.places == rename
    assert a.isomorphic(Net.load(NETS / "single_position_cell.yaml")) is None


def _expect(path: Path) -> str:
    side = path.with_suffix(".expect.json")
    if side.exists():
        return str(json.loads(side.read_text(encoding="utf-8"))["expect"])
    for line in path.read_text(encoding="utf-8").splitlines():
        for mark in ("# expect:", "<!-- expect:"):
            if mark in line:
                return line.split(mark, 1)[1].replace("-->", "").strip()
    raise AssertionError(f"{path} has no expected message")


BAD = sorted(
    p
    for p in (ROOT / "tests" / "bad" / "petri").iterdir()
    if p.is_file() and not p.name.endswith(".expect.json")
)


@pytest.mark.parametrize("path", BAD, ids=[p.name for p in BAD])
def test_bad_nets_give_located_errors(path: Path) -> None:
    with pytest.raises(ModelError) as e:
        Net.load(path)
    msg = str(e.value)
    assert _expect(path) in msg, msg
    assert e.value.line is not None, msg
    assert msg.startswith(str(path)), msg


def test_builder_errors_name_the_element() -> None:
    net = Net("bad")
    net.add_place("a", 1)
    net.add_transition("t", inputs={"b": 1})
    with pytest.raises(ModelError, match="unknown place `b` in inputs of transition `t`"):
        net.analyze()
    net2 = Net("bad2")
    # a negative count is refused at the call that gives it (the API boundary, docs/limits.md)
    with pytest.raises(ValueError, match="`tokens` = -1 must be ≥ 0"):
        net2.add_place("a", -1)


def test_inhibitor_read_capacity_from_python() -> None:
    net = Net("guarded")
    net.add_place("idle", 1)
    net.add_place("alarm")
    net.add_place("program", 1)
    net.add_place("buffer", capacity=2)
    net.add_transition(
        "work",
        inputs={"idle": 1},
        outputs={"idle": 1, "buffer": 1},
        inhibitors={"alarm": 1},
        reads={"program": 1},
    )
    net.add_transition("raise_alarm", outputs={"alarm": 1}, inhibitors={"alarm": 1})
    g = net.reachability()
    assert g.num_states == 6
    assert g.properties().bounds == {"idle": 1, "alarm": 1, "program": 1, "buffer": 2}
    m = net.fire("raise_alarm")
    with pytest.raises(InputError, match="inhibitor"):
        net.fire("work", m)


def test_whole_graph_table() -> None:
    net = Net.load(NETS / "multi_position_cell.yaml")
    text = net.reachability().to_table()
    lines = text.splitlines()
    assert len(lines) == 7  # header + μ0..μ5
    assert lines[1].split()[:13] == ["μ0", "1", "0", "1", "0", "1", "0", "0", "1", "0", "0", "0", "1"]
    assert lines[1].endswith("t1 → μ1")


def test_boundary_inputs_raise_typed_errors() -> None:
    net = Net.load(NETS / "multi_position_cell.yaml")
    with pytest.raises(InputError):
        net.reachability(max_states=0)
    with pytest.raises(InputError):
        net.reachability(max_seconds=float("nan"))
    with pytest.raises(InputError, match="strategy"):
        net.reachability(strategy="astar")
    with pytest.raises(InputError):
        net.simulate_timed(horizon=-1.0)
    with pytest.raises(InputError):
        net.fire("t1", [1.5] * 12)
    with pytest.raises(InputError):
        net.fire(99)
    with pytest.raises(InputError):
        net.reachability().marking(10_000)
    with pytest.raises(InputError, match="philosophers"):
        Net.classic("philosophers", 1)
    bad = Net("nan_delay")
    bad.add_place("a", 1)
    bad.add_transition("t", inputs={"a": 1}, delay=float("nan"))
    with pytest.raises((ModelError, InputError)):
        bad.analyze()
    with pytest.raises(InputError, match="marked graph"):
        Net.classic("cell", 2)._n.event_graph_cycle_time()


def test_deadlock_explained_by_empty_siphon() -> None:
    net = Net.classic("philosophers", 3)
    a = net.analyze()
    d = a.deadlocks[0]
    assert d.empty_siphon
    m = dict(zip(net.place_ids, d.marking.tolist(), strict=True))
    assert all(m[p] == 0 for p in d.empty_siphon)
    assert net.maximal_siphon(d.empty_siphon) == d.empty_siphon
    assert net.maximal_trap() == net.place_ids  # the philosophers' place set is a trap


def test_planner_style_cell_deadlock_and_fix() -> None:
    bad = Net.load(NETS / "one_machine_cell_deadlock.yaml")
    a = bad.analyze()
    assert a.deadlock_count == 1
    assert a.deadlocks[0].sequence == ["pick_H1", "load_TO1", "pick_H1", "machine_TO1"]
    assert set(a.deadlocks[0].empty_siphon) == {"robot_free", "robot_has_part", "TO1_idle", "TO1_loaded"}
    good = Net.load(NETS / "one_machine_cell.yaml")
    b = good.analyze()
    assert b.deadlock_count == 0 and b.live and b.reversible
    assert good.cycle_time().cycle_time == pytest.approx(50.0)
    u = good.utilization(["robot_free", "TO1_idle"])
    assert u["robot_free"] == pytest.approx(10.0 / 50.0)  # pick+load, unload+place
    assert u["TO1_idle"] == pytest.approx(46.0 / 50.0)  # from load start to unload end
    run = good.simulate_timed(horizon=60.0)
    assert [(f.transition, f.start) for f in run.trace[:5]] == [
        ("pick_H1", 0.0),
        ("load_TO1", 2.0),
        ("machine_TO1", 5.0),
        ("unload_TO1", 45.0),
        ("place_H2", 48.0),
    ]


def test_net_schema_is_committed_and_current() -> None:
    from robocell import _native

    text = _native.petri_net_schema().rstrip("\n") + "\n"
    committed = (ROOT / "schema" / "net.schema.json").read_text(encoding="utf-8")
    assert committed == text, "regenerate schema/net.schema.json from _native.petri_net_schema()"
    s = json.loads(text)
    assert {"places", "transitions"} <= set(s["required"])


def test_interval_delays_bound_cycle_time() -> None:
    d = Net.load(NETS / "multi_position_cell.yaml").to_dict()
    for t in d["transitions"]:
        if t.get("delay") == 3.0:
            t["interval"] = [2.5, 4.0]
    net = Net.from_dict(d)
    lo, mid, hi = (net.cycle_time(delays=c) for c in ("min", "nominal", "max"))
    assert (lo.cycle_time, mid.cycle_time, hi.cycle_time) == pytest.approx((14.0, 16.0, 20.0))
    assert lo.simulated == pytest.approx(14.0) and hi.simulated == pytest.approx(20.0)
    with pytest.raises(InputError, match="delays"):
        net.cycle_time(delays="average")


def test_threads_give_the_same_graph():
    """Two worker threads explore the same graph, numbering included (the explorer's
    parallel phases keep the sequential discovery order; threads start once 4 096
    states are queued, so a 39 202-marking net uses them)."""
    net = Net.classic("philosophers", 12)
    one = net.reachability(threads=1)
    two = net.reachability(threads=2)
    assert (one.num_states, one.num_edges) == (two.num_states, two.num_edges) == (39_202, 304_104)
    for i in (0, 1, 4_096, 20_000, 39_201):
        assert np.array_equal(one.marking(i), two.marking(i))
        assert one.successors(i) == two.successors(i)
    with pytest.raises((OverflowError, ValueError, TypeError)):
        net.reachability(threads=-1)


def test_invariant_basis_always_semiflows_on_request() -> None:
    from robocell.errors import LimitError

    ring = Net.classic("pair_ring", 30)  # 30 markings, 2^30 minimal P-semiflows
    a = ring.analyze()
    assert a.states == 30 and len(a.p_invariant_basis) == 31 and a.p_invariants == []
    assert a.report["p_invariants"] is None and a.incomplete == []
    b = ring.analyze(semiflows=True, max_semiflow_rows=500)
    assert len(b.incomplete) == 1 and b.incomplete[0].startswith("P-semiflows: more than 500")
    assert [str(x) for x in b.t_invariants] == [" + ".join(f"t{i}" for i in range(30))]
    with pytest.raises(LimitError, match="incomplete: the minimal P-semiflows were not all found"):
        ring.p_invariants(max_rows=500)
    assert len(Net.classic("pair_ring", 5).p_invariants()) == 32
    assert len(Net.classic("choice_ring", 5).t_invariants()) == 32
    with pytest.raises(InputError):
        ring.analyze(max_semiflow_rows=0)


def test_net_dot_has_every_arc_kind() -> None:
    n = Net("dot")
    n.add_place("a", 1)
    n.add_place("b", 0, capacity=2)
    n.add_place("r", 1)
    n.add_place("z", 0)
    n.add_transition("t", inputs={"a": 1}, outputs={"b": 2}, reads={"r": 1}, inhibitors={"z": 1})
    d = n.to_dot()
    assert '"p:b" [shape=circle, label="b\\n0\\ncap = 2", tokens=0, capacity=2];' in d
    assert '"p:r" -> "t:t" [kind=read, weight=1, style=dashed, dir=none];' in d
    assert '"p:z" -> "t:t" [kind=inhibitor, weight=1, arrowhead=odot];' in d
    assert '"t:t" -> "p:b" [kind=normal, weight=2, label="2"];' in d
