"""The design report: ``DIR/index.html`` (the outcome, the cell as written against the
best, each robot's model and base as written and in the best layout, the Pareto plot,
the top candidates, a heat map of the cycle time over each robot's base position),
``DIR/design.json`` (every candidate), ``DIR/best_cell.yaml`` (the best layout as a cell
file — the user's file is never overwritten) and ``DIR/best/`` (that file planned by
``cell run``: its full report).
"""

from __future__ import annotations

import html
import io
import json
import math
import os
from pathlib import Path
from typing import Any

from robocell.design.candidate import candidate_cell
from robocell.design.search import DesignResult
from robocell.yaml_out import dump_yaml


def best_cell_text(result: DesignResult, out_dir: Path) -> str | None:
    """The best layout as a cell file (YAML) for ``out_dir``, None when nothing works
    (each robot's base and model written into its ``robots[]`` entry in a several-robot
    cell). A robot file named relative to the cell file is named relative to ``out_dir``."""
    if result.best is None:
        return None
    lc = result.loaded
    cell = candidate_cell(lc.cell, result.design, result.best.values)
    data = cell.model_dump(mode="json", exclude_unset=True, exclude={"design"})
    specs = [data["robot"]] if cell.robots is None else data["robots"]
    for spec in specs:
        path = lc.base_dir / spec["model"]
        if path.suffix and path.exists():
            spec["model"] = os.path.relpath(path.resolve(), out_dir.resolve())
    head = (
        f"# The best layout of {lc.cell.name!r} found by `robocell cell design` "
        f"(cycle time {result.best.cycle_time:.2f} s).\n"
        f"# Designed from {Path(lc.file).name}; what varied: "
        + ", ".join(f"{k} = {v}" for k, v in sorted(result.best.values.items()))
        + "\n"
    )
    return head + dump_yaml(data)


def _svg(fig: Any) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)
    s = buf.getvalue()
    return s[s.find("<svg") :]


def pareto_svg(result: DesignResult) -> str | None:
    """Cycle time against the first secondary criterion; the front highlighted."""
    ok = [e for e in result.evaluations if e.ok and e.cycle_time is not None]
    if not ok or not result.criteria:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = result.criteria[0]
    unit = {"energy": "J", "footprint_area": "m²", "peak_force": "of the limit", "joint_travel": "rad"}[k]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.scatter(
        [e.metrics.get(k, math.nan) for e in ok],
        [float(e.cycle_time or 0.0) for e in ok],
        s=12,
        c="#999",
        label="working",
    )
    front = sorted(result.pareto, key=lambda e: e.metrics.get(k, math.nan))
    ax.plot(
        [e.metrics.get(k, math.nan) for e in front],
        [float(e.cycle_time or 0.0) for e in front],
        "o-",
        c="#c0392b",
        label="Pareto front",
    )
    ax.set_xlabel(f"{k.replace('_', ' ')} ({unit})")
    ax.set_ylabel("cycle time (s, first pass)")
    ax.legend()
    return _svg(fig)


def base_prefixes(result: DesignResult) -> list[str]:
    """The robots whose base x and y both vary: ``base`` (one robot) or ``R1.base`` …"""
    targets = {v.target for v in result.variables}
    robots = result.loaded.cell.robots
    prefixes = ["base"] if robots is None else [f"{r.id}.base" for r in robots]
    return [p for p in prefixes if f"{p}.x" in targets and f"{p}.y" in targets]


def heatmap_svg(result: DesignResult, prefix: str = "base") -> str | None:
    """The first pass's cycle time over a robot base position (x, y in file units; the
    variables ``{prefix}.x``, ``{prefix}.y``); crosses: candidates that do not work."""
    if prefix not in base_prefixes(result):
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kx, ky = f"{prefix}.x", f"{prefix}.y"
    ev = result.evaluations
    ok = [e for e in ev if e.ok]
    bad = [e for e in ev if not e.ok]
    unit = result.loaded.cell.units.length
    fig, ax = plt.subplots(figsize=(6, 5))
    if ok:
        sc = ax.scatter(
            [e.values[kx] for e in ok],
            [e.values[ky] for e in ok],
            c=[float(e.cycle_time or 0.0) for e in ok],
            cmap="viridis_r",
            s=40,
        )
        fig.colorbar(sc, ax=ax, label="cycle time (s)")
    if bad:
        ax.scatter(
            [e.values[kx] for e in bad],
            [e.values[ky] for e in bad],
            marker="x",
            c="#c0392b",
            s=25,
            label="does not work",
        )
        ax.legend()
    if result.best is not None:
        ax.scatter(
            [result.best.values[kx]],
            [result.best.values[ky]],
            marker="*",
            s=250,
            facecolors="none",
            edgecolors="k",
        )
    who = "robot base" if prefix == "base" else f"robot {prefix.split('.')[0]} base"
    ax.set_xlabel(f"{who} x ({unit})")
    ax.set_ylabel(f"{who} y ({unit})")
    ax.set_aspect("equal", adjustable="datalim")
    return _svg(fig)


def _heatmaps(result: DesignResult) -> str:
    out = []
    for p in base_prefixes(result):
        svg = heatmap_svg(result, p)
        who = "the robot base" if p == "base" else f"robot {p.split('.')[0]}'s base"
        if svg:
            out.append(f"<h2>Cycle time over {html.escape(who)} position (first pass)</h2>{svg}")
    return "\n".join(out)


def _robots_table(result: DesignResult) -> str:
    """Each robot's model and base, as written and in the best layout (file units)."""
    e = html.escape
    rows = []
    places = result.robots()
    for label, key in (("as written", "as_written"), ("best", "best")):
        for r in places[key]:
            x, y, z = (_f(v, "{:.1f}") for v in r["xyz"])
            rows.append(
                f"<tr><td>{label}</td><td>{e(r['id'])}</td><td>{e(r['model'])}</td><td>{x}</td><td>{y}</td>"
                f"<td>{z}</td><td>{_f(r['rotation'], '{:.1f}')}</td></tr>"
            )
    unit = result.loaded.cell.units
    return (
        f"<table><tr><th></th><th>robot</th><th>model</th><th>base x ({e(unit.length)})</th>"
        f"<th>y</th><th>z</th><th>rotation ({e(unit.angle)})</th></tr>{''.join(rows)}</table>"
    )


def _f(x: Any, fmt: str = "{:.2f}") -> str:
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else fmt.format(x)


def render_design_html(result: DesignResult, best_report: str | None) -> str:
    """The design report page (one self-contained HTML file)."""
    e = html.escape
    r, st = result, result.stats
    crit = r.criteria
    rows = []
    for k, ev in enumerate(r.top):
        vals = ", ".join(f"{a} = {b}" for a, b in sorted(ev.values.items()))
        rows.append(
            f"<tr><td>{k + 1}</td><td>{e(vals)}</td><td>{e(ev.status)}</td><td>{_f(ev.cycle_time)}</td>"
            + "".join(f"<td>{_f(ev.metrics.get(c))}</td>" for c in crit)
            + f"<td>{e('; '.join(ev.reasons[:1]))}</td></tr>"
        )
    w, b = r.as_written, r.best
    comp = (
        f"<tr><td>as written</td><td>{_f(w.cycle_time)}</td><td>{e(w.status)}</td>"
        + "".join(f"<td>{_f(w.metrics.get(c))}</td>" for c in crit)
        + "</tr>"
    )
    if b is not None:
        comp += (
            f"<tr><td>best</td><td>{_f(b.cycle_time)}</td><td>{e(b.status)}</td>"
            + "".join(f"<td>{_f(b.metrics.get(c))}</td>" for c in crit)
            + "</tr>"
        )
    hc = "".join(f"<th>{e(c)}</th>" for c in crit)
    pareto, heat = pareto_svg(r), _heatmaps(r)
    link = (
        f'<p>The best layout planned in full: <a href="{e(best_report)}">its cell report</a>, '
        f'file <a href="best_cell.yaml">best_cell.yaml</a>.</p>'
        if best_report
        else ""
    )
    counts = ", ".join(f"{n} {k}" for k, n in sorted(st.get("status", {}).items()))
    return f"""<!doctype html>
<html><head><meta charset="utf-8"><title>design of {e(r.loaded.cell.name)}</title>
<style>body{{font:14px/1.4 system-ui,sans-serif;margin:2em;max-width:1100px}}
table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 6px;text-align:left}}
svg{{max-width:100%;height:auto}}</style></head><body>
<h1>Layout design: {e(r.loaded.cell.name)}</h1>
<p><b>{e(r.message())}</b></p>
{link}
<h2>The cell as written against the best (planned in full)</h2>
<table><tr><th></th><th>cycle time (s)</th><th>status</th>{hc}</tr>{comp}</table>
<h2>The robots</h2>
{_robots_table(r)}
<h2>Search</h2>
<p>{e(r.design.search.method)}, seed {r.design.search.seed}: {st.get("candidates")} candidates ({e(counts)}),
{st.get("planned_here")} evaluated in this run, {st.get("from_store")} taken from the store,
{st.get("workers")} worker(s) ({e(str(st.get("runner")))}), {_f(st.get("seconds"), "{:.1f}")} s,
{_f(st.get("candidates_per_second"))} candidates/s in the first pass;
stopped by {e(str(st.get("stopped_by")))}.</p>
<p>Varied: {e(", ".join(v.path for v in r.variables))}.</p>
<h2>Top candidates (re-planned in full)</h2>
<table><tr><th>#</th><th>values (file units)</th><th>status</th><th>cycle time (s)</th>{hc}
<th>why not</th></tr>
{"".join(rows)}</table>
{"<h2>Pareto front (first pass)</h2>" + pareto if pareto else ""}
{heat}
</body></html>
"""


def write_design(
    result: DesignResult,
    out_dir: str | os.PathLike[str],
    plan_best: bool = True,
    force: bool = True,
    progress: Any = None,
) -> Path:
    """Write the design report into ``out_dir`` (module docstring); returns index.html."""
    from robocell.cell.run import _quiet, run_cell

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "design.json").write_text(json.dumps(result.to_dict(), indent=1, allow_nan=False, default=str))
    text = best_cell_text(result, out)
    best_report = None
    if text is not None:
        (out / "best_cell.yaml").write_text(text)
        if plan_best:
            run_cell(out / "best_cell.yaml", out / "best", force=True, progress=progress or _quiet)
            best_report = "best/index.html"
    index = out / "index.html"
    index.write_text(render_design_html(result, best_report))
    return index
