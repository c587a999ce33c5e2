"""The robotic cell planner (textbook lectures 11–16): one cell file in, a verified, timed
cell cycle and a report out.

>>> from robocell.cell import plan_cell
>>> result = plan_cell("examples/cells/two_machine_cell.yaml")
>>> result.timing.cycle_time            # s, periodic regime of the timed Petri net

A cell file with ``robots:`` (several robots linked by transfer positions) gives a
:class:`LinkedResult`: each robot's station planned alone, the whole cell verified and
timed on the joined net.

``scene: optimal`` (or :func:`optimize_order`) finds the best service order of a layout
by robotic-cell scheduling (:mod:`robocell.cell.schedule`) on travel times planned from
the layout itself.
"""

from robocell.cell import schedule
from robocell.cell.classification import Classification, classify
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
from robocell.cell.service_order import ServiceOrder, TravelTimes, optimize_order, travel_times
from robocell.cell.stations import Station, split_stations
from robocell.cell.timing import SceneResult, Timing, compare_scenes, time_cycle
from robocell.cell.turns import TurnPlan, choose_turns

__all__ = [
    "schedule",
    "Classification",
    "classify",
    "ServiceOrder",
    "TravelTimes",
    "optimize_order",
    "travel_times",
    "TurnPlan",
    "choose_turns",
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
