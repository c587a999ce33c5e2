"""The figures of the cell report, drawn with matplotlib into inline SVG.

Every function takes plain data from the result dict (see ``docs/cell.md``, "The
report") and returns the text of one ``<svg>`` element, ready to be pasted into the
page. Figures are built with :class:`matplotlib.figure.Figure` directly (no pyplot, no
GUI backend, no global state) and rendered by matplotlib's SVG writer with text kept as
text, so the page needs no fonts or files from anywhere.

- :func:`layout_svg` — plan view (top-down XY of the cell frame, mm): equipment frames
  as small X/Y axes with their ids, part and approach points, robot base and reach
  circle, the tool path of every move coloured by loaded/empty.
- :func:`joints_svg` — q, q̇, q̈ of every joint against time over the moves of the
  cycle placed back to back, limits as dashed lines.
- :func:`forces_svg` — drive forces F_i(t) (textbook fig. 9.2) with ± effort limits.
- :func:`petri_svg` — the cell's net with its main cycle on a ring (as the textbook
  draws cell nets): places (circles with their tokens), transitions (bars), arcs.
- :func:`gantt_svg` — the straightened-trajectory diagram (§13.2, figs. 13.6–13.10): one
  row per resource, segments coloured by kind.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

#: Colours of the report, shared with the HTML legend and CSS.
LOADED = "#d9480f"
EMPTY = "#1c7ed6"
LIMIT = "#c92a2a"
KIND_COLOURS = {
    "moving_loaded": LOADED,
    "moving_empty": EMPTY,
    "waiting": "#fab005",
    "working_in_zone": "#7048e8",
    "machining": "#2f9e44",
    "idle": "#dee2e6",
    "holding": "#74c0fc",
}
KIND_LABELS = {
    "moving_loaded": "moving with a part",
    "moving_empty": "moving empty",
    "waiting": "waiting",
    "working_in_zone": "working in a machine zone",
    "machining": "machining",
    "idle": "idle",
    "holding": "transfer position holds a part",
}
#: At most this many samples per move are drawn (the SVG stays small).
MAX_SAMPLES = 300


def _figure(width: float, height: float) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), dpi=96)


def to_svg(fig: Any, tight: bool = True) -> str:
    """The figure as one inline ``<svg>`` element (no XML prolog, no global CSS)."""
    import matplotlib

    buf = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": None}):
        fig.savefig(
            buf,
            format="svg",
            metadata={"Date": None, "Creator": None},
            bbox_inches="tight" if tight else None,
        )
    text = buf.getvalue()
    start = text.find("<svg")
    text = text[start:] if start >= 0 else text
    # matplotlib puts a document-wide `*{...}` rule inside the SVG; the page's CSS has it
    # scoped to svg instead.
    text = re.sub(r"<style[^>]*>.*?</style>", "", text, flags=re.S)
    text = re.sub(r"<metadata>.*?</metadata>", "", text, flags=re.S)
    # Let the page scale the figure down on narrow screens.
    text = text.replace("<svg ", '<svg class="fig" ', 1)
    return text


def _arr(x: Any, ndim: int = 1) -> np.ndarray | None:
    """A float array of ``ndim`` dims from a nested list, or None if it does not fit."""
    if x is None:
        return None
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None
    if a.ndim == 1 and ndim == 2 and a.size:
        a = a[:, None]
    if a.ndim != ndim or a.size == 0:
        return None
    return a


def _thin(n: int, most: int = MAX_SAMPLES) -> np.ndarray:
    """Indices of at most ``most`` samples out of n, keeping the first and last."""
    if n <= most:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, most).round().astype(int))


# ---------------------------------------------------------------------------- layout


def layout_svg(
    layout: Mapping[str, Any], moves: Sequence[Mapping[str, Any]], failed: Iterable[str] = ()
) -> str:
    """Plan view of the cell, XY of the cell frame in mm; equipment ids in ``failed``
    (named by a failure) are ringed in red."""
    failed = set(failed)
    first_failed = True
    fig = _figure(7.5, 7.0)
    ax = fig.add_subplot(1, 1, 1)
    pts: list[np.ndarray] = []
    equipment = layout.get("equipment") or []
    robot = layout.get("robot") or {}
    reach_mm = plan_reach(robot)
    scale = 0.12 * (reach_mm if reach_mm else 1000.0)

    for k, rb in enumerate(layout.get("robots") or [robot]):
        base = _arr(rb.get("base"), 2)
        if base is None or base.shape != (4, 4):
            continue
        reach = plan_reach(rb)
        bx, by = base[0, 3] * 1000.0, base[1, 3] * 1000.0
        ax.plot([bx], [by], "s", color="0.15", ms=10, zorder=5, label="robot base" if k == 0 else None)
        name = f"{rb['id']} {rb.get('name') or ''}" if rb.get("id") else str(rb.get("name") or "robot")
        _axes_glyph(ax, base, scale * 0.8, name, "0.15")
        pts.append(np.array([bx, by]))
        if reach:
            from matplotlib.patches import Circle

            ax.add_patch(
                Circle(
                    (bx, by),
                    reach,
                    fill=False,
                    ls="--",
                    lw=1.0,
                    color="0.45",
                    label="reach" if k == 0 else None,
                )
            )
            pts += [np.array([bx - reach, by - reach]), np.array([bx + reach, by + reach])]

    for k, ob in enumerate(layout.get("obstacles") or []):
        ring = _arr(ob.get("footprint"), 2)
        if ring is None or ring.shape != (4, 2):
            continue
        from matplotlib.patches import Polygon

        ax.add_patch(
            Polygon(
                ring * 1000.0,
                closed=True,
                fc="#ced4da",
                ec="#868e96",
                hatch="//",
                lw=0.8,
                zorder=2,
                label="obstacle" if k == 0 else None,
            )
        )
        pts += [ring.min(axis=0) * 1000.0, ring.max(axis=0) * 1000.0]

    first_point = first_approach = True
    for e in equipment:
        frame = _arr(e.get("frame"), 2)
        name = str(e.get("id", "?"))
        bad = name in failed
        if frame is not None and frame.shape == (4, 4):
            _axes_glyph(ax, frame, scale, name, LIMIT if bad else "0.1")
            pts.append(frame[:2, 3] * 1000.0)
            if bad:
                ax.plot(
                    [frame[0, 3] * 1000],
                    [frame[1, 3] * 1000],
                    "o",
                    ms=22,
                    mfc="none",
                    mec=LIMIT,
                    mew=2.0,
                    zorder=6,
                    label="failure here" if first_failed else None,
                )
                first_failed = False
        p = _arr(e.get("point"))
        if p is not None and p.size >= 2:
            ax.plot(
                [p[0] * 1000],
                [p[1] * 1000],
                "o",
                color="#212529",
                ms=6,
                zorder=6,
                label="part point" if first_point else None,
            )
            first_point = False
            pts.append(p[:2] * 1000)
        a = _arr(e.get("approach"))
        if a is not None and a.size >= 2:
            ax.plot(
                [a[0] * 1000],
                [a[1] * 1000],
                "D",
                mfc="white",
                mec="#495057",
                ms=6,
                zorder=6,
                label="approach point" if first_approach else None,
            )
            first_approach = False
            pts.append(a[:2] * 1000)

    seen: set[bool] = set()
    for number, m in enumerate(moves, start=1):
        xyz = _arr((m.get("samples") or {}).get("tool_xyz"), 2)
        if xyz is None or xyz.shape[1] < 2:
            continue
        loaded = bool(m.get("loaded"))
        xy = xyz[_thin(len(xyz)), :2] * 1000.0
        ax.plot(
            xy[:, 0],
            xy[:, 1],
            color=LOADED if loaded else EMPTY,
            lw=1.6,
            alpha=0.85,
            zorder=4,
            label=None if loaded in seen else ("move with a part" if loaded else "move empty"),
        )
        seen.add(loaded)
        mid = xy[len(xy) // 2]  # the number sits at the middle sample of the tool path
        ax.annotate(
            str(number),
            mid,
            fontsize=7,
            color=LOADED if loaded else EMPTY,
            xytext=(3, 3),
            textcoords="offset points",
        )
        pts += [xy.min(axis=0), xy.max(axis=0)]

    if pts:
        allp = np.vstack(pts)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        pad = 0.08 * max(float((hi - lo).max()), 1.0) + scale
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("X of the cell frame [mm]")
    ax.set_ylabel("Y of the cell frame [mm]")
    ax.grid(True, alpha=0.25)
    ax.legend(loc="upper left", fontsize=8, framealpha=0.85)
    ax.set_title("Plan view (top-down, cell frame)", fontsize=10)
    return to_svg(fig)


def _axes_glyph(ax: Any, frame: np.ndarray, length: float, label: str, colour: str) -> None:
    """A frame drawn as its X (red) and Y (green) axes projected on the XY plane."""
    o = frame[:2, 3] * 1000.0
    for k, c in ((0, "#e03131"), (1, "#2f9e44")):
        d = frame[:2, k]
        if float(np.hypot(*d)) < 1e-9:  # axis along ±Z: nothing to draw in plan
            continue
        ax.annotate(
            "",
            xy=(o[0] + d[0] * length, o[1] + d[1] * length),
            xytext=(o[0], o[1]),
            arrowprops={"arrowstyle": "-|>", "color": c, "lw": 1.4},
            zorder=3,
        )
    ax.annotate(
        label,
        (o[0], o[1]),
        fontsize=9,
        fontweight="bold",
        color=colour,
        xytext=(-4, -12),
        textcoords="offset points",
        ha="right",
        zorder=7,
    )


# ---------------------------------------------------------------------------- joints, forces


def concat_moves(
    moves: Sequence[Mapping[str, Any]], key: str, most: int = MAX_SAMPLES
) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """(move position, t, values) of every move that has ``samples[key]``, with the time
    of each move shifted so the moves follow one another back to back."""
    out: list[tuple[int, np.ndarray, np.ndarray]] = []
    t0 = 0.0
    for i, m in enumerate(moves):
        s = m.get("samples") or {}
        t = _arr(s.get("t"))
        v = _arr(s.get(key), 2)
        if t is None:
            continue
        if v is not None and len(v) == len(t):
            idx = _thin(len(t), most)
            out.append((i, t[idx] - t[0] + t0, v[idx]))
        t0 += float(t[-1] - t[0])
    return out


def _unflatten(ax: Any, values: list[np.ndarray], floor: float = 1e-6) -> None:
    """A curve that is constant up to round-off gets a ±1 range instead of an axis of
    1e-14 offsets (e.g. a wrist joint that does not move)."""
    if not values:
        return
    v = np.concatenate([np.ravel(x) for x in values])
    v = v[np.isfinite(v)]
    if v.size == 0:
        return
    lo, hi = float(v.min()), float(v.max())
    if hi - lo < floor * max(1.0, abs(lo), abs(hi)):
        mid = 0.0 if abs((lo + hi) / 2) < floor else (lo + hi) / 2
        ax.set_ylim(mid - 1.0, mid + 1.0)
    ax.ticklabel_format(axis="y", useOffset=False, style="plain")


def _limit(m: Mapping[str, Any], key: str, j: int) -> float | None:
    lim = (m.get("limits") or {}).get(key)
    if not isinstance(lim, Sequence) or j >= len(lim) or lim[j] is None:
        return None
    v = float(lim[j])
    return v if math.isfinite(v) else None


def _joint_unit(prismatic: bool, order: int) -> tuple[float, str]:
    """Display scale and unit of a joint quantity (order 0 q, 1 q̇, 2 q̈, -1 force)."""
    if order < 0:
        return 1.0, "N" if prismatic else "N·m"
    base, conv = ("mm", 1000.0) if prismatic else ("deg", 180.0 / math.pi)
    return conv, base + ("", "/s", "/s²")[order]


def _few_ticks(ax: Any) -> None:
    """Four or five ticks per axis: enough to read, and each tick costs matplotlib time."""
    from matplotlib.ticker import MaxNLocator

    ax.yaxis.set_major_locator(MaxNLocator(4))
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.tick_params(labelsize=7)
    ax.grid(True, alpha=0.3)


def _draw_joint(
    ax: Any,
    series: list[tuple[int, np.ndarray, np.ndarray]],
    moves: Sequence[Mapping[str, Any]],
    j: int,
    conv: float,
    limit_keys: Sequence[str],
    symmetric: bool,
) -> None:
    """One joint's curve over the moves: one line per colour (loaded/empty) and one dashed
    line of limits, broken by NaN between moves (few artists keep the SVG fast)."""
    parts: dict[bool, tuple[list[np.ndarray], list[np.ndarray]]] = {True: ([], []), False: ([], [])}
    lt: list[float] = []
    lv: list[float] = []
    drawn: list[np.ndarray] = []
    nan = float("nan")
    starts: list[float] = []
    for i, t, v in series:
        if j >= v.shape[1]:
            continue
        m = moves[i]
        ts, vs = parts[bool(m.get("loaded"))]
        drawn.append(v[:, j] * conv)
        ts += [t, np.array([nan])]
        vs += [drawn[-1], np.array([nan])]
        starts.append(float(t[0]))
        for key in limit_keys:
            lim = _limit(m, key, j)
            if lim is None:
                continue
            for y in [lim * conv, -lim * conv] if symmetric else [lim * conv]:
                lt += [float(t[0]), float(t[-1]), nan]
                lv += [y, y, nan]
    for loaded, (ts, vs) in parts.items():
        if ts:
            ax.plot(np.concatenate(ts), np.concatenate(vs), color=LOADED if loaded else EMPTY, lw=1.2)
    if lt:
        ax.plot(lt, lv, ls="--", color=LIMIT, lw=0.9)
    else:
        _unflatten(ax, drawn)
    for x in starts[1:]:
        ax.axvline(x, color="0.8", lw=0.5)


def joints_svg(
    moves: Sequence[Mapping[str, Any]], joint_names: Sequence[str], prismatic: Sequence[bool]
) -> str:
    """q, q̇, q̈ against time for every joint: one row per joint, three columns."""
    series = [concat_moves(moves, k, most=150) for k in ("q", "qd", "qdd")]
    n = max((v.shape[1] for s in series for _, _, v in s), default=0)
    h = 1.55 * n + 0.9
    fig = _figure(11.0, h)
    fig.subplots_adjust(left=0.07, right=0.99, wspace=0.38, hspace=0.15, top=1 - 0.55 / h, bottom=0.5 / h)
    axes = fig.subplots(n, 3, sharex=True, squeeze=False)
    titles = ("q", "q̇", "q̈")
    limit_keys = (("q_min", "q_max"), ("qd_max",), ("qdd_max",))
    for order, s in enumerate(series):
        for j in range(n):
            ax = axes[j][order]
            pris = bool(prismatic[j]) if j < len(prismatic) else False
            conv, unit = _joint_unit(pris, order)
            _draw_joint(ax, s, moves, j, conv, limit_keys[order], symmetric=order > 0)
            name = joint_names[j] if j < len(joint_names) else f"q{j + 1}"
            ax.set_ylabel(f"{name} [{unit}]", fontsize=8)
            _few_ticks(ax)
            if j == 0:
                ax.set_title(f"{titles[order]}(t)", fontsize=10)
    for order in range(3):
        axes[-1][order].set_xlabel("t [s] (moves back to back)", fontsize=8)
    fig.suptitle(
        "Joint motion over the cycle — orange: with a part, blue: empty, dashed: limits", fontsize=10
    )
    return to_svg(fig, tight=False)


def forces_svg(
    moves: Sequence[Mapping[str, Any]], joint_names: Sequence[str], prismatic: Sequence[bool]
) -> str:
    """Drive forces F_i(t) with ± effort limits (textbook fig. 9.2), one row per joint."""
    series = concat_moves(moves, "tau", most=200)
    n = max((v.shape[1] for _, _, v in series), default=0)
    h = 1.6 * n + 0.9
    fig = _figure(9.0, h)
    fig.subplots_adjust(left=0.1, right=0.99, hspace=0.15, top=1 - 0.5 / h, bottom=0.5 / h)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)
    for j in range(n):
        ax = axes[j][0]
        pris = bool(prismatic[j]) if j < len(prismatic) else False
        _, unit = _joint_unit(pris, -1)
        ax.axhline(0.0, color="0.6", lw=0.6)
        _draw_joint(ax, series, moves, j, 1.0, ("tau_max",), symmetric=True)
        name = joint_names[j] if j < len(joint_names) else f"F{j + 1}"
        ax.set_ylabel(f"F{j + 1} {name} [{unit}]", fontsize=8)
        _few_ticks(ax)
    axes[-1][0].set_xlabel("t [s] (moves back to back)", fontsize=8)
    fig.suptitle("Drive forces F_i(t) — orange: with a part, blue: empty, dashed: effort limits", fontsize=10)
    return to_svg(fig, tight=False)


# ---------------------------------------------------------------------------- petri


def net_layers(
    nodes: Sequence[str], arcs: Iterable[tuple[str, str]], roots: Sequence[str]
) -> tuple[dict[str, int], set[tuple[str, str]]]:
    """A layered layout of a directed graph: depth-first search from ``roots`` (then from
    any node not yet visited) marks the arcs that close cycles as back arcs; the rest is
    a DAG whose longest-path depth is each node's layer. Returns (layer of each node, the
    back arcs)."""
    succ: dict[str, list[str]] = {v: [] for v in nodes}
    for a, b in arcs:
        if a in succ and b in succ:
            succ[a].append(b)
    state: dict[str, int] = {}
    back: set[tuple[str, str]] = set()
    order: list[str] = []
    for r in list(roots) + list(nodes):
        if r in state or r not in succ:
            continue
        stack = [(r, iter(succ[r]))]
        state[r] = 1
        while stack:
            v, it = stack[-1]
            w = next(it, None)
            if w is None:
                state[v] = 2
                order.append(v)
                stack.pop()
            elif w not in state:
                state[w] = 1
                stack.append((w, iter(succ[w])))
            elif state[w] == 1:
                back.add((v, w))
    layer = {v: 0 for v in nodes}
    for v in reversed(order):  # reverse post-order is a topological order of the DAG
        for w in succ[v]:
            if (v, w) not in back:
                layer[w] = max(layer[w], layer[v] + 1)
    return layer, back


def _longest_cycle(start: str, succ: Mapping[str, Sequence[str]], budget: int = 100_000) -> list[str]:
    """The longest simple cycle through ``start`` found by depth-first search within
    ``budget`` steps (exact for the small nets of a cell)."""
    best: list[str] = []
    path = [start]
    on_path = {start}
    stack = [iter(succ[start])]
    steps = 0
    while stack and steps < budget:
        steps += 1
        w = next(stack[-1], None)
        if w is None:
            stack.pop()
            on_path.discard(path.pop())
            continue
        if w == start:
            if len(path) > len(best):
                best = list(path)
        elif w not in on_path:
            path.append(w)
            on_path.add(w)
            stack.append(iter(succ[w]))
    return best


def ring_layout(
    nodes: Sequence[str],
    arcs: Sequence[tuple[str, str]],
    roots: Sequence[str],
    spacing: float = 1.25,
    prefer: Iterable[str] = (),
) -> tuple[dict[str, tuple[float, float]], list[str], float]:
    """Positions for a cell net, drawn like the textbook's cycle nets: the longest simple
    cycle through the first marked place (in a cell net, the robot's cycle) on a circle,
    clockwise from the top (the longest chain if the net has no cycle); every other node
    (grippers, machine states, stores) next to the mean of its already placed neighbours —
    outside the ring when they sit on one side of it, inside when they are shared around
    it. If ``prefer`` names nodes (e.g. the robot module's places and every transition),
    the ring is first sought among them only. Returns (positions, the ring, its radius)."""
    succ: dict[str, list[str]] = {v: [] for v in nodes}
    nbrs: dict[str, list[str]] = {v: [] for v in nodes}
    for a, b in arcs:
        if a in succ and b in succ:
            succ[a].append(b)
            nbrs[a].append(b)
            nbrs[b].append(a)
    ring: list[str] = []
    keep = set(prefer)
    within = {v: [w for w in ws if w in keep] for v, ws in succ.items()} if keep else None
    for graph in ([within] if within else []) + [succ]:
        for start in [r for r in roots if r in succ] + list(nodes):
            if graph is within and start not in keep:
                continue
            ring = _longest_cycle(start, graph)
            if ring:
                break
        if ring:
            break
    if not ring and nodes:  # no cycle at all: the longest chain
        layer, back = net_layers(nodes, arcs, roots)
        preds: dict[str, list[str]] = {v: [] for v in nodes}
        for a, b in arcs:
            if a in preds and b in preds and (a, b) not in back:
                preds[b].append(a)
        cur: str | None = max(nodes, key=lambda v: (layer[v], -nodes.index(v)))
        while cur is not None:
            ring.append(cur)
            cands = [p for p in preds[cur] if layer[p] == layer[cur] - 1]
            cur = cands[0] if cands else None
        ring.reverse()
    radius = max(2.0, len(ring) * spacing / (2 * math.pi))
    pos: dict[str, tuple[float, float]] = {}
    for k, v in enumerate(ring):
        ang = math.pi / 2 - 2 * math.pi * k / max(len(ring), 1)
        pos[v] = (radius * math.cos(ang), radius * math.sin(ang))
    rest = [v for v in nodes if v not in pos]
    while rest:
        # Place next the node with the most placed neighbours (ties: file order).
        v = max(rest, key=lambda x: (sum(1 for w in nbrs[x] if w in pos), -rest.index(x)))
        placed = [pos[w] for w in nbrs[v] if w in pos]
        if placed:
            tx = sum(p[0] for p in placed) / len(placed)
            ty = sum(p[1] for p in placed) / len(placed)
        else:
            tx, ty = radius + 2.0, -radius
        dist = math.hypot(tx, ty)
        outside = dist > 0.55 * radius
        if outside:
            r0 = max(dist, radius) + 1.1
            ux, uy = tx / dist, ty / dist
            tx, ty = ux * r0, uy * r0
        for attempt in range(40):
            if all(math.hypot(tx - p[0], ty - p[1]) >= 0.95 for p in pos.values()):
                break
            if outside:
                tx, ty = tx + ux * 0.5, ty + uy * 0.5
            else:  # spiral out from the target inside the ring
                ang = attempt * 2.4
                step = 0.5 + 0.15 * attempt
                tx, ty = tx + step * math.cos(ang), ty + step * math.sin(ang)
        pos[v] = (tx, ty)
        rest.remove(v)
    return pos, ring, radius


#: Drawing sizes of the layered net, in points (1 data unit = 1 pt).
_NET_FONT = 7.0
_NET_R = 8.0  # place radius
_NET_BAR = (22.0, 6.0)  # transition bar: width, height
_NET_VGAP = 40.0  # between layers


def _text_width(text: str, size: float = _NET_FONT) -> float:
    """A generous estimate (pt) of the width of ``text`` in the page's sans-serif font."""
    return 0.62 * size * len(text) + 2.0


def layered_layout(
    nodes: Sequence[str], arcs: Sequence[tuple[str, str]], label_width: Mapping[str, float] | None = None
) -> tuple[dict[str, tuple[float, float]], dict[int, list[tuple[float, float]]]]:
    """A layered (Sugiyama) layout of a directed graph by igraph (``Graph.layout_sugiyama``:
    cycles broken by the Eades–Lin–Smyth feedback arc set, longest-path layering, dummy
    vertices on long arcs, barycentre crossing reduction; Sugiyama, Tagawa & Toda 1981).

    Returns the position of every node (pt, y downwards by layer) and, per arc index, the
    control points of its route through the layers it spans. igraph fixes the layers and
    the order within each layer; the x positions are then packed in that order with each
    node's label to its right — a node takes its circle plus its label (``label_width``
    pt, default estimated from the text), a route's control point a few points — each
    item at igraph's x where that leaves room, else pushed right. So labels of one layer
    cannot overlap, and layers are :data:`_NET_VGAP` apart, more than a line of text."""
    import igraph

    index = {v: k for k, v in enumerate(nodes)}
    kept = [k for k, (a, b) in enumerate(arcs) if a in index and b in index]
    g = igraph.Graph(
        n=len(nodes), edges=[(index[arcs[k][0]], index[arcs[k][1]]) for k in kept], directed=True
    )
    layout = g.layout_sugiyama(hgap=1, vgap=1, maxiter=200)
    routing = getattr(layout, "edge_routing", None) or []
    widths = label_width or {}
    # Items per layer: ("node", id) or ("route", arc index, control point index), with igraph's x.
    layers: dict[int, list[tuple[float, tuple[Any, ...]]]] = {}
    for v, k in index.items():
        layers.setdefault(round(float(layout[k][1])), []).append((float(layout[k][0]), ("node", v)))
    for e, k in enumerate(kept):
        for j, (x, y) in enumerate(routing[e] if e < len(routing) else []):
            layers.setdefault(round(float(y)), []).append((float(x), ("route", k, j)))
    pos: dict[str, tuple[float, float]] = {}
    cps: dict[int, dict[int, tuple[float, float]]] = {}
    unit = 24.0  # pt per unit of igraph's x: where room allows, its alignment of long arcs is kept
    for layer, items in layers.items():
        items.sort(key=lambda it: it[0])
        cursor = -math.inf
        y = layer * _NET_VGAP
        for gx, item in items:
            left = right = 4.0
            if item[0] == "node":
                left = _NET_BAR[0] / 2
                right = left + 3.0 + widths.get(item[1], _text_width(item[1]))
            x = max(gx * unit, cursor + left)
            cursor = x + right + 8.0
            if item[0] == "node":
                pos[item[1]] = (x, y)
            else:
                cps.setdefault(item[1], {})[item[2]] = (x, y)
    routes = {k: [c[j] for j in sorted(c)] for k, c in cps.items()}
    return pos, routes


def _trim(p: tuple[float, float], q: tuple[float, float], d: float) -> tuple[float, float]:
    """The point at distance d from p toward q."""
    L = math.hypot(q[0] - p[0], q[1] - p[1])
    if L < 1e-9:
        return p
    t = min(d / L, 0.45)
    return (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)


def petri_svg(
    petri: Mapping[str, Any], marking: Mapping[str, int] | None = None, gid_prefix: str = "petri-label-"
) -> str:
    """The net in layers (:func:`layered_layout`, igraph's Sugiyama layout): places as
    circles with their tokens of μ0 — or of ``marking`` ({place id: tokens}, e.g. a dead
    state, drawn in red; the layout stays that of μ0) — transitions as bars, arcs routed
    through the layers with their weights above 1; the arcs of the robot's cycle (the
    first marked place's module, see :func:`ring_layout`) drawn darker. Every label's
    SVG group has the id ``gid_prefix`` + node id."""
    from matplotlib.patches import Circle, FancyArrowPatch, Rectangle
    from matplotlib.path import Path

    places = [p for p in petri.get("places") or [] if "id" in p]
    transitions = [t for t in petri.get("transitions") or [] if "id" in t]
    pid = [str(p["id"]) for p in places]
    tid = [str(t["id"]) for t in transitions]
    nodes = pid + tid
    arcs = [(str(a.get("source")), str(a.get("target")), a) for a in petri.get("arcs") or []]
    roots = [str(p["id"]) for p in places if (p.get("tokens") or 0) > 0]
    module = next((p.get("module") for p in places if (p.get("tokens") or 0) > 0 and p.get("module")), None)
    prefer = [str(p["id"]) for p in places if module and p.get("module") == module] + (tid if module else [])
    _, ring, _ = (
        ring_layout(nodes, [(a, b) for a, b, _ in arcs], roots, prefer=prefer) if roots else ({}, [], 0)
    )
    on_ring = {(ring[k], ring[(k + 1) % len(ring)]) for k in range(len(ring))} if ring else set()
    xy, routes = layered_layout(nodes, [(a, b) for a, b, _ in arcs])

    every = list(xy.values()) + [c for r in routes.values() for c in r]
    xs = [p[0] for p in every] or [0.0]
    ys = [p[1] for p in every] or [0.0]
    wmax = max([_text_width(v) for v in nodes] + [20.0])
    xlim = (min(xs) - 3 * _NET_R, max(xs) + wmax + 3 * _NET_R)
    ylim = (max(ys) + 3 * _NET_R, min(ys) - 3 * _NET_R)  # layers downwards
    fig = _figure((xlim[1] - xlim[0]) / 72.0, (ylim[0] - ylim[1]) / 72.0)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    is_place = set(pid)

    def label(v: str, colour: str) -> None:
        x, y = xy[v]
        dx = _NET_R + 2.0 if v in is_place else _NET_BAR[0] / 2 + 2.0
        ax.text(
            x + dx,
            y - 4.0,
            v,
            ha="left",
            va="bottom",
            fontsize=_NET_FONT,
            color=colour,
            zorder=5,
            gid=f"{gid_prefix}{v}",
        )

    for p in places:
        v = str(p["id"])
        x, y = xy[v]
        tok = int((marking.get(v) if marking is not None else p.get("tokens")) or 0)
        ink = LIMIT if marking is not None and tok else "#212529"
        ax.add_patch(Circle((x, y), _NET_R, fill=True, fc="white", ec=ink, lw=1.2, zorder=3))
        if 1 <= tok <= 3:
            for k in range(tok):
                dx = (k - (tok - 1) / 2.0) * 4.0
                ax.add_patch(Circle((x + dx, y), 1.7, color=ink, zorder=4))
        elif tok > 3:
            ax.text(x, y, str(tok), ha="center", va="center", fontsize=7, color=ink, zorder=4)
        label(v, "#212529")
    for t in transitions:
        v = str(t["id"])
        x, y = xy[v]
        w, h = _NET_BAR
        ax.add_patch(Rectangle((x - w / 2, y - h / 2), w, h, color="#343a40", zorder=3))
        label(v, "#343a40")
    for k, (a, b, arc) in enumerate(arcs):
        if a not in xy or b not in xy:
            continue
        pts = [xy[a], *routes.get(k, []), xy[b]]
        ra = _NET_R if a in is_place else _NET_BAR[1] / 2 + 1.0
        rb = _NET_R if b in is_place else _NET_BAR[1] / 2 + 1.0
        pts[0] = _trim(pts[0], pts[1], ra)
        pts[-1] = _trim(pts[-1], pts[-2], rb)
        kind = str(arc.get("kind") or "normal")
        style = "-|>" if kind == "normal" else ("-[" if kind == "read" else "-o")
        main = (a, b) in on_ring
        ax.add_patch(
            FancyArrowPatch(
                path=Path(pts),
                arrowstyle=style,
                mutation_scale=8,
                lw=1.1 if main else 0.7,
                color="#212529" if main else "#868e96",
                zorder=2,
            )
        )
        w = int(arc.get("weight") or 1)
        if w != 1:
            (x0, y0), (x1, y1) = pts[0], pts[1]
            ax.text((x0 + x1) / 2 + 3, (y0 + y1) / 2, str(w), fontsize=7, color="#c92a2a", ha="left")
    ax.set_aspect("equal")
    ax.axis("off")
    return to_svg(fig, tight=False)


# ---------------------------------------------------------------------------- gantt


def gantt_svg(gantt: Sequence[Mapping[str, Any]], cycle_time: float | None) -> str:
    """The straightened-trajectory diagram: resources as rows (robot first), segments by kind."""
    rows: list[str] = []
    for g in gantt:
        res = str(g.get("resource", "?"))
        if res not in rows:
            rows.append(res)
    first = {r: k for k, r in enumerate(rows)}
    rows = sorted(rows, key=lambda r: (0 if r.lower().startswith("robot") else 1, first[r]))
    fig = _figure(11.0, 0.55 * len(rows) + 1.6)
    ax = fig.add_subplot(1, 1, 1)
    ends = [float(g["end"]) for g in gantt if isinstance(g.get("end"), (int, float))]
    starts = [float(g["start"]) for g in gantt if isinstance(g.get("start"), (int, float))]
    t_start = min(starts, default=0.0)
    t_end = t_start
    t_span = max(ends, default=t_start) - t_start
    used: list[str] = []
    for number, g in enumerate(gantt):
        try:
            s, e = float(g["start"]), float(g["end"])
        except (KeyError, TypeError, ValueError):
            continue
        kind = str(g.get("kind", "idle"))
        y = rows.index(str(g.get("resource", "?")))
        colour = KIND_COLOURS.get(kind, "#adb5bd")
        bars = ax.barh(
            y,
            e - s,
            left=s,
            height=0.6,
            color=colour,
            ec="white",
            lw=0.5,
            label=None if kind in used else KIND_LABELS.get(kind, kind),
        )
        bars.patches[0].set_gid(gantt_bar_id(number))  # the 3D view links its bars by id
        if kind not in used:
            used.append(kind)
        t_end = max(t_end, e)
        label = str(g.get("label") or "")
        # Only labels that fit in their bar (6 pt text on an ~11 in wide axis).
        if label and t_span > 0 and len(label) <= (e - s) / t_span * 210:
            ax.text(
                (s + e) / 2,
                y,
                label,
                ha="center",
                va="center",
                fontsize=6,
                color="white" if kind not in ("idle", "waiting") else "#212529",
                clip_on=True,
            )
    if cycle_time and cycle_time > 0 and t_end > t_start:
        k = 1
        while t_start + k * cycle_time <= t_end + 1e-9 and k < 20:
            ax.axvline(t_start + k * cycle_time, color="#212529", ls="--", lw=0.9)
            k += 1
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(rows, fontsize=9)
    ax.invert_yaxis()
    ax.set_xlabel("t [s]" + ("  (dashed: cycle boundaries)" if cycle_time else ""))
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_xlim(t_start, t_end + 0.01 * (t_end - t_start) if t_end > t_start else t_start + 1.0)
    if used:
        ax.legend(
            loc="upper center",
            bbox_to_anchor=(0.5, -0.28 if len(rows) < 4 else -0.15),
            ncol=6,
            fontsize=8,
            frameon=False,
        )
    ax.set_title("Straightened-trajectory diagram", fontsize=10)
    return to_svg(fig)


def gantt_bar_id(k: int) -> str:
    """The SVG id of the Gantt chart's k-th segment (its position in ``timing.gantt``)."""
    return f"gantt-bar-{k}"


def plan_reach(robot: Mapping[str, Any]) -> float | None:
    """The radius (mm) of a robot's reach circle in the plan view: its horizontal reach
    with the tool (``horizontal_reach``, sampled FK: robocell.view.chain) when the result
    has it, else the 3D ``reach``."""
    for key in ("horizontal_reach", "reach"):
        if robot.get(key) is not None:
            return float(robot[key]) * 1000.0
    return None


# ---------------------------------------------------------------------------- elevation


def elevation_svg(layout: Mapping[str, Any], moves: Sequence[Mapping[str, Any]]) -> str:
    """Side view (elevation) of the cell: X against Z of the cell frame in mm, seen from
    −Y — the line Z = 0, obstacle boxes (their X and Z extents), equipment frame origins with
    their ids, part (●) and approach (◇) points at their heights, each robot base and its
    pedestal, and every move's tool path (orange with a part, blue empty) numbered 1 … n
    as in the plan view."""
    from matplotlib.patches import Rectangle

    fig = _figure(7.5, 7.0)
    ax = fig.add_subplot(1, 1, 1)
    pts: list[np.ndarray] = []
    for k, ob in enumerate(layout.get("obstacles") or []):
        ring = _arr(ob.get("footprint"), 2)
        z = _arr(ob.get("z"))
        if ring is None or ring.shape != (4, 2) or z is None or z.size != 2:
            continue
        x0, x1 = ring[:, 0].min() * 1000.0, ring[:, 0].max() * 1000.0
        z0, z1 = z[0] * 1000.0, z[1] * 1000.0
        ax.add_patch(
            Rectangle(
                (x0, z0),
                x1 - x0,
                z1 - z0,
                fc="#ced4da",
                ec="#868e96",
                hatch="//",
                lw=0.8,
                zorder=2,
                label="obstacle" if k == 0 else None,
            )
        )
        ax.annotate(
            str(ob.get("name", "")),
            ((x0 + x1) / 2, z1),
            fontsize=7,
            ha="center",
            va="bottom",
            color="#495057",
        )
        pts += [np.array([x0, z0]), np.array([x1, z1])]
    first_point = first_approach = True
    for e in layout.get("equipment") or []:
        frame = _arr(e.get("frame"), 2)
        if frame is not None and frame.shape == (4, 4):
            o = frame[[0, 2], 3] * 1000.0
            ax.plot([o[0]], [o[1]], "+", color="0.1", ms=9, zorder=5)
            ax.annotate(
                str(e.get("id", "?")),
                (o[0], o[1]),
                fontsize=9,
                fontweight="bold",
                xytext=(-4, -12),
                textcoords="offset points",
                ha="right",
                zorder=7,
            )
            pts.append(o)
        p = _arr(e.get("point"))
        if p is not None and p.size >= 3:
            ax.plot(
                [p[0] * 1000],
                [p[2] * 1000],
                "o",
                color="#212529",
                ms=6,
                zorder=6,
                label="part point" if first_point else None,
            )
            first_point = False
            pts.append(np.array([p[0], p[2]]) * 1000)
        a = _arr(e.get("approach"))
        if a is not None and a.size >= 3:
            ax.plot(
                [a[0] * 1000],
                [a[2] * 1000],
                "D",
                mfc="white",
                mec="#495057",
                ms=6,
                zorder=6,
                label="approach point" if first_approach else None,
            )
            first_approach = False
            pts.append(np.array([a[0], a[2]]) * 1000)
    for k, rb in enumerate(layout.get("robots") or [layout.get("robot") or {}]):
        base = _arr(rb.get("base"), 2)
        if base is None or base.shape != (4, 4):
            continue
        bx, bz = base[0, 3] * 1000.0, base[2, 3] * 1000.0
        ax.plot([bx], [bz], "s", color="0.15", ms=10, zorder=5, label="robot base" if k == 0 else None)
        chain = rb.get("chain") or {}
        pre = _arr((chain.get("pre") or [None])[0], 2)
        if pre is not None and pre.shape == (4, 4):
            top = (base @ pre)[[0, 2], 3] * 1000.0
            ax.plot([bx, top[0]], [bz, top[1]], color="0.15", lw=4, solid_capstyle="butt", zorder=4)
            pts.append(top)
        name = f"{rb['id']} {rb.get('name') or ''}" if rb.get("id") else str(rb.get("name") or "robot")
        ax.annotate(
            name, (bx, bz), fontsize=9, fontweight="bold", xytext=(6, -12), textcoords="offset points"
        )
        pts.append(np.array([bx, bz]))
    seen: set[bool] = set()
    for number, m in enumerate(moves, start=1):
        xyz = _arr((m.get("samples") or {}).get("tool_xyz"), 2)
        if xyz is None or xyz.shape[1] < 3:
            continue
        loaded = bool(m.get("loaded"))
        xz = xyz[_thin(len(xyz))][:, [0, 2]] * 1000.0
        ax.plot(
            xz[:, 0],
            xz[:, 1],
            color=LOADED if loaded else EMPTY,
            lw=1.6,
            alpha=0.85,
            zorder=4,
            label=None if loaded in seen else ("move with a part" if loaded else "move empty"),
        )
        seen.add(loaded)
        mid = xz[len(xz) // 2]
        ax.annotate(
            str(number),
            mid,
            fontsize=7,
            color=LOADED if loaded else EMPTY,
            xytext=(3, 3),
            textcoords="offset points",
        )
        pts += [xz.min(axis=0), xz.max(axis=0)]
    if pts:
        allp = np.vstack(pts)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        pad = 0.08 * max(float((hi - lo).max()), 1.0) + 60.0
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(min(lo[1], 0.0) - pad, hi[1] + pad)
    ax.axhline(0.0, color="#495057", lw=1.2, zorder=1, label="Z = 0")
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("X of the cell frame [mm]")
    ax.set_ylabel("Z (height) [mm]")
    ax.grid(True, alpha=0.25)
    ax.legend(loc="upper left", fontsize=8, framealpha=0.85)
    ax.set_title("Side view (elevation, seen from −Y)", fontsize=10)
    return to_svg(fig)
