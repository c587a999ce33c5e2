"""Reading URDF attribute values: numbers and vectors, each error at its element."""

from __future__ import annotations

import math

import numpy as np

from robocell.urdf.located_xml import Element, error
from robocell.urdf.rigid import Array, origin


def floats_attr(file: str, el: Element, attr: str, n: int, default: list[float]) -> list[float]:
    """``n`` finite numbers separated by spaces (``default`` when the attribute is absent)."""
    text = el.attrib.get(attr)
    if text is None:
        return list(default)
    parts = text.split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise error(file, el, f'attribute {attr}="{text}" must be {n} finite numbers separated by spaces')
    return values


def float_attr(file: str, el: Element, attr: str) -> float | None:
    """One finite number, or None when the attribute is absent."""
    text = el.attrib.get(attr)
    if text is None:
        return None
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not math.isfinite(v):
        raise error(file, el, f'attribute {attr}="{text}" must be a finite number')
    return v


def origin_of(file: str, el: Element) -> Array:
    """The pose of ``el``'s ``<origin xyz rpy>`` child (identity when absent)."""
    o = el.find("origin")
    if o is None:
        return np.eye(4)
    return origin(floats_attr(file, o, "xyz", 3, [0.0] * 3), floats_attr(file, o, "rpy", 3, [0.0] * 3))
