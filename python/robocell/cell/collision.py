"""Collision check of planned motions against the cell's obstacle boxes: beyond the
loading-zone rule (textbook §14.4), a planned move must not hit anything.

Obstacles are boxes (``equipment[].obstacles`` in the equipment's frame, ``obstacles`` in
the cell frame; each may have its own ``frame``). A motion is checked on its samples:

- the **tool centre** (the gripper, with the part when loaded) keeps ``robot.clearance``
  from every box, plus half the part's largest size when it carries one;
- the arm's **skeleton** — the straight segments between consecutive joint frame origins
  (FK of every frame) and from the last one to the tool centre, each sampled at four
  points — keeps ``robot.clearance``. The skeleton follows the DH frames, so it cuts the
  corners of offset links: a model of the arm's centre line, not of its surface.

A box is inflated by the clearance (a point within the clearance of a face counts as
inside) and the depth of a point is its distance to the inflated box's surface. The
planner prefers collision-free variants and reports a collision of the chosen one as a
failure with the move, the time, the point and the obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robocell.cell.description import Cell, Equipment, LoadedCell, Obstacle
from robocell.cell.geometry import frame_pose, length_scale
from robocell.robot import Robot

Array = NDArray[np.float64]

#: Samples of each skeleton segment (ends included).
SEGMENT_POINTS = 4
#: At most this many samples of a motion are checked for the skeleton (evenly spread).
SKELETON_SAMPLES = 16


@dataclass(frozen=True)
class Box:
    """An obstacle in SI: ``pose`` cell_from_box (4, 4), corners ``lo``/``hi`` in the box
    frame (m), ``name`` for the messages ("TO1 column", "fence")."""

    name: str
    pose: Array
    lo: Array
    hi: Array

    def depth(self, points: Array, margin: float | Array) -> Array:
        """How far each point (N, 3), cell frame, lies inside the box inflated by ``margin``
        (m, one or one per point): > 0 inside, ≤ 0 outside."""
        local = (points - self.pose[:3, 3]) @ self.pose[:3, :3]
        m = np.asarray(margin, dtype=float).reshape(-1, 1)
        lo, hi = self.lo - m, self.hi + m
        inside = np.minimum(local - lo, hi - local)  # per-axis distance to the nearer face
        return np.asarray(inside.min(axis=1), dtype=float)


@dataclass(frozen=True)
class Collision:
    """The first sample of a motion that comes too close to an obstacle."""

    obstacle: str
    part: str  # "tool" or "arm"
    time: float
    point: Array
    depth: float

    def words(self) -> str:
        xyz = np.round(self.point * 1000, 1).tolist()
        what = "the gripper" if self.part == "tool" else "the arm"
        return (
            f"{what} comes {self.depth * 1000:.1f} mm inside the clearance of {self.obstacle} "
            f"at t = {self.time:.3f} s (point {xyz} mm)"
        )


def _box(name: str, ob: Obstacle, outer: Array, cell: Cell) -> Box:
    ls = length_scale(cell.units)
    inner = frame_pose(ob.frame, cell.units) if ob.frame is not None else np.eye(4)
    return Box(name, outer @ inner, np.asarray(ob.min) * ls, np.asarray(ob.max) * ls)


def equipment_boxes(cell: Cell, equipment: list[Equipment]) -> list[Box]:
    """The obstacle boxes of some equipment of ``cell``, in the cell frame."""
    out = []
    for e in equipment:
        E = frame_pose(e.frame, cell.units)
        for k, ob in enumerate(e.obstacles):
            out.append(_box(f"{e.id} {ob.name or f'obstacle {k + 1}'}", ob, E, cell))
    return out


def cell_boxes(lc: LoadedCell) -> BoxSet:
    """Every obstacle the cell's robot must avoid, in the cell frame."""
    c = lc.cell
    own = [_box(ob.name or f"obstacle {k + 1}", ob, np.eye(4), c) for k, ob in enumerate(c.obstacles)]
    if c.floor is not None:
        top = c.floor * length_scale(c.units)
        own.append(Box("the floor", np.eye(4), np.array([-1e3, -1e3, top - 1e3]), np.array([1e3, 1e3, top])))
    return BoxSet(own + equipment_boxes(c, c.equipment) + list(lc.foreign_boxes))


class BoxSet:
    """Boxes stacked for one vectorised depth pass over all of them."""

    def __init__(self, boxes: list[Box]) -> None:
        self.boxes = boxes
        self.R = np.stack([b.pose[:3, :3] for b in boxes]) if boxes else np.zeros((0, 3, 3))
        self.o = np.stack([b.pose[:3, 3] for b in boxes])[:, None, :] if boxes else np.zeros((0, 1, 3))
        self.lo = np.stack([b.lo for b in boxes])[:, None, :] if boxes else np.zeros((0, 1, 3))
        self.hi = np.stack([b.hi for b in boxes])[:, None, :] if boxes else np.zeros((0, 1, 3))

    def __len__(self) -> int:
        return len(self.boxes)

    def depths(self, points: Array, margin: Array) -> Array:
        """Depth (B, N) of every point (N, 3) inside every box inflated by ``margin`` (N,)."""
        local = (points[None, :, :] - self.o) @ self.R  # (B, N, 3), box frames
        m = margin[None, :, None]
        return np.asarray(np.minimum(local - (self.lo - m), (self.hi + m) - local).min(axis=2), dtype=float)


def first_collision(
    robot: Robot,
    t: Array,
    q: Array,
    tool_xyz: Array,
    boxes: BoxSet,
    clearance: float,
    part_margin: float = 0.0,
    zones: list[tuple[Array, float]] | None = None,
) -> Collision | None:
    """The first sample (tool centre over every sample, skeleton over at most
    :data:`SKELETON_SAMPLES`) closer than the clearance to a box; None when clear.

    ``zones`` are (part point, safe distance) of the stations the motion leaves and
    reaches: within them — the departure and the approach, where the gripper works in
    the equipment's zone — the tool centre only has to stay out of the boxes themselves."""
    if not len(boxes):
        return None
    margin = np.full(len(t), clearance + part_margin)
    for centre, radius in zones or []:
        margin[np.linalg.norm(tool_xyz - centre, axis=1) <= radius * (1 + 1e-9)] = 0.0
    found: list[Collision] = []
    d = boxes.depths(tool_xyz, margin)
    hit = np.argwhere(d > 0)
    if hit.size:
        bi, k = min(hit.tolist(), key=lambda h: h[1])
        found.append(Collision(boxes.boxes[bi].name, "tool", float(t[k]), tool_xyz[k], float(d[bi, k])))
    idx = np.unique(np.linspace(0, len(t) - 1, min(len(t), SKELETON_SAMPLES)).round().astype(int))
    qk = np.ascontiguousarray(q[idx], dtype=np.float64)
    # frame 1 … n and the tool of every sampled configuration, (S, n + 1, 3); the rows
    # are the planner's own joint vectors, so the native call skips the API checks
    frames = np.stack([robot._native.fkine_all(row)[1:, :3, 3] for row in qk])
    chain = np.concatenate([frames, tool_xyz[idx][:, None, :]], axis=1)
    s = np.linspace(0.0, 1.0, SEGMENT_POINTS)[None, None, :, None]
    seg = chain[:, :-1, None, :] + s * (chain[:, 1:, None, :] - chain[:, :-1, None, :])
    P = seg.reshape(-1, 3)
    K = np.repeat(idx, seg.shape[1] * SEGMENT_POINTS)
    d = boxes.depths(P, np.full(len(P), clearance))
    hit = np.argwhere(d > 0)
    if hit.size:
        bi, j = min(hit.tolist(), key=lambda h: (K[h[1]], -d[h[0], h[1]]))
        found.append(Collision(boxes.boxes[bi].name, "arm", float(t[K[j]]), P[j], float(d[bi, j])))
    return min(found, key=lambda c: c.time) if found else None


def points_inside(boxes: BoxSet, named: list[tuple[str, str, Array]]) -> list[tuple[str, str]]:
    """(equipment, message) for each (equipment, point name, point) that lies inside an
    obstacle box (no margin)."""
    out = []
    for eq, label, p in named:
        for b in boxes.boxes:
            if b.depth(p[None, :], 0.0)[0] > 0:
                out.append(
                    (
                        eq,
                        f"the {label} point of {eq} at {np.round(p * 1000, 1).tolist()} mm "
                        f"is inside {b.name}",
                    )
                )
    return out


__all__ = ["Box", "BoxSet", "Collision", "cell_boxes", "equipment_boxes", "first_collision", "points_inside"]
