"""Every exported net of every example cell is the net that was verified: result.json's
``petri`` section (places/arcs as drawn in the report, and the ``net`` description), the
report's ``net.pnml`` and ``net.dot`` re-imported give the same reachability graph (the
same markings and labelled edges, state for state) and the verified state, edge and
deadlock counts."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from robocell.cell import plan_cell
from robocell.cell.report import write_report
from robocell.petri import Net

ROOT = Path(__file__).resolve().parent.parent
CELLS = sorted((ROOT / "examples" / "cells").glob("*.yaml"))


def _from_arcs(petri: dict[str, Any]) -> Net:
    """The net as the report draws it: places, transitions and the ``arcs`` list."""
    n = Net(str(petri.get("scene") or "from arcs"))
    for p in petri["places"]:
        n.add_place(p["id"], p["tokens"], capacity=p.get("capacity"))
    for t in petri["transitions"]:
        n.add_transition(t["id"], delay=t["delay"])
    for a in petri["arcs"]:
        n.add_arc(a["source"], a["target"], a["weight"], kind=a["kind"])
    return n


def _from_transitions(petri: dict[str, Any]) -> Net:
    """The net from the ``transitions`` list's inputs/outputs/reads/inhibitors."""
    n = Net("from transitions")
    for p in petri["places"]:
        n.add_place(p["id"], p["tokens"], capacity=p.get("capacity"))
    for t in petri["transitions"]:
        n.add_transition(
            t["id"],
            inputs=t["inputs"],
            outputs=t["outputs"],
            reads=t["reads"],
            inhibitors=t["inhibitors"],
            delay=t["delay"],
        )
    return n


_NODE = re.compile(
    r'^\s*"p:(?P<id>[^"]+)" \[shape=circle, .*tokens=(?P<tok>\d+)(, capacity=(?P<cap>\d+))?\];$'
)
_TRANS = re.compile(r'^\s*"t:(?P<id>[^"]+)" \[shape=box')
_ARC = re.compile(r'^\s*"(?P<a>[pt]:[^"]+)" -> "(?P<b>[pt]:[^"]+)" \[kind=(?P<kind>\w+), weight=(?P<w>\d+)')


def _from_dot(text: str) -> Net:
    """Read back robocell's own DOT export (one element per line, ids without quotes)."""
    n = Net("from dot")
    for line in text.splitlines():
        if m := _NODE.match(line):
            n.add_place(m["id"], int(m["tok"]), capacity=int(m["cap"]) if m["cap"] else None)
        elif m := _TRANS.match(line):
            n.add_transition(m["id"])
        elif m := _ARC.match(line):
            n.add_arc(m["a"][2:], m["b"][2:], int(m["w"]), kind=m["kind"])
    return n


def _graph(net: Net, order: list[str]) -> tuple[list[tuple[int, ...]], list[tuple[int, str, int]]]:
    """Markings (places in ``order``) and labelled edges of the reachability graph."""
    g = net.reachability(max_states=200_000)
    assert g.complete
    js = g.to_json()
    col = [js["places"].index(p) for p in order]
    markings = [tuple(int(m[c]) for c in col) for m in js["markings"]]
    return markings, [(int(s), str(t), int(d)) for s, t, d in js["edges"]]


def _deadlocks(net: Net) -> int:
    return int(net.reachability(max_states=200_000).properties().deadlock_count)


@pytest.fixture(scope="module", params=CELLS, ids=[c.stem for c in CELLS])
def exported(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> tuple[Any, dict, Path]:
    r = plan_cell(request.param)
    data = r.to_dict()
    out = tmp_path_factory.mktemp(request.param.stem)
    write_report(data, out)
    return r, json.loads((out / "result.json").read_text(encoding="utf-8"))["petri"], out


def test_every_export_gives_the_verified_graph(exported: tuple[Any, dict, Path]) -> None:
    r, petri, out = exported
    ver = r.verification
    verified = ver.cell_net.net
    order = verified.place_ids
    want = _graph(verified, order)
    assert len(want[0]) == ver.states and len(want[1]) == ver.edges
    nets = {
        "result.json arcs": _from_arcs(petri),
        "result.json transitions": _from_transitions(petri),
        "result.json net": Net.from_dict(petri["net"]),
        "net.pnml": Net.load(out / "net.pnml"),
        "net.dot": _from_dot((out / "net.dot").read_text(encoding="utf-8")),
    }
    for what, net in nets.items():
        assert sorted(net.place_ids) == sorted(order), what
        assert _graph(net, order) == want, what
        assert _deadlocks(net) == ver.deadlock_count, what
        if ver.states <= 5_000:
            assert net.isomorphic(verified) is not None, what


def test_the_report_draws_and_tabulates_the_read_arcs(exported: tuple[Any, dict, Path]) -> None:
    r, petri, out = exported
    reads = sum(len(t.reads) for t in r.verification.cell_net.net.transitions)
    drawn = [a for a in petri["arcs"] if a["kind"] == "read"]
    assert len(drawn) == reads
    html = (out / "index.html").read_text(encoding="utf-8")
    assert html.count("[r ") >= min(reads, 1)


def test_two_robot_interlock_keeps_its_verified_counts() -> None:
    """The transfer interlock's read arcs are in the export: 332 states, no deadlock
    (without them the exported net would have 366 states and 2 deadlocks)."""
    r = plan_cell(ROOT / "examples" / "cells" / "two_robot_cell.yaml")
    petri = r.to_dict()["petri"]
    net = _from_arcs(petri)
    g = net.reachability()
    assert (g.num_states, r.verification.states) == (332, 332)
    assert g.properties().deadlock_count == 0
    no_reads = _from_arcs({**petri, "arcs": [a for a in petri["arcs"] if a["kind"] != "read"]})
    h = no_reads.reachability()
    assert (h.num_states, h.properties().deadlock_count) == (366, 2)
    assert np.array_equal(net.initial_marking, no_reads.initial_marking)
