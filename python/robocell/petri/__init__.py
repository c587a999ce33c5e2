"""Petri nets of robotic cells (textbook lecture 16).

A net N = {P, T, F, H, μ0}: places (conditions, e.g. "robot free"), transitions
(events, e.g. "load machine 1"), input/output arc weights F and H, initial marking
μ0. Build one in Python or load ``.pnml``/``.yaml``/``.json``; play the token game;
explore the reachability graph (deadlocks with the firing sequence that reaches
them, liveness, reversibility, bounds); compute P/T-invariants exactly; Karp–Miller
coverability for unbounded nets; simulate with deterministic transition delays (s)
and get the cycle time and resource utilization.

>>> from robocell.petri import Net
>>> net = Net("mutex")
>>> net.add_place("idle", 1)
>>> net.add_place("busy")
>>> net.add_place("lock", 1)
>>> net.add_transition("enter", inputs={"idle": 1, "lock": 1}, outputs={"busy": 1}, delay=1.0)
>>> net.add_transition("leave", inputs={"busy": 1}, outputs={"idle": 1, "lock": 1}, delay=2.0)
>>> net.reachability().num_states
2
"""

from __future__ import annotations

from robocell.petri.net import Net, ReachabilityGraph, isomorphic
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

__all__ = [
    "Net",
    "ReachabilityGraph",
    "isomorphic",
    "Analysis",
    "Coverability",
    "CycleTime",
    "Deadlock",
    "Firing",
    "Invariant",
    "Isomorphism",
    "MarkingTable",
    "Matrices",
    "Periodic",
    "Place",
    "Properties",
    "Pumping",
    "TimedRun",
    "Transition",
]

from robocell._boundary import guard  # noqa: E402

guard(globals(), __all__)
