"""The planned cycle as timed joint targets: each robot's q, q̇, q̈ sampled at a fixed rate
over one cycle of the periodic regime, as CSV or JSON.

The time base is the timing diagram's (``timing.gantt``, docs/cell.md "Timing"): t = 0 is
the start of its window (a firing of the cycle's first step), and the rows cover one cycle
time T, ``t = k / rate`` for ``0 ≤ k / rate < T`` (the row at T would repeat t = 0). While
a robot moves, its joints follow the move's planned law (robocell.export.law); while it
works in a zone or waits it stands at the last move's end point. Several robots share the
time base, one file each. Units: s, rad (revolute), m (prismatic), rad/s, rad/s².

JSON adds each move's start, end and characteristic points with their exact times (not
sampled), so the file can be checked against the plan without interpolation, and the
cycle program (robocell.export.cycle) — the joint moves, waits and outputs in the
verified order — for a PLC or a simulator that runs the cell's logic itself.
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell.errors import InputError
from robocell.export.cycle import cycle_program
from robocell.export.law import MoveLaw
from robocell.export.result import station

Array = NDArray[np.float64]
#: Highest sampling rate (Hz): 1 kHz is above any controller's interpolation cycle.
MAX_RATE = 1000.0


@dataclass
class Segment:
    """A stretch of the robot's timeline: a move (``law`` set, from ``offset`` s into it)
    or a rest at ``q``."""

    start: float
    end: float
    label: str
    q: Array
    law: MoveLaw | None = None
    offset: float = 0.0
    move: dict[str, Any] | None = None


def _rest_q(moves: dict[int, dict[str, Any]], step: int) -> Array:
    """Where the robot stands before step ``step``: the end of the last move before it."""
    before = [k for k in moves if k < step]
    m = moves[max(before)] if before else moves[max(moves)]
    return np.asarray(next(p for p in m["points"] if p["name"] == "A_K")["q"], dtype=float)


def timeline(d: dict[str, Any], rid: str) -> list[Segment]:
    """Robot ``rid``'s segments over one cycle of the timing diagram's window."""
    T = float(d["timing"]["cycle_time"])
    moves = {m["index"]: m for m in d["moves"] if m.get("robot", "R1") == rid}
    row = f"robot {rid}"
    gantt = [g for g in d["timing"]["gantt"] if g["resource"] in (row, "robot") and g["start"] < T - 1e-9]
    if not gantt:
        raise InputError(f"result: the timing diagram has no row `{row}`")
    window = d["timing"].get("gantt_window") or [0.0, float("inf")]
    length = float(window[1]) - float(window[0])
    out = []
    for g in sorted(gantt, key=lambda g: g["start"]):
        start, end, step = float(g["start"]), min(float(g["end"]), T), int(g["step"])
        if g["kind"] in ("moving_loaded", "moving_empty") and step in moves:
            m = moves[step]
            law = MoveLaw.from_move(m, f"result: move {step} of robot {rid}")
            shown = float(g["end"]) - start
            # a move cut at the window's start began before it
            offset = law.duration - shown if start <= 1e-9 and shown < law.duration - 1e-6 else 0.0
            cut_at_end = abs(float(g["end"]) - length) <= 1e-9 * max(1.0, length)
            if not cut_at_end and abs(shown + offset - law.duration) > 1e-6 * max(1.0, law.duration):
                raise InputError(
                    f"result: move {step} of robot {rid} lasts {law.duration:.6f} s but its timing-diagram "
                    f"bar {shown:.6f} s"
                )
            out.append(Segment(start, end, g.get("label", ""), law.sample([offset])[0][0], law, offset, m))
        else:
            out.append(Segment(start, end, g.get("label", ""), _rest_q(moves, step)))
    return out


def sample(d: dict[str, Any], rid: str, rate: float) -> dict[str, Any]:
    """Robot ``rid``'s joint targets at ``rate`` Hz: ``t``, ``q``, ``qd``, ``qdd``,
    ``activity`` (the timing diagram's label), one row per sample."""
    if not (0 < rate <= MAX_RATE):
        raise InputError(f"rate {rate} Hz: give a rate above 0 and at most {MAX_RATE:.0f} Hz")
    T = float(d["timing"]["cycle_time"])
    segs = timeline(d, rid)
    n = len(segs[0].q)
    count = int(np.ceil(T * rate - 1e-9))
    t = np.arange(count) / rate
    q, qd, qdd = np.zeros((count, n)), np.zeros((count, n)), np.zeros((count, n))
    labels = [""] * count
    starts = np.array([s.start for s in segs])
    which = np.searchsorted(starts, t, side="right") - 1
    for k, s in enumerate(segs):
        rows = np.flatnonzero(which == k)
        if not len(rows):
            continue
        for i in rows:
            labels[i] = s.label
        if s.law is None:
            q[rows] = s.q
            continue
        q[rows], qd[rows], qdd[rows] = s.law.sample(s.offset + t[rows] - s.start)
    return {"t": t, "q": q, "qd": qd, "qdd": qdd, "activity": labels, "segments": segs}


def to_csv(d: dict[str, Any], rid: str, rate: float) -> str:
    """CSV: ``t`` (s), ``q.<joint>``, ``qd.<joint>``, ``qdd.<joint>`` (SI), ``activity``."""
    s = sample(d, rid, rate)
    names = station(d, rid)["joint_names"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["t"] + [f"{k}.{j}" for k in ("q", "qd", "qdd") for j in names] + ["activity"])
    table = np.hstack([s["t"][:, None], s["q"], s["qd"], s["qdd"]]).tolist()
    # csv writes a float as its repr: the shortest text that reads back to the same double
    w.writerows(row + [label] for row, label in zip(table, s["activity"], strict=True))
    return buf.getvalue()


def to_json(d: dict[str, Any], rid: str, rate: float) -> str:
    """JSON: the samples, and every move with its exact start, end and points."""
    s = sample(d, rid, rate)
    st = station(d, rid)
    moves = []
    for seg in s["segments"]:
        if seg.move is None or seg.law is None:
            continue
        t0 = seg.start - seg.offset
        moves.append(
            {
                "index": seg.move["index"],
                "source": seg.move["source"],
                "target": seg.move["target"],
                "loaded": seg.move["loaded"],
                "start": t0,
                "end": t0 + seg.law.duration,
                "points": [
                    {"name": p["name"], "t": t0 + at, "q": p["q"], "xyz": p["xyz"]}
                    for p, at in zip(seg.move["points"], seg.law.point_times, strict=True)
                ],
            }
        )
    doc = {
        "robot": rid,
        "cell": d["cell"].get("name"),
        "rate": rate,
        "cycle_time": float(d["timing"]["cycle_time"]),
        "units": {"t": "s", "q": "rad or m", "qd": "rad/s or m/s", "qdd": "rad/s² or m/s²"},
        "joint_names": st["joint_names"],
        "prismatic": st["prismatic"],
        "t": s["t"].tolist(),
        "q": s["q"].tolist(),
        "qd": s["qd"].tolist(),
        "qdd": s["qdd"].tolist(),
        "activity": s["activity"],
        "moves": moves,
        # the cycle as its controller runs it: joint moves, waits, outputs (robocell.export.cycle)
        "program": cycle_program(d, rid).to_dict(),
    }
    return json.dumps(doc, indent=1, ensure_ascii=False) + "\n"


__all__ = ["Segment", "sample", "timeline", "to_csv", "to_json"]
