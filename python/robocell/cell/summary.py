"""A cell result in a few lines: what ``robocell cell run`` prints and ``print(result)`` shows."""

from __future__ import annotations

from typing import Any

from robocell.cell.classification import classification_lines


def summary_lines(d: dict[str, Any]) -> list[str]:
    """The run in a few lines, read from the result dict (one- and several-robot cells alike)."""
    t, v = d.get("timing") or {}, d.get("petri") or {}
    lines = [f"cell: {d['cell']['name']}  scene: {d['cell']['scene']}"]
    unplanned = sum(1 for m in d["moves"] if m.get("variant") is None)
    if unplanned:
        lines.append(f"cycle time: not available — {unplanned} move(s) could not be planned")
    elif t.get("cycle_time") is not None:
        lines.append(
            f"cycle time: {t['cycle_time']:.2f} s  throughput: {t.get('throughput_per_hour', 0):.1f} parts/h"
        )
    stations = t.get("stations", [])
    for st in stations if len(stations) > 1 else []:
        alone = st.get("cycle_time_alone")
        lines.append(
            f"  robot {st['robot']} ({st['scene']}): {', '.join(st['machines'])}"
            + (f", {alone:.2f} s alone" if alone is not None else "")
        )
    lines.append(
        "logic: "
        + (
            "verified (no deadlocks, live, bounded, returns to μ0)"
            if v.get("ok")
            else "NOT verified: " + "; ".join(v.get("deadlocks", [])[:3] or v.get("messages", []))
        )
    )
    if d.get("classification"):
        lines += classification_lines(d["classification"])[:2]
    for f in d["failures"]:
        lines.append(f"failure: {f['what']} at {f['where']}: {f['reason']}")
    lines += [f"info: {n}" for n in d.get("info", [])]
    lines += [f"note: {n}" for n in d["notes"]]
    lines += [f"warning: {w}" for w in d["warnings"]]
    return lines


__all__ = ["summary_lines"]
