"""RAPID for ABB robot controllers (RAPID Instructions, Functions and Data Types: MoveAbsJ,
jointtarget, speeddata, SetDO, PulseDO, WaitDI, WaitTime).

One module ``robocell_<robot>`` with the targets and speeds as ``CONST`` data, ``main``
(the move to the start, the outputs as the cycle starts, the cycle in a ``WHILE TRUE``
loop) and ``robocell_cycle``. Joint moves are
``MoveAbsJ target, speed \\T:=time, fine, tool0;``: the ``jointtarget``'s ``robax`` in
degrees (revolute) and mm (linear), external axes ``9E9`` (none); robots with fewer than
six joints write ``9E9`` for the missing ones, more than six is an error. The
``speeddata`` of a move is computed from its planned time: ``v_tcp`` the mean TCP speed
along the chord between the move's two points (mm/s, at least 1), ``v_ori`` 500°/s,
``v_leax`` 5000 mm/s, ``v_reax`` 1000°/s (the predefined data's values); ``\\T`` makes the
move take the planned time. ``v_tcp`` above 7000 mm/s (``vmax``) is an error, not a
clamp. Every target is ``fine`` (the robot stops there). Signals are used by name (declare
them in the controller's I/O configuration with the numbers of the header).
"""

from __future__ import annotations

import math
import re

import numpy as np

from robocell.errors import InputError
from robocell.export.cycle import CycleProgram, Dwell, JointMove, PulseOutput, SetOutput, WaitInput
from robocell.export.text import header_lines

#: ABB's fastest predefined speeddata (vmax): the TCP speed a RAPID program can ask for.
V_TCP_MAX = 7000.0
START_SPEED = "v100"


def _jointtarget(prog: CycleProgram, q: tuple[float, ...]) -> str:
    if len(q) > 6:
        raise InputError(f"RAPID: robot {prog.robot} has {len(q)} joints; a jointtarget's robax has 6")
    vals = [
        v * 1000.0 if pr else math.degrees(v)
        for v, pr in zip(prog.controller_q(q), prog.prismatic, strict=True)
    ]
    rob = ",".join(f"{v:.6f}" for v in vals) + ",9E9" * (6 - len(vals))
    return f"[[{rob}],[9E9,9E9,9E9,9E9,9E9,9E9]]"


def rapid(prog: CycleProgram) -> str:
    """The cycle program as a RAPID module (see the module docstring)."""
    mod = "robocell_" + re.sub(r"[^A-Za-z0-9_]", "_", prog.robot)
    moves = [x for x in prog.items if isinstance(x, JointMove)]
    data = [f"  CONST jointtarget rc_start := {_jointtarget(prog, prog.start)};"]
    body: list[str] = []
    k = 0
    here = prog.start_xyz
    for step in prog.steps:
        body.append(f"    ! {step.words}")
        for x in step.items:
            if isinstance(x, JointMove):
                k += 1
                tgt, spd = f"rc_m{x.move}_{k}", f"rc_v{x.move}_{k}"
                chord = float(np.linalg.norm(np.subtract(x.xyz, here))) * 1000.0
                here = x.xyz
                v_tcp = max(chord / x.duration, 1.0)
                if v_tcp > V_TCP_MAX:
                    raise InputError(
                        f"RAPID: {x.words} needs a TCP speed of {v_tcp:.0f} mm/s; RAPID's speeddata "
                        f"goes to {V_TCP_MAX:.0f} mm/s (vmax)"
                    )
                data.append(f"  CONST jointtarget {tgt} := {_jointtarget(prog, x.q)};")
                data.append(f"  CONST speeddata {spd} := [{v_tcp:.3f},500,5000,1000];")
                body.append(f"    MoveAbsJ {tgt}, {spd}\\T:={x.duration:.4f}, fine, tool0;  ! {x.words}")
            elif isinstance(x, SetOutput):
                body.append(f"    SetDO {x.signal.name}, {int(x.value)};  ! {x.words}")
            elif isinstance(x, PulseOutput):
                body.append(f"    PulseDO \\PLength:={x.length:.3f}, {x.signal.name};  ! {x.words}")
            elif isinstance(x, WaitInput):
                body.append(f"    WaitDI {x.signal.name}, 1;  ! {x.words}")
            elif isinstance(x, Dwell):
                body.append(f"    WaitTime {x.seconds:.3f};  ! {x.words}")
    assert k == len(moves)
    lines = [f"MODULE {mod}"]
    lines += [f"  ! {x}" for x in header_lines(prog, "deg", "RAPID")]
    lines += data
    lines += [
        "",
        "  PROC main()",
        f"    MoveAbsJ rc_start, {START_SPEED}, fine, tool0;  ! to the cycle's start",
    ]
    lines += [f"    SetDO {x.signal.name}, {int(x.value)};  ! {x.words}" for x in prog.initial]
    lines += ["    WHILE TRUE DO", "      robocell_cycle;", "    ENDWHILE", "  ENDPROC", ""]
    lines += ["  PROC robocell_cycle()", *body, "  ENDPROC", "ENDMODULE", ""]
    return "\n".join(lines)


__all__ = ["rapid"]
