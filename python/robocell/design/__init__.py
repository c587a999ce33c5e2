"""Layout design search (docs/design.md): what the cell file's ``design:`` block lets
vary — the robot base and model (each robot's, by its id, in a cell with several robots),
the equipment's places and orientations, the scene — searched for the shortest verified
cycle with a Pareto front over secondary criteria, in-process or on Dask.

>>> from robocell.design import design_search
>>> r = design_search("examples/design/two_machine_design.yaml", budget=40)
>>> r.best.cycle_time, r.as_written.cycle_time, r.improvement
"""

from __future__ import annotations

from typing import Any

__all__ = ["Design", "DesignResult", "Evaluation", "design_search", "write_design"]


def __getattr__(name: str) -> Any:
    # Lazy: robocell.cell.description imports robocell.design.space, and the search
    # imports the cell planner.
    if name == "Design":
        from robocell.design.space import Design

        return Design
    if name in ("DesignResult", "design_search"):
        from robocell.design import search

        return getattr(search, name)
    if name == "Evaluation":
        from robocell.design.objective import Evaluation

        return Evaluation
    if name == "write_design":
        from robocell.design.report import write_design

        return write_design
    raise AttributeError(name)
