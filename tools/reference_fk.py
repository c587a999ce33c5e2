#!/usr/bin/env python3
"""Independent reference forward kinematics for the robocell model zoo.

Reads every ``python/robocell/models/<robot>.yaml`` with PyYAML (not with robocell),
builds T_0n = base · T_01 · … · T_{n-1,n} · tool with plain numpy written directly from
the DH definitions, and writes ``reference/fk/<robot>.json``.

    standard (distal) DH:  T_{i-1,i} = Rz(θ_i) · Tz(s_i) · Tx(a_i) · Rx(α_i)
    modified (Craig) DH:   T_{i-1,i} = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(s_i)

The joint variable q (SI: rad for revolute, m for prismatic) replaces the field written
``q``; the row's ``offset`` (file units) is added to it. base/tool are ``{xyz, rpy}``
(rpy = roll, pitch, yaw; R = Rz(yaw) · Ry(pitch) · Rx(roll)) or ``{matrix}``.

Besides the generic product, the script checks some robots against closed forms that do
not use the DH product at all (Puma 560: Paul & Shimano-style closed form; R-P arm:
textbook eq. 8.9; two-link arm: fig. 8.5 projection equations; PPP and cylindrical arms:
textbook §8.2), and each generic product against an elementwise matrix written out as in
textbook eq. 4.1 (standard, (2,2) typo corrected) or Craig's eq. 3.6 (modified).

Requires numpy and PyYAML. Run from the repository root:

    python tools/reference_fk.py            # rewrite reference/fk/*.json
    python tools/reference_fk.py --check    # verify the committed files still agree
    python tools/reference_fk.py --check --rtb   # … and compare with Robotics Toolbox
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "python" / "robocell" / "models"
OUT = ROOT / "reference" / "fk"
SEED = 20261212
N_CASES = 5
LENGTH = {"m": 1.0, "cm": 0.01, "mm": 0.001}
ANGLE = {"rad": 1.0, "deg": math.pi / 180.0}


# ---- elementary transforms -------------------------------------------------------------


def rot_x(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def trans(x: float, y: float, z: float) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = [x, y, z]
    return t


def standard_dh(theta: float, s: float, a: float, alpha: float) -> np.ndarray:
    """Rz(θ) Tz(s) Tx(a) Rx(α) as a product of elementary transforms."""
    return rot_z(theta) @ trans(0, 0, s) @ trans(a, 0, 0) @ rot_x(alpha)


def modified_dh(alpha_prev: float, a_prev: float, theta: float, s: float) -> np.ndarray:
    """Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(s_i) as a product of elementary transforms."""
    return rot_x(alpha_prev) @ trans(a_prev, 0, 0) @ rot_z(theta) @ trans(0, 0, s)


def standard_dh_closed(theta: float, s: float, a: float, alpha: float) -> np.ndarray:
    """Textbook eq. 4.1 (§4.2) with its printed (2,2) element cθ·sα corrected to cθ·cα."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0, sa, ca, s],
            [0, 0, 0, 1.0],
        ]
    )


def modified_dh_closed(alpha_prev: float, a_prev: float, theta: float, s: float) -> np.ndarray:
    """Craig, Introduction to Robotics, eq. (3.6)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha_prev), math.sin(alpha_prev)
    return np.array(
        [
            [ct, -st, 0, a_prev],
            [st * ca, ct * ca, -sa, -sa * s],
            [st * sa, ct * sa, ca, ca * s],
            [0, 0, 0, 1.0],
        ]
    )


def fixed_transform(desc: dict | None, lu: float, au: float) -> np.ndarray:
    if not desc:
        return np.eye(4)
    if "matrix" in desc:
        m = np.array(desc["matrix"], dtype=float)
        m[:3, 3] *= lu
        return m
    x, y, z = (float(v) * lu for v in desc.get("xyz", [0, 0, 0]))
    roll, pitch, yaw = (float(v) * au for v in desc.get("rpy", [0, 0, 0]))
    return trans(x, y, z) @ rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


# ---- the robot as read from its file ----------------------------------------------------


class Robot:
    def __init__(self, path: Path):
        with path.open(encoding="utf-8") as f:
            self.doc = yaml.safe_load(f)
        d = self.doc
        self.name = d["name"]
        self.convention = d.get("convention", "standard")
        units = d.get("units", {})
        self.lu = LENGTH[units.get("length", "m")]
        self.au = ANGLE[units.get("angle", "rad")]
        self.rows = d["joints"]
        self.n = len(self.rows)
        self.base = fixed_transform(d.get("base"), self.lu, self.au)
        self.tool = fixed_transform(d.get("tool"), self.lu, self.au)
        self.revolute = []
        for i, r in enumerate(self.rows):
            for key in ("a", "alpha", "theta", "s"):
                v = r[key]
                if not (v == "q" or isinstance(v, (int, float))):
                    raise ValueError(f"{self.name} joint {i}: {key} = {v!r} is not a number")
            if (r["theta"] == "q") == (r["s"] == "q"):
                raise ValueError(f"{self.name} joint {i}: exactly one of theta/s must be q")
            self.revolute.append(r["theta"] == "q")

    def limits_si(self) -> list[tuple[float, float]]:
        out = []
        for r, rev in zip(self.rows, self.revolute, strict=True):
            u = self.au if rev else self.lu
            lo, hi = r["limits"]
            out.append((lo * u, hi * u))
        return out

    def joint_values(self, i: int, q: float) -> tuple[float, float, float, float]:
        """(theta, s, a, alpha) in SI for joint i at joint variable q (SI)."""
        r = self.rows[i]
        au, lu = self.au, self.lu
        off = float(r.get("offset", 0.0))
        if self.revolute[i]:
            theta = q + off * au
            s = float(r["s"]) * lu
        else:
            theta = float(r["theta"]) * au
            s = q + off * lu
        return theta, s, float(r["a"]) * lu, float(r["alpha"]) * au

    def link(self, i: int, q: float, closed: bool = False) -> np.ndarray:
        theta, s, a, alpha = self.joint_values(i, q)
        if self.convention == "standard":
            f = standard_dh_closed if closed else standard_dh
            return f(theta, s, a, alpha)
        if self.convention == "modified":
            f = modified_dh_closed if closed else modified_dh
            return f(alpha, a, theta, s)
        raise ValueError(f"unknown convention {self.convention}")

    def fk(self, q, closed: bool = False) -> np.ndarray:
        t = self.base.copy()
        for i, qi in enumerate(q):
            t = t @ self.link(i, float(qi), closed)
        return t @ self.tool


# ---- independent closed forms -----------------------------------------------------------


def puma_closed_form(rob: Robot, q) -> np.ndarray:
    """Puma 560 T_06 in closed form (the Paul & Shimano 1979 / Paul 1981 solution,
    written for Corke's link twists α = +90°, 0, −90°, +90°, −90°, 0; Paul and Lee use
    the opposite signs, which flips the sign of the d3 term and of q5). Not a DH product:

        r  = a2·c2 + a3·c23 − d4·s23
        p  = [c1·r + s1·d3,  s1·r − c1·d3,  a2·s2 + a3·s23 + d4·c23]   (wrist centre, d6 = 0)
        R_03 columns: x3 = [c1c23, s1c23, s23], y3 = [−s1, c1, 0], z3 = [−c1s23, −s1s23, c23]
        R_36 = Rz(q4)·Ry(−q5)·Rz(q6)   (the spherical wrist, written out elementwise)
    """
    q1, q2, q3, q4, q5, q6 = q
    a2 = float(rob.rows[1]["a"]) * rob.lu
    a3 = float(rob.rows[2]["a"]) * rob.lu
    d3 = float(rob.rows[2]["s"]) * rob.lu
    d4 = float(rob.rows[3]["s"]) * rob.lu
    c1, s1 = math.cos(q1), math.sin(q1)
    c2, s2 = math.cos(q2), math.sin(q2)
    c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
    c4, s4 = math.cos(q4), math.sin(q4)
    c5, s5 = math.cos(q5), math.sin(q5)
    c6, s6 = math.cos(q6), math.sin(q6)
    r = a2 * c2 + a3 * c23 - d4 * s23
    p = np.array([c1 * r + s1 * d3, s1 * r - c1 * d3, a2 * s2 + a3 * s23 + d4 * c23])
    r03 = np.array(
        [
            [c1 * c23, -s1, -c1 * s23],
            [s1 * c23, c1, -s1 * s23],
            [s23, 0, c23],
        ]
    )
    r36 = np.array(
        [
            [c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, -c4 * s5],
            [s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, -s4 * s5],
            [s5 * c6, -s5 * s6, c5],
        ]
    )
    t = np.eye(4)
    t[:3, :3] = r03 @ r36
    t[:3, 3] = p
    return rob.base @ t @ rob.tool


def check_closed_forms(rob: Robot, q, t: np.ndarray) -> list[str]:
    """Independent checks; returns the names of the checks applied."""
    done = []
    p = t[:3, 3]
    if rob.name == "puma560":
        np.testing.assert_allclose(t, puma_closed_form(rob, q), atol=1e-12)
        done.append("Paul-Shimano closed form")
    elif rob.name == "panda":
        # franka_description's URDF joint origins (xyz, rpy) — a joint-by-joint description
        # that is not the DH table — each followed by Rz(q_i); then the fixed flange joint.
        h = math.pi / 2
        origins = [
            ((0, 0, 0.333), (0, 0, 0)),
            ((0, 0, 0), (-h, 0, 0)),
            ((0, -0.316, 0), (h, 0, 0)),
            ((0.0825, 0, 0), (h, 0, 0)),
            ((-0.0825, 0.384, 0), (-h, 0, 0)),
            ((0, 0, 0), (h, 0, 0)),
            ((0.088, 0, 0), (h, 0, 0)),
        ]
        u = np.eye(4)
        for (xyz, rpy), qi in zip(origins, q, strict=True):
            u = u @ trans(*xyz) @ rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0]) @ rot_z(qi)
        u = rob.base @ u @ trans(0, 0, 0.107)
        np.testing.assert_allclose(t, u, atol=1e-12)
        done.append("franka_description URDF joint origins")
    elif rob.name == "irb140" and not any(q):
        # ABB calibration pose: upper arm vertical, forearm horizontal, flange facing +x0,
        # flange centre at (a1 + d4 + d6, 0, d1 + a2) = (0.515, 0, 0.712) m.
        np.testing.assert_allclose(t[:3, 3], [0.515, 0, 0.712], atol=1e-12)
        np.testing.assert_allclose(t[:3, 2], [1, 0, 0], atol=1e-12)
        done.append("ABB calibration pose at q = 0")
    elif rob.name == "rp_arm":
        l2 = float(rob.rows[1]["offset"]) * rob.lu
        q1, q2 = q
        np.testing.assert_allclose(p, [(l2 + q2) * math.cos(q1), (l2 + q2) * math.sin(q1), 0], atol=1e-12)
        done.append("textbook eq. (8.9)")
    elif rob.name == "two_link_planar":
        b1, b2 = (float(r["a"]) * rob.lu for r in rob.rows)
        q1, q2 = q
        np.testing.assert_allclose(
            p,
            [b1 * math.cos(q1) + b2 * math.cos(q1 + q2), b1 * math.sin(q1) + b2 * math.sin(q1 + q2), 0],
            atol=1e-12,
        )
        np.testing.assert_allclose(t[:3, :3], rot_z(q1 + q2)[:3, :3], atol=1e-12)
        done.append("fig. 8.5 projection equations")
    elif rob.name == "cartesian_ppp":
        q1, q2, q3 = q
        np.testing.assert_allclose(t, trans(q3, q2, q1), atol=1e-12)
        done.append("§8.2 example 1: q1 = z, q2 = y, q3 = x")
    elif rob.name == "cylindrical":
        q1, q2, q3 = q
        np.testing.assert_allclose(p, [q3 * math.cos(q1), q3 * math.sin(q1), q2], atol=1e-12)
        done.append("§8.2 example 2: (q3 cos q1, q3 sin q1, q2)")
    elif rob.name == "textbook_rpr":
        # hand-multiplied T_03 for the fig. 5.2 table (θ2 = π, α2 = π/2, α3 = −π/2)
        a2 = float(rob.rows[1]["a"]) * rob.lu
        a3 = float(rob.rows[2]["a"]) * rob.lu
        q1, q2, q3 = q
        c1, s1, c3, s3 = math.cos(q1), math.sin(q1), math.cos(q3), math.sin(q3)
        expect = np.array(
            [
                [-c1 * c3, s1, c1 * s3, -c1 * (a2 + a3 * c3)],
                [-s1 * c3, -c1, s1 * s3, -s1 * (a2 + a3 * c3)],
                [s3, 0, c3, q2 + a3 * s3],
                [0, 0, 0, 1.0],
            ]
        )
        np.testing.assert_allclose(t, expect, atol=1e-12)
        done.append("hand-multiplied closed form of T_03 for fig. 5.2")
    return done


# ---- cases ------------------------------------------------------------------------------


def cases_for(rob: Robot, rng: np.random.Generator) -> list[np.ndarray]:
    lims = rob.limits_si()
    zero = np.array([min(max(0.0, lo), hi) for lo, hi in lims])
    qs = [zero]
    while len(qs) < N_CASES:
        qs.append(np.array([rng.uniform(lo, hi) for lo, hi in lims]))
    return qs


def inertia_warnings(rob: Robot) -> list[str]:
    out = []
    for i, r in enumerate(rob.rows):
        link = r.get("link")
        if not link or "inertia" not in link:
            continue
        v = link["inertia"]
        if len(v) == 6:
            ixx, iyy, izz, ixy, iyz, ixz = v
            m = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], dtype=float)
        else:
            m = np.array(v, dtype=float)
        ev = np.linalg.eigvalsh(m)
        if ev.min() < -1e-12:
            out.append(f"joint {i}: inertia not positive semidefinite {ev}")
        e = sorted(ev)
        if e[0] + e[1] < e[2] - 1e-12:
            out.append(f"joint {i}: principal moments violate the triangle inequality {e}")
    return out


def build(path: Path, rng: np.random.Generator) -> tuple[dict, list[str]]:
    rob = Robot(path)
    cases = []
    checks: set[str] = set()
    for q in cases_for(rob, rng):
        t = rob.fk(q)
        np.testing.assert_allclose(t, rob.fk(q, closed=True), atol=1e-12)
        checks.update(check_closed_forms(rob, q, t))
        cases.append({"q": [float(v) for v in q], "T": [[float(x) for x in row] for row in t]})
    src = (
        "tools/reference_fk.py: numpy product of "
        + (
            "standard DH Rz(theta)Tz(s)Tx(a)Rx(alpha)"
            if rob.convention == "standard"
            else "modified DH Rx(alpha_prev)Tx(a_prev)Rz(theta)Tz(s)"
        )
        + f" from python/robocell/models/{path.name}, base and tool included; "
        + "cross-checked against the elementwise DH matrix"
        + "".join(f"; {c}" for c in sorted(checks))
        + f". Seed {SEED}; q in SI (rad, m), the joint offset is added inside."
    )
    types = "".join("R" if rev else "P" for rev in rob.revolute)
    return (
        {
            "robot": rob.name,
            "convention": rob.convention,
            "joint_types": types,
            "units": "q: rad (R) or m (P); T: translation in m",
            "source": src,
            "cases": cases,
        },
        inertia_warnings(rob),
    )


def dump(data: dict) -> str:
    """JSON with one line per case field and per matrix row (shortest round-trip floats)."""
    head = {k: v for k, v in data.items() if k != "cases"}
    lines = ["{"]
    for k, v in head.items():
        lines.append(f" {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)},")
    lines.append(' "cases": [')
    for i, case in enumerate(data["cases"]):
        rows = ",\n   ".join(json.dumps(r) for r in case["T"])
        sep = "," if i + 1 < len(data["cases"]) else ""
        lines.append(f'  {{"q": {json.dumps(case["q"])},\n   "T": [{rows}]}}{sep}')
    lines.append(" ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def cross_check_rtb() -> int:
    """Optional: compare the written files with Robotics Toolbox for Python's DH models
    (``pip install roboticstoolbox-python``). Known, intended differences are undone first:
    RTB's UR5 has d1 = 0.089459 (UR publishes 0.089159), its Panda carries the Franka Hand
    as tool, our IRB 140 has q2 = RTB q2 + 90°."""
    import warnings

    warnings.filterwarnings("ignore")
    import roboticstoolbox as rtb  # noqa: PLC0415 (optional dependency)
    from spatialmath import SE3  # noqa: PLC0415

    dh = rtb.models.DH
    ur5 = dh.UR5()
    ur5.links[0].d = 0.089159
    panda = dh.Panda()
    panda.tool = SE3()
    puma = dh.Puma560()
    if abs(puma.links[0].d) < 1e-12:  # RTB versions without the shoulder height in d1
        puma.base = SE3(0, 0, 0.67183)
    shift = np.array([0, -math.pi / 2, 0, 0, 0, 0])
    models = {
        "puma560": (puma, None),
        "stanford": (dh.Stanford(), None),
        "ur5": (ur5, None),
        "panda": (panda, None),
        "scara": (dh.Cobra600(), None),
        "irb140": (dh.IRB140(), shift),
    }
    status = 0
    for name, (robot, dq) in models.items():
        data = json.loads((OUT / f"{name}.json").read_text(encoding="utf-8"))
        worst = 0.0
        for case in data["cases"]:
            q = np.array(case["q"]) + (0 if dq is None else dq)
            worst = max(worst, float(np.abs(robot.fkine(q).A - np.array(case["T"])).max()))
        ok = worst < 1e-9
        status |= not ok
        print(f"RTB {name:10s} max |T_ref - T_rtb| = {worst:.2e} {'ok' if ok else 'MISMATCH'}")
    return status


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with committed files")
    ap.add_argument(
        "--rtb", action="store_true", help="also compare with Robotics Toolbox for Python (if installed)"
    )
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    status = 0
    for path in sorted(MODELS.glob("*.yaml")):
        rng = np.random.default_rng([SEED, sum(path.stem.encode())])
        data, warnings = build(path, rng)
        for w in warnings:
            print(f"warning: {path.name}: {w}")
        target = OUT / f"{path.stem}.json"
        if args.check:
            old = json.loads(target.read_text(encoding="utf-8"))
            for c_old, c_new in zip(old["cases"], data["cases"], strict=True):
                if not (
                    np.allclose(c_old["q"], c_new["q"], atol=0)
                    and np.allclose(c_old["T"], c_new["T"], atol=1e-12)
                ):
                    print(f"MISMATCH {target.name} q={c_new['q']}")
                    status = 1
        else:
            target.write_text(dump(data), encoding="utf-8")
            print(f"wrote {target.relative_to(ROOT)} ({len(data['cases'])} cases)")
    if args.rtb:
        status |= cross_check_rtb()
    return status


if __name__ == "__main__":
    sys.exit(main())
