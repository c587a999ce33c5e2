"""The arm as a 3-D stick figure with its link frames (textbook figs. 4.9/5.2).

Each link is drawn as the path the DH parameters describe between consecutive frame
origins: for standard DH first along z_{i−1} by s_i, then along x_i by a_i; for modified
DH first along x_{i−1} by a_{i−1}, then along z_i by s_i (general joints: along z_{i−1},
then straight on). Every frame i = 0 … n gets its x, y, z axes (red, green, blue) with
labels ``x0, y0, z0 …``; frames whose origins coincide get successively longer axes so
each stays visible. The tool frame is drawn with labels ``xt, yt, zt`` when the robot has
a tool transform. Lengths are in metres, in the world frame (the robot's ``base`` applied).
"""

from __future__ import annotations

import math
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robocell.errors import InputError

if TYPE_CHECKING:
    from robocell.robot import Robot

Array = NDArray[np.float64]

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")
LINK_COLOUR = "0.25"


def _q_text(robot: Robot, q: Array) -> str:
    parts = []
    for v, prismatic in zip(q, robot.prismatic, strict=True):
        parts.append(f"{v:.4g} m" if prismatic else f"{math.degrees(v):.4g}°")
    return "q = (" + ", ".join(parts) + ")"


def _link_path(convention: str, a: Array, b: Array) -> list[Array]:
    """Points from frame a's origin to frame b's along the DH segments (4x4 world frames)."""
    o0, o1 = a[:3, 3], b[:3, 3]
    d = o1 - o0
    if convention == "modified":
        z = b[:3, 2]
        elbow = o1 - (d @ z) * z
    else:
        z = a[:3, 2]
        elbow = o0 + (d @ z) * z
    if min(np.linalg.norm(elbow - o0), np.linalg.norm(o1 - elbow)) < 1e-9:
        return [o0, o1]
    return [o0, elbow, o1]


def plot_robot(
    robot: Robot,
    q: ArrayLike | None = None,
    ax: Any = None,
    out: str | PathLike[str] | None = None,
) -> Any:
    """Draw ``robot`` at joint values ``q`` (rad / m, shape (n,); default zeros).

    ``ax``: an existing 3-D Axes to draw into; otherwise a new figure is made (without
    pyplot, so no display is needed, when ``out`` is given). ``out``: save the figure
    there (``.svg``, ``.png``, ``.pdf`` …; SVG keeps the labels as text). Returns the Axes.
    """
    qv = np.zeros(robot.n) if q is None else np.asarray(q, dtype=float)
    if qv.shape != (robot.n,):
        raise InputError(f"q must have shape ({robot.n},), got {qv.shape}")
    frames = robot.fkine_all(qv)
    tool = robot.fkine(qv)
    has_tool = not np.allclose(robot.tool, np.eye(4), atol=1e-12)

    if ax is None:
        if out is not None:
            from matplotlib.figure import Figure

            fig = Figure(figsize=(7, 7))
        else:
            import matplotlib.pyplot as plt

            fig = plt.figure(figsize=(7, 7))
        ax = fig.add_subplot(projection="3d")

    # Everything that is drawn, to size the axes arrows and the view box.
    points = [frames[0][:3, 3], tool[:3, 3], np.zeros(3)]
    paths = [_link_path(robot.convention, frames[i], frames[i + 1]) for i in range(robot.n)]
    if has_tool:
        paths.append([frames[-1][:3, 3], tool[:3, 3]])
    for p in paths:
        points.extend(p)
    pts = np.array(points)
    extent = float(np.max(np.ptp(pts, axis=0))) if len(pts) > 1 else 0.0
    length = 0.12 * extent if extent > 0 else 0.1

    base_origin = frames[0][:3, 3]
    if np.linalg.norm(base_origin) > 1e-12:
        ax.plot(*zip(np.zeros(3), base_origin, strict=True), color="0.6", linestyle="--", linewidth=1.5)
    for p in paths:
        ax.plot(*np.array(p).T, color=LINK_COLOUR, linewidth=3.0, solid_capstyle="round")
    origins = np.array([f[:3, 3] for f in frames])
    ax.scatter(*origins.T, color="black", s=18, depthshade=False)

    drawn: list[Array] = []
    labelled = [(str(i), f) for i, f in enumerate(frames)]
    if has_tool:
        labelled.append(("t", tool))
    tips = []
    for tag, f in labelled:
        o = f[:3, 3]
        k = sum(1 for d in drawn if np.linalg.norm(d - o) < 1e-6 * max(extent, 1.0))
        drawn.append(o)
        s = length * (1.0 + 0.35 * k)
        for j, (name, colour) in enumerate(zip("xyz", AXIS_COLOURS, strict=True)):
            tip = o + s * f[:3, j]
            tips.append(tip)
            ax.plot(*zip(o, tip, strict=True), color=colour, linewidth=1.5)
            ax.text(*(o + 1.12 * s * f[:3, j]), f"{name}{tag}", color=colour, fontsize=9)

    # Equal aspect: a cube around everything drawn.
    allp = np.vstack([pts, np.array(tips)])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    centre, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2, 1e-3) * 1.05
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x, m")
    ax.set_ylabel("y, m")
    ax.set_zlabel("z, m")
    ax.set_title(f"{robot.name}: {robot.scheme}, {robot.convention} DH\n{_q_text(robot, qv)}")

    if out is not None:
        import matplotlib

        path = Path(out)
        with matplotlib.rc_context({"svg.fonttype": "none"}):
            ax.figure.savefig(path, bbox_inches="tight")
    return ax


__all__ = ["plot_robot"]
