"""The robotic cell planner (issue 8; spec §9–§11): one cell file in, a verified, timed
cell cycle and a report out.

>>> from robocell.cell import plan_cell
>>> result = plan_cell("examples/cells/two_machine_cell.yaml")
>>> result.timing.cycle_time            # s, periodic regime of the timed Petri net

A cell file with ``robots:`` (several robots linked by transfer positions) gives a
:class:`LinkedResult`: each robot's station planned alone, the whole cell verified and
timed on the joined net.
"""

from robocell.cell.description import Cell, LoadedCell, load_cell, parse_cell
from robocell.cell.linked import (
    LinkedResult,
    LinkedTiming,
    linked_net,
    plan_linked,
    time_linked,
    verify_linked,
)
from robocell.cell.logic import CellNet, Verification, cell_net, custom_cycle, forward_cycle, verify
from robocell.cell.report import render_html, write_report
from robocell.cell.run import CellResult, plan_cell, run_cell
from robocell.cell.scenes import SCENES, Move, Operation, ServiceCycle, service_cycle
from robocell.cell.stations import Station, split_stations
from robocell.cell.timing import SceneResult, Timing, compare_scenes, time_cycle

__all__ = [
    "LinkedResult",
    "LinkedTiming",
    "linked_net",
    "plan_linked",
    "time_linked",
    "verify_linked",
    "Station",
    "split_stations",
    "render_html",
    "write_report",
    "Cell",
    "LoadedCell",
    "load_cell",
    "parse_cell",
    "CellNet",
    "Verification",
    "cell_net",
    "custom_cycle",
    "forward_cycle",
    "verify",
    "CellResult",
    "plan_cell",
    "run_cell",
    "SCENES",
    "Move",
    "Operation",
    "ServiceCycle",
    "service_cycle",
    "SceneResult",
    "Timing",
    "compare_scenes",
    "time_cycle",
]
