"""``robocell petri analyze|simulate|show``: Petri nets of cells (textbook lecture 16)."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from robocell.errors import InputError, LimitError
from robocell.petri import Net


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("petri", help="Petri nets: reachability, deadlocks, invariants, timing, PNML")
    ps = p.add_subparsers(dest="petri_command", metavar="ACTION")
    ps.required = True

    a = ps.add_parser("analyze", help="reachability graph, properties with witnesses, invariants")
    a.add_argument("net", help="net file (.pnml, .yaml, .json)")
    a.add_argument("--json", action="store_true", help="machine-readable report on stdout")
    a.add_argument("--dot", metavar="OUT", help="write the reachability graph as Graphviz DOT")
    a.add_argument("--graph-json", metavar="OUT", help="write the reachability graph as JSON")
    a.add_argument("--table", action="store_true", help="print the whole graph as a marking table")
    a.add_argument("--max-states", type=int, default=10_000_000, metavar="N", help="stop after N markings")
    a.add_argument("--max-seconds", type=float, metavar="S", help="stop after S seconds")
    a.add_argument("--max-bytes", type=int, metavar="B", help="stop after B bytes of graph storage")
    a.add_argument("--strategy", choices=["bfs", "dfs"], default="bfs")
    a.add_argument(
        "--threads", type=int, default=1, metavar="K", help="BFS worker threads (0: one per core; same graph)"
    )
    a.add_argument("--progress", action="store_true", help="show progress on stderr during long runs")
    a.add_argument(
        "--semiflows",
        action="store_true",
        help="also enumerate the minimal P-/T-semiflows (Farkas; exponential in general; "
        "the bases are always given)",
    )
    a.add_argument(
        "--max-semiflows",
        type=int,
        default=10_000,
        metavar="N",
        help="row limit of the Farkas table (default 10000); beyond it the semiflows are 'incomplete'",
    )
    a.add_argument(
        "--out", metavar="FILE", help="write the whole JSON report to FILE (the terminal shows a summary)"
    )
    a.set_defaults(func=analyze)

    s = ps.add_parser("simulate", help="token game (--fire) or timed run (--timed)")
    s.add_argument("net", help="net file (.pnml, .yaml, .json)")
    s.add_argument(
        "--fire",
        metavar="SEQ",
        help="transitions to fire, e.g. t5,t1,t5+t6,t2 ('+' joins transitions of one table row)",
    )
    s.add_argument("--timed", action="store_true", help="earliest-firing run with the transition delays")
    s.add_argument("--horizon", type=float, metavar="S", help="timed run: stop after S seconds")
    s.add_argument("--max-firings", type=int, default=10_000, help="timed run: stop after this many firings")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=simulate)

    w = ps.add_parser("show", help="places, transitions, F, H, C = H − F, invariants; convert to PNML/JSON")
    w.add_argument("net", help="net file (.pnml, .yaml, .json)")
    w.add_argument("--json", action="store_true")
    w.add_argument("--pnml", metavar="OUT", help="write the net as PNML")
    w.add_argument("--save", metavar="OUT", help="write the net as JSON/YAML description (.json)")
    w.set_defaults(func=show)


def _progress(d: dict[str, float]) -> bool:
    print(
        f"\r  {int(d['states']):>12,} states  {int(d['edges']):>13,} edges  "
        f"{d['seconds']:7.1f} s  {d['bytes'] / 2**20:8.1f} MiB",
        end="",
        file=sys.stderr,
        flush=True,
    )
    return True


# Terminal lines longer than this are summarised; --json / --out have everything.
WIDTH = 200
# Invariants (or witnesses) listed on the terminal; the rest are counted.
SHOWN = 10


def _clip(text: str, what: str = "") -> str:
    """``text`` cut to :data:`WIDTH` characters with the number left out."""
    if len(text) <= WIDTH:
        return text
    more = f" … ({len(text) - WIDTH + 40:,} more characters{what}; all in --json/--out)"
    return text[: WIDTH - 40] + more


def _bounds_line(r: dict[str, Any]) -> str:
    bd = r["bounds"]
    every = ", ".join(f"{k}≤{'ω' if bd[k] is None else bd[k]}" for k in r["places"])
    if len(every) <= WIDTH:
        return every
    finite = [v for v in bd.values() if v is not None]
    omega = len(bd) - len(finite)
    top = max(finite, default=0)
    return (
        f"{len(bd)} places, largest bound {top}"
        + (f", {omega} unbounded (ω)" if omega else "")
        + " (per place in --json/--out)"
    )


def _print_invariants(r: dict[str, Any]) -> None:
    for kind, label, order in (
        ("p_invariant_basis", "P-invariant basis", r["places"]),
        ("t_invariant_basis", "T-invariant basis", r["transitions"]),
        ("p_invariants", "P-semiflows (minimal)", r["places"]),
        ("t_invariants", "T-semiflows (minimal)", r["transitions"]),
    ):
        inv = r[kind]
        if inv is None:
            continue
        if isinstance(inv, dict):
            print(f"{label}: {'incomplete: ' + inv['incomplete'] if 'incomplete' in inv else inv['error']}")
            continue
        print(f"{label}: {len(inv)}")
        for y in inv[:SHOWN]:
            print("  " + _clip(" + ".join(k if y[k] == 1 else f"{y[k]}·{k}" for k in order if k in y)))
        if len(inv) > SHOWN:
            print(f"  … {len(inv) - SHOWN} more (all in --json/--out)")
    if r["p_invariants"] is None:
        print("minimal semiflows: not computed (--semiflows)")


def _print_report(r: dict[str, Any]) -> None:
    yes = {True: "yes", False: "no", None: "unknown (graph incomplete)"}
    print(f"net {r['net']}: {len(r['places'])} places, {len(r['transitions'])} transitions")
    done = "complete" if r["complete"] else f"INCOMPLETE (stopped by {r['stopped_by']})"
    print(f"reachability graph: {r['states']} states, {r['edges']} edges, {done}, {r['seconds']:.3f} s")
    print(f"bounded: {yes[r['bounded']]}   safe: {yes[r['safe']]}   bounds: {_bounds_line(r)}")
    for w in r["unbounded_witnesses"][:SHOWN]:
        prefix = " ".join(w["prefix"]) or "(nothing)"
        print(_clip(f"  {w['place']} unbounded: fire {prefix}, then repeat {' '.join(w['pump'])}"))
    d = r["deadlocks"]
    print(f"deadlocks: {d['count']}" + ("" if r["complete"] else " found so far (graph incomplete)"))
    for wit in d["witnesses"][:3]:
        seq = wit["sequence"]
        print(_clip(f"  {tuple(wit['marking'])}", " of the marking"))
        print(_clip(f"    after {len(seq)} firings: {' '.join(seq) or '(μ0)'}", " of the sequence"))
        if wit.get("empty_siphon"):
            print(_clip(f"    empty siphon (never marked again): {', '.join(wit['empty_siphon'])}"))
    if len(d["witnesses"]) > 3:
        print(f"  … {len(d['witnesses']) - 3} more witnesses (all in --json/--out)")
    print(_clip(f"dead transitions: {', '.join(r['dead_transitions']) or 'none'}"))
    live, rev, home = yes[r["live"]], yes[r["reversible"]], yes[r["home_marking"]]
    print(f"live: {live}   reversible: {rev}   μ0 home marking: {home}")
    _print_invariants(r)
    for msg in r["incomplete"]:
        print(f"incomplete: {msg}")


def analyze(args: argparse.Namespace) -> int:
    net = Net.load(args.net)
    if args.max_states < 1:
        raise InputError("--max-states must be ≥ 1")
    if args.threads < 0:
        raise InputError("--threads must be ≥ 0 (0: one per core)")
    if args.max_semiflows < 1:
        raise InputError("--max-semiflows must be ≥ 1")
    kw: dict[str, Any] = dict(
        max_states=args.max_states,
        max_seconds=args.max_seconds,
        max_bytes=args.max_bytes,
        strategy=args.strategy,
        progress=_progress if args.progress else None,
        threads=args.threads,
    )
    res = net.analyze(**kw, semiflows=args.semiflows, max_semiflow_rows=args.max_semiflows)
    if args.progress:
        print(file=sys.stderr)
    if args.dot or args.graph_json or args.table:
        g = net.reachability(**kw)
        if args.table:
            if g.num_states > 500:
                raise InputError(f"--table: the graph has {g.num_states} states; the table is for ≤ 500")
            print(g.to_table(), file=sys.stderr if args.json else sys.stdout)
        if args.dot:
            with open(args.dot, "w", encoding="utf-8") as f:
                f.write(g.to_dot())
        if args.graph_json:
            with open(args.graph_json, "w", encoding="utf-8") as f:
                json.dump(g.to_json(), f)
    r = res.report
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            json.dump(r, f, indent=2, ensure_ascii=False)
            f.write("\n")
    if args.json:
        json.dump(r, sys.stdout, indent=2, ensure_ascii=False)
        sys.stdout.write("\n")
        return 0
    _print_report(r)
    if args.out:
        print(f"whole report: {args.out}")
    return 0


def _steps(text: str) -> list[list[str]]:
    steps = [
        [t.strip() for t in s.split("+") if t.strip()] for s in text.replace(" ", ",").split(",") if s.strip()
    ]
    if not steps:
        raise InputError("--fire needs transition ids, e.g. t1,t2")
    return steps


def simulate(args: argparse.Namespace) -> int:
    net = Net.load(args.net)
    if not args.fire and not args.timed:
        # Token game from μ0: show what can fire.
        m0 = net.initial_marking
        en = net.enabled()
        if args.json:
            json.dump({"marking": m0.tolist(), "enabled": en}, sys.stdout)
            sys.stdout.write("\n")
        else:
            print(f"μ0 = {tuple(m0.tolist())}; enabled: {', '.join(en) or 'none (dead marking)'}")
            print("fire with --fire t1,t2,...; timed run with --timed")
        return 0
    if args.fire:
        table = net.marking_table(_steps(args.fire))
        last = table.rows[-1][1]
        en = net.enabled(last)
        if args.json:
            out = {
                "places": table.places,
                "rows": [{"fired": f, "marking": m.tolist()} for f, m in table.rows],
                "enabled": en,
            }
            json.dump(out, sys.stdout, ensure_ascii=False)
            sys.stdout.write("\n")
        else:
            print(table.text, end="")
            print(f"enabled now: {', '.join(en) or 'none (dead marking)'}")
        return 0
    run = net.simulate_timed(args.horizon, args.max_firings, args.horizon is None)
    per = run.periodic
    if args.json:
        out = {
            "trace": [[f.transition, f.start, f.end] for f in run.trace],
            "end_time": run.end_time,
            "deadlocked": run.deadlocked,
            "final_marking": run.final_marking.tolist(),
            "periodic": None
            if per is None
            else {
                "start": per.start,
                "period": per.period,
                "cycle_time": per.cycle_time,
                "firings": per.firings,
                "place_mean_tokens": per.place_mean_tokens,
                "transition_busy": per.transition_busy,
            },
        }
        if net.is_marked_graph and not run.deadlocked:
            out["cycle_time_max_plus"] = net.cycle_time().cycle_time
        json.dump(out, sys.stdout, ensure_ascii=False)
        sys.stdout.write("\n")
        return 0
    names = {t.id: t.name for t in net.transitions}
    print(f"{'transition':<12} {'name':<24} {'start s':>10} {'end s':>10}")
    for f in run.trace:
        print(f"{f.transition:<12} {names[f.transition][:24]:<24} {f.start:>10.3f} {f.end:>10.3f}")
    if run.deadlocked:
        print(f"deadlock at {run.end_time:.3f} s, marking {tuple(run.final_marking.tolist())}")
    if per is not None:
        print(f"periodic regime from {per.start:.3f} s: period {per.period:.3f} s, ", end="")
        print(f"cycle time {per.cycle_time:.3f} s")
        if net.is_marked_graph:
            print(f"cycle time by max-plus (exact): {net.cycle_time().cycle_time:.3f} s")
        busy = ", ".join(f"{t} {v:.0%}" for t, v in per.transition_busy.items())
        print(f"busy: {busy}")
    return 0


def _semiflows(net: Net, kind: str) -> list[Any] | str:
    """The minimal semiflows of ``show`` (Farkas, 10 s at most), or why not."""
    try:
        return net.p_invariants(max_seconds=10.0) if kind == "P" else net.t_invariants(max_seconds=10.0)
    except LimitError as e:
        return str(e)


def show(args: argparse.Namespace) -> int:
    net = Net.load(args.net)
    if args.pnml:
        with open(args.pnml, "w", encoding="utf-8") as f:
            f.write(net.to_pnml())
    if args.save:
        net.save(args.save)
    mats = net.matrices()
    if args.json:
        out = {
            "net": net.to_dict(),
            "F": mats.F.tolist(),
            "H": mats.H.tolist(),
            "C": mats.C.tolist(),
            "places": mats.places,
            "transitions": mats.transitions,
            **{
                f"{k.lower()}_invariants": v
                if isinstance(v := _semiflows(net, k), str)
                else [y.weights for y in v]
                for k in ("P", "T")
            },
            "marked_graph": net.is_marked_graph,
        }
        json.dump(out, sys.stdout, indent=2, ensure_ascii=False)
        sys.stdout.write("\n")
        return 0
    print(f"net {net.name}")
    print("places:")
    for p in net.places:
        cap = f" (capacity {p.capacity})" if p.capacity is not None else ""
        print(f"  {p.id:<8} μ0={p.tokens}{cap}  {p.name}{': ' + p.description if p.description else ''}")
    print("transitions:")
    for t in net.transitions:
        print(f"  {t.id:<8} delay {t.delay:g} s  {t.name}{': ' + t.description if t.description else ''}")
    w = max(len(x) for x in mats.places + mats.transitions) + 1
    for label, m in (("F (input)", mats.F), ("H (output)", mats.H), ("C = H − F", mats.C)):
        print(f"{label}:")
        print(" " * w + "".join(f"{p:>{w}}" for p in mats.places))
        for tid, row in zip(mats.transitions, m, strict=True):
            print(f"{tid:<{w}}" + "".join(f"{v:>{w}}" for v in row))
    for k in ("P", "T"):
        v = _semiflows(net, k)
        print(f"{k}-invariants: " + (v if isinstance(v, str) else "; ".join(str(y) for y in v)))
    return 0
