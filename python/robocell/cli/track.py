"""``robocell track``: follow a cartesian path with inverse kinematics (textbook §8.3).

Path files:

- CSV with a header: ``t,x,y,z`` and optionally three angle columns (named for
  ``--angles``: ``roll,pitch,yaw`` / ``psi,theta,phi`` / ``phi,theta,psi``); one pose
  per row (missing angles: the orientation of the first row's start pose, identity).
- YAML/JSON: ``units: {length: m|mm, angle: rad|deg}``, ``angles: rpy|zxz|zyz``,
  optional ``q0``, and either ``poses: [{t, xyz, angles}]`` or
  ``segments: [{type: line|arc, from: [x,y,z,a,b,c], to: [...], via: [x,y,z] (arc),
  duration: s, samples: N, law: linear|cosine}]``.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np

from robocell import _native
from robocell._reader import Doc, clip, read_document, read_table
from robocell.cli._common import add_robot_argument, load_robot, print_json
from robocell.errors import InputError

ANGLE_NAMES = {
    "rpy": ("roll", "pitch", "yaw"),
    "zxz": ("psi", "theta", "phi"),
    "zyz": ("phi", "theta", "psi"),
}


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("track", help="track a cartesian path: joint table, rates, jumps, path deviation")
    add_robot_argument(p)
    p.add_argument("path", help="path file (.csv, .yaml, .json)")
    p.add_argument(
        "--angles", choices=list(ANGLE_NAMES), default=None, help="angle convention (CSV; default rpy)"
    )
    p.add_argument("--deg", action="store_true", help="CSV angles in degrees")
    p.add_argument("--mm", action="store_true", help="CSV lengths in millimetres")
    p.add_argument("--q0", help="start configuration in SI (rad, m), comma separated")
    p.add_argument(
        "--law",
        choices=["linear", "lagrange", "spline"],
        default="spline",
        help="joint law for the deviation",
    )
    p.add_argument(
        "--max-samples", type=int, default=MAX_PATH_SAMPLES, help="most poses of the path (docs/limits.md)"
    )
    p.add_argument("--jump", type=float, default=0.5, help="joint step reported as a jump (rad or m)")
    p.add_argument("--plot", metavar="OUT", help="plot joints vs time and the deviation (SVG/PNG)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run)


def _rot(angles: list[float], conv: str, deg: bool) -> np.ndarray:
    a = [math.radians(v) if deg else float(v) for v in angles]
    return np.asarray(_native.euler_to_matrix(a, conv))


def _pose(vals: list[float], conv: str, deg: bool, scale: float, what: str) -> np.ndarray:
    if len(vals) not in (3, 6):
        raise InputError(f"{what}: give x,y,z or x,y,z,a,b,c, got {len(vals)} values")
    T = np.eye(4)
    T[:3, 3] = np.asarray(vals[:3], dtype=float) * scale
    if len(vals) == 6:
        T[:3, :3] = _rot(list(vals[3:]), conv, deg)
    return T


#: Most poses of one path (every pose is one IK solve); raise with ``--max-samples``.
MAX_PATH_SAMPLES = 100_000
_PATH_FIELDS = ("units", "angles", "q0", "poses", "segments")
_POSE_FIELDS = ("t", "xyz", "angles")
_SEGMENT_FIELDS = ("type", "from", "to", "via", "duration", "samples", "law")


def read_csv(
    path: Path, conv: str, deg: bool, mm: bool, max_samples: int = MAX_PATH_SAMPLES
) -> tuple[np.ndarray, np.ndarray, Any]:
    table = read_table(path, "path file")
    header = [h.lower() for h in table.header]
    names = ANGLE_NAMES[conv]
    need = ["t", "x", "y", "z"]
    if not all(h in header for h in need):
        raise table.error(1, f"the header must name t,x,y,z (and optionally {','.join(names)})")
    has_angles = all(n in header for n in names)
    known = need + list(names)
    extra = [h for h in header if h not in known]
    if extra:
        raise table.error(1, f"unknown column `{clip(extra[0])}`; valid columns: {', '.join(known)}")
    if len(table.rows) > max_samples:
        n = len(table.rows)
        raise table.error(None, f"{n} poses, more than the limit of {max_samples} (--max-samples)")
    ts, poses = [], []
    for ln, row in table.rows:
        rec = dict(zip(header, row, strict=True))
        vals = [rec["x"], rec["y"], rec["z"]] + ([rec[n] for n in names] if has_angles else [])
        ts.append(rec["t"])
        poses.append(_pose(vals, conv, deg, 1e-3 if mm else 1.0, f"{path}:{ln}"))
    if len(ts) < 2:
        raise table.error(None, "a path needs at least two poses")
    return np.asarray(ts), np.asarray(poses), None


def read_yaml(path: Path, max_samples: int = MAX_PATH_SAMPLES) -> tuple[np.ndarray, np.ndarray, Any]:
    doc = read_document(path, "path file")
    top = doc.value
    if not isinstance(top, dict):
        raise doc.error("", "the path file must be a mapping with `poses` or `segments`")
    doc.mapping("", top, _PATH_FIELDS)
    units = doc.mapping("units", top.get("units") or {}, ("length", "angle"))
    length = doc.choice("units.length", units.get("length", "m"), ("m", "mm"))
    angle = doc.choice("units.angle", units.get("angle", "rad"), ("rad", "deg"))
    scale, deg = (1e-3 if length == "mm" else 1.0), angle == "deg"
    conv = doc.choice("angles", top.get("angles", "rpy"), tuple(ANGLE_NAMES))
    q0 = doc.numbers("q0", top["q0"]) if top.get("q0") is not None else None
    if "poses" in top and "segments" in top:
        raise doc.error("segments", "give `poses` or `segments`, not both")
    if "poses" in top:
        ts, poses = _poses(doc, top["poses"], conv, deg, scale, max_samples)
    elif "segments" in top:
        ts, poses = _segments(doc, top["segments"], conv, deg, scale, max_samples)
    else:
        raise doc.error("", "give `poses` or `segments`")
    if len(ts) < 2:
        raise doc.error("poses" if "poses" in top else "segments", "a path needs at least two poses")
    bad = np.flatnonzero(np.diff(ts) <= 0)
    if bad.size and "poses" in top:
        i = int(bad[0]) + 1
        raise doc.error(f"poses[{i}].t", f"times must increase: t = {ts[i]:g} s after {ts[i - 1]:g} s")
    return ts, poses, q0


def _poses(
    doc: Doc, raw: Any, conv: str, deg: bool, scale: float, max_samples: int
) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(raw, list):
        raise doc.error("poses", "expected a list of poses {t, xyz, angles}")
    if len(raw) > max_samples:
        raise doc.error("poses", f"{len(raw)} poses, more than the limit of {max_samples} (--max-samples)")
    ts, poses = [], []
    for i, p in enumerate(raw):
        where = f"poses[{i}]"
        doc.mapping(where, p, _POSE_FIELDS, required=("t", "xyz"))
        ts.append(doc.number(f"{where}.t", p["t"]))
        xyz = doc.numbers(f"{where}.xyz", p["xyz"], 3)
        ang = doc.numbers(f"{where}.angles", p["angles"], 3) if "angles" in p else []
        poses.append(_pose(xyz + ang, conv, deg, scale, f"{doc.file}: at `{where}`"))
    return np.asarray(ts), np.asarray(poses)


def _segments(
    doc: Doc, raw: Any, conv: str, deg: bool, scale: float, max_samples: int
) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(raw, list):
        raise doc.error("segments", "expected a list of segments {type, from, to, duration, samples, law}")
    ts_all: list[float] = []
    poses_all: list[np.ndarray] = []
    t_off = 0.0
    for i, s in enumerate(raw):
        where = f"segments[{i}]"
        doc.mapping(where, s, _SEGMENT_FIELDS, required=("from", "to", "duration"))
        kind = doc.choice(f"{where}.type", s.get("type", "line"), ("line", "arc"))
        ends = [_six_or_three(doc, f"{where}.{k}", s[k]) for k in ("from", "to")]
        a, b = (_pose(v, conv, deg, scale, f"{doc.file}: at `{where}`") for v in ends)
        dur = doc.number(f"{where}.duration", s["duration"], positive=True)
        n = doc.count(f"{where}.samples", s.get("samples", 21), 2, max_samples, "raise it with --max-samples")
        if len(ts_all) + n > max_samples:
            raise doc.error(
                f"{where}.samples", f"the path would have more than {max_samples} poses (--max-samples)"
            )
        law = doc.choice(f"{where}.law", s.get("law", "cosine"), ("linear", "cosine"))
        if kind == "line":
            t, p = _native.ik_line(a, b, dur, n, law)
        else:
            if "via" not in s:
                raise doc.error(where, "an arc needs via: [x, y, z]")
            via = [v * scale for v in doc.numbers(f"{where}.via", s["via"], 3)]
            t, p = _native.ik_arc(a, via, b, dur, n, law)
        tt = np.asarray(t) + t_off
        start = 1 if ts_all else 0
        ts_all.extend(tt[start:].tolist())
        poses_all.extend(list(np.asarray(p)[start:]))
        t_off = ts_all[-1]
    return np.asarray(ts_all), np.asarray(poses_all)


def _six_or_three(doc: Doc, path: str, raw: Any) -> list[float]:
    vals = doc.numbers(path, raw)
    if len(vals) not in (3, 6):
        raise doc.error(path, f"give x,y,z or x,y,z,a,b,c, got {len(vals)} values")
    return vals


def run(args: argparse.Namespace) -> int:

    robot = load_robot(args)
    path = Path(args.path)
    if not path.exists():
        raise InputError(f"{path}: no such path file")
    if path.suffix.lower() == ".csv":
        t, poses, q0 = read_csv(path, args.angles or "rpy", args.deg, args.mm, args.max_samples)
    elif path.suffix.lower() in (".yaml", ".yml", ".json"):
        t, poses, q0 = read_yaml(path, args.max_samples)
    else:
        raise InputError(f"{path}: path files are .csv, .yaml, .yml or .json")
    if args.q0 is not None:
        try:
            q0 = [float(v) for v in args.q0.replace(",", " ").split()]
        except ValueError:
            raise InputError(f"--q0: `{clip(args.q0)}` is not a comma-separated list of numbers") from None
    tr = robot.track(poses, t, q0, jump_threshold=args.jump)
    dev = robot.path_deviation(tr.t, tr.q, poses[:, :3, 3], law=args.law) if len(t) >= 2 else None
    record = {
        "robot": robot.name,
        "success": tr.success,
        "t": tr.t,
        "q": tr.q,
        "qd": tr.qd,
        "qdd": tr.qdd,
        "manipulability": tr.manipulability,
        "jumps": [j.__dict__ for j in tr.jumps],
        "failed": [k for k, s in enumerate(tr.solutions) if not s.success],
        "deviation": None
        if dev is None
        else {"max_m": dev.max, "segment": dev.segment, "t": dev.t, "law": args.law},
    }
    if args.plot:
        _plot(robot, tr, dev, args.plot)
    if args.json:
        print_json(record)
    else:
        print(
            f"{robot.name}: {len(t)} samples, "
            f"{'all solved' if tr.success else 'FAILED samples: ' + str(record['failed'])}"
        )
        print("   k        t  " + "  ".join(f"{n:>10}" for n in robot.joint_names))
        for k in range(len(t)):
            print(f"{k:>4} {tr.t[k]:>8.3f}  " + "  ".join(f"{v:>10.5f}" for v in tr.q[k]))
        k_min = int(np.argmin(tr.manipulability))
        print(f"smallest manipulability {tr.manipulability[k_min]:.3e} at sample {k_min}")
        for j in tr.jumps:
            print(f"jump at sample {j.index}: {j.kind} (joint {j.joint + 1}, step {j.step:+.4f})")
        if dev is not None:
            print(
                f"largest deviation from the path ({args.law} joint law): {dev.max * 1000:.4f} mm "
                f"in segment {dev.segment} at t = {dev.t:.3f} s"
            )
    return 0 if tr.success else 1


def _plot(robot: Any, tr: Any, dev: Any, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i, name in enumerate(robot.joint_names):
        axes[0].plot(tr.t, tr.q[:, i], marker=".", label=name)
    for j in tr.jumps:
        axes[0].axvline(tr.t[j.index], color="red", lw=0.8, ls="--")
    axes[0].set_ylabel("q (rad / m)")
    axes[0].legend(fontsize="small", ncol=3)
    axes[0].set_title(f"{robot.name}: joint table (red: jumps)")
    for i in range(tr.q.shape[1]):
        axes[1].plot(tr.t, tr.qd[:, i])
    axes[1].set_ylabel("q̇ (central differences)")
    axes[1].set_xlabel("t (s)")
    if dev is not None:
        axes[1].set_title(f"largest path deviation {dev.max * 1000:.3f} mm")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
