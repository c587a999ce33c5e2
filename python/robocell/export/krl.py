"""KRL for KUKA robot controllers (KUKA System Software 8 "Programming for system
integrators": PTP, AXIS, $VEL_AXIS, $ACC_AXIS, SIGNAL, WAIT FOR, WAIT SEC, PULSE).

Two files, as KUKA keeps a program: ``robocell_<robot>.src`` (the signal declarations,
the move to the start, the outputs as the cycle starts, the cycle in a ``LOOP``) and
``robocell_<robot>.dat`` (the joint targets, ``DECL AXIS`` in degrees for rotary and mm
for linear axes; at most six joints). Every joint move is a ``PTP`` to an ``AXIS`` target
(exact stop: no ``C_PTP``) after ``$VEL_AXIS[i]`` and ``$ACC_AXIS[i]``, the axis speed
and acceleration in % of the axis' maximum (the robot file's drive limit; where the file
gives none, of the plan's limit — set the axis' machine data to match). KRL takes
integer percentages 1…100: each is rounded **down** (never faster than planned; the move
may take slightly longer) and raised to 1 for axes that hardly move (the PTP is
synchronised to its leading axis, so a higher cap on them changes nothing); a percentage
above 100 is an error. Signals are declared by name (``SIGNAL di_TO1_done $IN[1]``).
"""

from __future__ import annotations

import math
import re

import numpy as np

from robocell.errors import InputError
from robocell.export.cycle import CycleProgram, Dwell, JointMove, PulseOutput, SetOutput, WaitInput
from robocell.export.text import header_lines

#: Axis speed and acceleration of the move to the cycle's start (%).
START_PERCENT = 10


def _axis(prog: CycleProgram, q: tuple[float, ...]) -> str:
    if len(q) > 6:
        raise InputError(f"KRL: robot {prog.robot} has {len(q)} joints; an AXIS target has A1…A6")
    vals = [
        v * 1000.0 if pr else math.degrees(v)
        for v, pr in zip(prog.controller_q(q), prog.prismatic, strict=True)
    ]
    return "{" + ",".join(f"A{i + 1} {v:.6f}" for i, v in enumerate(vals)) + "}"


def percentages(prog: CycleProgram, x: JointMove, start: tuple[float, ...]) -> tuple[list[int], list[int]]:
    """$VEL_AXIS and $ACC_AXIS (%) of the joint move ``x`` from ``start``: each joint's peak
    speed and acceleration in the synchronised move, in % of its drive limit, rounded down."""
    d = np.abs(np.subtract(x.q, start))
    scale = d / d[x.lead]
    out = []
    for peak, ref, what in ((x.v * scale, prog.vdrive, prog.vmax), (x.a * scale, prog.adrive, prog.amax)):
        pct = []
        for j, p in enumerate(peak):
            r = ref[j]
            v = 100.0 * float(p) / float(r if r is not None else what[j])
            if v > 100.0 + 1e-9:
                raise InputError(
                    f"KRL: {x.words}: axis {j + 1} needs {v:.1f} % of its limit; KRL's $VEL_AXIS/$ACC_AXIS "
                    "go to 100 %"
                )
            pct.append(max(1, min(100, math.floor(v + 1e-9))))
        out.append(pct)
    return out[0], out[1]


def below_one_percent(prog: CycleProgram, x: JointMove) -> bool:
    """Whether the leading joint of ``x`` needs less than KRL's least 1 % of its speed or
    acceleration limit (then the move is faster than planned; the program says so)."""
    dv, da = prog.vdrive[x.lead], prog.adrive[x.lead]
    r_v = dv if dv is not None else prog.vmax[x.lead]
    r_a = da if da is not None else prog.amax[x.lead]
    return 100.0 * x.v / r_v < 1.0 or 100.0 * x.a / r_a < 1.0


def krl(prog: CycleProgram, name: str | None = None) -> tuple[str, str]:
    """The cycle program as KRL: (the .src text, the .dat text). ``name``: the program's
    name, which KUKA wants equal to the files' name (default ``robocell_<robot>``)."""
    name = name or "robocell_" + re.sub(r"[^A-Za-z0-9_]", "_", prog.robot)
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]{0,23}", name):
        raise InputError(
            f"KRL: the program name `{name[:40]}` (the file's name) is not a KRL name: a letter or _, "
            "then letters, digits or _, at most 24 characters"
        )
    dat = [f"DEFDAT {name}", f"  DECL AXIS XRC_START={_axis(prog, prog.start)}"]
    body: list[str] = []
    here, k = prog.start, 0
    fast: list[str] = []
    for step in prog.steps:
        body.append(f"    ; {step.words}")
        for x in step.items:
            if isinstance(x, JointMove):
                k += 1
                tgt = f"XRC_M{x.move}_{k}"
                dat.append(f"  DECL AXIS {tgt}={_axis(prog, x.q)}")
                vel, acc = percentages(prog, x, here)
                if below_one_percent(prog, x):
                    fast.append(x.words)
                body += [f"    $VEL_AXIS[{i + 1}]={v}" for i, v in enumerate(vel)]
                body += [f"    $ACC_AXIS[{i + 1}]={v}" for i, v in enumerate(acc)]
                body.append(f"    PTP {tgt} ; {x.words} ({x.duration:.3f} s planned)")
                here = x.q
            elif isinstance(x, SetOutput):
                body.append(f"    {x.signal.name}={'TRUE' if x.value else 'FALSE'} ; {x.words}")
            elif isinstance(x, PulseOutput):
                body.append(f"    PULSE({x.signal.name}, TRUE, {x.length:.3f}) ; {x.words}")
            elif isinstance(x, WaitInput):
                body.append(f"    WAIT FOR {x.signal.name} ; {x.words}")
            elif isinstance(x, Dwell):
                body.append(f"    WAIT SEC {x.seconds:.3f} ; {x.words}")
    dat.append("ENDDAT")
    src = [f"DEF {name}( )"]
    src += [f"  ; {x}" for x in header_lines(prog, "deg", "KRL")]
    src += [f"  ; {w}: below KRL's least 1 % of the leading axis' limit: faster than planned" for w in fast]
    for what, ref in (("speed", prog.vdrive), ("acceleration", prog.adrive)):
        missing = [str(j + 1) for j, r in enumerate(ref) if r is None]
        if missing:
            var = "$VEL_AXIS" if what == "speed" else "$ACC_AXIS"
            src.append(
                f"  ; axes {', '.join(missing)}: the robot file gives no {what} limit; their {var} "
                "are % of the plan's limit — match the machine data"
            )
    src += [f"  SIGNAL {s.name} {'$IN' if s.direction == 'in' else '$OUT'}[{s.index}]" for s in prog.signals]
    bad = [s for s in prog.signals if s.index < 1]
    if bad:
        raise InputError(f"KRL: signal {bad[0].name} has number {bad[0].index}; $IN/$OUT count from 1")
    src += [f"  $VEL_AXIS[{i + 1}]={START_PERCENT}" for i in range(len(prog.start))]
    src += [f"  $ACC_AXIS[{i + 1}]={START_PERCENT}" for i in range(len(prog.start))]
    src.append("  PTP XRC_START ; to the cycle's start (slowly: the robot comes from where it stands)")
    src += [f"  {x.signal.name}={'TRUE' if x.value else 'FALSE'} ; {x.words}" for x in prog.initial]
    src += ["  LOOP", *body, "  ENDLOOP", "END", ""]
    return "\n".join(src), "\n".join(dat) + "\n"


__all__ = ["below_one_percent", "krl", "percentages"]
