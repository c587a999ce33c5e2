"""The visual meshes of a URDF, attached to robocell's frames for the 3D view.

URDF (ROS ``urdf`` XML): each ``<link>`` may have ``<visual>`` elements with an
``<origin xyz rpy>`` in the link frame and a ``<geometry>`` — ``<mesh filename scale>``,
``<box size>``, ``<cylinder radius length>`` (along the link's z) or ``<sphere radius>`` —
and an optional ``<material><color rgba>``. :mod:`robocell.urdf` makes frame i of the
robot the child link frame of the i-th movable joint and merges fixed joints (those before
the first movable joint into ``base``, the others into the next joint's origin or the
tool), so a link hangs on the frame of the last movable joint above it, moved by the fixed
joints in between; links fixed to the root hang on frame 0 through the inverse of the base.

Mesh files: ``package://PKG/rest`` is looked up as a folder ``PKG`` next to the URDF's
folder or any folder above it (the layout of a ROS workspace and of a downloaded
description package) — or the URDF's own folder when it is named PKG; other names are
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
    """The mesh file a URDF names (module docstring), or None when it is not found."""
    if filename.startswith("package://"):
        pkg, _, rest = filename[len("package://") :].partition("/")
        folder = urdf.resolve().parent
        for d in [folder, *folder.parents]:
            cand = d if d.name == pkg else d / pkg
            if (cand / rest).is_file():
                return cand / rest
        return None
    if filename.startswith("file://"):
        p = Path(filename[len("file://") :])
        return p if p.is_file() else None
    p = urdf.resolve().parent / filename
    return p if p.is_file() else None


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


def urdf_visuals(urdf: str | Path, n: int) -> UrdfVisuals:
    """The visuals of the URDF at ``urdf`` as three.js objects per robocell frame 0 … n
    (module docstring); ``n`` is the robot's number of movable joints."""
    path = Path(urdf)
    root = ET.parse(path).getroot()
    links = {el.attrib.get("name"): el for el in root.findall("link")}
    joints = root.findall("joint")
    child_of = {j.find("parent").attrib["link"]: [] for j in joints if j.find("parent") is not None}  # type: ignore[union-attr]
    for j in joints:
        p, c = j.find("parent"), j.find("child")
        if p is not None and c is not None:
            child_of.setdefault(p.attrib["link"], []).append(j)
    children = {j.find("child").attrib["link"] for j in joints if j.find("child") is not None}  # type: ignore[union-attr]
    roots = [name for name in links if name not in children]
    frames: list[list[dict[str, Any]]] = [[] for _ in range(n + 1)]
    skipped: list[str] = []
    if not roots:
        return UrdfVisuals(frames, ["the URDF has no root link"])
    # Walk the chain from the root: (link, frame index, frame_from_link); before the first
    # movable joint the frame is the root's (index -1), re-expressed in frame 0 at the end.
    before: list[tuple[ET.Element, Array]] = []
    base = np.eye(4)
    stack: list[tuple[str, int, Array]] = [(roots[0], -1, np.eye(4))]
    movable = 0
    while stack:
        name, k, T = stack.pop()
        link = links.get(name)
        if link is not None:
            for vis in link.findall("visual"):
                if k < 0:
                    before.append((vis, T))
                else:
                    obj = _visual(vis, path, T, skipped)
                    if obj:
                        frames[k].append(obj)
        for j in child_of.get(name, []):
            child = j.find("child").attrib["link"]  # type: ignore[union-attr]
            O = _origin(j.find("origin"))
            if j.attrib.get("type", "fixed") == "fixed":
                stack.append((child, k, T @ O))
            else:
                movable += 1
                if movable > n:
                    continue
                if k < 0:
                    base = T  # root → frame 0 (the fixed joints before the first movable one)
                stack.append((child, movable, np.eye(4)))
    inv = np.linalg.inv(base)
    for vis, T in before:
        obj = _visual(vis, path, inv @ T, skipped)
        if obj:
            frames[0].append(obj)
    return UrdfVisuals(frames, skipped)


__all__ = ["UrdfVisuals", "resolve_mesh", "urdf_visuals"]
