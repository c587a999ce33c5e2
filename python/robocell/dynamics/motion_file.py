"""Motion files for ``robocell dyn`` and :meth:`Robot.drive_forces`.

Two forms (SI unless ``units`` says otherwise):

**YAML / JSON** (parsed by robocell's located document reader)::

    # point-to-point quintic (zero velocity and acceleration at both ends)
    type: quintic
    units: {angle: deg, length: m}   # optional; default rad and m
    q0: [0, -30]
    q1: [90, 45]
    T: 1.5                            # s
    samples: 301                      # optional (default 201)
    payload: {mass: 2.0, com: [0, 0, 0.05], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}  # optional

    # or sampled joint values (q̇, q̈ by finite differences unless given)
    type: samples
    t: [0, 0.1, 0.2, ...]
    q: [[...], [...], ...]            # len(t) rows × n joints
    qd: ...                           # optional
    qdd: ...                          # optional

**Motion plans** of ``robocell traj`` (robocell.motion, ``family``/``points`` keys, see
docs/motion.md) are read with :func:`robocell.motion.read_plan`; their spline (after the
plan's scaling) is sampled at the plan's ``samples`` times.

**CSV**: a header ``t,q1,...,qn`` (any joint names after ``t``), then one row per
sample, SI units; optional further columns named ``qd_<name>`` and ``qdd_<name>``.
Without them q̇ and q̈ are central differences (second order, one-sided at the ends).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robocell._reader import Doc, clip, read_document, read_table
from robocell.dynamics.results import Payload
from robocell.errors import InputError

Array = NDArray[np.float64]


@dataclass(frozen=True)
class SampledMotion:
    """Joint-space samples: ``t`` (N,) s; ``q``, ``qd``, ``qdd`` (N, n) SI."""

    t: Array
    q: Array
    qd: Array
    qdd: Array
    payload: Payload | None = None


def quintic(q0: Any, q1: Any, T: float, samples: int = 201) -> SampledMotion:
    """Point-to-point quintic q(t) = q0 + (q1 − q0)(10s³ − 15s⁴ + 6s⁵), s = t/T."""
    a0 = np.asarray(q0, dtype=float).reshape(-1)
    a1 = np.asarray(q1, dtype=float).reshape(-1)
    if a0.shape != a1.shape:
        raise InputError(f"q0 has {a0.size} values, q1 has {a1.size}")
    if not (np.isfinite(T) and T > 0):
        raise InputError(f"T must be > 0 s, got {T}")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)):
        raise InputError(f"samples must be a whole number ≥ 2, got {clip(repr(samples))}")
    if samples < 2:
        raise InputError(f"samples must be ≥ 2, got {samples}")
    if samples > MAX_SAMPLES:
        raise InputError(
            f"samples = {clip(samples)} is too large: {int(samples) * len(a0) * 4 * 8} bytes of samples "
            f"would be needed; the limit is {MAX_SAMPLES} samples"
        )
    t = np.linspace(0.0, T, samples)
    s = (t / T)[:, None]
    d = (a1 - a0)[None, :]
    q = a0 + d * (10 * s**3 - 15 * s**4 + 6 * s**5)
    qd = d * (30 * s**2 - 60 * s**3 + 30 * s**4) / T
    qdd = d * (60 * s - 180 * s**2 + 120 * s**3) / T**2
    return SampledMotion(t, q, qd, qdd)


def differentiate(t: Array, q: Array) -> tuple[Array, Array]:
    """q̇, q̈ by second-order finite differences on (possibly uneven) samples."""
    if len(t) < 3:
        raise InputError("at least 3 samples are needed to differentiate q(t)")
    qd = np.gradient(q, t, axis=0, edge_order=2)
    qdd = np.gradient(qd, t, axis=0, edge_order=2)
    return qd, qdd


#: Most samples of one motion (a quintic's ``samples``, a samples file's rows); raise
#: it with ``max_samples`` (``robocell dyn --max-samples``).
MAX_SAMPLES = 1_000_000

_FIELDS = {
    "quintic": ("type", "units", "q0", "q1", "T", "samples", "payload"),
    "samples": ("type", "units", "t", "q", "qd", "qdd", "payload"),
}
_UNITS = ("angle", "length")


def _scale(doc: Doc, units: Any, prismatic: list[bool] | None, n: int, field: str) -> Array:
    """Per-joint factor to SI from the file's ``units`` (rad/deg for revolute, m/mm for prismatic)."""
    if prismatic is not None and n != len(prismatic):
        raise doc.error(field, f"has {n} joint values, the robot has {len(prismatic)} joints")
    u = doc.mapping("units", units, _UNITS) if units is not None else {}
    angle = doc.choice("units.angle", u.get("angle", "rad"), ("rad", "deg"))
    length = doc.choice("units.length", u.get("length", "m"), ("m", "mm"))
    a = np.pi / 180 if angle == "deg" else 1.0
    ln = 1e-3 if length == "mm" else 1.0
    if prismatic is None:
        return np.full(n, a)
    return np.array([ln if p else a for p in prismatic])


def read_motion(
    path: str | Path, prismatic: list[bool] | None = None, max_samples: int = MAX_SAMPLES
) -> SampledMotion:
    """Read a motion file (.yaml/.yml/.json or .csv); see the module docs.

    Errors name ``file:line:col: at field``; unknown fields (``unit:`` for ``units:``)
    are errors listing the valid names; more than ``max_samples`` samples are refused.
    """
    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: no such motion file")
    if p.suffix.lower() == ".csv":
        return _read_csv(p, prismatic, max_samples)
    doc = read_document(p, "motion file")
    top = doc.value
    if isinstance(top, dict) and "type" not in top and ("family" in top or "points" in top):
        return _from_motion_plan(p, prismatic, max_samples)
    if not isinstance(top, dict):
        raise doc.error("", "a motion file must be a mapping with `type: quintic` or `type: samples`")
    kind = doc.choice("type", top.get("type"), tuple(_FIELDS))
    required = ("t", "q") if kind == "samples" else ("q0", "q1", "T")
    doc.mapping("", top, _FIELDS[kind], required=required)
    try:
        payload = Payload.coerce(top.get("payload"))
    except InputError as e:
        raise doc.error("payload", e.message) from None
    if kind == "quintic":
        return _quintic(doc, top, prismatic, payload, max_samples)
    return _samples(doc, top, prismatic, payload, max_samples)


def _quintic(
    doc: Doc, top: dict[str, Any], prismatic: list[bool] | None, payload: Payload | None, max_samples: int
) -> SampledMotion:
    q0 = np.asarray(doc.numbers("q0", top["q0"]))
    q1 = np.asarray(doc.numbers("q1", top["q1"]))
    if q0.shape != q1.shape:
        raise doc.error("q1", f"has {q1.size} values, q0 has {q0.size}")
    k = _scale(doc, top.get("units"), prismatic, q0.size, "q0")
    T = doc.number("T", top["T"])
    if T <= 0:
        raise doc.error("T", f"T must be > 0 s, got {T:g}")
    samples = doc.count("samples", top.get("samples", 201), 2, max_samples, "raise it with --max-samples")
    m = quintic(q0 * k, q1 * k, T, samples)
    return SampledMotion(m.t, m.q, m.qd, m.qdd, payload)


def _samples(
    doc: Doc, top: dict[str, Any], prismatic: list[bool] | None, payload: Payload | None, max_samples: int
) -> SampledMotion:
    t = np.asarray(doc.numbers("t", top["t"]))
    if len(t) > max_samples:
        raise doc.error("t", f"{len(t)} samples, more than the limit of {max_samples} (--max-samples)")
    raw = top["q"]
    if isinstance(raw, list) and raw and not isinstance(raw[0], list):
        raw = [[v] for v in raw]
    q = np.asarray(doc.matrix("q", raw), dtype=float).reshape(len(raw), -1)
    if q.shape[0] != len(t):
        raise doc.error("q", f"expected shape ({len(t)}, n): one row per time in `t`, got {q.shape[0]} rows")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        msg = f"times must increase: t[{i}] = {t[i]:g} s after t[{i - 1}] = {t[i - 1]:g} s"
        raise doc.error(f"t[{i}]", msg)
    k = _scale(doc, top.get("units"), prismatic, q.shape[1], "q")
    q = q * k
    if "qd" in top and "qdd" in top:
        qd = np.asarray(doc.matrix("qd", top["qd"], q.shape[1]), dtype=float).reshape(-1, q.shape[1])
        qdd = np.asarray(doc.matrix("qdd", top["qdd"], q.shape[1]), dtype=float).reshape(-1, q.shape[1])
        for name, a in (("qd", qd), ("qdd", qdd)):
            if a.shape[0] != len(t):
                raise doc.error(name, f"expected shape ({len(t)}, {q.shape[1]}), got {a.shape}")
        qd, qdd = qd * k, qdd * k
    elif "qd" in top or "qdd" in top:
        raise doc.error("qd" if "qd" in top else "qdd", "give both `qd` and `qdd`, or neither")
    else:
        if len(t) < 3:
            raise doc.error("t", "at least 3 samples are needed to differentiate q(t)")
        qd, qdd = differentiate(t, q)
    return SampledMotion(t, q, qd, qdd, payload)


def _from_motion_plan(p: Path, prismatic: list[bool] | None, max_samples: int) -> SampledMotion:
    """A ``robocell traj`` plan file (robocell.motion): its spline after the requested
    scaling, sampled at the plan's ``samples`` uniform times."""
    from robocell.motion import read_plan

    plan = read_plan(p)
    spline = plan.spline
    if prismatic is not None and spline.n_joints != len(prismatic):
        raise InputError(f"{p}: the plan has {spline.n_joints} joints, the robot has {len(prismatic)}")
    n = max(int(plan.samples), 3)
    if n > max_samples:
        raise InputError(f"{p}: at `samples`: {n} is too large: the limit is {max_samples} (--max-samples)")
    t = np.linspace(0.0, spline.duration, n)
    q, qd, qdd = spline.sample(t)
    return SampledMotion(
        t, np.asarray(q, dtype=float), np.asarray(qd, dtype=float), np.asarray(qdd, dtype=float)
    )


def _read_csv(p: Path, prismatic: list[bool] | None, max_samples: int) -> SampledMotion:
    table = read_table(p, "motion CSV")
    header = table.header
    if header[0] != "t":
        raise table.error(1, f"the first column must be `t`, got `{clip(header[0])}`")
    if len(table.rows) < 1:
        raise table.error(None, "a motion CSV needs a header `t,q1,...` and at least one row")
    if len(table.rows) > max_samples:
        n = len(table.rows)
        raise table.error(None, f"{n} samples, more than the limit of {max_samples} (--max-samples)")
    data = np.array([r for _, r in table.rows], dtype=float)
    t = data[:, 0]
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        line = table.rows[int(bad[0]) + 1][0]
        raise table.error(line, f"times in column t must increase (t = {t[int(bad[0]) + 1]:g} s)")
    qcols = [i for i, h in enumerate(header) if i > 0 and not h.startswith(("qd_", "qdd_"))]
    names = [header[i] for i in qcols]
    if prismatic is not None and len(names) != len(prismatic):
        raise table.error(1, f"{len(names)} joint columns, the robot has {len(prismatic)} joints")
    for h in header[1:]:
        if h.startswith(("qd_", "qdd_")) and h.split("_", 1)[1] not in names:
            raise table.error(1, f"column `{clip(h)}` names no joint column; joints: {', '.join(names)}")
    q = data[:, qcols]
    qd_cols = [header.index(f"qd_{n}") for n in names if f"qd_{n}" in header]
    qdd_cols = [header.index(f"qdd_{n}") for n in names if f"qdd_{n}" in header]
    if len(qd_cols) == len(names) and len(qdd_cols) == len(names):
        qd, qdd = data[:, qd_cols], data[:, qdd_cols]
    else:
        if len(t) < 3:
            raise table.error(None, "at least 3 samples are needed to differentiate q(t)")
        qd, qdd = differentiate(t, q)
    return SampledMotion(t, q, qd, qdd)
