"""Showing a view: written to a file, or inline in Jupyter (``_repr_html_``)."""

from __future__ import annotations

import html
import os
from pathlib import Path
from typing import Any

from robocell.view.html import view_page


class ViewDisplay:
    """A scene ready to show: Jupyter renders it inline (an ``<iframe srcdoc>`` holding
    the same self-contained page ``robocell view`` writes, so the notebook's own scripts
    and styles do not mix with the viewer's); :meth:`save` writes the page."""

    def __init__(self, scene: dict[str, Any], height: int = 620) -> None:
        self.scene = scene
        self.height = height

    def html(self) -> str:
        """The whole page (see :func:`robocell.view.view_page`)."""
        return view_page(self.scene)

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the page to ``path`` and return it."""
        return write_view(self.scene, path)

    def _repr_html_(self) -> str:
        doc = html.escape(self.html(), quote=True)
        return (
            f'<iframe srcdoc="{doc}" style="width:100%;height:{self.height}px;border:0" '
            'sandbox="allow-scripts"></iframe>'
        )

    def __repr__(self) -> str:
        return f"ViewDisplay({self.scene.get('title')!r}, {len(self.scene.get('objects', []))} objects)"


def write_view(scene: dict[str, Any], path: str | os.PathLike[str]) -> Path:
    """Write the self-contained viewer page of ``scene`` to ``path`` (parents created)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(view_page(scene), encoding="utf-8")
    return p
