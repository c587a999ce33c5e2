"""The cell's place in the textbook's classification of robotic complexes (§11.2, §12.1).

- **Structure** (§11.2, figs. 11.2–11.4): *single-position* — one robot with one machine
  ("machine – robot"); *group* — one robot serving a group of machines; *multi-position* —
  a group of robots doing linked work.
- **Layout scheme** (§11.2, figs. 11.5–11.9), set by the robot's coordinate system (the
  type of its transfer motions, which shapes its work zone) and by the arrangement of the
  equipment: 1 — rectangular (planar Cartesian) robot, equipment on a line; 2 — gantry
  (rectangular) robot, equipment on two parallel lines; 3 — cylindrical robot with a
  horizontal axis, linear-parallel equipment; 4 — cylindrical (or polar) robot with a
  vertical axis, equipment on a circle around it; 5 — spherical or angular robot (up to six
  degrees of freedom), equipment in two parallel rows or on a circle; 6 — mixed: several
  robots, as a rule of different designs.
- **Production situation** (§12.1): 1 — the robot only loads or only unloads the machine
  (its catcher or feeder does the rest), or input and output are combined; 2 — input and output
  close to each other; 3 — input and output far apart, the robot serving 2 … 6 machines in
  process order (the general case).

The arrangement is judged from the service points (each equipment's part point, in the
cell frame, seen from above) and the robot's base: on one line, on two parallel lines, on
a circle about the robot's first axis, or irregular.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell.cell.description import LoadedCell
from robocell.cell.geometry import frame_pose, length_scale

Array = NDArray[np.float64]

#: Service points closer than this (m) to a line / circle count as on it (or 5 % of the span).
TOLERANCE = 0.05
#: Input and output closer than this (m) are "close to each other" (§12.1 situation 2).
CLOSE_STORES = 0.4

SCHEME_FIGURES = {1: "11.5", 2: "11.6", 3: "11.7", 4: "11.8", 5: "11.9", 6: "—"}


@dataclass(frozen=True)
class Classification:
    """Structure, layout scheme and production situation, each with the textbook's reason."""

    structure: str
    structure_reason: str
    arrangement: str
    scheme: int
    scheme_reason: str
    situation: int
    situation_reason: str

    def lines(self) -> list[str]:
        """Three lines for the terminal and the report."""
        return classification_lines(self.to_dict())

    def to_dict(self) -> dict[str, Any]:
        return {
            "structure": self.structure,
            "structure_reason": self.structure_reason,
            "arrangement": self.arrangement,
            "scheme": self.scheme,
            "scheme_reason": self.scheme_reason,
            "situation": self.situation,
            "situation_reason": self.situation_reason,
        }


def classification_lines(d: Mapping[str, Any]) -> list[str]:
    """The classification (as in ``result.json``) in three lines, each with its reason."""
    fig = SCHEME_FIGURES.get(int(d["scheme"]), "—")
    return [
        f"structure: {str(d['structure']).replace('_', '-')} RTK (§11.2) — {d['structure_reason']}",
        f"layout: scheme {d['scheme']} (§11.2, fig. {fig}) — {d['scheme_reason']}",
        f"situation: {d['situation']} (§12.1) — {d['situation_reason']}",
    ]


# ---- arrangement of the equipment ---------------------------------------------------------
def arrangement(points: Array, centre: Array) -> tuple[str, str]:
    """``linear``, ``linear_parallel``, ``circular`` or ``irregular`` for service points
    (k, 2) seen from above, with ``centre`` (2,) the robot's first axis; and the words."""
    P = np.asarray(points, float)
    if len(P) <= 2:
        return "linear", f"{len(P)} service point{'s' if len(P) > 1 else ''} (on one line)"
    c = P.mean(axis=0)
    _, _, vt = np.linalg.svd(P - c)
    along, across = (P - c) @ vt[0], (P - c) @ vt[1]
    span = float(np.ptp(along))
    tol = max(TOLERANCE, 0.05 * span)
    if np.abs(across).max() <= tol:
        return "linear", f"the {len(P)} service points lie on one line (within {tol * 1000:.0f} mm)"
    r = np.linalg.norm(P - centre, axis=1)
    if np.ptp(r) <= 2 * tol:
        return (
            "circular",
            f"the {len(P)} service points lie on a circle of radius {r.mean() * 1000:.0f} mm about the robot",
        )
    rows = _two_rows(across, tol)
    rows = rows if rows is not None else _two_rows(along, max(TOLERANCE, 0.05 * float(np.ptp(across))))
    if rows is not None:
        return "linear_parallel", f"the service points stand in two parallel rows {rows * 1000:.0f} mm apart"
    return (
        "irregular",
        "the service points are neither on a line, two parallel rows nor a circle about the robot",
    )


def _two_rows(across: Array, tol: float) -> float | None:
    """The distance between two parallel rows the points split into, or None."""
    order = np.sort(across)
    gaps = np.diff(order)
    k = int(np.argmax(gaps))
    a, b = order[: k + 1], order[k + 1 :]
    if np.ptp(a) <= 2 * tol and np.ptp(b) <= 2 * tol and gaps[k] > 2 * tol:
        return float(b.mean() - a.mean()) if len(a) > 1 or len(b) > 1 else None
    return None


# ---- the robot ------------------------------------------------------------------------------
def first_axis(robot: Any, q: Array) -> tuple[Array, Array]:
    """Direction (3,) of the robot's first joint axis in the cell frame and a point on it
    (from the change of the tool frame when joint 1 turns a little; for a prismatic first
    joint, the direction of its stroke and the base origin)."""
    T0 = robot.fkine(q)
    dq = np.zeros(robot.n)
    dq[0] = 1e-4
    T1 = robot.fkine(q + dq)
    if robot.prismatic[0]:
        d = T1[:3, 3] - T0[:3, 3]
        return d / np.linalg.norm(d), robot.base[:3, 3]
    R = T1[:3, :3] @ T0[:3, :3].T
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    axis = w / np.linalg.norm(w)
    # the point p on the axis: the tool point moves by ω × (x − p) ≈ dx
    dx = (T1[:3, 3] - T0[:3, 3]) / 1e-4
    p = np.cross(axis, dx) + T0[:3, 3] - axis * float(axis @ T0[:3, 3])  # p ⊥ axis
    return axis, p


def _scheme(coord: str, vertical: bool, arr: str, name: str) -> tuple[int, str]:
    words = {
        "linear": "on one line",
        "linear_parallel": "in two parallel rows",
        "circular": "on a circle about it",
        "irregular": "irregularly",
    }[arr]
    if coord == "rectangular":
        k = 2 if arr == "linear_parallel" else 1
        kind = "a gantry robot" if k == 2 else "a robot in a rectangular (Cartesian) system"
        return k, f"{kind} ({name}) with the equipment {words}"
    if coord in ("cylindrical", "polar"):
        if vertical:
            return 4, f"a {coord} robot with a vertical axis ({name}) with the equipment {words}"
        return 3, f"a {coord} robot with a horizontal axis ({name}) with the equipment {words}"
    article = "an" if coord[:1] in "aeiou" else "a"
    return 5, f"a robot in {article} {coord} coordinate system ({name}) with the equipment {words}"


def _situation(lc: LoadedCell) -> tuple[int, str]:
    c = lc.cell
    if c.input == c.output:
        return 1, f"combined input and output ({c.input}): the forward and return paths coincide"
    last, first = lc.equipment(c.route[-1]), lc.equipment(c.route[0])
    if len(c.route) == 1 and (last.unloader or first.loader):
        only = "loads" if last.unloader else "unloads"
        device = last.unloader or first.loader
        return 1, f"the robot only {only} {last.id} (its {str(device).replace('_', ' ')} does the rest)"
    a, b = (_point(lc, e) for e in (c.input, c.output))
    d = float(np.linalg.norm(a - b))
    if d <= CLOSE_STORES:
        return 2, f"input {c.input} and output {c.output} are {d * 1000:.0f} mm apart (close)"
    n = len(c.route)
    return (
        3,
        f"input and output {d * 1000:.0f} mm apart, the robot serving {n} "
        f"machine{'s' if n > 1 else ''} in process order",
    )


def _point(lc: LoadedCell, eid: str) -> Array:
    e = lc.equipment(eid)
    E = frame_pose(e.frame, lc.cell.units)
    return (E @ np.append(np.asarray(e.point) * length_scale(lc.cell.units), 1.0))[:3]


# ---- the classification ------------------------------------------------------------------
def classify(lc: LoadedCell, robot: Any, q: Array) -> Classification:
    """Classify a one-robot cell (``robot`` placed in the cell, ``q`` a posture)."""
    c = lc.cell
    m = len(c.route)
    if m == 1:
        structure, why = "single_position", f"one robot with one machine ({c.route[0]})"
    else:
        structure, why = "group", f"one robot serving a group of {m} machines ({', '.join(c.route)})"
    axis, on_axis = first_axis(robot, q)
    vertical = abs(float(axis[2])) > 0.9
    pts = np.array([_point(lc, e.id)[:2] for e in c.equipment])
    arr, arr_words = arrangement(pts, on_axis[:2])
    coord = str(robot.structure().get("coordinate_system", "other"))
    scheme, scheme_why = _scheme(coord, vertical, arr, robot.name.split(" in ")[0])
    sit, sit_why = _situation(lc)
    return Classification(structure, why, arr, scheme, f"{scheme_why}; {arr_words}", sit, sit_why)


def classify_several(lc: LoadedCell, models: list[str], parts: list[Classification]) -> Classification:
    """A cell of several robots (multi-position, scheme 6 — mixed)."""
    kinds = sorted(set(models))
    design = "of different designs" if len(kinds) > 1 else "of one design"
    sit = parts[0].situation if parts else 3
    return Classification(
        "multi_position",
        f"{len(models)} robots ({', '.join(models)}) doing linked work, passing the part on",
        "mixed",
        6,
        f"the mixed scheme: several robots {design}, each station laid out by its own scheme "
        f"({', '.join(str(p.scheme) for p in parts)})",
        sit,
        _situation(lc)[1],
    )


__all__ = [
    "Classification",
    "arrangement",
    "classification_lines",
    "classify",
    "classify_several",
    "first_axis",
]
