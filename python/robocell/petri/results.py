"""Typed results of the Petri-net analyses (:mod:`robocell.petri`).

Markings are numpy ``int64`` vectors with one count per place, in the net's place
order (``net.place_ids``); transitions are named by their ids. Times are seconds.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Place:
    """A place: ``id``, human ``name``, ``description``, initial ``tokens``, optional ``capacity``."""

    id: str
    name: str
    description: str
    tokens: int
    capacity: int | None


@dataclass(frozen=True)
class Transition:
    """A transition with its arcs as ``{place id: weight}`` and its delay (s)."""

    id: str
    name: str
    description: str
    delay: float
    interval: tuple[float, float] | None
    inputs: dict[str, int]
    outputs: dict[str, int]
    inhibitors: dict[str, int]
    reads: dict[str, int]


@dataclass(frozen=True)
class Matrices:
    """Incidence matrices in the textbook's orientation: rows transitions, columns places.

    ``F[t, p]`` = weight of arc p → t, ``H[t, p]`` = weight of arc t → p, ``C = H − F``.
    """

    F: np.ndarray
    H: np.ndarray
    C: np.ndarray
    places: list[str]
    transitions: list[str]


@dataclass(frozen=True)
class Deadlock:
    """A dead marking and the shortest firing sequence (transition ids) from μ0 to it;
    ``empty_siphon`` (in :meth:`Net.analyze` reports) is the largest set of places,
    all empty there, that no transition can ever mark again."""

    marking: np.ndarray
    sequence: list[str]
    empty_siphon: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class Properties:
    """Behavioural properties read off a reachability graph.

    ``live``, ``reversible``, ``home_marking`` are ``None`` when the graph is incomplete;
    ``bounds`` (per place id) are then lower bounds.
    """

    deadlock_count: int
    deadlocks: list[Deadlock]
    dead_transitions: list[str]
    quasi_live: bool
    live: bool | None
    live_transitions: list[str] | None
    reversible: bool | None
    home_marking: bool | None
    home_markings_exist: bool | None
    bounds: dict[str, int]
    safe: bool


@dataclass(frozen=True)
class Invariant:
    """A P- or T-invariant: non-zero weights by place (or transition) id.

    For a P-invariant, ``sum(weights[p] * μ[p])`` equals ``value`` in every reachable
    marking μ; for a T-invariant, firing each transition ``weights[t]`` times returns
    to the same marking (``value`` is then 0).
    """

    weights: dict[str, int]
    value: int = 0

    def __str__(self) -> str:
        terms = " + ".join(k if v == 1 else f"{v}·{k}" for k, v in self.weights.items())
        return f"{terms} = {self.value}" if self.value else terms


@dataclass(frozen=True)
class Pumping:
    """Why ``place`` is unbounded: fire ``prefix`` from μ0, then repeat ``pump``."""

    place: str
    prefix: list[str]
    pump: list[str]


@dataclass(frozen=True)
class Coverability:
    """Karp–Miller coverability graph. In ``markings`` ω is ``-1``; ``bounds`` has
    ``None`` for unbounded places."""

    markings: np.ndarray
    edges: list[tuple[int, str, int]]
    bounds: dict[str, int | None]
    pumping: list[Pumping]
    complete: bool

    @property
    def bounded(self) -> bool:
        """Every place bounded."""
        return all(b is not None for b in self.bounds.values())


@dataclass(frozen=True)
class Firing:
    """One firing of a timed run: transition id, start and end time (s)."""

    transition: str
    start: float
    end: float


@dataclass(frozen=True)
class Periodic:
    """The periodic regime of a timed run.

    ``period`` s contain ``firings[t]`` firings of each transition; ``cycle_time`` =
    period / firings of ``reference``. ``place_mean_tokens`` is the time average of
    each place's marking over one period, ``transition_busy`` the fraction of the
    period each transition is running.
    """

    start: float
    period: float
    cycle_time: float
    reference: str
    firings: dict[str, int]
    place_mean_tokens: dict[str, float]
    transition_busy: dict[str, float]

    def utilization(self, resource: str, capacity: int = 1) -> float:
        """Fraction of time a resource is in use, for a place whose tokens are its free
        units (``robot_free``, ``machine1_idle``): 1 − mean free tokens / capacity."""
        if resource not in self.place_mean_tokens:
            from robocell.errors import InputError

            raise InputError(f"unknown place `{resource}`")
        return 1.0 - self.place_mean_tokens[resource] / capacity


@dataclass(frozen=True)
class TimedRun:
    """Earliest-firing simulation: ``trace`` of firings (for a Gantt chart), whether it
    ``deadlocked``, the ``final_marking`` and the periodic regime when one was found."""

    trace: list[Firing]
    end_time: float
    deadlocked: bool
    final_marking: np.ndarray
    periodic: Periodic | None


@dataclass(frozen=True)
class CycleTime:
    """Cycle time (s) of the net's periodic regime.

    ``method`` is ``"max-plus"`` (exact maximum cycle mean of a timed event graph, then
    also ``simulated`` for the cross-check) or ``"simulation"``.
    """

    cycle_time: float
    method: str
    simulated: float | None
    periodic: Periodic | None


@dataclass(frozen=True)
class MarkingTable:
    """The textbook's marking table: ``rows`` of (transitions fired, marking)."""

    places: list[str]
    rows: list[tuple[list[str], np.ndarray]]
    text: str

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class Isomorphism:
    """Renaming under which two nets have the same reachability graph: transition ids
    of the first net → ids of the second; place map when markings agree place by place."""

    transitions: dict[str, str]
    places: dict[str, str] | None


@dataclass(frozen=True)
class Analysis:
    """The full report of :meth:`robocell.petri.Net.analyze` (the CLI's ``--json``).

    ``p_invariants``/``t_invariants`` are the minimal semiflows when asked for
    (``semiflows=True``), else empty; the bases are always there. ``incomplete`` lists
    the phases a bound stopped ("phase: why"); empty when every answer is final."""

    states: int
    edges: int
    complete: bool
    stopped_by: str | None
    bounded: bool | None
    bounds: dict[str, int | None]
    safe: bool | None
    deadlocks: list[Deadlock]
    deadlock_count: int
    dead_transitions: list[str]
    live: bool | None
    reversible: bool | None
    home_marking: bool | None
    p_invariants: list[Invariant]
    t_invariants: list[Invariant]
    p_invariant_basis: list[Invariant]
    t_invariant_basis: list[Invariant]
    incomplete: list[str]
    report: dict[str, Any] = field(repr=False)
