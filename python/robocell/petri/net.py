"""The :class:`Net` class: building, loading, token game and every analysis."""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from robocell import _native
from robocell.errors import InputError
from robocell.petri.results import (
    Analysis,
    Coverability,
    CycleTime,
    Deadlock,
    Firing,
    Invariant,
    Isomorphism,
    MarkingTable,
    Matrices,
    Periodic,
    Place,
    Properties,
    Pumping,
    TimedRun,
    Transition,
)

Progress = Callable[[dict[str, float]], "bool | None"]


def _weights(d: Mapping[str, int] | None, what: str) -> dict[str, int]:
    if d is None:
        return {}
    if not isinstance(d, Mapping):
        raise InputError(f"{what} must be a mapping {{place id: weight}}, got {type(d).__name__}")
    return dict(d)


class Net:
    """A place/transition net with optional capacities, read and inhibitor arcs and
    deterministic transition delays (s).

    Build it element by element (``Net(name)``, :meth:`add_place`,
    :meth:`add_transition`, :meth:`add_arc`) or read it (:meth:`load`,
    :meth:`from_dict`, :meth:`from_pnml`). Markings are numpy integer vectors in the
    order of :attr:`place_ids`. The net is checked (ids, arc ends, weights) when it is
    first used; errors are :class:`robocell.errors.ModelError` naming the element.
    """

    def __init__(self, name: str = "net", description: str = "") -> None:
        self._desc: dict[str, Any] = {
            "name": name,
            "description": description,
            "places": [],
            "transitions": [],
            "arcs": [],
        }
        self._native_net: Any = None
        self._source = "<python>"

    # ---- construction -------------------------------------------------------------

    def add_place(
        self,
        id: str,
        tokens: int = 0,
        *,
        name: str | None = None,
        description: str | None = None,
        capacity: int | None = None,
    ) -> None:
        """Add a place with ``tokens`` in μ0 (a non-negative integer)."""
        p: dict[str, Any] = {"id": id, "tokens": tokens}
        if name is not None:
            p["name"] = name
        if description is not None:
            p["description"] = description
        if capacity is not None:
            p["capacity"] = capacity
        self._desc["places"].append(p)
        self._native_net = None

    def add_transition(
        self,
        id: str,
        *,
        inputs: Mapping[str, int] | None = None,
        outputs: Mapping[str, int] | None = None,
        delay: float = 0.0,
        interval: tuple[float, float] | None = None,
        inhibitors: Mapping[str, int] | None = None,
        reads: Mapping[str, int] | None = None,
        name: str | None = None,
        description: str | None = None,
    ) -> None:
        """Add a transition: ``inputs`` F(p, t) and ``outputs`` H(p, t) as
        ``{place id: weight}``, deterministic ``delay`` in s, optional ``interval``
        [min, max] s, ``inhibitors`` (enabled only while μ(p) < w) and ``reads``
        (need μ(p) ≥ w, consume nothing)."""
        t: dict[str, Any] = {
            "id": id,
            "inputs": _weights(inputs, "inputs"),
            "outputs": _weights(outputs, "outputs"),
            "delay": float(delay),
        }
        if interval is not None:
            t["interval"] = [float(interval[0]), float(interval[1])]
        if inhibitors:
            t["inhibitors"] = _weights(inhibitors, "inhibitors")
        if reads:
            t["reads"] = _weights(reads, "reads")
        if name is not None:
            t["name"] = name
        if description is not None:
            t["description"] = description
        self._desc["transitions"].append(t)
        self._native_net = None

    def add_arc(self, source: str, target: str, weight: int = 1, kind: str = "normal") -> None:
        """Add an arc between a place and a transition (``kind``: normal, inhibitor, read)."""
        self._desc["arcs"].append({"from": source, "to": target, "weight": weight, "kind": kind})
        self._native_net = None

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Net:
        """Read a ``.pnml``, ``.yaml``/``.yml`` or ``.json`` net file."""
        return cls._wrap(_native.PetriNet.load(Path(path)), str(path))

    @classmethod
    def from_dict(cls, description: Mapping[str, Any], source: str = "<dict>") -> Net:
        """Build from a dict in the YAML/JSON net format (see ``docs/petri.md``)."""
        try:
            text = json.dumps(description)
        except (TypeError, ValueError) as e:
            raise InputError(f"the net description is not JSON-serialisable: {e}") from None
        return cls._wrap(_native.PetriNet.from_json(text, source), source)

    @classmethod
    def from_pnml(cls, text: str, source: str = "<pnml>") -> Net:
        """Parse PNML text (ISO/IEC 15909-2 P/T nets; PIPE and TAPAAL/MCC dialects)."""
        return cls._wrap(_native.PetriNet.from_pnml(text, source), source)

    @classmethod
    def classic(
        cls, kind: str, n: int, *, load_s: float = 1.0, process_s: float = 5.0, unload_s: float = 1.0
    ) -> Net:
        """A classic net: ``"philosophers"`` (n seats), ``"mutex"`` (n processes),
        ``"buffer"`` (capacity n), ``"cell"`` (one robot, n machines), or a scalable
        test net: ``"token_ring"`` (n stations), ``"pair_ring"`` (2ⁿ minimal
        P-semiflows), ``"choice_ring"`` (2ⁿ minimal T-semiflows)."""
        return cls._wrap(_native.PetriNet.classic(kind, n, load_s, process_s, unload_s), kind)

    @classmethod
    def _wrap(cls, native: Any, source: str) -> Net:
        net = cls.__new__(cls)
        net._desc = json.loads(native.to_json())
        net._desc.setdefault("arcs", [])
        net._native_net = native
        net._source = source
        return net

    @property
    def _n(self) -> Any:
        if self._native_net is None:
            self._native_net = _native.PetriNet.from_json(json.dumps(self._desc), self._source)
            self._desc = json.loads(self._native_net.to_json())
            self._desc.setdefault("arcs", [])
        return self._native_net

    def _check(self) -> None:
        """Validate (and compile) the description if it changed."""
        _ = self._n

    def to_dict(self) -> dict[str, Any]:
        """The net in the YAML/JSON description format."""
        self._check()
        d = dict(self._desc)
        d.pop("arcs", None)
        return d

    def to_pnml(self) -> str:
        """PNML text (ISO/IEC 15909-2; delays and descriptions in a robocell ``toolspecific``)."""
        return str(self._n.to_pnml())

    def to_dot(self) -> str:
        """Graphviz DOT text of the net: places (μ0, capacity), transitions and every arc —
        normal, read (dashed, no head) and inhibitor (circle head) — with its weight and
        kind as attributes (docs/petri.md)."""
        return str(self._n.to_dot())

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write ``.pnml`` or ``.json``/``.yaml`` (JSON text is valid YAML)."""
        p = Path(path)
        if p.suffix.lower() == ".pnml":
            p.write_text(self.to_pnml(), encoding="utf-8")
        else:
            p.write_text(json.dumps(self.to_dict(), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")

    # ---- structure ----------------------------------------------------------------

    @property
    def name(self) -> str:
        """Name of the net."""
        return str(self._n.name)

    @property
    def places(self) -> list[Place]:
        """The places, in marking order."""
        self._check()
        return [
            Place(
                p["id"],
                p.get("name", p["id"]),
                p.get("description", ""),
                p.get("tokens", 0),
                p.get("capacity"),
            )
            for p in self._desc["places"]
        ]

    @property
    def transitions(self) -> list[Transition]:
        """The transitions, in matrix-row order."""
        self._check()
        out = []
        for t in self._desc["transitions"]:
            iv = t.get("interval")
            out.append(
                Transition(
                    t["id"],
                    t.get("name", t["id"]),
                    t.get("description", ""),
                    float(t.get("delay", 0.0)),
                    (float(iv[0]), float(iv[1])) if iv else None,
                    dict(t.get("inputs", {})),
                    dict(t.get("outputs", {})),
                    dict(t.get("inhibitors", {})),
                    dict(t.get("reads", {})),
                )
            )
        return out

    @property
    def place_ids(self) -> list[str]:
        """Place ids in marking order."""
        return [p.id for p in self.places]

    @property
    def transition_ids(self) -> list[str]:
        """Transition ids in matrix-row order."""
        return [t.id for t in self.transitions]

    @property
    def initial_marking(self) -> np.ndarray:
        """μ0, shape (places,)."""
        return np.array(self._n.initial_marking(), dtype=np.int64)

    def matrices(self) -> Matrices:
        """F, H and C = H − F, shape (transitions, places)."""
        f, h, c = self._n.matrices()
        t, p = self.transition_ids, self.place_ids
        shape = (len(t), len(p))
        return Matrices(
            np.array(f, dtype=np.int64).reshape(shape),
            np.array(h, dtype=np.int64).reshape(shape),
            np.array(c, dtype=np.int64).reshape(shape),
            p,
            t,
        )

    @property
    def is_marked_graph(self) -> bool:
        """Every place has exactly one input and one output transition (a timed event graph)."""
        return bool(self._n.is_marked_graph())

    # ---- token game ---------------------------------------------------------------

    def _marking(self, marking: Sequence[int] | np.ndarray | None) -> list[int]:
        if marking is None:
            return list(self._n.initial_marking())
        arr = np.asarray(marking)
        if arr.ndim != 1 or arr.shape[0] != len(self._desc["places"]):
            raise InputError(
                f"the marking has shape {arr.shape}, the net has {len(self._desc['places'])} places"
            )
        if arr.size and (not np.all(arr == np.round(arr)) or arr.min() < 0):
            raise InputError("token counts must be non-negative integers")
        return [int(v) for v in arr]

    def _t(self, transition: str | int) -> int:
        if isinstance(transition, (int, np.integer)) and not isinstance(transition, bool):
            if not 0 <= int(transition) < len(self._desc["transitions"]):
                raise InputError(f"transition index {transition} out of range")
            return int(transition)
        return int(self._n.transition_index(str(transition)))

    def enabled(self, marking: Sequence[int] | np.ndarray | None = None) -> list[str]:
        """Ids of the transitions enabled at ``marking`` (default μ0)."""
        ids = self.transition_ids
        return [ids[i] for i in self._n.enabled(self._marking(marking))]

    def fire(self, transition: str | int, marking: Sequence[int] | np.ndarray | None = None) -> np.ndarray:
        """Fire one transition at ``marking`` (default μ0) and return the new marking.

        Raises :class:`~robocell.errors.InputError` naming the places short of tokens
        when the transition is not enabled."""
        return np.array(self._n.fire(self._marking(marking), self._t(transition)), dtype=np.int64)

    def fire_sequence(
        self, sequence: Iterable[str | int], marking: Sequence[int] | np.ndarray | None = None
    ) -> list[np.ndarray]:
        """Fire transitions one after another; returns every marking, the start first."""
        m = np.array(self._marking(marking), dtype=np.int64)
        out = [m]
        for k, t in enumerate(sequence):
            try:
                m = self.fire(t, m)
            except InputError as e:
                raise InputError(f"{e} (step {k + 1} of the sequence)") from None
            out.append(m)
        return out

    def marking_table(self, steps: Iterable[str | Sequence[str]]) -> MarkingTable:
        """The textbook's marking table for a firing sequence; a step may be several
        transitions fired together (``["t5", "t6"]``)."""
        st = [[s] if isinstance(s, str) else list(s) for s in steps]
        rows = self._n.marking_table(st)
        return MarkingTable(
            self.place_ids,
            [(list(f), np.array(m, dtype=np.int64)) for f, m in rows],
            str(self._n.render_marking_table(st)),
        )

    # ---- reachability -------------------------------------------------------------

    def reachability(
        self,
        max_states: int = 10_000_000,
        max_seconds: float | None = None,
        max_bytes: int | None = None,
        strategy: str = "bfs",
        progress: Progress | None = None,
        threads: int = 1,
    ) -> ReachabilityGraph:
        """Explore the reachability graph from μ0 (``strategy`` "bfs" or "dfs").

        Stops at ``max_states`` markings, ``max_seconds`` s or ``max_bytes`` of storage,
        or when ``progress`` (called with a dict of states, edges, seconds, bytes about
        every 65 536 states) returns ``False``; then ``complete`` is ``False`` and
        ``stopped_by`` names the bound. ``threads``: worker threads of a breadth-first
        search (1 sequential, 0 one per core); the graph and its numbering are the same
        for any value (docs/performance.md: on a 2-vCPU VM two were not faster)."""
        g = self._n.reachability(max_states, max_seconds, max_bytes, strategy, progress, threads)
        return ReachabilityGraph(self, g)

    def analyze(
        self,
        max_states: int = 10_000_000,
        max_seconds: float | None = None,
        max_bytes: int | None = None,
        strategy: str = "bfs",
        progress: Progress | None = None,
        threads: int = 1,
        semiflows: bool = False,
        max_semiflow_rows: int = 10_000,
    ) -> Analysis:
        """Reachability graph, properties with witnesses, bounds (from invariants or
        coverability when the graph is incomplete) and the P- and T-invariant bases in
        one report (``threads`` as in :meth:`reachability`).

        ``max_seconds`` bounds every phase, not only the exploration; a phase it (or its
        own limit) stops is listed in ``incomplete`` and its answers are ``None``. The
        minimal semiflows (Farkas, exponential in general) only with ``semiflows=True``,
        within ``max_semiflow_rows`` rows of the Farkas table (docs/petri.md)."""
        _, text = self._n.analyze(
            max_states,
            max_seconds,
            max_bytes,
            strategy,
            progress,
            threads,
            bool(semiflows),
            _count(max_semiflow_rows, "max_semiflow_rows"),
        )
        r = json.loads(text)
        return _analysis(r)

    def coverability(self, max_nodes: int = 1_000_000) -> Coverability:
        """Karp–Miller coverability graph (ω as -1) with a pumping sequence per unbounded place."""
        r = json.loads(self._n.coverability(max_nodes))
        ids = self.place_ids
        marks = np.array([[-1 if v is None else v for v in m] for m in r["markings"]], dtype=np.int64)
        return Coverability(
            marks.reshape(len(r["markings"]), len(ids)),
            [(int(a), str(t), int(b)) for a, t, b in r["edges"]],
            dict(zip(ids, r["bounds"], strict=True)),
            [Pumping(w["place"], w["prefix"], w["pump"]) for w in r["pumping"]],
            bool(r["complete"]),
        )

    # ---- invariants ---------------------------------------------------------------

    def p_invariants(self, max_rows: int = 200_000, max_seconds: float | None = None) -> list[Invariant]:
        """Minimal-support non-negative P-semiflows y (C·y = 0), with y·μ0 as value (Farkas;
        their number can be exponential: :class:`~robocell.errors.LimitError` when the
        table exceeds ``max_rows`` rows or the time ``max_seconds`` s)."""
        m0 = self.initial_marking
        ys = self._n.p_invariants(_count(max_rows, "max_rows"), max_seconds)
        return [_inv(y, self.place_ids, int(np.dot(y, m0))) for y in ys]

    def t_invariants(self, max_rows: int = 200_000, max_seconds: float | None = None) -> list[Invariant]:
        """Minimal-support non-negative T-semiflows x (Cᵀ·x = 0), bounded as :meth:`p_invariants`."""
        xs = self._n.t_invariants(_count(max_rows, "max_rows"), max_seconds)
        return [_inv(x, self.transition_ids, 0) for x in xs]

    def p_invariant_basis(self) -> list[Invariant]:
        """Integer basis of every P-invariant (signs allowed)."""
        m0 = self.initial_marking
        return [_inv(y, self.place_ids, int(np.dot(y, m0))) for y in self._n.p_invariant_basis()]

    def t_invariant_basis(self) -> list[Invariant]:
        """Integer basis of every T-invariant (signs allowed)."""
        return [_inv(x, self.transition_ids, 0) for x in self._n.t_invariant_basis()]

    # ---- siphons and traps ----------------------------------------------------------

    def _place_indices(self, places: Iterable[str]) -> list[int]:
        ids = self.place_ids
        out = []
        for p in places:
            if p not in ids:
                raise InputError(f"unknown place `{p}`")
            out.append(ids.index(p))
        return out

    def maximal_siphon(self, places: Iterable[str] | None = None) -> list[str]:
        """Largest siphon (•S ⊆ S•: once empty, never marked again) inside ``places``
        (default: all places); empty list when there is none."""
        ids = self.place_ids
        sel = self._place_indices(places) if places is not None else list(range(len(ids)))
        return [ids[i] for i in self._n.maximal_siphon(sel, False)]

    def maximal_trap(self, places: Iterable[str] | None = None) -> list[str]:
        """Largest trap (S• ⊆ •S: once marked, always marked) inside ``places``."""
        ids = self.place_ids
        sel = self._place_indices(places) if places is not None else list(range(len(ids)))
        return [ids[i] for i in self._n.maximal_siphon(sel, True)]

    # ---- time ---------------------------------------------------------------------

    def simulate_timed(
        self,
        horizon: float | None = None,
        max_firings: int = 100_000,
        stop_when_periodic: bool = False,
        delays: str = "nominal",
    ) -> TimedRun:
        """Earliest-firing simulation with the transitions' delays (s).

        Semantics: a transition starts as soon as it is enabled (conflicts to the one
        listed first), takes its inputs at the start and delivers its outputs ``delay``
        s later; it does not overlap itself. Runs until ``horizon`` s, ``max_firings``,
        a deadlock or (with ``stop_when_periodic``) the periodic regime. ``delays``:
        ``"nominal"`` (each transition's ``delay``), ``"min"`` or ``"max"`` (the ends of
        its ``interval``, where given)."""
        r = json.loads(self._n.simulate_timed(horizon, max_firings, stop_when_periodic, delays))
        return TimedRun(
            [Firing(t, float(a), float(b)) for t, a, b in r["trace"]],
            float(r["end_time"]),
            bool(r["deadlocked"]),
            np.array(r["final_marking"], dtype=np.int64),
            self._periodic(r["periodic"]),
        )

    def _periodic(self, p: dict[str, Any] | None) -> Periodic | None:
        if p is None:
            return None
        return Periodic(
            float(p["start"]),
            float(p["period"]),
            float(p["cycle_time"]),
            str(p["reference"]),
            dict(zip(self.transition_ids, p["firings"], strict=True)),
            dict(zip(self.place_ids, p["place_mean_tokens"], strict=True)),
            dict(zip(self.transition_ids, p["transition_busy"], strict=True)),
        )

    def cycle_time(self, max_firings: int = 1_000_000, delays: str = "nominal") -> CycleTime:
        """Cycle time (s) of the periodic regime.

        For a timed event graph the exact maximum cycle mean (max-plus algebra, Karp's
        algorithm), cross-checked by the simulation; otherwise the simulation's period
        per firing of the first transition that fires in it. With ``delays="min"`` and
        ``"max"`` the two results bound the cycle time of an event graph whose delays
        vary inside their intervals."""
        run = self.simulate_timed(None, max_firings, True, delays)
        sim = run.periodic.cycle_time if run.periodic else None
        if self.is_marked_graph:
            return CycleTime(float(self._n.event_graph_cycle_time(delays)), "max-plus", sim, run.periodic)
        if run.periodic is None:
            from robocell.errors import LimitError

            why = (
                "the net deadlocks" if run.deadlocked else f"no periodic regime within {max_firings} firings"
            )
            raise LimitError(f"no cycle time: {why}")
        return CycleTime(run.periodic.cycle_time, "simulation", sim, run.periodic)

    def utilization(
        self, resources: Iterable[str] | None = None, max_firings: int = 1_000_000
    ) -> dict[str, float]:
        """Utilization in the periodic regime of resource places whose tokens are free
        units (``robot_free``): 1 − mean tokens / tokens in μ0. Default: every place
        marked in μ0."""
        run = self.simulate_timed(None, max_firings, True)
        if run.periodic is None:
            from robocell.errors import LimitError

            raise LimitError("no periodic regime: the net deadlocks or did not repeat")
        m0 = dict(zip(self.place_ids, self.initial_marking.tolist(), strict=True))
        names = list(resources) if resources is not None else [p for p, v in m0.items() if v > 0]
        out = {}
        for r in names:
            if r not in m0:
                raise InputError(f"unknown place `{r}`; the net has {', '.join(m0)}")
            if m0[r] == 0:
                raise InputError(f"place `{r}` has no tokens in μ0; a resource place holds its free units")
            out[r] = run.periodic.utilization(r, m0[r])
        return out

    def isomorphic(self, other: Net, max_states: int = 1_000_000) -> Isomorphism | None:
        """A renaming of transitions (and places) under which both reachability graphs
        are the same, or ``None``."""
        return isomorphic(self, other, max_states)

    def __repr__(self) -> str:
        n_p, n_t = len(self._desc["places"]), len(self._desc["transitions"])
        return f"Net({self.name!r}, places={n_p}, transitions={n_t})"


def _count(n: int, name: str) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
        raise InputError(f"{name} = {n!r}: expected an integer ≥ 1")
    return int(n)


def _inv(v: Sequence[int], ids: list[str], value: int) -> Invariant:
    return Invariant({ids[i]: int(c) for i, c in enumerate(v) if c != 0}, value)


def _analysis(r: dict[str, Any]) -> Analysis:
    def invs(x: Any, order: list[str]) -> list[Invariant]:
        if not isinstance(x, list):
            return []
        return [Invariant({k: int(d[k]) for k in order if k in d}) for d in x]

    return Analysis(
        states=r["states"],
        edges=r["edges"],
        complete=r["complete"],
        stopped_by=r["stopped_by"],
        bounded=r["bounded"],
        bounds={p: r["bounds"][p] for p in r["places"]},
        safe=r["safe"],
        deadlocks=[
            Deadlock(np.array(d["marking"], dtype=np.int64), d["sequence"], d.get("empty_siphon", []))
            for d in r["deadlocks"]["witnesses"]
        ],
        deadlock_count=r["deadlocks"]["count"],
        dead_transitions=r["dead_transitions"],
        live=r["live"],
        reversible=r["reversible"],
        home_marking=r["home_marking"],
        p_invariants=invs(r["p_invariants"], r["places"]),
        t_invariants=invs(r["t_invariants"], r["transitions"]),
        p_invariant_basis=invs(r["p_invariant_basis"], r["places"]),
        t_invariant_basis=invs(r["t_invariant_basis"], r["transitions"]),
        incomplete=list(r["incomplete"]),
        report=r,
    )


class ReachabilityGraph:
    """The reachability graph of a net: markings (states, 0 = μ0) and edges labelled
    by transition ids. Kept compactly in Rust; read states one at a time."""

    def __init__(self, net: Net, native: Any) -> None:
        self.net = net
        self._g = native

    @property
    def num_states(self) -> int:
        """Stored markings."""
        return int(self._g.num_states)

    @property
    def num_edges(self) -> int:
        """Stored edges."""
        return int(self._g.num_edges)

    @property
    def complete(self) -> bool:
        """Every reachable marking was stored and expanded."""
        return bool(self._g.complete)

    @property
    def stopped_by(self) -> str | None:
        """The bound that stopped an incomplete exploration (``"max_states = 100"``)."""
        s = self._g.stopped_by
        return None if s is None else str(s)

    @property
    def seconds(self) -> float:
        """Exploration wall-clock time, s."""
        return float(self._g.seconds)

    @property
    def bytes(self) -> int:
        """Bytes of the kept graph (packed markings, edges, offsets)."""
        return int(self._g.bytes)

    def marking(self, state: int) -> np.ndarray:
        """Marking of a state, shape (places,)."""
        return np.array(self._g.marking(int(state)), dtype=np.int64)

    def markings(self) -> np.ndarray:
        """Every marking, shape (states, places) — for small graphs."""
        n = len(self.net.place_ids)
        return np.array([self._g.marking(i) for i in range(self.num_states)], dtype=np.int64).reshape(-1, n)

    def successors(self, state: int) -> list[tuple[str, int]]:
        """Outgoing edges of a state as (transition id, target state)."""
        ids = self.net.transition_ids
        return [(ids[t], j) for t, j in self._g.successors(int(state))]

    def find(self, marking: Sequence[int] | np.ndarray) -> int | None:
        """State number of a marking, or ``None`` if not reached."""
        r = self._g.find([int(v) for v in marking])
        return None if r is None else int(r)

    def properties(self) -> Properties:
        """Deadlocks with shortest witnesses, dead transitions, liveness, reversibility,
        home marking, bounds and safeness."""
        r = json.loads(self._g.properties())
        tids, pids = self.net.transition_ids, self.net.place_ids
        lt = r["live_transitions"]
        return Properties(
            r["deadlock_count"],
            [Deadlock(np.array(d["marking"], dtype=np.int64), d["sequence"]) for d in r["deadlocks"]],
            r["dead_transitions"],
            r["quasi_live"],
            r["live"],
            None if lt is None else [t for t, ok in zip(tids, lt, strict=True) if ok],
            r["reversible"],
            r["home_marking"],
            r["home_markings_exist"],
            dict(zip(pids, r["bounds"], strict=True)),
            r["safe"],
        )

    def to_table(self) -> str:
        """The whole graph in the textbook's marking-table layout: one row μk per
        marking with the transitions leaving it (use on small graphs)."""
        return str(self._g.to_table())

    def to_dot(self) -> str:
        """Graphviz DOT text (states labelled with markings, edges with transition ids)."""
        return str(self._g.to_dot())

    def to_json(self) -> dict[str, Any]:
        """``{places, transitions, complete, markings, edges: [[source, transition, target]]}``."""
        return dict(json.loads(self._g.to_json()))

    def __repr__(self) -> str:
        return (
            f"ReachabilityGraph(states={self.num_states}, edges={self.num_edges}, complete={self.complete})"
        )


def isomorphic(a: Net, b: Net, max_states: int = 1_000_000) -> Isomorphism | None:
    """Whether two nets have isomorphic reachability graphs (rooted at μ0, edge labels
    renamed by a bijection of transitions); returns the renaming or ``None``."""
    r = _native.petri_isomorphic(a._n, b._n, max_states)
    if r is None:
        return None
    d = json.loads(r)
    return Isomorphism(d["transitions"], d["places"])
