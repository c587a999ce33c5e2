"""Link mass properties of a URDF: reading ``<inertial>``, checking, lumping.

``<inertial>`` (ROS ``urdf`` XML): ``<mass value>`` kg, ``<origin xyz rpy>`` placing the
centre-of-mass frame in the link frame, ``<inertia ixx ixy ixz iyy iyz izz>`` kg·m² about
the COM on that frame's axes. Bodies are lumped by the parallel-axis (Huygens–Steiner)
theorem, exactly: I = Σ (I_k + m_k (|d_k|² 1 − d_k d_kᵀ)) with d_k from the common COM.

A rigid body's principal moments are ≥ 0 and obey the triangle inequality I1 + I2 ≥ I3
(each moment is a sum of two of the three second moments of the mass). A negative moment
is refused; a triangle violation — common in published data — is refused under
``inertia_check="strict"`` and otherwise loads with a located note.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robocell.urdf.located_xml import Element, error, where
from robocell.urdf.numbers import float_attr, origin_of
from robocell.urdf.rigid import Array

INERTIA_CHECKS = ("warn", "strict")


@dataclass
class Inertial:
    """A body's mass (kg), COM (m) and inertia about the COM (kg·m²), in one frame."""

    mass: float = 0.0
    com: Array = field(default_factory=lambda: np.zeros(3))
    inertia: Array = field(default_factory=lambda: np.zeros((3, 3)))

    def moved(self, t: Array) -> Inertial:
        """The same body seen from a frame in which its frame is the pose `t`."""
        r = t[:3, :3]
        return Inertial(self.mass, r @ self.com + t[:3, 3], r @ self.inertia @ r.T)

    def plus(self, other: Inertial) -> Inertial:
        """Both bodies as one (both given in the same frame): parallel-axis theorem."""
        m = self.mass + other.mass
        if m == 0.0:
            return Inertial(0.0, np.zeros(3), self.inertia + other.inertia)
        com = (self.mass * self.com + other.mass * other.com) / m
        total = np.zeros((3, 3))
        for b in (self, other):
            d = b.com - com
            total += b.inertia + b.mass * (d @ d * np.eye(3) - np.outer(d, d))
        return Inertial(m, com, total)


def _numbers(values: dict[str, float]) -> str:
    return ", ".join(f"{k}={v:g}" for k, v in values.items())


def _check(
    file: str, link: str, el: Element, tensor: Array, values: dict[str, float], check: str
) -> str | None:
    """None when a rigid body can have ``tensor``; a located note for a triangle
    violation under ``warn``; raises for a negative moment or a violation under ``strict``."""
    a, b, c = np.linalg.eigvalsh(tensor)
    tol = 1e-9 * max(abs(a), abs(c), 1e-12)
    moments = f"principal moments {a:.6g}, {b:.6g}, {c:.6g} kg·m² ({_numbers(values)})"
    if a < -tol:
        raise error(
            file,
            el,
            f"link `{link}`: the inertia has a negative principal moment: {moments}; "
            "moments of inertia are ≥ 0",
        )
    if a + b >= c - tol:
        return None
    what = (
        f"link `{link}`: the inertia violates the triangle inequality of principal moments: {moments}, "
        f"I1 + I2 = {a + b:.6g} < I3 = {c:.6g} (a rigid body has I1 + I2 ≥ I3)"
    )
    if check == "strict":
        raise error(file, el, f'{what}; inertia_check="strict" refuses it')
    return (
        f"{where(file, el)} {what}; loaded anyway "
        '(Pinocchio and RTB accept such data; inertia_check="strict" refuses it)'
    )


def read_inertial(file: str, link: Element, check: str) -> tuple[Inertial, str | None]:
    """The link's ``<inertial>`` in the link frame (zero when absent) and the note, if any,
    of a triangle violation (see :func:`_check`)."""
    el = link.find("inertial")
    if el is None:
        return Inertial(), None
    name = link.attrib.get("name", "?")
    m_el = el.find("mass")
    mass = float_attr(file, m_el, "value") if m_el is not None else None
    if mass is None:
        raise error(file, m_el or el, f'link `{name}`: <inertial> needs <mass value="…"/> (kg)')
    if mass < 0:
        raise error(file, m_el, f"link `{name}`: mass must be ≥ 0 kg, got {mass}")
    i_el = el.find("inertia")
    inertia = np.zeros((3, 3))
    note = None
    if i_el is not None:
        v = {k: float_attr(file, i_el, k) or 0.0 for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        inertia = np.array(
            [[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]]
        )
        note = _check(file, name, el, inertia, v, check)
    # <origin> places the COM frame in the link frame; the inertia is on the COM frame's axes.
    return Inertial(mass, np.zeros(3), inertia).moved(origin_of(file, el)), note
