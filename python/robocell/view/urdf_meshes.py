"""The visual meshes of a URDF, attached to robocell's frames for the 3D view.

URDF (ROS ``urdf`` XML): each ``<link>`` may have ``<visual>`` elements with an
``<origin xyz rpy>`` in the link frame and a ``<geometry>`` — ``<mesh filename scale>``,
``<box size>``, ``<cylinder radius length>`` (along the link's z) or ``<sphere radius>`` —
and an optional ``<material><color rgba>``. :mod:`robocell.urdf` makes frame i of the
robot the child link frame of the chain's i-th movable joint; every link hangs on the frame
it moves with (:attr:`robocell.urdf.importer.Imported.link_frames`: the chain's links and
the subtrees lumped into them, joints off the chain held at q = 0; the other links on
frame 0, where they sit with every joint at 0).

Mesh files: ``package://PKG/rest`` is looked up by :mod:`robocell.urdf.package`
(``ROS_PACKAGE_PATH``, then a folder ``PKG`` at or above the URDF's folder); other names are
relative to the URDF's folder (``file://`` absolute paths as given). STL (binary or ASCII)
and Collada (.dae) are drawn (Meshcat's three.js loaders); other formats are reported
and skipped.
"""

from __future__ import annotations

import base64
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

Array = np.ndarray


@dataclass
class UrdfVisuals:
    """Per robot frame 0 … n, the three.js objects to attach to it; and what was skipped."""

    frames: list[list[dict[str, Any]]]
    skipped: list[str] = field(default_factory=list)


def _rpy(r: float, p: float, y: float) -> Array:
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # URDF: R = Rz(yaw) · Ry(pitch) · Rx(roll)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _origin(el: ET.Element | None) -> Array:
    T = np.eye(4)
    if el is None:
        return T
    xyz = [float(v) for v in el.attrib.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in el.attrib.get("rpy", "0 0 0").split()]
    T[:3, :3] = _rpy(*rpy)
    T[:3, 3] = xyz
    return T


def resolve_mesh(filename: str, urdf: Path) -> Path | None:
    """The mesh file a URDF names (:func:`robocell.urdf.package.resolve_uri`), or None
    when it is not found."""
    from robocell.urdf.package import resolve_uri

    return resolve_uri(filename, urdf)


def _material(colour: int, opacity: float) -> dict[str, Any]:
    from robocell.view.scene import _uid

    m: dict[str, Any] = {"uuid": _uid(), "type": "MeshLambertMaterial", "color": colour}
    if opacity < 1.0:
        m.update({"transparent": True, "opacity": opacity})
    return m


def _mesh_object(geometry: dict[str, Any], colour: int, opacity: float, T: Array) -> dict[str, Any]:
    from robocell.view.scene import _col_major, _uid

    mat = _material(colour, opacity)
    return {
        "metadata": {"version": 4.5, "type": "Object"},
        "geometries": [geometry],
        "materials": [mat],
        "object": {
            "uuid": _uid(),
            "type": "Mesh",
            "geometry": geometry["uuid"],
            "material": mat["uuid"],
            "matrix": _col_major(T),
        },
    }


def _visual(vis: ET.Element, urdf: Path, T_frame_link: Array, skipped: list[str]) -> dict[str, Any] | None:
    from robocell.view.scene import ROBOT, _uid

    T = T_frame_link @ _origin(vis.find("origin"))
    colour, opacity = ROBOT, 1.0
    rgba = vis.find("material/color")
    if rgba is not None:
        c = [float(v) for v in rgba.attrib.get("rgba", "1 1 1 1").split()]
        colour = (int(c[0] * 255) << 16) | (int(c[1] * 255) << 8) | int(c[2] * 255)
        opacity = c[3] if len(c) > 3 else 1.0
    geo = vis.find("geometry")
    if geo is None or not len(geo):
        return None
    g = geo[0]
    uid = _uid()
    if g.tag == "box":
        sx, sy, sz = (float(v) for v in g.attrib.get("size", "0 0 0").split())
        return _mesh_object(
            {"uuid": uid, "type": "BoxGeometry", "width": sx, "height": sy, "depth": sz}, colour, opacity, T
        )
    if g.tag == "sphere":
        r = float(g.attrib.get("radius", "0"))
        return _mesh_object(
            {"uuid": uid, "type": "SphereGeometry", "radius": r, "widthSegments": 20, "heightSegments": 14},
            colour,
            opacity,
            T,
        )
    if g.tag == "cylinder":
        r, L = float(g.attrib.get("radius", "0")), float(g.attrib.get("length", "0"))
        Rx = np.eye(4)  # three.js cylinders stand along y, URDF's along z
        Rx[1:3, 1:3] = [[0.0, -1.0], [1.0, 0.0]]
        return _mesh_object(
            {
                "uuid": uid,
                "type": "CylinderGeometry",
                "radiusTop": r,
                "radiusBottom": r,
                "height": L,
                "radialSegments": 24,
            },
            colour,
            opacity,
            T @ Rx,
        )
    if g.tag == "mesh":
        name = g.attrib.get("filename", "")
        path = resolve_mesh(name, urdf)
        if path is None:
            skipped.append(f"mesh {name}: file not found")
            return None
        fmt = path.suffix.lower().lstrip(".")
        if fmt not in ("stl", "dae"):
            skipped.append(f"mesh {name}: .{fmt} is not drawn (STL and Collada are)")
            return None
        scale = [float(v) for v in g.attrib.get("scale", "1 1 1").split()]
        S = np.diag([*scale, 1.0])
        raw = path.read_bytes()
        data: Any = base64.b64encode(raw).decode("ascii") if fmt == "stl" else raw.decode("utf-8", "replace")
        geometry = {"uuid": uid, "type": "_meshfile_geometry", "format": fmt, "data": data}
        if fmt == "stl":
            geometry["encoding"] = "base64"  # viewer.js turns it into the bytes the loader reads
        return _mesh_object(geometry, colour, opacity, T @ S)
    skipped.append(f"geometry <{g.tag}> is not drawn")
    return None


def _chain_ends(root: ET.Element, joints: list[str] | None) -> tuple[str | None, str | None]:
    """(tip, base) of the chain whose movable joints are ``joints``: the child link of the
    last and the parent link of the first (None, None: the default chain)."""
    if not joints:
        return None, None
    ends = {j.attrib.get("name"): (j.find("parent"), j.find("child")) for j in root.findall("joint")}
    first, last = ends.get(joints[0]), ends.get(joints[-1])
    if first is None or last is None or first[0] is None or last[1] is None:
        return None, None
    return last[1].attrib.get("link"), first[0].attrib.get("link")


def urdf_visuals(urdf: str | Path, n: int, joints: list[str] | None = None) -> UrdfVisuals:
    """The visuals of the URDF at ``urdf`` as three.js objects per robocell frame 0 … n
    (module docstring); ``n`` is the robot's number of movable joints and ``joints`` their
    names (which chain of the URDF the robot is; default: the default chain)."""
    from robocell.errors import ModelError
    from robocell.urdf import _read
    from robocell.urdf.importer import import_urdf

    path = Path(urdf)
    frames: list[list[dict[str, Any]]] = [[] for _ in range(n + 1)]
    try:
        text = _read(path)
        tip, base = _chain_ends(ET.fromstring(text), joints)
        imp = import_urdf(text, str(path), tip=tip, base=base)
    except (ModelError, ET.ParseError) as e:
        return UrdfVisuals(frames, [f"the URDF's chain could not be read: {e}"])
    if len(imp.elements) != n:
        return UrdfVisuals(frames, [f"the URDF's chain has {len(imp.elements)} joints, the robot {n}"])
    root = ET.fromstring(text)
    skipped: list[str] = []
    for link in root.findall("link"):
        where = imp.link_frames.get(link.attrib.get("name", ""))
        if where is None:
            continue
        k, T = where
        for vis in link.findall("visual"):
            obj = _visual(vis, path, T, skipped)
            if obj:
                frames[k].append(obj)
    return UrdfVisuals(frames, skipped)


__all__ = ["UrdfVisuals", "resolve_mesh", "urdf_visuals"]
