"""URDF import and export (ROS ``urdf`` XML).

``load_urdf(path, tip=…, base=…)`` reads the serial chain between two links of a URDF —
by default from the root link along the longest actuated chain — and builds a
:class:`robocell.Robot` with ``convention: general`` (units m, rad). Frame i of the
robot is the URDF child link frame of the chain's i-th movable joint. Fixed joints are
folded into the transforms; every subtree hanging off the chain (flanges, tool frames, a
gripper and its fingers) is held at q = 0 and lumped, exactly, into the moving link it
hangs from; each movable joint so held is named in a note (:attr:`Robot.notes` and a
:class:`robocell.errors.ModelWarning`). Modules:

- :mod:`robocell.urdf.tree` — the kinematic tree and the choice of chain;
- :mod:`robocell.urdf.importer` — the chain as a robot-file description (frames, lumping,
  limits, friction, gravity);
- :mod:`robocell.urdf.inertial` — ``<inertial>``: reading, the rigid-body check
  (``inertia_check="warn"|"strict"``), the parallel-axis theorem;
- :mod:`robocell.urdf.package` — ``package://`` and ``$(find)``; :mod:`robocell.urdf.xacro_expand`
  — ``.xacro`` files through the ``xacro`` package;
- :mod:`robocell.urdf.export` — ``export_urdf(robot)``.

Errors are :class:`robocell.errors.ModelError` with ``file``, ``line``, ``column`` and
``path`` (the XML element, e.g. ``robot/joint[@name='j2']``).
"""

from __future__ import annotations

import json
import warnings
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robocell.errors import ModelError, ModelWarning
from robocell.urdf.export import export_urdf
from robocell.urdf.importer import import_urdf
from robocell.urdf.located_xml import Element, error

if TYPE_CHECKING:
    from robocell.robot import Robot

#: File name endings read as xacro (expanded by the ``xacro`` package first).
XACRO_SUFFIXES = (".xacro",)


def _warn(notes: list[str]) -> None:
    for n in notes:
        warnings.warn(ModelWarning(n), stacklevel=4)


def urdf_to_dict(
    text: bytes | str,
    file: str = "<urdf>",
    tip: str | None = None,
    base: str | None = None,
    inertia_check: str = "warn",
) -> tuple[dict[str, Any], list[Element]]:
    """Convert URDF text to a robot-file dict (``convention: general``, m, rad).

    The chain runs from link ``base`` (default: the root) to link ``tip`` (default: the
    end of the longest actuated chain; :mod:`robocell.urdf.tree`). Also returns, per row
    of ``joints``, the URDF <joint> element it came from (for pointing messages at
    lines). The import's notes are issued as :class:`ModelWarning`.
    """
    imp = import_urdf(text, file, tip=tip, base=base, inertia_check=inertia_check)
    _warn(imp.notes + imp.inertia_notes)
    return imp.description, imp.elements


def _read(p: Path) -> bytes:
    from robocell._reader import max_file_bytes

    if p.name.lower().endswith(XACRO_SUFFIXES):
        from robocell.urdf.xacro_expand import expand_xacro

        data = expand_xacro(p)
    else:
        try:
            with p.open("rb") as f:
                data = f.read(max_file_bytes() + 1)
        except OSError as e:
            raise ModelError(f"{p}: cannot read: {e.strerror}", file=str(p)) from None
    limit = max_file_bytes()
    if len(data) > limit:
        raise ModelError(
            f"{p}: the URDF is larger than the limit of {limit} bytes (ROBOCELL_MAX_FILE_BYTES)", file=str(p)
        )
    return data


def load_urdf(
    path: str | PathLike[str],
    tip: str | None = None,
    base: str | None = None,
    inertia_check: str | None = None,
) -> Robot:
    """Load the chain ``base`` → ``tip`` of a URDF (or ``.xacro``) file as a
    :class:`robocell.Robot` (``convention: general``).

    ``tip``/``base``: link names (defaults: :mod:`robocell.urdf.tree`). ``inertia_check``:
    ``"warn"`` (default) loads link inertias that break the triangle inequality with a
    warning naming the link and its principal moments; ``"strict"`` refuses them. What
    was dropped or held is in the robot's :attr:`~robocell.Robot.notes` and issued as
    :class:`ModelWarning`. Raises :class:`ModelError` naming file, line and element.
    """
    from robocell import _native
    from robocell.robot import Robot

    p = Path(path)
    imp = import_urdf(_read(p), str(p), tip=tip, base=base, inertia_check=inertia_check or "warn")
    try:
        native = _native.Robot.parse(json.dumps(imp.description), str(p))
    except ModelError as e:
        # A value the robot model rejects: point at the URDF joint of the row.
        where = e.path or ""
        if where.startswith("joints["):
            idx = int(where[len("joints[") : where.index("]")])
            k = e.message.find("`: ")
            detail = e.message[k + 3 :] if k >= 0 else e.message
            raise error(str(p), imp.elements[idx], f"{where.split('.', 1)[-1]}: {detail}") from None
        raise
    # The lumped inertias the model checks again are sums of the links checked above; a
    # violation there repeats one already noted.
    notes = imp.notes + (imp.inertia_notes or list(native.notes))
    _warn(notes)
    return Robot(native, notes=notes)


__all__ = ["load_urdf", "export_urdf", "urdf_to_dict"]


from robocell._boundary import guard  # noqa: E402

guard(globals(), ["load_urdf", "export_urdf", "urdf_to_dict"])
