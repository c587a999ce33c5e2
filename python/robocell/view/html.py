"""The viewer as HTML: one self-contained fragment (or page) with Meshcat's three.js
viewer bundle, robocell's ``viewer.js`` and the scene data inline — no network needed.

The bundle is the file the ``meshcat`` package installs (``meshcat/viewer/dist/
main.min.js``: three.js, its orbit controls and STL/Collada/OBJ loaders, built by the
Meshcat project); it is read from the installed package, not copied into robocell.
"""

from __future__ import annotations

import html
import importlib.util
import json
import math
from functools import lru_cache
from pathlib import Path
from typing import Any

from robocell.errors import RobocellError

CSS = """
.rc-view{position:relative;margin:8px 0;border:1px solid #ced4da;border-radius:6px;overflow:hidden;
  background:#fff}
.rc-view .rc-stage{position:relative;height:560px}
.rc-view .rc-pane{position:absolute;inset:0}
.rc-view .rc-stage>.dg.main{position:absolute;right:0;top:0;z-index:3}
.rc-view .rc-labels{position:absolute;inset:0;pointer-events:none;overflow:hidden;z-index:2}
.rc-view .rc-label{position:absolute;transform:translate(4px,-50%);font:11px system-ui,sans-serif;
  color:#212529;background:rgba(255,255,255,.78);padding:0 3px;border-radius:3px;white-space:nowrap}
.rc-view .rc-equipment,.rc-view .rc-robot{font-weight:700;font-size:12px}
.rc-view .rc-loaded{color:#e8590c;font-weight:700}.rc-view .rc-empty{color:#1971c2;font-weight:700}
.rc-view .rc-point{color:#495057;font-size:10px}
.rc-view .rc-controls{display:flex;gap:10px;align-items:center;flex-wrap:wrap;padding:6px 10px;
  background:#f1f3f5;border-top:1px solid #ced4da;font:13px system-ui,sans-serif}
.rc-view .rc-time{flex:1;min-width:200px}
.rc-view .rc-clock{font-variant-numeric:tabular-nums;min-width:150px}
.rc-view .rc-activity{color:#495057;font-size:12px;flex-basis:100%}
.rc-view .rc-alarm{display:none;position:absolute;left:8px;top:8px;z-index:4;background:#e03131;color:#fff;
  padding:4px 8px;border-radius:4px;font:12px system-ui,sans-serif;max-width:70%}
.rc-view button{font:inherit;padding:2px 10px}
pre#robocell-test{display:none}
"""


@lru_cache(maxsize=1)
def meshcat_bundle() -> str:
    """The text of Meshcat's viewer bundle from the installed ``meshcat`` package (found
    without importing it: its Python side needs ZeroMQ and a server we do not start)."""
    spec = importlib.util.find_spec("meshcat")
    roots = list(spec.submodule_search_locations or []) if spec else []
    for root in roots:
        f = Path(root) / "viewer" / "dist" / "main.min.js"
        if f.is_file():
            return f.read_text(encoding="utf-8")
    raise RobocellError(
        "the 3D view needs the `meshcat` package (its three.js viewer bundle): pip install meshcat"
    )


@lru_cache(maxsize=1)
def viewer_script() -> str:
    """robocell's viewer script (``viewer.js`` beside this module)."""
    return (Path(__file__).with_name("viewer.js")).read_text(encoding="utf-8")


def _script_json(data: Any) -> str:
    """JSON safe inside <script>: no "</" sequence, no NaN."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False, default=_default)
    return text.replace("</", "<\\/").replace("<!--", "<\\!--")


def _default(o: Any) -> Any:
    import numpy as np

    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o)}")


def _clean(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    return x


def view_fragment(scene: dict[str, Any], element_id: str = "rc-view", libraries: bool = True) -> str:
    """The viewer as an HTML fragment: the stage, its controls, the scene data and (with
    ``libraries``) the Meshcat bundle and ``viewer.js``; a page holding several views
    passes ``libraries=False`` for all but the first."""
    eid = html.escape(element_id, quote=True)
    timed = "rc-timed"
    controls = (
        f'<div class="rc-controls"><button type="button" class="rc-play {timed}">▶ play</button>'
        f'<label class="{timed}">speed <select class="rc-speed">'
        + "".join(
            f'<option value="{v}"{" selected" if v == 4 else ""}>{v}×</option>'
            for v in (0.25, 0.5, 1, 2, 4, 8, 16)
        )
        + f'</select></label><input class="rc-time {timed}" type="range" min="0" step="0.01" value="0" '
        f'aria-label="time">'
        f'<span class="rc-clock {timed}"></span>'
        '<label><input type="checkbox" class="rc-show-labels" checked> point labels</label>'
        '<span class="rc-activity"></span></div>'
    )
    libs = ""
    if libraries:
        libs = f"<script>{meshcat_bundle()}</script>\n<script>{viewer_script()}</script>\n"
    return (
        f'<div class="rc-view" id="{eid}"><div class="rc-stage"><div class="rc-pane"></div>'
        f'<div class="rc-labels"></div><div class="rc-alarm"></div></div>{controls}</div>\n'
        f'<script type="application/json" id="{eid}-data">{_script_json(_clean(scene))}</script>\n'
        f"{libs}"
    )


def start_script(element_id: str = "rc-view") -> str:
    """The one call that starts a view once the page (and its Gantt chart) is parsed."""
    return f"<script>robocellStartView({json.dumps(element_id)});</script>"


def view_page(scene: dict[str, Any], title: str | None = None) -> str:
    """A whole self-contained HTML page with one view filling the window."""
    name = html.escape(title or str(scene.get("title") or "robocell view"))
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>{name} — robocell 3D view</title><style>body{{margin:0;font-family:system-ui,sans-serif}}"
        f"h1{{font-size:1.1em;margin:6px 10px}}{CSS}.rc-view .rc-stage{{height:calc(100vh - 110px)}}</style>"
        f"</head><body><h1>{name}</h1>\n{view_fragment(scene)}{start_script()}</body></html>\n"
    )


__all__ = ["CSS", "meshcat_bundle", "view_fragment", "view_page", "start_script", "viewer_script"]
