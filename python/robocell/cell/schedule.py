"""The scheduling core under the cell package's name: ``robocell.cell.schedule`` is
:mod:`robocell.schedule` (its home: it knows no robot or geometry and is usable on its
own). The cell planner hands it the cell's travel times (robocell.cell.service_order)."""

from robocell.schedule import *  # noqa: F403 — the same public API, one implementation
from robocell.schedule import __all__  # noqa: F401
