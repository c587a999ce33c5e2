"""URDF import: the chain between two links of a URDF as a robot-file description.

Frames. URDF places the child link frame of a joint at
``parent_link · origin(xyz, rpy) · Motion(axis, q)``, which is exactly the general joint
row of a robot file, so **frame i of the imported robot is the URDF child link frame of
the i-th movable joint of the chain**. Fixed joints of the chain are folded into the
transforms: those before the first movable joint (and the joints from the URDF's root
down to ``base``, held at q = 0) become the robot's ``base`` (root link → frame 0),
those between two movable joints the next joint's origin, those after the last one the
``tool`` transform (frame n → ``tip``).

Mass. Every link the chain's movable joints carry is lumped into the moving link it is
rigidly attached to — the chain's own links after fixed joints and every subtree hanging
off the chain, with its joints held at q = 0 (flanges, tool frames, covers, a gripper
and its fingers) — exactly, by the parallel-axis theorem
(:mod:`robocell.urdf.inertial`). Links before the first movable joint never move and
are dropped. ``<dynamics damping friction>`` becomes the joint's viscous and Coulomb
friction; gravity is −9.81 m/s² along the root link's −z (URDF has none).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robocell.urdf.inertial import INERTIA_CHECKS, Inertial, read_inertial
from robocell.urdf.located_xml import Element, error, parse_xml
from robocell.urdf.numbers import float_attr
from robocell.urdf.rigid import Array, vec, xyz_rpy
from robocell.urdf.tree import NOTE_NAMES, Chain, Joint, Tree, choose_chain, read_tree

STANDARD_GRAVITY = 9.81


@dataclass
class Imported:
    """A URDF chain as a robot-file description, with the URDF element of each row and
    the notes (held joints, inertia warnings) the import made."""

    description: dict[str, Any]
    elements: list[Element]
    notes: list[str] = field(default_factory=list)
    inertia_notes: list[str] = field(default_factory=list)
    #: Per URDF link of the chain's tree: the robot frame k (0 … n) it moves with and its
    #: pose in that frame, joints off the chain held at q = 0 (for drawing its visuals).
    link_frames: dict[str, tuple[int, Array]] = field(default_factory=dict)


def _limits(file: str, j: Joint) -> dict[str, Any]:
    row: dict[str, Any] = {}
    lim = j.el.find("limit")
    if lim is None:
        if j.kind in ("revolute", "prismatic"):
            raise error(
                file,
                j.el,
                f"joint `{j.name}` is {j.kind} but has no <limit>; URDF requires "
                '<limit lower="…" upper="…" effort="…" velocity="…"/> '
                '(use type="continuous" for an unlimited revolute joint)',
            )
        return row
    if j.kind != "continuous":
        lo = float_attr(file, lim, "lower") or 0.0
        hi = float_attr(file, lim, "upper") or 0.0
        if lo > hi:
            raise error(file, lim, f"joint `{j.name}`: lower {lo} > upper {hi}; write lower ≤ upper")
        row["limits"] = [lo, hi]
    # URDF requires effort and velocity; 0 (or absent) is read as "not given".
    for attr, key in (("velocity", "velocity_limit"), ("effort", "effort_limit")):
        v = float_attr(file, lim, attr)
        if v is not None and v > 0:
            row[key] = v
    return row


def _friction(file: str, j: Joint) -> dict[str, float] | None:
    d = j.el.find("dynamics")
    if d is None:
        return None
    damping = float_attr(file, d, "damping") or 0.0
    coulomb = float_attr(file, d, "friction") or 0.0
    if damping < 0 or coulomb < 0:
        raise error(file, d, "damping and friction must be ≥ 0")
    if damping == 0 and coulomb == 0:
        return None
    return {"viscous": damping, "coulomb": coulomb}


def _link_dict(b: Inertial) -> dict[str, Any]:
    i = b.inertia
    return {
        "mass": float(b.mass),
        "com": vec(b.com),
        "inertia": vec([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[1, 2], i[0, 2]]),
    }


class _Bodies:
    """Reads and lumps link inertials, collecting the inertia notes and the joints held."""

    def __init__(self, tree: Tree, chain: Chain, check: str) -> None:
        self.tree, self.check = tree, check
        self.on_chain = {j.name for j in chain.joints}
        self.inertia_notes: list[str] = []
        #: chain link → the movable joints held at q = 0 in the subtrees hanging off it
        self.held: dict[str, list[Joint]] = {}
        #: link → (robot frame, pose in that frame) of every link read
        self.frames: dict[str, tuple[int, Array]] = {}

    def link(self, name: str) -> Inertial:
        body, note = read_inertial(self.tree.file, self.tree.links[name], self.check)
        if note:
            self.inertia_notes.append(note)
        return body

    def rigid(self, name: str, frame: int, pose: Array) -> Inertial:
        """Link ``name`` of the chain and every subtree hanging off it (joints held at
        q = 0), in ``name``'s frame; ``name`` sits at ``pose`` in robot frame ``frame``."""
        body = self.link(name)
        self.frames[name] = (frame, pose)
        for side in self.tree.children.get(name, []):
            if side.name in self.on_chain:
                continue
            for j, t in [(side, side.origin), *self.tree.below(side.child)]:
                if j is not side:
                    t = side.origin @ t
                if j.kind != "fixed":
                    self.held.setdefault(name, []).append(j)
                self.frames[j.child] = (frame, pose @ t)
                body = body.plus(self.link(j.child).moved(t))
        return body


def _listing(joints: list[Joint]) -> str:
    names = [j.label() for j in joints]
    more = f" … and {len(names) - NOTE_NAMES} more" if len(names) > NOTE_NAMES else ""
    return ", ".join(names[:NOTE_NAMES]) + more


def _held_notes(tree: Tree, chain: Chain, bodies: _Bodies, moving: dict[str, int]) -> list[str]:
    """One note per chain link whose side subtrees hold movable joints (lumped at q = 0),
    and one for the movable joints that do not move with the chain at all (above
    ``base``, hanging off frame 0, elsewhere in the tree)."""
    notes: list[str] = []
    lumped: set[str] = set()
    for link, joints in bodies.held.items():
        if moving.get(link, 0) == 0:
            continue
        lumped.update(j.name for j in joints)
        notes.append(
            f"{tree.file}: {len(joints)} movable joint(s) off the chain at link `{link}` are held at "
            f"q = 0 (dropped; their links' mass is lumped into robot link {moving[link]}): {_listing(joints)}"
        )
    on_chain = {j.name for j in chain.joints}
    rest = [j for j in tree.joints if j.kind != "fixed" and j.name not in on_chain and j.name not in lumped]
    if rest:
        notes.append(
            f"{tree.file}: {len(rest)} movable joint(s) are not part of the chain `{chain.base}` → "
            f"`{chain.tip}` and do not move with it (dropped with their links): {_listing(rest)}"
        )
    return notes


def _rows(
    file: str, chain: Chain, bodies: _Bodies
) -> tuple[list[dict[str, Any]], list[Element], Array, Array, dict[str, int]]:
    """The general rows, their joint elements, base and tool poses, and the robot link
    each chain link belongs to (0 = fixed to frame 0)."""
    rows: list[dict[str, Any]] = []
    elements: list[Element] = []
    above = np.eye(4)
    for j in chain.above:
        above = above @ j.origin
    pending = np.eye(4)  # fixed transforms since the last moving link frame
    base: Array | None = None
    body = Inertial()
    moving = {chain.base: 0}
    for j in chain.joints:
        if j.kind == "fixed":
            pending = pending @ j.origin
            moving[j.child] = len(rows)
            if rows:
                body = body.plus(bodies.rigid(j.child, len(rows), pending).moved(pending))
            continue
        if not rows:
            base, pending = above @ pending, np.eye(4)
        else:
            rows[-1]["link"] = _link_dict(body)
        xyz, rpy = xyz_rpy(pending @ j.origin)
        row: dict[str, Any] = {
            "name": j.name,
            "type": "prismatic" if j.kind == "prismatic" else "revolute",
            "xyz": xyz,
            "rpy": rpy,
            "axis": vec(j.axis / np.linalg.norm(j.axis)),
        }
        row.update(_limits(file, j))
        friction = _friction(file, j)
        if friction:
            row["friction"] = friction
        rows.append(row)
        elements.append(j.el)
        pending = np.eye(4)
        moving[j.child] = len(rows)
        body = bodies.rigid(j.child, len(rows), np.eye(4))
    rows[-1]["link"] = _link_dict(body)
    assert base is not None  # choose_chain refuses a chain without a movable joint
    return rows, elements, base, pending, moving


def import_urdf(
    text: bytes | str,
    file: str = "<urdf>",
    tip: str | None = None,
    base: str | None = None,
    inertia_check: str = "warn",
) -> Imported:
    """The chain ``base`` → ``tip`` of URDF text as a robot-file description (module
    docstring; :mod:`robocell.urdf.tree` for the choice of chain)."""
    if inertia_check not in INERTIA_CHECKS:
        raise error(file, None, f'inertia_check="{inertia_check}" is not one of "warn", "strict"')
    data = text.encode() if isinstance(text, str) else text
    robot = parse_xml(data, file)
    if robot.tag != "robot":
        raise error(file, robot, f"the root element is <{robot.tag}>; a URDF has one <robot> element")
    if any(":" in c.tag for c in robot.children):
        macro = next(c for c in robot.children if ":" in c.tag)
        raise error(
            file,
            macro,
            f"<{macro.tag}> is not URDF (a xacro macro?); name the file .xacro to have it expanded "
            "(needs the `xacro` package), or expand it first (`xacro file.urdf.xacro > file.urdf`)",
        )
    tree = read_tree(file, robot)
    chain = choose_chain(tree, tip=tip, base=base)
    bodies = _Bodies(tree, chain, inertia_check)
    rows, elements, base_pose, tool_pose, moving = _rows(file, chain, bodies)
    gravity = base_pose[:3, :3].T @ np.array([0.0, 0.0, -STANDARD_GRAVITY])
    d: dict[str, Any] = {
        "name": robot.attrib.get("name", Path(file).stem),
        "description": f"imported from URDF {Path(file).name}: {chain.base} → {chain.tip}",
        "source": Path(file).name,
        "convention": "general",
        "units": {"length": "m", "angle": "rad"},
        "gravity": vec(gravity),
        "joints": rows,
    }
    if not np.array_equal(base_pose, np.eye(4)):
        xyz, rpy = xyz_rpy(base_pose)
        d["base"] = {"xyz": xyz, "rpy": rpy}
    if not np.array_equal(tool_pose, np.eye(4)):
        xyz, rpy = xyz_rpy(tool_pose)
        d["tool"] = {"xyz": xyz, "rpy": rpy}
    notes = [f"{file}: {n}" for n in chain.notes] + _held_notes(tree, chain, bodies, moving)
    return Imported(d, elements, notes, bodies.inertia_notes, _link_frames(tree, chain, bodies, base_pose))


def _link_frames(tree: Tree, chain: Chain, bodies: _Bodies, base: Array) -> dict[str, tuple[int, Array]]:
    """Every link of the chain's tree with its robot frame and pose there: the links the
    chain moves as lumped, the others on frame 0 where they sit with every joint at 0."""
    root = chain.above[0].parent if chain.above else chain.base
    to_frame0 = np.linalg.inv(base).astype(np.float64)
    out = {root: (0, to_frame0)}
    out.update({j.child: (0, to_frame0 @ t) for j, t in tree.below(root)})
    out.update(bodies.frames)
    return out
