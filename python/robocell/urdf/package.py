"""Finding ROS packages for ``package://PKG/rest`` URIs and xacro's ``$(find PKG)``.

A URDF names files inside ROS packages (ROS ``resource_retriever``: ``package://PKG/path``).
Without a ROS installation robocell looks for folder ``PKG`` in this order:

1. each folder of the environment variable ``ROS_PACKAGE_PATH`` (``:``-separated, as in
   ROS 1): the folder itself when it is named ``PKG``, else its child ``PKG``, else a
   grandchild ``*/PKG`` (a workspace's ``src/`` holding package folders);
2. the URDF's own folder and each folder above it: the folder itself when named ``PKG``,
   else its child ``PKG`` — the layout of a downloaded description package
   (``ur_description/urdf/ur5.urdf`` naming ``package://ur_description/meshes/…``) and
   of a ROS workspace.

Kinematics and dynamics never need these files (meshes are only drawn by the 3D view).
"""

from __future__ import annotations

import os
from pathlib import Path


def _candidates(name: str, start: Path) -> list[Path]:
    out: list[Path] = []
    for root in filter(None, os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep)):
        r = Path(root)
        out += [r] if r.name == name else [r / name, *sorted(r.glob(f"*/{name}"))]
    folder = start.resolve() if start.is_dir() else start.resolve().parent
    for d in [folder, *folder.parents]:
        out.append(d if d.name == name else d / name)
    return out


def find_package(name: str, start: Path) -> Path | None:
    """The folder of ROS package ``name`` as seen from file or folder ``start``, or None."""
    if not name or "/" in name or name in (".", ".."):
        return None
    return next((c for c in _candidates(name, start) if c.is_dir()), None)


def resolve_uri(uri: str, start: Path) -> Path | None:
    """The file a ``package://PKG/rest``, ``file://`` or relative URI names, seen from the
    file ``start`` (the URDF); None when there is no such file."""
    if uri.startswith("package://"):
        pkg, _, rest = uri[len("package://") :].partition("/")
        for c in _candidates(pkg, start):
            if (c / rest).is_file():
                return c / rest
        return None
    if uri.startswith("file://"):
        p = Path(uri[len("file://") :])
        return p if p.is_file() else None
    p = start.resolve().parent / uri
    return p if p.is_file() else None
