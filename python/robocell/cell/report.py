"""The cell report: one self-contained HTML page and the result as JSON.

:func:`write_report` turns the planner's result dict (schema in ``docs/cell.md``, "The
report") into ``out_dir/index.html`` and ``out_dir/result.json``. The page needs nothing
from the network: figures are inline SVG drawn by matplotlib (:mod:`robocell.cell.report_plots`),
the CSS is inline, and the scripts are inline too: the 3D view (:mod:`robocell.view`, Meshcat's
three.js bundle and robocell's viewer script) and one line that marks the page as loaded.

Sections, each ``<section id=...>`` with an ``<h2>``: ``summary``, ``view``, ``layout``, ``moves``,
``joints``, ``forces``, ``variants``, ``petri``, ``timing``, ``warnings``. A section whose
data is missing says "not available"; a section that cannot be drawn from malformed
data says so with the reason (also listed under warnings) and the rest of the page is
still written.

Units on the page: lengths in mm, angles in deg (the dict holds SI: m, rad), time in s.
"""

from __future__ import annotations

import html
import json
import math
import os
import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from robocell.errors import InputError
from robocell.view.html import CSS as VIEW_CSS

SECTIONS = (
    "summary",
    "view",
    "layout",
    "moves",
    "joints",
    "forces",
    "variants",
    "petri",
    "timing",
    "service_order",
    "warnings",
)
TITLES = {
    "summary": "Summary",
    "view": "3D view and cycle playback",
    "layout": "Layout",
    "moves": "Moves",
    "joints": "Joint motion",
    "forces": "Drive forces",
    "variants": "Variants",
    "petri": "Petri net and verification",
    "timing": "Timing",
    "service_order": "Service order",
    "warnings": "Warnings and failures",
}
#: Characteristic points of a move (§15): textbook letters Н, У, П, К.
POINT_LABELS = {
    "A_H": "A<sub>Н</sub>",
    "A_Y": "A<sub>У</sub>",
    "A_P": "A<sub>П</sub>",
    "A_K": "A<sub>К</sub>",
}
POINT_LABELS.update({f"A_{c}": f"A<sub>{c}</sub>" for c in "НУПК"})  # the textbook's own letters
#: Element ids of the 3D view and of the Gantt chart's container (the view links to it).
VIEW_ID = "cell-view"
GANTT_ID = "gantt-chart"
VERDICTS = (
    ("deadlock_free", "deadlock-free"),
    ("live", "live"),
    ("bounded", "bounded"),
    ("reversible", "reversible"),
)

CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;color:#212529;
  background:#f8f9fa;line-height:1.4}
header{background:#1c3d5a;color:#fff;padding:14px 24px}
header h1{margin:0;font-size:1.5em}
header p{margin:4px 0 0;opacity:.85}
nav{position:sticky;top:0;background:#e9ecef;padding:6px 24px;border-bottom:1px solid #ced4da;z-index:2}
nav a{margin-right:14px;color:#1c3d5a;text-decoration:none;font-size:.92em}
main{padding:0 24px 40px;max-width:1400px}
section{background:#fff;border:1px solid #dee2e6;border-radius:6px;margin:18px 0;padding:6px 18px 14px}
h2{border-bottom:2px solid #1c3d5a;padding-bottom:4px;font-size:1.25em}
h3{font-size:1.05em;margin:16px 0 6px}
table{border-collapse:collapse;margin:6px 0 10px;font-size:.86em}
th,td{border:1px solid #dee2e6;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f1f3f5}
td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
tr.best td{background:#ebfbee;font-weight:600}
tr.bad td{background:#fff5f5}
.ok{color:#2b8a3e;font-weight:600}
.bad{color:#c92a2a;font-weight:600}
.na{color:#868e96;font-style:italic}
.badge{display:inline-block;padding:2px 9px;border-radius:10px;margin:2px 4px 2px 0;font-size:.88em;
  color:#fff}
.badge.ok{background:#2f9e44;color:#fff}.badge.bad{background:#e03131;color:#fff}.badge.unk{background:#868e96}
.big{font-size:1.6em;font-weight:700;margin-right:6px}
.kpis{display:flex;gap:28px;flex-wrap:wrap;margin:8px 0}
svg.fig{max-width:100%;height:auto}
svg *{stroke-linejoin:round;stroke-linecap:butt}
details{margin:6px 0}
code{background:#f1f3f5;padding:0 3px;border-radius:3px}
.scroll{overflow-x:auto}
.views{display:flex;flex-wrap:wrap;gap:8px;align-items:flex-start}.views svg.fig{flex:1 1 480px;min-width:0}
"""


def write_report(
    result: Mapping[str, Any],
    out_dir: str | os.PathLike[str],
    force: bool = False,
    progress: Callable[[str], None] | None = None,
) -> Path:
    """Write ``out_dir/index.html``, ``out_dir/result.json`` and the verified net as
    ``net.pnml`` and ``net.dot``; return the page's path.

    ``result`` is the planner's result dict (SI units; schema in ``docs/cell.md``).
    ``out_dir`` is created if missing; an existing non-empty ``out_dir`` is refused with
    :class:`robocell.errors.InputError` unless ``force`` is true (then only the two
    report files are replaced; other files in it are left alone). ``progress`` is called
    with a short message before each stage ("report: layout", …).
    """
    if not isinstance(result, Mapping):
        raise InputError(f"the report needs the result dict of the cell planner, got {type(result).__name__}")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"report directory {out} exists and is not a directory")
    if out.is_dir() and not force:
        entries = sorted(p.name for p in out.iterdir())
        if entries:
            shown = ", ".join(entries[:5]) + (" …" if len(entries) > 5 else "")
            raise InputError(
                f"report directory {out} is not empty ({len(entries)} entries: {shown}); "
                "choose an empty or new directory, or pass force=True (--force) to overwrite the report in it"
            )
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise InputError(f"cannot create report directory {out}: {e.strerror or e}") from e

    say = progress or (lambda _msg: None)
    say("report: result.json")
    (out / "result.json").write_text(
        json.dumps(_jsonable(result), indent=2, ensure_ascii=False) + "\n", encoding="utf-8"
    )
    _write_net(result, out, say)
    page = render_html(result, progress=say)
    index = out / "index.html"
    index.write_text(page, encoding="utf-8")
    say(f"report: {index}")
    return index


def _write_net(result: Mapping[str, Any], out: Path, say: Callable[[str], None]) -> None:
    """The verified net as ``net.pnml`` and ``net.dot`` beside result.json (read and
    inhibitor arcs and capacities included), when the result carries it."""
    desc = _dict(_dict(result.get("petri")).get("net"))
    if not desc:
        return
    from robocell.petri import Net

    say("report: net.pnml, net.dot")
    net = Net.from_dict(desc, "result.json: petri.net")
    (out / "net.pnml").write_text(net.to_pnml(), encoding="utf-8")
    (out / "net.dot").write_text(net.to_dot(), encoding="utf-8")


def render_html(result: Mapping[str, Any], progress: Callable[[str], None] | None = None) -> str:
    """The report page as a string (see :func:`write_report`)."""
    say = progress or (lambda _msg: None)
    if not isinstance(result, Mapping):
        raise InputError(f"the report needs the result dict of the cell planner, got {type(result).__name__}")
    # Plain JSON values from here on: numpy arrays become lists, NaN/∞ become None ("—").
    result = _jsonable(result)
    problems: list[str] = []
    bodies: dict[str, str] = {}
    builders: dict[str, Callable[[Mapping[str, Any]], str]] = {
        "summary": _summary,
        "view": _view,
        "layout": _layout,
        "moves": _per_station(_moves),
        "joints": _per_station(_joints),
        "forces": _per_station(_forces),
        "variants": _per_station(_variants),
        "petri": _petri,
        "timing": _timing,
        "service_order": _service_order,
    }
    for sid, build in builders.items():
        say(f"report: {sid}")
        try:
            bodies[sid] = build(result)
        except Exception as e:  # noqa: BLE001 — one malformed part must not lose the whole report
            msg = f"{type(e).__name__}: {e}"
            problems.append(f"report section `{sid}` could not be drawn: {msg}")
            bodies[sid] = f'<p class="bad">This section could not be drawn from the result: {_e(msg)}</p>'
    say("report: warnings")
    bodies["warnings"] = _warnings(result, problems)

    cell = _dict(result.get("cell"))
    name = str(cell.get("name") or "robotic cell")
    nav = "".join(f'<a href="#{s}">{_e(TITLES[s])}</a>' for s in SECTIONS)
    sections = "\n".join(
        f'<section id="{s}"><h2>{_e(TITLES[s])}</h2>\n{bodies[s]}\n</section>' for s in SECTIONS
    )
    sub = _e(str(cell.get("description") or ""))
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>{_e(name)} — robocell cell report</title><style>{CSS}{VIEW_CSS}</style></head>\n"
        f"<body><header><h1>{_e(name)}</h1><p>{sub}</p></header><nav>{nav}</nav><main>\n"
        f"{sections}\n</main>"
        f"{_view_start(bodies['view'])}"
        "<script>document.body.setAttribute('data-report-loaded','yes');</script>"
        "</body></html>\n"
    )


# ---------------------------------------------------------------------------- helpers


def _per_station(build: Callable[[Mapping[str, Any]], str]) -> Callable[[Mapping[str, Any]], str]:
    """A section drawn once per robot for a several-robot cell (``stations`` in the
    result: each one a one-robot result), else once."""

    def drawn(r: Mapping[str, Any]) -> str:
        stations = [_dict(s) for s in _list(r.get("stations"))]
        if not stations:
            return build(r)
        return "\n".join(
            f"<h3>Robot {_e(s.get('robot', '?'))}</h3>\n{build({**s, 'cell': r.get('cell')})}"
            for s in stations
        )

    return drawn


def _e(s: Any) -> str:
    return html.escape(str(s), quote=True)


def _dict(x: Any) -> Mapping[str, Any]:
    return x if isinstance(x, Mapping) else {}


def _list(x: Any) -> list[Any]:
    return list(x) if isinstance(x, Sequence) and not isinstance(x, (str, bytes)) else []


def _na(what: str = "") -> str:
    return f'<p class="na">not available{(" — " + _e(what)) if what else ""}</p>'


def _num(x: Any, digits: int = 3, scale: float = 1.0) -> str:
    if x is None or isinstance(x, bool):
        return "—"
    try:
        v = float(x) * scale
    except (TypeError, ValueError):
        return _e(x)
    if not math.isfinite(v):
        return "—" if math.isnan(v) else ("∞" if v > 0 else "−∞")
    text = f"{v:.{digits}f}"
    return text[1:] if text.startswith("-") and not text.strip("-0.") else text  # no "-0.00"


def _int_or_num(x: Any, digits: int = 2) -> str:
    if isinstance(x, float) and x.is_integer():
        return str(int(x))
    return _e(x) if isinstance(x, (int, str)) else _num(x, digits)


def _yes(x: Any, yes: str = "yes", no: str = "no") -> str:
    if x is True:
        return f'<span class="ok">{yes}</span>'
    if x is False:
        return f'<span class="bad">{no}</span>'
    return '<span class="na">unknown</span>'


def _badge(label: str, ok: Any) -> str:
    cls = "ok" if ok is True else ("bad" if ok is False else "unk")
    mark = "✓" if ok is True else ("✗" if ok is False else "?")
    return f'<span class="badge {cls}">{mark} {_e(label)}</span>'


def _table(
    head: Sequence[str],
    rows: Sequence[Sequence[str]],
    row_classes: Sequence[str] | None = None,
    numeric: Sequence[bool] | None = None,
) -> str:
    """A table of already-escaped cells; ``numeric`` columns are right-aligned."""
    num = list(numeric or [False] * len(head))
    th = "".join(f"<th>{h}</th>" for h in head)
    body = []
    for i, r in enumerate(rows):
        cls = f' class="{row_classes[i]}"' if row_classes and row_classes[i] else ""
        tds = "".join(
            f'<td class="n">{c}</td>' if k < len(num) and num[k] else f"<td>{c}</td>" for k, c in enumerate(r)
        )
        body.append(f"<tr{cls}>{tds}</tr>")
    return (
        f'<div class="scroll"><table><thead><tr>{th}</tr></thead><tbody>{"".join(body)}</tbody></table></div>'
    )


def _kv(items: Sequence[tuple[str, str]]) -> str:
    return _table(["", ""], [[f'<b style="white-space:nowrap">{_e(k)}</b>', v] for k, v in items]).replace(
        "<thead><tr><th></th><th></th></tr></thead>", ""
    )


def _jsonable(x: Any) -> Any:
    """The result as plain JSON values: numpy arrays/scalars to lists/numbers, NaN/∞ to null."""
    if isinstance(x, Mapping):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, bool) or x is None or isinstance(x, (str, int)):
        return x
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if hasattr(x, "tolist"):  # numpy arrays and scalars
        return _jsonable(x.tolist())
    if isinstance(x, os.PathLike):
        return os.fspath(x)
    return str(x)


def _joint_meta(result: Mapping[str, Any], n: int) -> tuple[list[str], list[bool]]:
    names = [str(s) for s in _list(result.get("joint_names"))]
    pris = [bool(b) for b in _list(result.get("prismatic"))]
    names += [f"q{i + 1}" for i in range(len(names), n)]
    pris += [False] * (n - len(pris))
    return names, pris


def _n_joints(result: Mapping[str, Any]) -> int:
    n = len(_list(result.get("joint_names")))
    for m in _list(result.get("moves")):
        for p in _list(_dict(m).get("points")):
            n = max(n, len(_list(_dict(p).get("q"))))
    return n


def _move_where(m: Mapping[str, Any], number: int | None = None) -> str:
    """ "move k (A → B)", k the move's number 1 … n as the summary counts the moves (its
    position in ``moves``) when given, else its cycle step."""
    k = number if number is not None else m.get("index", "?")
    return f"move {k} ({m.get('source', '?')} → {m.get('target', '?')})"


# ---------------------------------------------------------------------------- sections


def _service_order(r: Mapping[str, Any]) -> str:
    """The optimal service order (robotic-cell scheduling on the cell's travel times)
    beside the textbook scenes and the cell as written, with the saving."""
    so = _dict(r.get("service_order"))
    if not so:
        return _na("the service order was not searched for this cell (several robots, or a tool changer)")
    out = []
    w = _dict(so.get("as_written"))
    kpis = []
    if so.get("cycle_time") is not None:
        kpis.append(f'<div><span class="big">{_num(so.get("cycle_time"), 2)}</span>s optimal order</div>')
    if w.get("cycle_time") is not None:
        kpis.append(
            f'<div><span class="big">{_num(w.get("cycle_time"), 2)}</span>s as written '
            f"({_e(w.get('scene'))})</div>"
        )
    if so.get("saving") is not None:
        kpis.append(
            f'<div><span class="big">{_num(so.get("saving"), 2)}</span>s saved '
            f"({_num(so.get('saving_percent'), 1)} %)</div>"
        )
    if kpis:
        out.append(f'<div class="kpis">{"".join(kpis)}</div>')
    exact = (
        "proved optimal (branch and bound)"
        if so.get("exact")
        else f"not proved optimal: {_e(so.get('reason'))}"
    )
    out.append(
        "<p>Activities A<sub>i</sub> = take the part from station i to i+1 (stations "
        + ", ".join(f"{k} = {_e(e)}" for k, e in enumerate(_list(so.get("stations"))))
        + f"). The orders are ranked on the least-time move between every pair of stations; "
        f"the best are then planned in full (joint turns closed around the cycle) and timed. "
        f"Search: {exact}; lower bound {_num(so.get('lower_bound'), 2)} s.</p>"
    )
    rows = []
    for k, x in enumerate(_dict(y) for y in _list(so.get("ranked"))):
        acts = " ".join(f"A{a}" for a in _list(x.get("activities")))
        rows.append(
            [str(k + 1), _num(x.get("cycle_time"), 2), _e(acts), _e(" → ".join(_list(x.get("order"))))]
        )
    if rows:
        out.append(
            _table(
                ["#", "cycle time [s]", "activities", "service order"],
                rows,
                numeric=[True, True, False, False],
            )
        )
    planned = _dict(so.get("scenes_planned"))
    srows = [[_e(name), _num(t, 2), _num(planned.get(name), 2)] for name, t in _dict(so.get("named")).items()]
    if srows:
        out.append(
            "<h3>The textbook's scenes</h3>"
            + _table(["scene", "on the travel times [s]", "planned [s]"], srows, numeric=[False, True, True])
        )
    return "\n".join(out)


def _summary(r: Mapping[str, Any]) -> str:
    cell = _dict(r.get("cell"))
    timing = _dict(r.get("timing"))
    fitness = _dict(r.get("fitness"))
    petri = _dict(r.get("petri"))
    moves = [_dict(m) for m in _list(r.get("moves"))]
    if not cell and not timing and not moves and not petri:
        return _na("the result has no cell, moves, net or timing")
    parts = []
    kpis = []
    if timing.get("cycle_time") is not None:
        kpis.append(f'<div><span class="big">{_num(timing.get("cycle_time"), 2)}</span>s cycle time</div>')
    if timing.get("throughput_per_hour") is not None:
        kpis.append(
            f'<div><span class="big">{_num(timing.get("throughput_per_hour"), 1)}</span>parts per hour</div>'
        )
    if moves:
        kpis.append(f'<div><span class="big">{len(moves)}</span>robot moves</div>')
    if kpis:
        parts.append(f'<div class="kpis">{"".join(kpis)}</div>')

    limits_ok = None if not moves else all(not _list(m.get("violations")) for m in moves)
    failures = _list(r.get("failures"))
    verdicts = [
        _badge("robot fits the cell", fitness.get("ok") if fitness else None),
        _badge("net verified", petri.get("verified") if petri else None),
        _badge("limits hold on every move", limits_ok),
        _badge(f"{len(failures)} failure(s)" if failures else "no failures", not failures),
    ]
    parts.append(f"<p>{''.join(verdicts)}</p>")
    rows = [
        ("cell", _e(cell.get("name", "—"))),
        ("description", _e(cell.get("description", "—"))),
        ("cell file", f"<code>{_e(cell.get('file', '—'))}</code>"),
        ("robot", _e(cell.get("robot", "—"))),
        ("service scene", _e(cell.get("scene", "—"))),
        ("variant criterion", _e(cell.get("criterion", "—"))),
    ]
    kind = _dict(r.get("classification"))
    if kind.get("scheme") is not None:
        from robocell.cell.classification import classification_lines

        for line in classification_lines(kind):
            head, _, rest = line.partition(": ")
            rows.append((_e(head), _e(rest)))
    parts.append(_kv(rows))
    phases = _dict(r.get("phases_ms"))
    if phases:
        # nested phases ("plan.ik", "R1.plan") are parts of a top-level one
        total = sum(float(v) for k, v in phases.items() if isinstance(v, (int, float)) and "." not in k)
        prow = [[_e(k), _num(v, 1)] for k, v in phases.items()] + [
            ["<b>total</b>", f"<b>{_num(total, 1)}</b>"]
        ]
        parts.append("<h3>Compute time by phase</h3>" + _table(["phase", "ms"], prow, numeric=[False, True]))
    return "\n".join(parts)


def _robot_title(rb: Mapping[str, Any]) -> str:
    """ "R1: ur5" for a robot of a several-robot cell, the model's name alone otherwise."""
    name = str(rb.get("name", "—"))
    return f"{rb['id']}: {name}" if rb.get("id") else name


def _layout(r: Mapping[str, Any]) -> str:
    from robocell.cell import report_plots as rp

    layout = _dict(r.get("layout"))
    if not _list(layout.get("equipment")) and not _dict(layout.get("robot")):
        return _na("the result has no layout")
    moves = [_dict(m) for m in _list(r.get("moves"))]
    ids = [str(_dict(e).get("id")) for e in _list(layout.get("equipment"))]
    # Failures located at a piece of equipment (not at a move between two of them).
    wheres = [str(_dict(f).get("where", "")) for f in _list(r.get("failures"))]
    wheres = [w for w in wheres if not w.lower().startswith("move")]
    failed = {i for i in ids for w in wheres if re.search(rf"(^|[^\w]){re.escape(i)}($|[^\w])", w)}
    svg = (
        f'<div class="views">{rp.layout_svg(layout, moves, failed)}{rp.elevation_svg(layout, moves)}</div>'
        f"{_move_legend(moves)}"
    )
    rows = []
    for e in (_dict(x) for x in _list(layout.get("equipment"))):
        frame = _list(e.get("frame"))
        origin = (
            [row[3] for row in frame[:3]]
            if len(frame) >= 3 and all(len(_list(x)) == 4 for x in frame[:3])
            else None
        )
        rows.append(
            [
                f"<b>{_e(e.get('id', '?'))}</b>",
                _e(e.get("kind", "—")),
                _e(e.get("name", "—")),
                _xyz_mm(origin),
                _xyz_mm(e.get("point")),
                _xyz_mm(e.get("approach")),
                _e(e.get("removal") or "—"),
                _e(e.get("entry") or "—"),
                _e(e.get("zone_group") or "—"),
            ]
        )
    robots = [_dict(x) for x in _list(layout.get("robots"))] or [_dict(layout.get("robot"))]
    note = "".join(
        f"<p>Robot <b>{_e(_robot_title(rb))}</b>, "
        + (
            f"horizontal reach {_num(rb.get('horizontal_reach'), 0, 1000.0)} mm with its tool (dashed circle "
            "around the base: the farthest the tool centre gets from the base's vertical axis, sampled over "
            f"the joint ranges); 3D reach {_num(rb.get('reach'), 0, 1000.0)} mm from the base origin.</p>"
            if rb.get("horizontal_reach") is not None
            else f"reach {_num(rb.get('reach'), 0, 1000.0)} mm (dashed circle around the base).</p>"
        )
        for rb in robots
        if rb
    )
    table = _table(
        [
            "id",
            "kind",
            "name",
            "frame origin [mm]",
            "part point [mm]",
            "approach point [mm]",
            "removal",
            "entry",
            "zone group",
        ],
        rows,
    )
    return f"{note}{svg}\n<h3>Equipment (cell frame)</h3>{table}"


def _move_legend(moves: Sequence[Mapping[str, Any]]) -> str:
    """What the numbers on the tool paths mean: move k of the summary's n, from its A_Н
    to its A_К, the number written at the middle of its tool path."""
    if not moves:
        return ""
    items = []
    for number, m in enumerate(moves, start=1):
        robot = f"{_e(m['robot'])}: " if m.get("robot") else ""
        items.append(
            f"<b>{number}</b> {robot}{_e(m.get('source', '?'))} → {_e(m.get('target', '?'))} "
            f"({'with a part' if m.get('loaded') else 'empty'})"
        )
    return (
        f"<p>Tool paths numbered 1 … {len(moves)} as the summary counts the moves (the moves table has "
        "the same numbers). Each number stands at the middle of its move's tool path, which runs from "
        f"A<sub>Н</sub> (the part point at the source) through A<sub>У</sub> and A<sub>П</sub> to "
        f"A<sub>К</sub> (the part point at the target): {'; '.join(items)}.</p>"
    )


def _view(r: Mapping[str, Any]) -> str:
    """The interactive 3D view (robocell.view): the cell, its robots moving through the
    cycle as the Gantt chart times it, linked with that chart."""
    from robocell.cell import report_plots as rp
    from robocell.view.html import view_fragment
    from robocell.view.scene import cell_scene

    layout = _dict(r.get("layout"))
    robots = [_dict(x) for x in _list(layout.get("robots"))] or [_dict(layout.get("robot"))]
    if not any(rb.get("chain") for rb in robots):
        return _na("the result has no robot chain (layout.robot.chain) to draw")
    scene = cell_scene(r)
    gantt = [_dict(g) for g in _list(_dict(r.get("timing")).get("gantt"))]
    bars = []
    for k, g in enumerate(gantt):
        if isinstance(g.get("start"), (int, float)) and isinstance(g.get("end"), (int, float)):
            bars.append(
                {
                    "id": rp.gantt_bar_id(k),
                    "start": g["start"],
                    "end": g["end"],
                    "label": str(g.get("label") or ""),
                }
            )
    scene["gantt"] = [
        {"resource": str(g.get("resource")), "start": b["start"], "end": b["end"], "label": b["label"]}
        for g, b in zip(
            (
                g
                for g in gantt
                if isinstance(g.get("start"), (int, float)) and isinstance(g.get("end"), (int, float))
            ),
            bars,
            strict=True,
        )
        if str(g.get("resource", "")).lower().startswith("robot")
    ]
    scene["ganttLink"] = {"container": GANTT_ID, "bars": bars}
    events = scene.get("events") or []
    words = (
        "<p>Drag to turn the view, scroll to zoom, right-drag to pan. ▶ plays the cycle as the timing "
        "section's Gantt chart shows it (every robot at once); the slider and a click on a Gantt bar set "
        "the time. Tool paths: orange with a part, blue empty, numbered as the moves; black spheres are part "
        "points, white ones approach points; grey boxes are obstacles (translucent stands under the part "
        "points when the cell file gives no equipment bodies)."
        + (
            f" Red spheres: {len(events)} collision(s) or near miss(es), named at their time."
            if events
            else ""
        )
        + "</p>"
    )
    return words + view_fragment(scene, VIEW_ID)


def _view_start(body: str) -> str:
    """The call that starts the 3D view, after the whole page (and its Gantt chart)."""
    from robocell.view.html import start_script

    return start_script(VIEW_ID) if f'id="{VIEW_ID}"' in body else ""


def _xyz_mm(x: Any) -> str:
    v = _list(x)
    if len(v) < 3:
        return "—"
    return ", ".join(_num(c, 1, 1000.0) for c in v[:3])


def _turns(turn: list[Any], prismatic: list[bool]) -> str:
    """Each joint's signed motion over the move (deg, or mm for prismatic joints); a turn
    over half a revolution (the long way round) in bold."""
    if not turn:
        return "—"
    out = []
    for j, t in enumerate(turn):
        pr = j < len(prismatic) and prismatic[j]
        text = _num(t, 1, 1000.0 if pr else 180.0 / math.pi)
        out.append(f"<b>{text}</b>" if not pr and isinstance(t, (int, float)) and abs(t) > math.pi else text)
    return ", ".join(out)


def _moves(r: Mapping[str, Any]) -> str:
    moves = [_dict(m) for m in _list(r.get("moves"))]
    ops = [_dict(o) for o in _list(r.get("operations"))]
    if not moves and not ops:
        return _na("the result has no moves")
    out = []
    if moves:
        rows, cls = [], []
        n_j = _n_joints(r)
        _, pris_j = _joint_meta(r, n_j)
        for number, m in enumerate(moves, start=1):
            viol = _list(m.get("violations"))
            rows.append(
                [
                    f"{number}"
                    + (f" <small>(step {_e(m['index'])})</small>" if m.get("index") is not None else ""),
                    f"{_e(m.get('source', '?'))} → {_e(m.get('target', '?'))}",
                    '<span style="color:#d9480f">loaded</span>'
                    if m.get("loaded")
                    else '<span style="color:#1c7ed6">empty</span>',
                    _e(m.get("gripper") or "—"),
                    _num(m.get("duration"), 3),
                    _turns(_list(m.get("turn")), pris_j),
                    _e(m.get("variant") or "—"),
                    '<span class="ok">none</span>' if not viol else "<br>".join(_e(v) for v in viol),
                ]
            )
            cls.append("bad" if viol else "")
        total = sum(float(m["duration"]) for m in moves if isinstance(m.get("duration"), (int, float)))
        out.append(
            _table(
                [
                    "#",
                    "from → to",
                    "load",
                    "gripper",
                    "duration [s]",
                    "joint turns A_H → A_K [deg / mm]",
                    "chosen variant",
                    "limit violations",
                ],
                rows,
                cls,
                numeric=[True, False, False, False, True, False, False, False],
            )
        )
        out.append(f"<p>Total moving time {_num(total, 3)} s.</p>")
        n = _n_joints(r)
        names, pris = _joint_meta(r, n)
        head = [
            "#",
            "point",
            "equipment",
            "x [mm]",
            "y [mm]",
            "z [mm]",
            "in equipment frame",
            "in robot frame",
        ] + [f"{_e(names[j])} [{'mm' if pris[j] else 'deg'}]" for j in range(n)]
        prow = []
        for number, m in enumerate(moves, start=1):
            for p in (_dict(x) for x in _list(m.get("points"))):
                xyz = _list(p.get("xyz")) + [None] * 3
                q = _list(p.get("q"))
                pname = str(p.get("name", "?"))
                label = POINT_LABELS.get(pname, _e(pname))
                prow.append(
                    [
                        str(number),
                        f'<span title="{_e(pname)}">{label}</span>',
                        _e(p.get("equipment") or "—"),
                    ]
                    + [_num(c, 2, 1000.0) for c in xyz[:3]]
                    + [_xyz_mm(p.get("xyz_equipment")), _xyz_mm(p.get("xyz_robot"))]
                    + [
                        _num(q[j], 2, 1000.0 if pris[j] else 180.0 / math.pi) if j < len(q) else "—"
                        for j in range(n)
                    ]
                )
        if prow:
            out.append(
                "<h3>Characteristic points (cell frame; also in the equipment's and the robot's frame) "
                "and joint values</h3>"
            )
            out.append(
                "<p>A<sub>Н</sub> start, A<sub>У</sub> departure, A<sub>П</sub> approach, "
                "A<sub>К</sub> end (§15).</p>"
            )
            out.append(
                _table(head, prow, numeric=[True, False, False] + [True] * 3 + [False] * 2 + [True] * n)
            )
    if ops:
        orow = [
            [
                _e(o.get("index", "")),
                _e(o.get("action", "—")),
                _e(o.get("equipment", "—")),
                _e(o.get("gripper") or "—"),
                _num(o.get("duration"), 3),
            ]
            for o in ops
        ]
        out.append("<h3>Operations at the equipment</h3>")
        out.append(
            _table(
                ["#", "action", "equipment", "gripper", "duration [s]"],
                orow,
                numeric=[True, False, False, False, True],
            )
        )
    return "\n".join(out)


def _has_samples(moves: Sequence[Mapping[str, Any]], key: str) -> bool:
    return any(_list(_dict(m.get("samples")).get(key)) for m in moves)


def _joints(r: Mapping[str, Any]) -> str:
    from robocell.cell import report_plots as rp

    moves = [_dict(m) for m in _list(r.get("moves"))]
    if not _has_samples(moves, "q"):
        return _na("the moves have no joint samples")
    names, pris = _joint_meta(r, _n_joints(r) or 1)
    return (
        "<p>Revolute joints in deg, deg/s, deg/s²; prismatic in mm, mm/s, mm/s². "
        "The moves are placed back to back (operations between them are left out).</p>"
        + rp.joints_svg(moves, names, pris)
    )


def _forces(r: Mapping[str, Any]) -> str:
    from robocell.cell import report_plots as rp

    moves = [_dict(m) for m in _list(r.get("moves"))]
    out = []
    if _has_samples(moves, "tau"):
        names, pris = _joint_meta(r, _n_joints(r) or 1)
        out.append(rp.forces_svg(moves, names, pris))
    n = _n_joints(r)
    names, pris = _joint_meta(r, n)
    rows = []
    limits: list[Any] = [None] * n
    for m in moves:
        peak, rms = _list(m.get("peak_tau")), _list(m.get("rms_tau"))
        lim = _list(_dict(m.get("limits")).get("tau_max"))
        if not peak and not rms:
            continue
        row = [
            _e(m.get("index", "")),
            f"{_e(m.get('source', '?'))} → {_e(m.get('target', '?'))}",
            "loaded" if m.get("loaded") else "empty",
        ]
        for j in range(n):
            pk = peak[j] if j < len(peak) else None
            rm = rms[j] if j < len(rms) else None
            lj = lim[j] if j < len(lim) else None
            if limits[j] is None and lj is not None:
                limits[j] = lj
            cell = f"{_num(pk, 2)} / {_num(rm, 2)}"
            over = isinstance(pk, (int, float)) and isinstance(lj, (int, float)) and lj and abs(pk) > abs(lj)
            row.append(f'<span class="bad">{cell}</span>' if over else cell)
        rows.append(row)
    if rows:
        rows.append(["", "<b>effort limit</b>", ""] + [_num(v, 1) for v in limits])
        head = ["move", "from → to", "load"] + [
            f"{_e(names[j])} [{'N' if pris[j] else 'N·m'}]" for j in range(n)
        ]
        out.append("<h3>Peak |F| / RMS F per move and joint</h3>")
        out.append("<p>Red: the peak exceeds the effort limit; — : no limit in the robot file.</p>")
        out.append(_table(head, rows, numeric=[True, False, False] + [True] * n))
    return "\n".join(out) if out else _na("the moves have no drive forces")


def _branches(r: Mapping[str, Any]) -> str:
    """The IK branches compared around the whole cycle (robocell.cell.branches)."""
    bs = [_dict(b) for b in _list(r.get("branches"))]
    if not bs:
        return ""
    rows, cls = [], []
    for b in bs:
        chosen = bool(b.get("chosen"))
        rows.append(
            [
                ("★ " if chosen else "")
                + _e(b.get("label", "?"))
                + (" (posture)" if b.get("preferred") else ""),
                _num(b.get("duration_estimate"), 2),
                _num(b.get("joint_travel"), 1, 180.0 / math.pi),
                _int_or_num(b.get("moving_joints", "—")),
                '<span class="ok">yes</span>' if b.get("reachable") else _e(b.get("reason") or "no"),
            ]
        )
        cls.append("best" if chosen else ("" if b.get("reachable") else "bad"))
    return (
        "<h3>IK branches around the cycle</h3><p>One closed-form branch is kept for the whole "
        "cycle; each is measured by the moves' rest-to-rest time estimate (not the planned "
        "splines, which are faster), joint travel and moving joints. ★ = used.</p>"
        + _table(
            ["branch", "moves ≈ [s]", "joint travel [deg]", "moving joints", "every point reachable"],
            rows,
            cls,
            numeric=[False, True, True, True, False],
        )
    )


def _variants(r: Mapping[str, Any]) -> str:
    moves = [_dict(m) for m in _list(r.get("moves"))]
    crit = _dict(r.get("cell")).get("criterion")
    out = [_branches(r)] if r.get("branches") else []
    for number, m in enumerate(moves, start=1):
        vs = [_dict(v) for v in _list(m.get("variants"))]
        if not vs:
            continue
        rows, cls = [], []
        for v in vs:
            chosen = bool(v.get("chosen"))
            rows.append(
                [
                    ("★ " if chosen else "") + _e(v.get("label", "?")),
                    _num(v.get("duration"), 3),
                    _num(v.get("path_length"), 1, 1000.0),
                    _num(v.get("joint_travel"), 1, 180.0 / math.pi),
                    _int_or_num(v.get("moving_joints", "—")),
                    _num(v.get("peak_force_ratio"), 2),
                    {1.0: "yes", 0.0: '<span class="bad">no</span>'}.get(v.get("collision_free", -1.0), "—"),
                    '<span class="ok">best</span>' if chosen else (_e(v.get("rejected")) or "—"),
                ]
            )
            cls.append("best" if chosen else "")
        out.append(f"<h3>{_e(_move_where(m, number))}</h3>")
        out.append(
            _table(
                [
                    "variant",
                    "duration [s]",
                    "path length [mm]",
                    "joint travel [deg]",
                    "moving joints",
                    "peak force / limit",
                    "clear of obstacles",
                    "chosen, or why not",
                ],
                rows,
                cls,
                numeric=[False, True, True, True, True, True, False, False],
            )
        )
    if not out:
        return _na("no variants were compared")
    head = (
        f"<p>Best variant per move chosen by <b>{_e(crit or 'the planner')}</b>; "
        "the chosen one is marked ★. Obstacles: variants are checked in the order of the "
        "criterion until one is clear (— : not checked, or the cell has no obstacles).</p>"
    )
    return head + "\n".join(out)


def _petri(r: Mapping[str, Any]) -> str:
    from robocell.cell import report_plots as rp

    petri = _dict(r.get("petri"))
    places = [_dict(p) for p in _list(petri.get("places"))]
    transitions = [_dict(t) for t in _list(petri.get("transitions"))]
    if not places and not transitions:
        return _na("the result has no Petri net")
    analysis = _dict(petri.get("analysis"))
    out = []
    verdict = [_badge("verified", petri.get("verified"))]
    verdict += [_badge(label, _verdict(analysis, key, petri)) for key, label in VERDICTS]
    out.append(f"<p>{''.join(verdict)}</p>")
    deadlocks = [str(d) for d in _list(petri.get("deadlocks"))]
    if deadlocks:
        out.append(
            '<h3 class="bad">Deadlocks</h3><ol>' + "".join(f"<li>{_e(d)}</li>" for d in deadlocks) + "</ol>"
        )
    out.append(_witnesses(petri))
    messages = [str(m) for m in _list(petri.get("messages")) if str(m) not in deadlocks]
    if messages:
        out.append("<ul>" + "".join(f"<li>{_e(m)}</li>" for m in messages) + "</ul>")
    dead = next(
        (
            _dict(w).get("marking")
            for w in _list(petri.get("deadlock_witnesses"))
            if _dict(_dict(w).get("marking"))
        ),
        None,
    )
    if dead:
        out.append("<p>The net in the first dead state (its tokens in red):</p>")
        out.append(
            rp.petri_svg(petri, {str(k): int(v) for k, v in dead.items()}, gid_prefix="petri-dead-label-")
        )
        out.append("<p>The net at μ0:</p>")
    out.append(
        "<p>Places are circles with the tokens of μ0, transitions are bars, drawn in layers by "
        "igraph's Sugiyama layout (cycles broken at a small set of arcs, long arcs routed through "
        "the layers, crossings reduced). Black arcs: the main cycle (the robot's, or that of the first "
        "marked place); grey arcs join the places of grippers, machines and stores.</p>"
    )
    out.append(rp.petri_svg(petri))
    out.append("<h3>Places and the initial marking μ0</h3>")
    out.append(
        _table(
            ["place", "name", "meaning", "μ0"],
            [
                [
                    f"<b>{_e(p.get('id', '?'))}</b>",
                    _e(p.get("name") or ""),
                    _e(p.get("description") or ""),
                    _e(p.get("tokens", 0)),
                ]
                for p in places
            ],
            numeric=[False, False, False, True],
        )
    )
    out.append("<h3>Transitions</h3>")
    out.append(
        _table(
            ["transition", "name", "meaning", "delay [s]"],
            [
                [
                    f"<b>{_e(t.get('id', '?'))}</b>",
                    _e(t.get("name") or ""),
                    _e(t.get("description") or ""),
                    _num(t.get("delay"), 3),
                ]
                for t in transitions
            ],
            numeric=[False, False, False, True],
        )
    )
    out.append(_incidence(places, transitions, _list(petri.get("arcs"))))
    if analysis:
        out.append("<h3>Analysis</h3>" + _analysis(analysis))
    return "\n".join(out)


def _witnesses(petri: Mapping[str, Any]) -> str:
    """Each deadlock witness: the firing sequence and the dead state in the cell's words."""
    out = []
    for k, w in enumerate(_dict(x) for x in _list(petri.get("deadlock_witnesses"))):
        seq = [str(x) for x in _list(w.get("sequence_words")) or _list(w.get("sequence"))]
        state = [str(x) for x in _list(w.get("state_words"))]
        body = f"<h3>Deadlock {k + 1}: how the cell gets there</h3>"
        if w.get("explanation"):
            body += f'<p class="bad">{_e(w["explanation"])}</p>'
        if seq:
            body += "<ol>" + "".join(f"<li>{_e(x)}</li>" for x in seq) + "</ol>"
        if state:
            body += "<p>The dead state:</p><ul>" + "".join(f"<li>{_e(x)}</li>" for x in state) + "</ul>"
        out.append(body)
    return "\n".join(out)


def _verdict(analysis: Mapping[str, Any], key: str, petri: Mapping[str, Any] | None = None) -> Any:
    if key not in analysis and petri is not None and key in petri:
        v = petri[key]
        return v if isinstance(v, bool) else None
    if key in analysis:
        v = analysis[key]
        return v if isinstance(v, bool) else None
    if key == "deadlock_free":  # from the petri analysis report: deadlocks.count
        d = analysis.get("deadlocks")
        if isinstance(d, Mapping) and isinstance(d.get("count"), int):
            return d["count"] == 0 and bool(analysis.get("complete", True))
        if isinstance(analysis.get("deadlock_count"), int):
            return analysis["deadlock_count"] == 0
    return None


def _incidence(
    places: Sequence[Mapping[str, Any]], transitions: Sequence[Mapping[str, Any]], arcs: Sequence[Any]
) -> str:
    """The incidence matrix C = H − F (places × transitions), with F and H entries shown;
    read arcs (``r w``: needs w tokens, takes none) and inhibitor arcs (``i w``: needs
    fewer than w) change no token count, so they are shown beside C, not in it."""
    pid = [str(p.get("id")) for p in places]
    tid = [str(t.get("id")) for t in transitions]
    f: dict[tuple[str, str], int] = {}
    h: dict[tuple[str, str], int] = {}
    tests: dict[tuple[str, str], str] = {}
    for a in (_dict(x) for x in arcs):
        s, t, w = str(a.get("source")), str(a.get("target")), int(a.get("weight") or 1)
        kind = str(a.get("kind") or "normal")
        if kind != "normal":
            mark = f"{'r' if kind == 'read' else 'i'} {w}"
            tests[(s, t)] = f"{tests[(s, t)]}, {mark}" if (s, t) in tests else mark
            continue
        if s in pid and t in tid:
            f[(s, t)] = f.get((s, t), 0) + w
        elif s in tid and t in pid:
            h[(t, s)] = h.get((t, s), 0) + w
    rows = []
    for p in pid:
        row = [f"<b>{_e(p)}</b>"]
        for t in tid:
            fi, hi = f.get((p, t), 0), h.get((p, t), 0)
            c = hi - fi
            cell = "" if not fi and not hi else (f"{c:+d}" if not (fi and hi) else f"{c:+d} ({hi}−{fi})")
            if (p, t) in tests:
                cell = f"{cell} [{tests[(p, t)]}]" if cell else f"[{tests[(p, t)]}]"
            row.append(cell)
        rows.append(row)
    return (
        "<h3>Incidence matrix C = H − F</h3><p>Rows are places, columns transitions; "
        "−w: the transition takes w tokens from the place, +w: puts w tokens in it; "
        "[r w]: a read arc (needs w tokens, takes none), [i w]: an inhibitor arc (needs "
        "fewer than w tokens).</p>"
        + _table(["", *(_e(t) for t in tid)], rows, numeric=[False] + [True] * len(tid))
    )


def _analysis(a: Mapping[str, Any]) -> str:
    rows = []
    for k, v in a.items():
        if k in ("places", "transitions"):
            continue
        rows.append((k.replace("_", " "), _value(v)))
    return _kv(rows)


def _value(v: Any, depth: int = 0) -> str:
    if isinstance(v, bool) or v is None:
        return _yes(v)
    if isinstance(v, float):
        return _num(v, 4)
    if isinstance(v, (int, str)):
        return _e(v)
    if isinstance(v, Mapping):
        if depth > 2:
            return _e(json.dumps(_jsonable(v))[:300])
        return "; ".join(f"{_e(k)}: {_value(x, depth + 1)}" for k, x in v.items()) or "—"
    if isinstance(v, Sequence):
        items = list(v)
        if depth == 0 and items and all(isinstance(x, (str, Mapping)) for x in items):
            # Invariants, witnesses …: one per line; a dict with "words" shows those.
            lines = [
                _e(x.get("words")) if isinstance(x, Mapping) and "words" in x else _value(x, 1) for x in items
            ]
            return "<ul>" + "".join(f"<li>{x}</li>" for x in lines) + "</ul>"
        shown = ", ".join(_value(x, depth + 1) for x in items[:20])
        return (f"[{shown}{' …' if len(items) > 20 else ''}]") if items else "none"
    return _e(v)


def _timing(r: Mapping[str, Any]) -> str:
    from robocell.cell import report_plots as rp

    t = _dict(r.get("timing"))
    if not t:
        return _na("the result has no timing")
    out = []
    gantt = [_dict(g) for g in _list(t.get("gantt"))]
    ct = t.get("cycle_time")
    if gantt:
        chart = rp.gantt_svg(gantt, float(ct) if isinstance(ct, (int, float)) else None)
        out.append(
            f'<div id="{GANTT_ID}">{chart}</div>'
            "<p>Click a bar to show that moment in the 3D view; the red line marks the time it shows.</p>"
        )
    else:
        out.append(_na("no timing diagram"))
    rows = [
        ("cycle time", f"{_num(ct, 3)} s" + (f" ({_e(t['method'])})" if t.get("method") else "")),
        ("throughput", f"{_num(t.get('throughput_per_hour'), 1)} parts/h"),
    ]
    if t.get("cycle_time_simulated") is not None:
        rows.append(("cycle time by simulation", f"{_num(t.get('cycle_time_simulated'), 3)} s"))
    if t.get("parts_per_cycle") is not None:
        rows.append(("parts per cycle", _e(t.get("parts_per_cycle"))))
    if t.get("bottleneck"):
        rows.append(("bottleneck", _e(t.get("bottleneck"))))
    robot = _dict(t.get("robot"))
    parts = [(k, robot.get(k)) for k in ("moving_loaded", "moving_empty", "working_in_zone", "waiting")]
    if any(isinstance(v, (int, float)) for _, v in parts):
        rows.append(
            (
                "robot per cycle",
                ", ".join(
                    f"{_e(rp.KIND_LABELS.get(k, k))} {_num(v, 2)} s" for k, v in parts if v is not None
                ),
            )
        )
    for rid, rt in _dict(t.get("robots")).items():
        rt = _dict(rt)
        rows.append(
            (
                f"robot {_e(rid)} per cycle",
                ", ".join(
                    f"{_e(rp.KIND_LABELS.get(k, k))} {_num(rt.get(k), 2)} s"
                    for k in ("moving_loaded", "moving_empty", "working_in_zone", "waiting")
                ),
            )
        )
    out.append("<h3>Cycle time</h3>" + _kv(rows))
    stations = [_dict(x) for x in _list(t.get("stations"))]
    if stations:
        out.append(
            "<h3>Stations (one robot each, linked by transfer positions)</h3>"
            "<p>Each robot's own cycle time assumes its transfer positions are always ready; "
            "the cell's cycle time is the slowest station's or a transfer's.</p>"
            + _table(
                ["robot", "scene", "machines", "takes from", "puts into", "own cycle time [s]"],
                [
                    [
                        _e(x.get("robot", "?")),
                        _e(x.get("scene", "—")),
                        _e(", ".join(map(str, _list(x.get("machines"))))),
                        _e(x.get("takes_from") or "—"),
                        _e(x.get("puts_into") or "—"),
                        _num(x.get("cycle_time_alone"), 3),
                    ]
                    for x in stations
                ],
                numeric=[False, False, False, False, False, True],
            )
        )
    util, idle = _dict(t.get("utilization")), _dict(t.get("idle"))
    res = list(dict.fromkeys([*util.keys(), *idle.keys()]))
    if res:
        out.append(
            _table(
                ["resource", "utilization [%]", "idle per cycle [s]"],
                [[_e(k), _num(util.get(k), 1, 100.0), _num(idle.get(k), 3)] for k in res],
                numeric=[False, True, True],
            )
        )
    scenes = [_dict(s) for s in _list(t.get("scenes"))]
    if scenes:
        out.append("<h3>Service scenes side by side (§13.2)</h3>")
        out.append(_scenes_table(scenes, _dict(r.get("cell")).get("scene")))
    for st in (_dict(x) for x in _list(r.get("stations"))):
        st_scenes = [_dict(s) for s in _list(_dict(st.get("timing")).get("scenes"))]
        if st_scenes:
            out.append(f"<h3>Robot {_e(st.get('robot', '?'))}: its scenes side by side (station alone)</h3>")
            out.append(_scenes_table(st_scenes, _dict(st.get("cell")).get("scene")))
    return "\n".join(out)


def _scenes_table(scenes: Sequence[Mapping[str, Any]], chosen: Any) -> str:
    """The §13.2 comparison of the service scenes on one cell (★: the fastest that works)."""
    ok_cts = [
        float(s["cycle_time"])
        for s in scenes
        if s.get("ok") and isinstance(s.get("cycle_time"), (int, float))
    ]
    best = min(ok_cts) if ok_cts else None
    srows, cls = [], []
    for s in scenes:
        is_best = best is not None and s.get("ok") and s.get("cycle_time") == best
        name = _e(s.get("scene", "?")) + (" (this cell)" if s.get("scene") == chosen else "")
        srows.append(
            [
                ("★ " if is_best else "") + name,
                _num(s.get("cycle_time"), 3),
                _num(s.get("throughput_per_hour"), 1),
                _num(s.get("robot_utilization"), 1, 100.0),
                _e(s.get("bottleneck") or "—"),
                "does not apply" if s.get("applicable") is False else _yes(s.get("ok"), "works", "fails"),
                _e(s.get("reason") or ""),
            ]
        )
        cls.append("best" if is_best else ("bad" if s.get("ok") is False and s.get("applicable") else ""))
    return _table(
        [
            "scene",
            "cycle time [s]",
            "throughput [parts/h]",
            "robot utilization [%]",
            "bottleneck",
            "works",
            "reason",
        ],
        srows,
        cls,
        numeric=[False, True, True, True, False, False, False],
    )


def _warnings(r: Mapping[str, Any], problems: Sequence[str]) -> str:
    out = []
    warnings = [str(w) for w in _list(r.get("warnings"))] + list(problems)
    failures = [_dict(f) for f in _list(r.get("failures"))]
    fitness = _dict(r.get("fitness"))
    moves = [_dict(m) for m in _list(r.get("moves"))]
    viol = [
        (_move_where(m, k), str(v)) for k, m in enumerate(moves, start=1) for v in _list(m.get("violations"))
    ]
    deadlocks = [str(d) for d in _list(_dict(r.get("petri")).get("deadlocks"))]
    if failures:
        out.append('<h3 class="bad">Failures</h3>')
        out.append(
            _table(
                ["what", "where", "reason"],
                [
                    [_e(f.get("what", "—")), _e(f.get("where", "—")), _e(f.get("reason", "—"))]
                    for f in failures
                ],
                ["bad"] * len(failures),
            )
        )
    if viol:
        out.append('<h3 class="bad">Limit violations</h3>')
        out.append(_table(["where", "violation"], [[_e(w), _e(v)] for w, v in viol], ["bad"] * len(viol)))
    if deadlocks:
        out.append(
            '<h3 class="bad">Deadlocks of the cell\'s net</h3><ol>'
            + "".join(f"<li>{_e(d)}</li>" for d in deadlocks)
            + "</ol>"
        )
    msgs = [str(x) for x in _list(fitness.get("messages"))]
    if fitness:
        out.append(
            "<h3>Fitness of the robot for the cell (§14.5): "
            f"{_yes(fitness.get('ok'), 'fits', 'does not fit')}</h3>"
        )
        if msgs:
            out.append("<ul>" + "".join(f"<li>{_e(x)}</li>" for x in msgs) + "</ul>")
    if warnings:
        out.append("<h3>Warnings</h3><ul>" + "".join(f"<li>{_e(w)}</li>" for w in warnings) + "</ul>")
    info = [str(n) for n in _list(r.get("info"))]
    if info:
        out.append("<h3>Information</h3><ul>" + "".join(f"<li>{_e(n)}</li>" for n in info) + "</ul>")
    notes = [str(n) for n in _list(r.get("notes"))]
    if notes:
        out.append(
            "<h3>Planner notes (entry sides, IK branches, joint turns)</h3><ul>"
            + "".join(f"<li>{_e(n)}</li>" for n in notes)
            + "</ul>"
        )
    if not failures and not viol and not deadlocks and not warnings and fitness.get("ok") is not False:
        out.append('<p class="ok">No warnings and no failures.</p>')
    return "\n".join(out)
