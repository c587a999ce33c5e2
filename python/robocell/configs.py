"""Named joint configurations of a robot file: the optional ``configs:`` field.

A mapping from a name to one joint vector, in the file's units (``units: {angle: deg}``
→ revolute values in degrees; ``length`` for prismatic values), e.g. the Robotics
Toolbox names ``qz`` (all zeros), ``qr`` (ready), ``qs`` (stretched), ``qn`` (nominal):

    configs:
      qz: [0, 0, 0, 0, 0, 0]
      qr: [0, 90, -90, 0, 0, 0]

Each name is an identifier (letters, digits, ``_``; not starting with a digit), each
vector has one value per joint, finite and inside the joint's ``limits`` when it has
them. ``Robot.configs[name]`` is the vector in SI (rad / m).

The compiled robot reader knows nothing of ``configs:``: a file that has the field is
read by the located document reader, the field is validated here (errors name file,
line and field) and the rest is given to the compiled reader, whose errors are located
back in the original file by their field path.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell import _native
from robocell._reader import Doc, clip, max_file_bytes, parse_document, read_text
from robocell.errors import InputError, ModelError

Array = NDArray[np.float64]

FIELD = "configs"
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_LENGTH_SI = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_ANGLE_SI = {"rad": 1.0, "deg": math.pi / 180.0}
_BLOCK = re.compile(r"^configs:[ \t]*(?:#.*)?$", re.M)
_LOCATION = re.compile(r"^.*?:\d+(?::\d+)?: (?:at `[^`]*`: )?")


class UnknownConfig(InputError, KeyError):
    """No configuration of that name (a ``KeyError`` too, so ``in`` and ``get`` work)."""

    def __str__(self) -> str:
        return self.message


@dataclass(frozen=True)
class Configs(Mapping[str, Array]):
    """Named joint configurations, read-only: ``configs["qr"]`` is an (n,) SI array
    (rad / m)."""

    robot: str
    si: Mapping[str, Array]

    def __getitem__(self, name: str) -> Array:
        try:
            return self.si[name]
        except (KeyError, TypeError):
            known = ", ".join(self.si) or "none (the robot file has no `configs:`)"
            raise UnknownConfig(f"{self.robot} has no configuration `{clip(name)}`; known: {known}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self.si)

    def __len__(self) -> int:
        return len(self.si)

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={np.round(v, 6).tolist()}" for k, v in self.si.items())
        return f"Configs({inner})"


def empty(robot: str) -> Configs:
    return Configs(robot, MappingProxyType({}))


def scales(units: dict[str, str], prismatic: list[bool]) -> Array:
    """SI per file unit of each joint's value (length unit for prismatic joints)."""
    length = _LENGTH_SI[units.get("length", "m")]
    angle = _ANGLE_SI[units.get("angle", "rad")]
    return np.array([length if p else angle for p in prismatic])


def in_units(configs: Configs, units: dict[str, str], prismatic: list[bool]) -> dict[str, list[float]]:
    """The configurations written in a file's ``units`` (the inverse of reading them)."""
    s = scales(units, prismatic)
    return {k: [float(x) for x in v / s] for k, v in configs.si.items()}


def validate(doc: Doc, raw: Any, native: _native.Robot, path: str = FIELD) -> Configs:
    """The ``configs`` value ``raw`` of ``doc`` checked against the robot it belongs to."""
    if not isinstance(raw, dict):
        raise doc.error(path, "expected a mapping from a configuration name to one value per joint")
    file = json.loads(native.to_json())
    units = file.get("units", {})
    joints = file["joints"]
    scale = scales(units, native.prismatic)
    si: dict[str, Array] = {}
    # file order (the located reader's mapping is sorted by key; its marks keep the order)
    order = sorted(raw, key=lambda k: doc.marks.get(f"{path}.{k}", (math.inf, math.inf)))
    for name in order:
        v = raw[name]
        where = f"{path}.{name}"
        if not _NAME.match(name):
            raise doc.error(
                where, f"`{clip(name)}` is not a name: use letters, digits and _ (e.g. qr, ready)"
            )
        q = doc.numbers(where, v, native.n)
        for i, (x, joint) in enumerate(zip(q, joints, strict=True)):
            lim = joint.get("limits")
            if lim and not (lim[0] <= x <= lim[1]):
                unit = units.get("length", "m") if native.prismatic[i] else units.get("angle", "rad")
                raise doc.error(
                    f"{where}[{i}]",
                    f"{x:g} {unit} is outside joint {i + 1}'s limits [{lim[0]:g}, {lim[1]:g}] {unit} "
                    f"(values are in the file's units)",
                )
        a = np.asarray(q, dtype=np.float64) * scale
        a.setflags(write=False)
        si[name] = a
    return Configs(native.name, MappingProxyType(si))


def _relocated(err: ModelError, doc: Doc) -> ModelError:
    """A compiled-reader error on the file without ``configs`` placed back in ``doc``."""
    rest = _LOCATION.sub("", err.message, count=1)
    if err.path:
        return doc.error(err.path, rest)
    return ModelError(f"{doc.file}: {rest}", file=doc.file)


def _block(text: str) -> tuple[str, str] | None:
    """(text with the block blanked, the block) when ``configs:`` is one top-level YAML
    block (``configs:`` at column 0, its entries indented below): the block's lines are
    replaced by empty lines, so every other line keeps its number for the compiled
    reader, and the block is parsed alone, preceded by as many empty lines. None for
    any other layout (JSON, flow style, a repeated key)."""
    found = list(_BLOCK.finditer(text))
    if len(found) != 1:
        return None
    lines = text.split("\n")
    start = text.count("\n", 0, found[0].start())
    end = start + 1
    while end < len(lines) and (not lines[end].strip() or lines[end][0] in " #"):
        end += 1
    rest = "\n".join(lines[:start] + [""] * (end - start) + lines[end:])
    block = "\n" * start + "\n".join(lines[start:end])
    return rest, block


def parse_text(text: str, name: str, inertia_check: str | None = None) -> tuple[_native.Robot, Configs]:
    """A robot file's text (YAML/JSON) → the compiled robot and its configurations
    (``inertia_check`` as in :meth:`robocell.Robot.load`)."""
    if FIELD not in text:  # the common case: the compiled reader alone, unchanged
        native = _native.Robot.parse(text, name, inertia_check)
        return native, empty(native.name)
    split = _block(text)
    if split is not None:  # the zoo's layout: one read of each part, lines kept
        rest_text, block = split
        native = _native.Robot.parse(rest_text, name, inertia_check)
        doc = parse_document(block, name)
        return native, validate(doc, doc.value.get(FIELD) if isinstance(doc.value, dict) else None, native)
    doc = parse_document(text, name)
    if not isinstance(doc.value, dict) or FIELD not in doc.value:
        native = _native.Robot.parse(text, name, inertia_check)
        return native, empty(native.name)
    rest = {k: v for k, v in doc.value.items() if k != FIELD}
    try:
        native = _native.Robot.parse(json.dumps(rest), name, inertia_check)
    except ModelError as err:
        raise _relocated(err, doc) from None
    return native, validate(doc, doc.value[FIELD], native)


def read_file(path: str, inertia_check: str | None = None) -> tuple[_native.Robot, Configs]:
    """A robot file (.yaml/.yml/.json) → the compiled robot and its configurations."""
    if not _mentions_configs(path):  # unchanged: the compiled reader reads the file itself
        native = _native.Robot.load(path, inertia_check)
        return native, empty(native.name)
    text, name = read_text(path, "robot file")
    return parse_text(text, name, inertia_check)


def _mentions_configs(path: str) -> bool:
    try:
        p = Path(path)
        if p.stat().st_size > max_file_bytes():
            return False  # the compiled reader reports the size
        return FIELD.encode() in p.read_bytes()
    except OSError:
        return False  # the compiled reader reports what is wrong


def from_dict(
    description: dict[str, Any], name: str, inertia_check: str | None = None
) -> tuple[_native.Robot, Configs]:
    """A robot description dict (robot-file schema, ``configs`` optional)."""
    if not isinstance(description, dict):
        raise InputError(
            f"a robot description is a dict with the robot-file schema, got {type(description).__name__}"
        )
    rest = {k: v for k, v in description.items() if k != FIELD}
    native = _native.Robot.parse(json.dumps(rest), name, inertia_check)
    if FIELD not in description:
        return native, empty(native.name)
    return native, validate(Doc(name, description, {}), description[FIELD], native)


def carried(configs: Configs, robot: str) -> Configs:
    """The same configurations on a robot with the same joints (a converted robot)."""
    return Configs(robot, configs.si)  # read-only already


__all__ = ["Configs", "UnknownConfig", "parse_text", "read_file", "from_dict"]
