"""A robot file that names a URDF and the chain to take from it.

    # arm.yaml — YAML or JSON, paths relative to this file
    urdf: ../franka_description/panda.urdf   # or a .xacro
    tip: panda_hand           # optional: the link the chain ends at
    base: panda_link0         # optional: the link it starts from
    inertia_check: strict     # optional: warn (default) | strict

``Robot.load("arm.yaml")`` then loads the URDF's chain as :func:`robocell.urdf.load_urdf`
does, so cell files and CLI commands that take a robot file take this one too. A file is
this kind when it has a top-level ``urdf`` field; every other robot file is a table.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

from robocell.urdf.inertial import INERTIA_CHECKS

if TYPE_CHECKING:
    from robocell.robot import Robot

FIELDS = ("urdf", "tip", "base", "inertia_check")
_URDF_KEY = re.compile(r'^urdf\s*:|^\s*\{?\s*"urdf"\s*:', re.M)


def names_urdf(path: Path) -> bool:
    """Whether the robot file at ``path`` is a URDF reference (a top-level ``urdf`` field)."""
    try:
        with path.open("rb") as f:
            head = f.read(1 << 16).decode("utf-8", "replace")
    except OSError:
        return False
    return bool(_URDF_KEY.search(head))


def load_reference(
    path: Path, tip: str | None = None, base: str | None = None, inertia_check: str | None = None
) -> Robot:
    """The robot a URDF-reference file describes; ``tip``, ``base`` and ``inertia_check``
    given here replace the file's."""
    from robocell._reader import read_document
    from robocell.urdf import load_urdf

    doc = read_document(path, "robot file")
    d = doc.mapping("", doc.value, FIELDS, required=("urdf",))

    def text(key: str) -> str | None:
        v = d.get(key)
        if v is not None and (not isinstance(v, str) or not v):
            raise doc.error(key, f"`{key}` must be a link name (text), got {v!r}")
        return v

    urdf = text("urdf")
    assert urdf is not None
    target = path.parent / urdf
    if not target.is_file():
        raise doc.error("urdf", f"no URDF `{urdf}` (paths are relative to the robot file's folder)")
    check = inertia_check or (
        doc.choice("inertia_check", d["inertia_check"], INERTIA_CHECKS) if "inertia_check" in d else None
    )
    return load_urdf(target, tip=tip or text("tip"), base=base or text("base"), inertia_check=check)
