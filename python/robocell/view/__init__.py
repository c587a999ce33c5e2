"""The 3D view of a robot or a planned cell (docs/view.md).

- :func:`robot_scene` / :func:`cell_scene` build the scene data (robocell.view.scene);
- :func:`view_page` / :func:`view_fragment` write it as self-contained HTML with
  Meshcat's three.js viewer (robocell.view.html);
- :func:`write_view` writes a page to a file; :class:`ViewDisplay` shows it in Jupyter.
"""

from __future__ import annotations

from robocell.view.chain import chain_dict, chain_fk, horizontal_reach
from robocell.view.display import ViewDisplay, write_view
from robocell.view.html import view_fragment, view_page
from robocell.view.scene import cell_scene, pose_at, robot_scene

__all__ = [
    "ViewDisplay",
    "cell_scene",
    "chain_dict",
    "chain_fk",
    "horizontal_reach",
    "pose_at",
    "robot_scene",
    "view_fragment",
    "view_page",
    "write_view",
]
