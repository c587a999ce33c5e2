"""Joint turns chosen around the whole cycle.

Inverse kinematics gives every revolute joint's angle only up to a whole turn: the closed
forms return it in (−π, π], while the drive may allow more (the UR5's joints turn ±2π). At
each *visit* of the cycle (the robot stops at a station to work there; a station served
twice in a cycle is visited twice) the joint can take any equivalent q + 2πk inside its
limits, and the choice decides whether a move goes the short or the long way round.

Choosing the nearest way move by move is wrong twice over: a long way can be forced by a
joint limit, and taking the nearest way everywhere may wind a joint by whole turns per
cycle (the cables wind up; a limited joint cannot repeat it). So the equivalents are
chosen for the whole cycle at once — a shortest *closed* path over visits × equivalents:

    min over k_0 … k_{n−1} of  Σ_i c_i(k_i, k_{i+1}),   k_n = k_0  (the cycle closes),

where k_i is the vector of turn counts of visit i (both its approach point A_Y/A_П and its
part point A_H/A_K take the same turns) and c_i the cost of the move from visit i to
visit i+1 by the cell's criterion: the least rest-to-rest time of the cruise
A_Y → A_П under the drives' limits (trapezoidal law, the slowest joint; the segments at
the stations do not depend on the turns), the joint travel, or the number of moving
joints. The minimum over the closed paths is the min-plus matrix product
C_0 ⊗ C_1 ⊗ … ⊗ C_{n−1} read on its diagonal (exact). When the product of every joint's
equivalents is too large for it (continuous joints on a 6R arm give 3⁶ per visit), the
joints are optimised one at a time with the others fixed until nothing improves
(coordinate descent from the per-joint optima; ``exact`` is then False).

A net winding is never chosen: when taking the nearest way in every move would be cheaper
it is said in a note, with the turns per cycle it would wind.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
TAU = 2.0 * np.pi

#: Largest number of equivalents per visit (product over joints) solved exactly.
EXACT_STATES = 128
#: Limits assumed for a continuous joint (no limits in the robot file): ±3π around 0.
CONTINUOUS = 3.0 * np.pi


@dataclass(frozen=True)
class Visit:
    """The robot at one station of the cycle: joint values (SI) at its approach and part points."""

    station: str
    approach: Array
    part: Array


@dataclass(frozen=True)
class JointLimits:
    """What the turn choice needs of the robot: position limits (n, 2), which joints are
    revolute, and the velocity / acceleration limits the time estimate uses."""

    qlim: Array
    revolute: Array
    vmax: Array
    amax: Array


@dataclass
class TurnPlan:
    """The chosen equivalents: ``offsets[i]`` (n,) is added to visit i's joint values
    (multiples of 2π on revolute joints, 0 elsewhere); ``cost`` is the cycle's criterion
    estimate with them. ``nearest_cost`` / ``winding`` describe taking the nearest way in
    every move instead (turns per cycle per joint), which the plan never does silently."""

    offsets: list[Array]
    cost: float
    exact: bool
    nearest_cost: float
    winding: Array
    notes: list[str] = field(default_factory=list)

    def visit_q(self, visits: Sequence[Visit], i: int) -> tuple[Array, Array]:
        """Approach and part joint values of visit ``i`` with its turns."""
        return visits[i].approach + self.offsets[i], visits[i].part + self.offsets[i]


# ---- the cost of one cruise ------------------------------------------------------------
def cruise_cost(dq: Array, criterion: str, lim: JointLimits) -> Array:
    """Cost of cruise motions ``dq`` (..., n) by the criterion: the slowest joint's least
    rest-to-rest time (trapezoidal law: 2√(Δ/a) below v²/a, else Δ/v + v/a), the joint
    travel Σ|Δq|, or the number of moving joints (ties broken by travel)."""
    d = np.abs(dq)
    if criterion == "joint_travel":
        return d.sum(axis=-1)
    if criterion == "moving_joints":
        return (d > 1e-3).sum(axis=-1) + 1e-6 * d.sum(axis=-1)
    v, a = lim.vmax, lim.amax
    t = np.where(d < v**2 / a, 2.0 * np.sqrt(d / a), d / v + v / a)
    return t.max(axis=-1)


# ---- the equivalents of one visit ------------------------------------------------------
def joint_equivalents(visit: Visit, lim: JointLimits) -> list[Array]:
    """Per joint, the offsets 2πk that keep both of the visit's points inside the joint's
    limits (a continuous joint: within ±3π); ``[0]`` for prismatic joints and for a joint
    whose values are outside its limits whatever the turn (reported elsewhere)."""
    out = []
    for j in range(len(visit.approach)):
        if not lim.revolute[j]:
            out.append(np.zeros(1))
            continue
        lo, hi = lim.qlim[j]
        lo = lo if np.isfinite(lo) else -CONTINUOUS
        hi = hi if np.isfinite(hi) else CONTINUOUS
        vals = (visit.approach[j], visit.part[j])
        k_lo = int(np.ceil((lo - min(vals)) / TAU - 1e-12))
        k_hi = int(np.floor((hi - max(vals)) / TAU + 1e-12))
        ks = np.arange(k_lo, k_hi + 1, dtype=float) * TAU
        out.append(ks if ks.size else np.zeros(1))
    return out


def _states(per_joint: list[Array]) -> Array:
    """Every combination of the joints' offsets, (S, n)."""
    return np.array(list(itertools.product(*per_joint)), dtype=float)


# ---- exact: min-plus product around the cycle ------------------------------------------
def _move_costs(
    visits: Sequence[Visit], states: list[Array], criterion: str, lim: JointLimits
) -> list[Array]:
    """C_i[s, s'] = cost of the cruise from visit i in state s to visit i+1 in state s',
    plus the tie-breaks of :func:`_tie_break` (the state entered)."""
    n = len(visits)
    out = []
    for i in range(n):
        j = (i + 1) % n
        a = visits[i].approach + states[i]  # (S_i, n)
        b = visits[j].approach + states[j]  # (S_j, n)
        dq = b[None, :, :] - a[:, None, :]
        out.append(cruise_cost(dq, criterion, lim) + _tie_break(dq, b, lim))
    return out


def _tie_break(dq: Array, b: Array, lim: JointLimits) -> Array:
    """Among turns of equal cost (the slowest joint sets a move's time, so the others'
    turns are free), prefer the least joint travel, then joint values nearest the middle
    of their limits (the most room to the limits for the splines between the points)."""
    lo = np.where(np.isfinite(lim.qlim[:, 0]), lim.qlim[:, 0], 0.0)
    hi = np.where(np.isfinite(lim.qlim[:, 1]), lim.qlim[:, 1], 0.0)
    centre = np.abs(b - 0.5 * (lo + hi)).sum(axis=-1)  # (S_j,)
    return 1e-6 * np.abs(dq).sum(axis=-1) + 1e-9 * centre[None, :]


def _closed_min_plus(costs: list[Array]) -> tuple[float, list[int]]:
    """The least closed path through the cost matrices (state of visit 0 = state after the
    last move) and its states, by min-plus products with back-pointers."""
    P = costs[0]  # (S_0, S_1): from each start state to each state of visit 1
    back: list[Array] = []
    for C in costs[1:]:
        total = P[:, :, None] + C[None, :, :]  # (S_0, S_i, S_{i+1})
        arg = total.argmin(axis=1)
        back.append(arg)
        P = np.take_along_axis(total, arg[:, None, :], axis=1)[:, 0, :]
    diag = np.diagonal(P)
    s0 = int(np.argmin(diag))
    path = [s0]
    for b in reversed(back):  # b[s0, s_{i+1}] = best s_i
        path.append(int(b[s0, path[-1]]))
    # path holds s_0 (as the end state), s_{n-1}, …, s_1
    return float(diag[s0]), [s0, *reversed(path[1:])]


# ---- bounded: one joint at a time -------------------------------------------------------
def _per_joint_costs(
    visits: Sequence[Visit], per_joint: list[list[Array]], j: int, lim: JointLimits
) -> list[Array]:
    """Per-move time of joint ``j`` alone for each pair of its equivalents."""
    n = len(visits)
    out = []
    for i in range(n):
        k = (i + 1) % n
        a = visits[i].approach[j] + per_joint[i][j]
        b = visits[k].approach[j] + per_joint[k][j]
        dq = b[None, :] - a[:, None]
        single = JointLimits(
            lim.qlim[j : j + 1], lim.revolute[j : j + 1], lim.vmax[j : j + 1], lim.amax[j : j + 1]
        )
        out.append(cruise_cost(dq[..., None], "duration", single))
    return out


def _coordinate_descent(
    visits: Sequence[Visit], per_joint: list[list[Array]], criterion: str, lim: JointLimits
) -> list[Array]:
    """Offsets by optimising one joint at a time (the others fixed), from each joint's own
    closed optimum, until the cycle's cost stops improving."""
    n, dof = len(visits), len(visits[0].approach)
    off = [np.zeros(dof) for _ in range(n)]
    for j in range(dof):  # start: each joint's own optimum
        _, path = _closed_min_plus(_per_joint_costs(visits, per_joint, j, lim))
        for i in range(n):
            off[i][j] = per_joint[i][j][path[i]]
    best = _cycle_cost(visits, off, criterion, lim, tie_break=True)
    for _ in range(20):
        improved = False
        for j in range(dof):
            states = []
            for i in range(n):
                s = np.repeat(off[i][None, :], len(per_joint[i][j]), axis=0)
                s[:, j] = per_joint[i][j]
                states.append(s)
            cost, path = _closed_min_plus(_move_costs(visits, states, criterion, lim))
            if cost < best - 1e-12:
                best, improved = cost, True
                off = [states[i][path[i]].copy() for i in range(n)]
        if not improved:
            break
    return off


def _cycle_cost(
    visits: Sequence[Visit], offsets: list[Array], criterion: str, lim: JointLimits, tie_break: bool = False
) -> float:
    """The cycle's cost with the given offsets (with the tie-breaks when asked)."""
    n, total = len(visits), 0.0
    for i in range(n):
        b = visits[(i + 1) % n].approach + offsets[(i + 1) % n]
        dq = b - (visits[i].approach + offsets[i])
        total += float(cruise_cost(dq, criterion, lim))
        if tie_break:
            total += float(_tie_break(dq[None, :], b[None, :], lim)[0, 0])
    return total


# ---- the nearest way everywhere (for the note) ------------------------------------------
def nearest_way(visits: Sequence[Visit], lim: JointLimits, criterion: str) -> tuple[float, Array]:
    """Cost of taking every revolute joint the nearest way in every cruise (limits
    ignored), and the whole turns per cycle it winds each joint by."""
    n = len(visits)
    total, wind = 0.0, np.zeros(len(visits[0].approach))
    for i in range(n):
        dq = visits[(i + 1) % n].approach - visits[i].approach
        short = np.where(lim.revolute, (dq + np.pi) % TAU - np.pi, dq)
        wind += np.where(lim.revolute, short - dq, 0.0)
        total += float(cruise_cost(short, criterion, lim))
    return total, np.round(wind / TAU)


# ---- the visits of a cycle ---------------------------------------------------------------
def cycle_visits(stations: Sequence[str], q: dict[tuple[str, str], Array], lim: JointLimits) -> list[Visit]:
    """The visits of a cycle whose moves start at ``stations`` (in order), with the joint
    values ``q[(station, "approach" | "part")]``; a part point is taken the near way from
    its approach point where that stays inside the limits (they are one station's points,
    a short motion apart)."""
    lo, hi = lim.qlim[:, 0], lim.qlim[:, 1]
    out = []
    for st in stations:
        a, p = np.asarray(q[(st, "approach")], float), np.asarray(q[(st, "part")], float)
        near = a + (p - a + np.pi) % TAU - np.pi
        ok = lim.revolute & (near >= lo) & (near <= hi)
        out.append(Visit(st, a, np.where(ok, near, p)))
    return out


# ---- the choice --------------------------------------------------------------------------
#: Turn plans by (visits, limits, criterion): the branch comparison and the plan of the
#: chosen branch ask for the same cycle.
_CACHE: dict[tuple[bytes, ...], TurnPlan] = {}


def _key(visits: Sequence[Visit], lim: JointLimits, criterion: str) -> tuple[bytes, ...]:
    parts = [
        criterion.encode(),
        lim.qlim.tobytes(),
        lim.revolute.tobytes(),
        lim.vmax.tobytes(),
        lim.amax.tobytes(),
    ]
    for v in visits:
        parts += [v.station.encode(), v.approach.tobytes(), v.part.tobytes()]
    return tuple(parts)


def choose_turns(visits: Sequence[Visit], lim: JointLimits, criterion: str = "duration") -> TurnPlan:
    """The equivalents of every visit minimising the cycle's criterion with the cycle
    closed (module docstring); notes say where a move goes the long way and why, and
    when a winding cycle would be cheaper."""
    key = _key(visits, lim, criterion)
    hit = _CACHE.get(key)
    if hit is None:
        hit = _choose_turns(visits, lim, criterion)
        if len(_CACHE) > 256:
            _CACHE.clear()
        _CACHE[key] = hit
    return TurnPlan(
        [o.copy() for o in hit.offsets], hit.cost, hit.exact, hit.nearest_cost, hit.winding, list(hit.notes)
    )


def _choose_turns(visits: Sequence[Visit], lim: JointLimits, criterion: str) -> TurnPlan:
    if not visits:
        return TurnPlan([], 0.0, True, 0.0, np.zeros(0))
    crit = criterion if criterion in ("joint_travel", "moving_joints") else "duration"
    per_joint = [joint_equivalents(v, lim) for v in visits]
    sizes = [int(np.prod([len(k) for k in pj])) for pj in per_joint]
    if max(sizes) <= EXACT_STATES:
        states = [_states(pj) for pj in per_joint]
        _, path = _closed_min_plus(_move_costs(visits, states, crit, lim))
        offsets, exact = [states[i][path[i]] for i in range(len(visits))], True
    else:
        offsets, exact = _coordinate_descent(visits, per_joint, crit, lim), False
    cost = _cycle_cost(visits, offsets, crit, lim)
    near_cost, wind = nearest_way(visits, lim, crit)
    plan = TurnPlan(offsets, cost, exact, near_cost, wind)
    plan.notes = long_way_notes(visits, plan, lim) + _winding_note(plan, crit)
    return plan


def _winding_note(plan: TurnPlan, criterion: str) -> list[str]:
    wound = [(j, int(w)) for j, w in enumerate(plan.winding) if w != 0]
    if not wound or plan.nearest_cost >= plan.cost - 1e-9:
        return []
    unit = " s" if criterion == "duration" else ""
    turns = ", ".join(f"joint {j + 1} by {w:+d} turn{'s' if abs(w) > 1 else ''}" for j, w in wound)
    return [
        f"joint turns: taking the nearest way in every move would be "
        f"{plan.cost - plan.nearest_cost:.2f}{unit} "
        f"shorter per cycle ({criterion} estimate) but winds {turns} per cycle; the cycle is kept "
        "closed (every joint back where it started), so no cable winds up"
    ]


def long_way_notes(visits: Sequence[Visit], plan: TurnPlan, lim: JointLimits) -> list[str]:
    """A note for every cruise where a revolute joint turns more than half a turn, saying
    whether no equivalents of the two stations allow the short way inside the joint's
    limits, or the short way is open but the cycle only closes cheaper this way."""
    n = len(visits)
    notes = []
    for i in range(n):
        k = (i + 1) % n
        qa, _ = plan.visit_q(visits, i)
        qb, _ = plan.visit_q(visits, k)
        for j in np.where(lim.revolute)[0]:
            d = qb[j] - qa[j]
            if abs(d) <= np.pi + 1e-9:
                continue
            short = d - np.sign(d) * TAU
            lo, hi = lim.qlim[j]
            where = f"{visits[i].station}→{visits[k].station}: joint {j + 1} turns {np.degrees(d):+.1f}°"
            if not _short_way_open(visits[i], visits[k], int(j), short, lim):
                why = (
                    f"the short way ({np.degrees(short):+.1f}°) leaves the joint's limits "
                    f"[{np.degrees(lo):.0f}°, {np.degrees(hi):.0f}°] whichever turn the two stations take"
                )
            else:
                why = (
                    f"the short way ({np.degrees(short):+.1f}°) is open, but with it the cycle "
                    "closes (every joint back where it started) only at a higher cost"
                )
            notes.append(f"{where} the long way round: {why}")
    return notes


def _short_way_open(a: Visit, b: Visit, j: int, short: float, lim: JointLimits) -> bool:
    """Whether some equivalents of visits ``a`` and ``b`` inside the limits make joint ``j``
    cruise by ``short``."""
    ka = joint_equivalents(a, lim)[j]
    kb = joint_equivalents(b, lim)[j]
    d = (b.approach[j] + kb[None, :]) - (a.approach[j] + ka[:, None])
    return bool(np.any(np.abs(d - short) < 1e-6))


__all__ = [
    "JointLimits",
    "cycle_visits",
    "TurnPlan",
    "Visit",
    "choose_turns",
    "cruise_cost",
    "joint_equivalents",
    "long_way_notes",
    "nearest_way",
]
