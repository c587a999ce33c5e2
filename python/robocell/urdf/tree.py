"""The kinematic tree of a URDF and the serial chain taken from it.

A URDF (ROS ``urdf`` XML) is a tree: links, and joints each joining a ``<parent>`` link
to a ``<child>`` link, every link the child of at most one joint, one root. robocell
models a serial chain, so it takes the path between two links of the tree:

- ``base`` (default: the root link) and ``tip`` (default below) name its ends; ``tip``
  must lie below ``base``;
- the default tip follows the longest actuated path from ``base`` (the most revolute,
  continuous and prismatic joints): at each link it goes into the branch with the most
  movable joints below; where two branches tie (two fingers of a gripper, two arms) it
  stops at that link, and after the last movable joint it follows fixed joints while
  there is only one (a flange, a tool frame);
- every joint off the chain is held at q = 0 (its ``<origin>`` only): subtrees hanging
  off a chain link are rigid bodies of that link (:mod:`robocell.urdf.importer` lumps
  them), and each movable joint so held is reported in a note.

Floating and planar joints, and ``<mimic>`` joints, cannot be rows of a serial chain:
on the chain they are refused with the reason, off it they are held like the others.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from robocell.urdf.located_xml import Element, error
from robocell.urdf.numbers import floats_attr, origin_of
from robocell.urdf.rigid import Array

MOVABLE = ("revolute", "continuous", "prismatic")
KNOWN = (*MOVABLE, "fixed", "floating", "planar")
#: Most joint names listed in one note.
NOTE_NAMES = 12


@dataclass
class Joint:
    """A URDF ``<joint>``: its element, type, links, ``<origin>`` pose and ``<axis>``."""

    el: Element
    name: str
    kind: str
    parent: str
    child: str
    origin: Array
    axis: Array
    mimic: Element | None

    @property
    def movable(self) -> bool:
        return self.kind in MOVABLE

    def label(self) -> str:
        """The name, with what makes it special (mimic, floating) in brackets."""
        if self.mimic is not None:
            return f"{self.name} (mimics {self.mimic.attrib.get('joint', '?')})"
        return self.name if self.kind in MOVABLE else f"{self.name} ({self.kind})"


@dataclass
class Tree:
    """Links by name, joints in file order, and the parent/child relations."""

    file: str
    robot: Element
    links: dict[str, Element]
    joints: list[Joint]
    by_child: dict[str, Joint] = field(default_factory=dict)
    children: dict[str, list[Joint]] = field(default_factory=dict)

    def roots(self) -> list[str]:
        return [n for n in self.links if n not in self.by_child]

    def below(self, link: str) -> Iterator[tuple[Joint, Array]]:
        """Every joint under ``link`` with the pose of its child link in ``link``'s frame,
        all joints held at q = 0 (depth first; a cycle is an error)."""
        stack: list[tuple[Joint, Array]] = [(j, j.origin) for j in reversed(self.children.get(link, []))]
        seen = {link}
        while stack:
            j, t = stack.pop()
            if j.child in seen:
                raise self.cycle_error(j.child)
            seen.add(j.child)
            yield j, t
            stack.extend((c, t @ c.origin) for c in reversed(self.children.get(j.child, [])))

    def path_up(self, link: str) -> list[Joint]:
        """The joints from the root of ``link``'s tree down to ``link``, in order."""
        out: list[Joint] = []
        seen = {link}
        while link in self.by_child:
            j = self.by_child[link]
            out.append(j)
            link = j.parent
            if link in seen:
                raise self.cycle_error(link)
            seen.add(link)
        return out[::-1]

    def cycle_error(self, start: str) -> Exception:
        seen = [start]
        while True:
            p = self.by_child[seen[-1]].parent
            if p in seen:
                cycle = seen[seen.index(p) :] + [p]
                break
            seen.append(p)
        return error(
            self.file,
            None,
            "the joints form a cycle ("
            + " → ".join(reversed(cycle))
            + "), so there is no root (base) link; a URDF must be a tree",
        )


def _read_joint(file: str, el: Element, links: dict[str, Element]) -> Joint:
    name = el.attrib.get("name")
    if name is None:
        raise error(file, el, "a <joint> needs a name attribute")
    kind = el.attrib.get("type", "")
    if kind not in KNOWN:
        raise error(file, el, f"joint `{name}` has type `{kind}`; valid types are {', '.join(KNOWN)}")
    ends: dict[str, str] = {}
    for end in ("parent", "child"):
        e = el.find(end)
        if e is None or "link" not in e.attrib:
            raise error(file, e or el, f'joint `{name}` needs <{end} link="…"/>')
        if e.attrib["link"] not in links:
            raise error(
                file,
                e,
                f"joint `{name}`: {end} link `{e.attrib['link']}` is not defined; "
                f"defined links: {_names(sorted(links))}",
            )
        ends[end] = e.attrib["link"]
    axis = np.array([1.0, 0.0, 0.0])
    a_el = el.find("axis")
    if a_el is not None:
        axis = np.array(floats_attr(file, a_el, "xyz", 3, [1.0, 0.0, 0.0]))
    if kind in MOVABLE and np.linalg.norm(axis) < 1e-12:
        raise error(file, a_el or el, f"joint `{name}`: the axis must be a non-zero vector")
    mimic = el.find("mimic") if kind in MOVABLE else None
    return Joint(el, name, kind, ends["parent"], ends["child"], origin_of(file, el), axis, mimic)


def read_tree(file: str, robot: Element) -> Tree:
    """Links and joints of a ``<robot>``, checked to form a forest (one parent per link)."""
    links: dict[str, Element] = {}
    for el in robot.findall("link"):
        name = el.attrib.get("name")
        if name is None:
            raise error(file, el, "a <link> needs a name attribute")
        if name in links:
            raise error(file, el, f"link `{name}` is defined twice (first at line {links[name].line})")
        links[name] = el
    if not links:
        raise error(file, robot, "no <link> elements")
    tree = Tree(file, robot, links, [_read_joint(file, el, links) for el in robot.findall("joint")])
    for j in tree.joints:
        if j.child in tree.by_child:
            first = tree.by_child[j.child]
            raise error(
                file,
                j.el,
                f"not a tree: link `{j.child}` is the child of two joints, `{first.name}` "
                f"(line {first.el.line}) and `{j.name}`",
            )
        tree.by_child[j.child] = j
        tree.children.setdefault(j.parent, []).append(j)
    return tree


def _names(names: list[str]) -> str:
    shown = ", ".join(f"`{n}`" for n in names[:NOTE_NAMES])
    return shown + (f" … and {len(names) - NOTE_NAMES} more" if len(names) > NOTE_NAMES else "")


@dataclass
class Chain:
    """The joints from ``base`` down to ``tip`` and what was said about the choice."""

    base: str
    tip: str
    joints: list[Joint]
    #: The joints from the tree's root down to ``base`` (all held at q = 0).
    above: list[Joint]
    notes: list[str] = field(default_factory=list)


def _longest(tree: Tree, base: str) -> dict[str, int]:
    """Per link below ``base`` (and ``base``), the most movable joints on a path down."""
    order = [j for j, _ in tree.below(base)]
    best: dict[str, int] = {}
    for j in reversed(order):  # children before parents
        best.setdefault(j.child, 0)
        best[j.parent] = max(best.get(j.parent, 0), best[j.child] + j.movable)
    best.setdefault(base, 0)
    return best


def _deepest(tree: Tree, best: dict[str, int], j: Joint) -> str:
    """The end link of a longest path through ``j``."""
    link = j.child
    while tree.children.get(link):
        link = max(tree.children[link], key=lambda c: best[c.child] + c.movable).child
    return link


def _default_path(tree: Tree, base: str) -> tuple[list[Joint], str | None]:
    """The default chain from ``base`` (module docstring) and, when it stops where the
    longest paths branch, a sentence saying so."""
    best = _longest(tree, base)
    path: list[Joint] = []
    link = base
    while True:
        options = tree.children.get(link, [])
        if not options:
            return path, None
        top = max(best[j.child] + j.movable for j in options)
        if top == 0:
            if len(options) == 1 and options[0].kind == "fixed":  # one frame after the last joint
                path.append(options[0])
                link = options[0].child
                continue
            return path, None
        winners = [j for j in options if best[j.child] + j.movable == top]
        if len(winners) > 1:
            ends = _names([_deepest(tree, best, j) for j in winners])
            return path, (
                f"the longest chains below link `{link}` ({top} movable joint(s) each) branch there "
                f"towards {ends}"
            )
        path.append(winners[0])
        link = winners[0].child


def _path_between(tree: Tree, base: str, tip: str) -> list[Joint]:
    path: list[Joint] = []
    link = tip
    while link != base:
        j = tree.by_child.get(link)
        if j is None:
            raise error(
                tree.file,
                tree.links[tip],
                f"tip link `{tip}` is not below base link `{base}` (the chain runs from base down "
                f"to tip through child links); links below `{base}`: "
                f"{_names([j.child for j, _ in tree.below(base)])}",
            )
        path.append(j)
        link = j.parent
        if len(path) > len(tree.joints):
            raise tree.cycle_error(tip)
    return path[::-1]


def _check_link(tree: Tree, name: str | None, what: str) -> None:
    if name is not None and name not in tree.links:
        raise error(
            tree.file,
            tree.robot,
            f"{what}=`{name}` is not a link of the URDF; its links: {_names(list(tree.links))}",
        )


def _check_on_chain(tree: Tree, chain: list[Joint], base: str, tip: str) -> None:
    for j in chain:
        if j.kind in ("floating", "planar"):
            hint = (
                f"the robot's base moves freely; robocell models fixed-base arms: pass base=`{j.child}` "
                "to take the arm from the link it floats"
                if j.kind == "floating"
                else f"pass base=`{j.child}` or tip=`{j.parent}` to take the chain on one side of it"
            )
            raise error(
                tree.file,
                j.el,
                f"joint `{j.name}` on the chain `{base}` → `{tip}` is {j.kind}: floating and planar joints "
                f"are not rows of a serial chain ({hint})",
            )
        if j.mimic is not None:
            raise error(
                tree.file,
                j.mimic,
                f"joint `{j.name}` on the chain `{base}` → `{tip}` mimics joint "
                f"`{j.mimic.attrib.get('joint', '?')}`; coupled (mimic) joints are not rows of a serial "
                f"chain: end the chain above it with tip=`{j.parent}` (side branches with mimic joints "
                "are held at q = 0), or remove <mimic> to import it as an independent joint",
            )


def choose_chain(tree: Tree, tip: str | None = None, base: str | None = None) -> Chain:
    """The chain ``base`` → ``tip`` (module docstring); errors name the file and element."""
    _check_link(tree, base, "base")
    _check_link(tree, tip, "tip")
    if base is None:
        roots = tree.roots()
        if not roots:
            raise tree.cycle_error(next(iter(tree.links)))
        if tip is not None:
            above = tree.path_up(tip)
            base = above[0].parent if above else tip
        elif len(roots) > 1:
            lines = ", ".join(f"`{r}` (line {tree.links[r].line})" for r in roots[:NOTE_NAMES])
            raise error(
                tree.file,
                tree.robot,
                f"not one tree: links {lines} all have no parent joint; connect them to one base link "
                "or say which chain with base= and tip=",
            )
        else:
            base = roots[0]
    notes: list[str] = []
    if tip is None:
        joints, branch = _default_path(tree, base)
        tip = joints[-1].child if joints else base
        if branch is not None and any(j.movable for j in joints):
            notes.append(f"the default chain ends at link `{tip}`: {branch}; pass tip= to follow one of them")
    else:
        joints = _path_between(tree, base, tip)
        branch = None
    if not any(j.movable for j in joints):
        why = branch or f"no revolute, continuous or prismatic joint lies between `{base}` and `{tip}`"
        raise error(
            tree.file,
            tree.robot,
            f"the chain `{base}` → `{tip}` has no movable joint: {why}; say which chain with tip= "
            "(and base=), e.g. tip=<the link at the end of the arm>",
        )
    _check_on_chain(tree, joints, base, tip)
    return Chain(base, tip, joints, tree.path_up(base), notes)
