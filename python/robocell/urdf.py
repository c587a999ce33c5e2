"""URDF import and export for serial chains (issue 2 §2).

``load_urdf(path)`` reads a URDF whose joints form one chain from the root (base) link to
a single leaf (tip) link, with ``revolute``, ``continuous``, ``prismatic`` and ``fixed``
joints, and builds a :class:`robocell.Robot` with ``convention: general`` (units m, rad).

Frames. URDF places the child link frame of a joint at
``parent_link · origin(xyz, rpy) · Motion(axis, q)``, which is exactly the general joint
row of a robot file, so **frame i of the imported robot is the URDF child link frame of
movable joint i**. Fixed joints are merged: those before the first movable joint become
the robot's ``base`` (root link → frame 0), those between two movable joints are folded
into the next joint's origin, those after the last one become the ``tool`` transform.
Inertial data (``<inertial>``: mass, origin, inertia about the COM on the origin's axes)
is re-expressed in the link frame; links attached by fixed joints are lumped into the
moving link they hang on (parallel-axis theorem); links fixed to the root are dropped
(they never move). ``<dynamics damping friction>`` becomes the joint's viscous and Coulomb
friction.

``export_urdf(robot)`` writes any robocell robot as URDF. A URDF joint axis passes
through the child link frame's origin, which a standard-DH frame in general does not (its
origin sits on the *next* axis), so the exported link frame of link i is the frame whose z
axis is joint i's axis, moved by the joint: for modified DH and general robots that is
frame i itself; for standard DH it is frame i−1 · Rz(q_i) (or · Tz(q_i)) and the fixed
part Tz(s) Tx(a) Rx(α) moves into the next joint's origin. Inertial data is transformed
accordingly, ``base`` and ``tool`` become fixed joints (``world`` → ``base_link`` and
last link → ``tool``). Forward kinematics of the tool is preserved exactly.

Not carried by URDF (dropped on export): acceleration limits, motor inertia and gear
ratio, gravity (import assumes −9.81 m/s² along the root link's −z). Errors are
:class:`robocell.errors.ModelError` with ``file``, ``line``, ``column`` and ``path``
(the XML element, e.g. ``robot/joint[@name='j2']``).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.parsers import expat
from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from robocell.errors import ModelError

if TYPE_CHECKING:
    from robocell.robot import Robot

Array = NDArray[np.float64]

SUPPORTED = ("revolute", "continuous", "prismatic", "fixed")
UNSUPPORTED = ("floating", "planar")
STANDARD_GRAVITY = 9.81


# ---- a tiny line-tracking XML tree ------------------------------------------------------
@dataclass
class _Element:
    tag: str
    attrib: dict[str, str]
    line: int
    column: int
    path: str
    children: list[_Element] = field(default_factory=list)

    def find(self, tag: str) -> _Element | None:
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag: str) -> Iterator[_Element]:
        return (c for c in self.children if c.tag == tag)


def _element_path(parent: _Element | None, tag: str, attrib: dict[str, str]) -> str:
    step = f"{tag}[@name='{attrib['name']}']" if "name" in attrib else tag
    return step if parent is None else f"{parent.path}/{step}"


#: Deepest element nesting and most elements of a URDF (docs/limits.md); a real
#: URDF nests 4 levels and has a few hundred elements.
MAX_XML_DEPTH = 128
MAX_XML_ELEMENTS = 1_000_000


class _Refused(Exception):
    """A construct the reader refuses (DTD, entity, limit), raised from expat callbacks."""


def _parse_xml(text: bytes, file: str) -> _Element:
    """Parse XML into `_Element`s that know their line and column (1-based).

    Like the PNML reader, a DOCTYPE (and with it every entity declaration, internal or
    external) is refused: a URDF needs none, and entities are how XML bombs and
    external-entity reads (XXE) get in. Depth and element count are bounded.
    """
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[_Element] = []
    root: list[_Element] = []
    count = [0]

    def refuse(message: str) -> None:
        raise _Refused(parser.CurrentLineNumber, parser.CurrentColumnNumber + 1, message)

    def doctype(*_: object) -> None:
        refuse("a DOCTYPE is not allowed in a URDF (DTDs and entities are refused)")

    def entity(*_: object) -> None:
        refuse("entity declarations are not allowed in a URDF")

    def external(*_: object) -> int:
        refuse("external entities are not allowed in a URDF")
        return 0

    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    parser.ExternalEntityRefHandler = external

    def start(tag: str, attrib: dict[str, str]) -> None:
        count[0] += 1
        if len(stack) >= MAX_XML_DEPTH:
            refuse(f"elements are nested more than {MAX_XML_DEPTH} levels deep; the limit is {MAX_XML_DEPTH}")
        if count[0] > MAX_XML_ELEMENTS:
            refuse(f"more than {MAX_XML_ELEMENTS} elements; the limit is {MAX_XML_ELEMENTS}")
        parent = stack[-1] if stack else None
        el = _Element(
            tag,
            attrib,
            parser.CurrentLineNumber,
            parser.CurrentColumnNumber + 1,
            _element_path(parent, tag, attrib),
        )
        if parent is None:
            root.append(el)
        else:
            parent.children.append(el)
        stack.append(el)

    def end(tag: str) -> None:
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(text, True)
    except _Refused as e:
        line, col, message = e.args
        raise ModelError(f"{file}:{line}:{col}: {message}", file=file, line=line, column=col) from None
    except expat.ExpatError as e:
        msg = expat.ErrorString(e.code)
        col = e.offset + 1
        raise ModelError(
            f"{file}:{e.lineno}:{col}: not well-formed XML: {msg} (line {e.lineno}, column {col}); "
            "a URDF must be one well-formed <robot> document",
            file=file,
            line=e.lineno,
            column=col,
        ) from None
    if not root:
        raise ModelError(f"{file}: no <robot> element", file=file)
    return root[0]


def _error(file: str, el: _Element | None, message: str) -> ModelError:
    if el is None:
        return ModelError(f"{file}: {message}", file=file)
    return ModelError(
        f"{file}:{el.line}:{el.column}: at `{el.path}`: {message}",
        file=file,
        line=el.line,
        column=el.column,
        path=el.path,
    )


# ---- small rigid-body helpers (4x4 homogeneous matrices) --------------------------------
def _rot_x(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def _rot_z(a: float) -> Array:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _pose(r: Array | None = None, p: Any = (0.0, 0.0, 0.0)) -> Array:
    t = np.eye(4)
    if r is not None:
        t[:3, :3] = r
    t[:3, 3] = p
    return t


def _rpy_matrix(rpy: Any) -> Array:
    """URDF/robot-file roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    return _rot_z(y) @ _rot_y(p) @ _rot_x(r)


def _origin(xyz: Any, rpy: Any) -> Array:
    return _pose(_rpy_matrix(rpy), xyz)


def _matrix_rpy(r: Array) -> tuple[float, float, float]:
    """(roll, pitch, yaw) of a rotation, exact to rounding also near pitch = ±90°.

    Yaw and pitch come from the first column; roll is then read from the remaining
    rotation Ry(−p) Rz(−y) R = Rx(roll), so any ill-conditioning of yaw near the singular
    pitch is absorbed by roll and the product stays exact.
    """
    yaw = math.atan2(r[1, 0], r[0, 0]) if math.hypot(r[1, 0], r[0, 0]) > 1e-300 else 0.0
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    m = _rot_y(-pitch) @ _rot_z(-yaw) @ r
    roll = math.atan2(m[2, 1], m[1, 1])
    return roll, pitch, yaw


def _clean(v: float) -> float:
    """Drop rounding noise so written files read well (|v| < 1e-15 → 0)."""
    return 0.0 if abs(v) < 1e-15 else float(v)


def _vec(v: Any) -> list[float]:
    return [_clean(x) for x in v]


def _xyz_rpy(t: Array) -> tuple[list[float], list[float]]:
    return _vec(t[:3, 3]), _vec(_matrix_rpy(t[:3, :3]))


# ---- import -----------------------------------------------------------------------------
@dataclass
class _Joint:
    el: _Element
    name: str
    kind: str
    parent: str
    child: str
    origin: Array
    axis: Array


@dataclass
class _Inertial:
    mass: float = 0.0
    com: Array = field(default_factory=lambda: np.zeros(3))
    inertia: Array = field(default_factory=lambda: np.zeros((3, 3)))  # about COM, link axes

    def moved(self, t: Array) -> _Inertial:
        """The same body seen from a frame in which this link frame is `t`."""
        r = t[:3, :3]
        return _Inertial(self.mass, r @ self.com + t[:3, 3], r @ self.inertia @ r.T)

    def plus(self, other: _Inertial) -> _Inertial:
        """Lump two bodies (both given in the same frame)."""
        m = self.mass + other.mass
        if m == 0.0:
            return _Inertial(0.0, np.zeros(3), self.inertia + other.inertia)
        com = (self.mass * self.com + other.mass * other.com) / m
        total = np.zeros((3, 3))
        for b in (self, other):
            d = b.com - com
            total += b.inertia + b.mass * (d @ d * np.eye(3) - np.outer(d, d))
        return _Inertial(m, com, total)


def _floats(file: str, el: _Element, attr: str, n: int, default: list[float]) -> list[float]:
    text = el.attrib.get(attr)
    if text is None:
        return list(default)
    parts = text.split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise _error(file, el, f'attribute {attr}="{text}" must be {n} finite numbers separated by spaces')
    return values


def _float(file: str, el: _Element, attr: str) -> float | None:
    text = el.attrib.get(attr)
    if text is None:
        return None
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not math.isfinite(v):
        raise _error(file, el, f'attribute {attr}="{text}" must be a finite number')
    return v


def _origin_of(file: str, el: _Element) -> Array:
    o = el.find("origin")
    if o is None:
        return np.eye(4)
    return _origin(_floats(file, o, "xyz", 3, [0.0] * 3), _floats(file, o, "rpy", 3, [0.0] * 3))


def _inertial_of(file: str, link: _Element) -> _Inertial:
    el = link.find("inertial")
    if el is None:
        return _Inertial()
    m_el = el.find("mass")
    mass = _float(file, m_el, "value") if m_el is not None else None
    if mass is None:
        raise _error(file, m_el or el, '<inertial> needs <mass value="…"/> (kg)')
    if mass < 0:
        raise _error(file, m_el, f"mass must be ≥ 0 kg, got {mass}")
    i_el = el.find("inertia")
    inertia = np.zeros((3, 3))
    if i_el is not None:
        v = {k: _float(file, i_el, k) or 0.0 for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        inertia = np.array(
            [[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]]
        )
    # <origin> places the COM frame in the link frame; the inertia is on the COM frame's axes.
    return _Inertial(mass, np.zeros(3), inertia).moved(_origin_of(file, el))


def _read_joint(file: str, el: _Element, links: dict[str, _Element]) -> _Joint:
    name = el.attrib.get("name")
    if name is None:
        raise _error(file, el, "a <joint> needs a name attribute")
    kind = el.attrib.get("type")
    if kind in UNSUPPORTED:
        raise _error(
            file,
            el,
            f"unsupported joint type `{kind}` (joint `{name}`): floating and planar joints are not "
            f"rows of a serial chain; robocell imports {', '.join(SUPPORTED)} joints",
        )
    if kind not in SUPPORTED:
        raise _error(file, el, f"joint `{name}` has type `{kind}`; valid types are {', '.join(SUPPORTED)}")
    mimic = el.find("mimic")
    if mimic is not None and kind != "fixed":
        raise _error(
            file,
            mimic,
            f"joint `{name}` mimics joint `{mimic.attrib.get('joint', '?')}`; coupled (mimic) joints "
            "are not supported: remove <mimic> to import it as an independent joint",
        )
    ends: dict[str, str] = {}
    for end in ("parent", "child"):
        e = el.find(end)
        if e is None or "link" not in e.attrib:
            raise _error(file, e or el, f'joint `{name}` needs <{end} link="…"/>')
        if e.attrib["link"] not in links:
            raise _error(
                file,
                e,
                f"joint `{name}`: {end} link `{e.attrib['link']}` is not defined; "
                f"defined links: {', '.join(sorted(links))}",
            )
        ends[end] = e.attrib["link"]
    axis = np.array([1.0, 0.0, 0.0])
    a_el = el.find("axis")
    if a_el is not None:
        axis = np.array(_floats(file, a_el, "xyz", 3, [1.0, 0.0, 0.0]))
    if kind != "fixed" and np.linalg.norm(axis) < 1e-12:
        raise _error(file, a_el or el, f"joint `{name}`: the axis must be a non-zero vector")
    return _Joint(el, name, kind, ends["parent"], ends["child"], _origin_of(file, el), axis)


def _chain(file: str, robot: _Element, links: dict[str, _Element], joints: list[_Joint]) -> list[_Joint]:
    """The joints from the root link to the single leaf, in order."""
    by_parent: dict[str, _Joint] = {}
    by_child: dict[str, _Joint] = {}
    for j in joints:
        if j.parent in by_parent:
            first = by_parent[j.parent]
            raise _error(
                file,
                j.el,
                f"not a serial chain: link `{j.parent}` has two child joints, `{first.name}` "
                f"(line {first.el.line}) and `{j.name}`; robocell imports serial chains only",
            )
        if j.child in by_child:
            first = by_child[j.child]
            raise _error(
                file,
                j.el,
                f"not a tree: link `{j.child}` is the child of two joints, `{first.name}` "
                f"(line {first.el.line}) and `{j.name}`",
            )
        by_parent[j.parent] = j
        by_child[j.child] = j
    roots = [n for n in links if n not in by_child]
    if not roots:
        # Every link has a parent: follow parents from any link until one repeats.
        start = next(iter(links))
        seen = [start]
        while True:
            p = by_child[seen[-1]].parent
            if p in seen:
                cycle = seen[seen.index(p) :] + [p]
                break
            seen.append(p)
        raise _error(
            file,
            None,
            "the joints form a cycle ("
            + " → ".join(reversed(cycle))
            + "), so there is no root (base) link; a URDF must be a tree",
        )
    if len(roots) > 1:
        lines = ", ".join(f"`{r}` (line {links[r].line})" for r in roots)
        raise _error(
            file,
            robot,
            f"not one chain: links {lines} all have no parent joint; connect them to one base link",
        )
    chain: list[_Joint] = []
    link = roots[0]
    visited = {link}
    while link in by_parent:
        j = by_parent[link]
        chain.append(j)
        link = j.child
        if link in visited:  # pragma: no cover - excluded by the single-root check
            raise _error(file, j.el, "the joints form a cycle")
        visited.add(link)
    return chain


def _limits(file: str, j: _Joint) -> dict[str, Any]:
    row: dict[str, Any] = {}
    lim = j.el.find("limit")
    if lim is None:
        if j.kind in ("revolute", "prismatic"):
            raise _error(
                file,
                j.el,
                f"joint `{j.name}` is {j.kind} but has no <limit>; URDF requires "
                '<limit lower="…" upper="…" effort="…" velocity="…"/> '
                '(use type="continuous" for an unlimited revolute joint)',
            )
        return row
    if j.kind != "continuous":
        lo = _float(file, lim, "lower") or 0.0
        hi = _float(file, lim, "upper") or 0.0
        if lo > hi:
            raise _error(file, lim, f"joint `{j.name}`: lower {lo} > upper {hi}; write lower ≤ upper")
        row["limits"] = [lo, hi]
    # URDF requires effort and velocity; 0 (or absent) is read as "not given".
    for attr, key in (("velocity", "velocity_limit"), ("effort", "effort_limit")):
        v = _float(file, lim, attr)
        if v is not None and v > 0:
            row[key] = v
    return row


def _friction(file: str, j: _Joint) -> dict[str, float] | None:
    d = j.el.find("dynamics")
    if d is None:
        return None
    damping = _float(file, d, "damping") or 0.0
    coulomb = _float(file, d, "friction") or 0.0
    if damping < 0 or coulomb < 0:
        raise _error(file, d, "damping and friction must be ≥ 0")
    if damping == 0 and coulomb == 0:
        return None
    return {"viscous": damping, "coulomb": coulomb}


def _link_dict(b: _Inertial) -> dict[str, Any]:
    i = b.inertia
    return {
        "mass": float(b.mass),
        "com": _vec(b.com),
        "inertia": _vec([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[1, 2], i[0, 2]]),
    }


def urdf_to_dict(text: bytes | str, file: str = "<urdf>") -> tuple[dict[str, Any], list[_Element]]:
    """Convert URDF text to a robot-file dict (``convention: general``, m, rad).

    Also returns, per row of ``joints``, the URDF <joint> element it came from (for
    pointing messages at lines).
    """
    data = text.encode() if isinstance(text, str) else text
    robot = _parse_xml(data, file)
    if robot.tag != "robot":
        raise _error(file, robot, f"the root element is <{robot.tag}>; a URDF has one <robot> element")
    if any(":" in c.tag for c in robot.children):
        xacro = next(c for c in robot.children if ":" in c.tag)
        raise _error(
            file,
            xacro,
            f"<{xacro.tag}> is not URDF (a xacro macro?); expand it first (`xacro file.urdf.xacro`)",
        )
    links: dict[str, _Element] = {}
    for el in robot.findall("link"):
        name = el.attrib.get("name")
        if name is None:
            raise _error(file, el, "a <link> needs a name attribute")
        if name in links:
            raise _error(file, el, f"link `{name}` is defined twice (first at line {links[name].line})")
        links[name] = el
    if not links:
        raise _error(file, robot, "no <link> elements")
    joints = [_read_joint(file, el, links) for el in robot.findall("joint")]
    chain = _chain(file, robot, links, joints)
    movable = [j for j in chain if j.kind != "fixed"]
    if not movable:
        raise _error(file, robot, "the chain has no movable (revolute, continuous or prismatic) joint")

    rows: list[dict[str, Any]] = []
    elements: list[_Element] = []
    pending = np.eye(4)  # fixed transforms since the last moving link frame
    base: Array | None = None
    body = _Inertial()  # lumped inertia of the current moving link, in its frame
    for j in chain:
        if j.kind == "fixed":
            pending = pending @ j.origin
            if rows:
                body = body.plus(_inertial_of(file, links[j.child]).moved(pending))
            continue
        if not rows:
            base, pending = pending, np.eye(4)
        else:
            rows[-1]["link"] = _link_dict(body)
        xyz, rpy = _xyz_rpy(pending @ j.origin)
        row: dict[str, Any] = {
            "name": j.name,
            "type": "prismatic" if j.kind == "prismatic" else "revolute",
            "xyz": xyz,
            "rpy": rpy,
            "axis": _vec(j.axis / np.linalg.norm(j.axis)),
        }
        row.update(_limits(file, j))
        friction = _friction(file, j)
        if friction:
            row["friction"] = friction
        rows.append(row)
        elements.append(j.el)
        pending = np.eye(4)
        body = _inertial_of(file, links[j.child])
    rows[-1]["link"] = _link_dict(body)

    assert base is not None
    gravity = base[:3, :3].T @ np.array([0.0, 0.0, -STANDARD_GRAVITY])
    d: dict[str, Any] = {
        "name": robot.attrib.get("name", Path(file).stem),
        "description": f"imported from URDF {Path(file).name}: {chain[0].parent} → {chain[-1].child}",
        "source": Path(file).name,
        "convention": "general",
        "units": {"length": "m", "angle": "rad"},
        "gravity": _vec(gravity),
        "joints": rows,
    }
    if not np.allclose(base, np.eye(4), rtol=0, atol=0):
        xyz, rpy = _xyz_rpy(base)
        d["base"] = {"xyz": xyz, "rpy": rpy}
    if not np.allclose(pending, np.eye(4), rtol=0, atol=0):
        xyz, rpy = _xyz_rpy(pending)
        d["tool"] = {"xyz": xyz, "rpy": rpy}
    return d, elements


def load_urdf(path: str | PathLike[str]) -> Robot:
    """Load a serial-chain URDF as a :class:`robocell.Robot` (``convention: general``).

    Frame i of the robot is the URDF child link frame of the i-th movable joint; see the
    module docstring for how fixed joints, inertias and limits are carried over.
    Raises :class:`ModelError` naming file, line and element.
    """
    from robocell._reader import max_file_bytes
    from robocell.robot import Robot

    p = Path(path)
    limit = max_file_bytes()
    try:
        with p.open("rb") as f:
            data = f.read(limit + 1)
    except OSError as e:
        raise ModelError(f"{p}: cannot read: {e.strerror}", file=str(p)) from None
    if len(data) > limit:
        raise ModelError(
            f"{p}: the URDF is larger than the limit of {limit} bytes (ROBOCELL_MAX_FILE_BYTES)", file=str(p)
        )
    d, elements = urdf_to_dict(data, str(p))
    try:
        return Robot.from_dict(d, name=str(p))
    except ModelError as e:
        # A value the robot model rejects (e.g. an unrealisable inertia): point at the joint.
        where = e.path or ""
        if where.startswith("joints["):
            idx = int(where[len("joints[") : where.index("]")])
            el = elements[idx]
            k = e.message.find("`: ")
            detail = e.message[k + 3 :] if k >= 0 else e.message
            raise _error(str(p), el, f"{where.split('.', 1)[-1]}: {detail}") from None
        raise


# ---- export -----------------------------------------------------------------------------
_LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_ANGLE = {"rad": 1.0, "deg": math.pi / 180.0}


def _trans(x: float, y: float, z: float) -> Array:
    return _pose(None, (x, y, z))


def _rx(a: float) -> Array:
    return _pose(_rot_x(a))


def _rz(a: float) -> Array:
    return _pose(_rot_z(a))


@dataclass
class _Row:
    """Joint i as frame_{i−1} · before · Motion(axis, q + offset) · after (SI)."""

    before: Array
    axis: Array
    after: Array


def _joint_rows(robot: Robot) -> list[_Row]:
    """Each joint of a robot in the `_Row` form, from its description (mirrors the core)."""
    d = robot.to_dict()
    conv = robot.convention
    rows: list[_Row] = []
    if conv == "general":
        units = d.get("units", {})
        lu = _LENGTH[units.get("length", "m")]
        au = _ANGLE[units.get("angle", "rad")]
        for r in d["joints"]:
            xyz = [v * lu for v in r.get("xyz", [0.0, 0.0, 0.0])]
            rpy = [v * au for v in r.get("rpy", [0.0, 0.0, 0.0])]
            axis = np.array(r.get("axis", [0.0, 0.0, 1.0]), dtype=float)
            rows.append(_Row(_origin(xyz, rpy), axis / np.linalg.norm(axis), np.eye(4)))
        return rows
    z = np.array([0.0, 0.0, 1.0])
    for (theta, s, a, alpha), prismatic in zip(robot._native.dh_rows(), robot.prismatic, strict=True):
        if conv == "standard":
            after = (_rz(theta) if prismatic else _trans(0, 0, s)) @ _trans(a, 0, 0) @ _rx(alpha)
            rows.append(_Row(np.eye(4), z, after))
        else:
            # Modified DH: the fixed Rz(θ) or Tz(s) commutes with the motion about/along z,
            # so it joins the origin and URDF link i is frame i itself.
            fixed = _rz(theta) if prismatic else _trans(0, 0, s)
            rows.append(_Row(_rx(alpha) @ _trans(a, 0, 0) @ fixed, z, np.eye(4)))
    return rows


def _motion(axis: Array, v: float, prismatic: bool) -> Array:
    if prismatic:
        return _pose(None, axis * v)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return _pose(np.eye(3) + math.sin(v) * k + (1 - math.cos(v)) * (k @ k))


def _num(v: float) -> str:
    return repr(_clean(v))


def _origin_xml(t: Array) -> str:
    xyz, rpy = _xyz_rpy(t)
    return f'<origin xyz="{" ".join(map(_num, xyz))}" rpy="{" ".join(map(_num, rpy))}"/>'


def _inertial_xml(mass: float, com: Array, inertia: Array, indent: str) -> list[str]:
    i = inertia
    return [
        f"{indent}<inertial>",
        f'{indent}  <origin xyz="{" ".join(map(_num, com))}" rpy="0 0 0"/>',
        f'{indent}  <mass value="{_num(mass)}"/>',
        f'{indent}  <inertia ixx="{_num(i[0, 0])}" ixy="{_num(i[0, 1])}" ixz="{_num(i[0, 2])}" '
        f'iyy="{_num(i[1, 1])}" iyz="{_num(i[1, 2])}" izz="{_num(i[2, 2])}"/>',
        f"{indent}</inertial>",
    ]


def _link_inertials(robot: Robot) -> list[tuple[float, Array, Array] | None]:
    """(mass, com m, inertia about COM kg·m²) per link in its own frame i, from the file."""
    d = robot.to_dict()
    lu = _LENGTH[d.get("units", {}).get("length", "m")]
    out: list[tuple[float, Array, Array] | None] = []
    for r in d["joints"]:
        link = r.get("link")
        if not link:
            out.append(None)
            continue
        inertia = np.zeros((3, 3))
        raw = link.get("inertia")
        if raw is not None:
            a = np.asarray(raw, dtype=float)
            if a.shape == (3, 3):
                inertia = a
            else:
                ixx, iyy, izz, ixy, iyz, ixz = a
                inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        out.append(
            (float(link.get("mass", 0.0)), np.asarray(link.get("com", [0, 0, 0]), float) * lu, inertia)
        )
    return out


def _comment(text: str) -> str:
    """Text safe inside an XML comment: no `--` and no trailing `-` (XML 1.0 §2.5)."""
    out = "".join(c for c in text if c >= " " or c == "\t")
    while "--" in out:
        out = out.replace("--", "- -")
    return out + " " if out.endswith("-") else out


def export_urdf(robot: Robot) -> str:
    """The robot as URDF XML text (SI units).

    Links ``base_link``, ``link1`` … ``link<n>`` and ``tool``; joints keep the robot's
    joint names; ``base`` becomes a fixed joint from ``world`` (only when it is not the
    identity) and the tool a fixed joint ``tool_joint``. ``load_urdf(export)`` has the
    same tool forward kinematics for every q. Link frames are those described in the
    module docstring. Raises :class:`ModelError` for a prismatic joint without limits
    (URDF requires them).
    """
    rows = _joint_rows(robot)
    n = robot.n
    qlim = robot.qlim
    offsets = robot._native.offsets
    dl = robot._native.drive_limits
    friction = [r.get("friction") for r in robot.to_dict()["joints"]]
    inertials = _link_inertials(robot)
    names = robot.joint_names
    links = ["base_link"] + [f"link{i + 1}" for i in range(n)]

    out = ['<?xml version="1.0"?>']
    out.append(
        f"<!-- {_comment(robot.name)}: exported by robocell from a {robot.convention} robot description. -->"
    )
    out.append("<!-- Units m, rad, kg. Link i frame: joint i's axis is its z axis (URDF needs the axis -->")
    out.append(
        "<!-- through the child link origin); acceleration limits, motors and gravity are not in URDF. -->"
    )
    out.append(f"<robot name={quoteattr(robot.name)}>")
    base = robot.base
    if not np.array_equal(base, np.eye(4)):
        out.append('  <link name="world"/>')
        out.append('  <joint name="base_joint" type="fixed">')
        out.append('    <parent link="world"/>')
        out.append('    <child link="base_link"/>')
        out.append(f"    {_origin_xml(base)}")
        out.append("  </joint>")
    out.append('  <link name="base_link"/>')
    prev_after = np.eye(4)
    for i, row in enumerate(rows):
        prismatic = robot.prismatic[i]
        origin = prev_after @ row.before @ _motion(row.axis, offsets[i], prismatic)
        lo, hi = qlim[i]
        finite = math.isfinite(lo) and math.isfinite(hi)
        if prismatic and not finite:
            raise ModelError(
                f"{robot.name}: joint `{names[i]}` is prismatic without limits; "
                "URDF requires <limit lower upper>"
            )
        kind = "prismatic" if prismatic else ("revolute" if finite else "continuous")
        # Link i: the frame after the motion; the table's frame i is this · after.
        out.append(f"  <link name={quoteattr(links[i + 1])}>")
        body = inertials[i]
        if body is not None:
            mass, com, inertia = body
            r = row.after[:3, :3]
            out += _inertial_xml(mass, row.after[:3, :3] @ com + row.after[:3, 3], r @ inertia @ r.T, "    ")
        out.append("  </link>")
        out.append(f'  <joint name={quoteattr(names[i])} type="{kind}">')
        out.append(f"    <parent link={quoteattr(links[i])}/>")
        out.append(f"    <child link={quoteattr(links[i + 1])}/>")
        out.append(f"    {_origin_xml(origin)}")
        out.append(f'    <axis xyz="{" ".join(map(_num, row.axis))}"/>')
        vel, _acc, eff = dl[i]
        attrs = f'lower="{_num(lo)}" upper="{_num(hi)}" ' if finite else ""
        effort = _num(eff) if math.isfinite(eff) else "0"
        velocity = _num(vel) if math.isfinite(vel) else "0"
        attrs += f'effort="{effort}" velocity="{velocity}"'
        out.append(f"    <limit {attrs}/>")
        f = friction[i]
        if f:
            out.append(
                f'    <dynamics damping="{_num(f.get("viscous", 0.0))}" '
                f'friction="{_num(f.get("coulomb", 0.0))}"/>'
            )
        out.append("  </joint>")
        prev_after = row.after
    out.append('  <link name="tool"/>')
    out.append('  <joint name="tool_joint" type="fixed">')
    out.append(f"    <parent link={quoteattr(links[-1])}/>")
    out.append('    <child link="tool"/>')
    out.append(f"    {_origin_xml(prev_after @ robot.tool)}")
    out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


__all__ = ["load_urdf", "export_urdf", "urdf_to_dict"]


from robocell._boundary import guard  # noqa: E402

guard(globals(), ["load_urdf", "export_urdf", "urdf_to_dict"])
