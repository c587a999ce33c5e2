"""URScript for Universal Robots (URScript manual, e-Series, "Move" and "IO" sections).

One ``def robocell_<robot>():`` program: the move to the cycle's start, the outputs as
the cycle starts, then the cycle in a ``while True:`` loop. Joint moves are
``movej(q, a=…, v=…, t=…, r=0)``: q in rad (URScript joint positions are radians), a and
v the leading joint's acceleration (rad/s²) and speed (rad/s), t the move's time (s), r = 0
— the robot stops at every target. Digital I/O: numbers 0–7 are the standard digital
outputs/inputs (``set_standard_digital_out``, ``get_standard_digital_in``), 8–15 the
configurable ones 0–7; another number is an error. A wait is
``while not get_standard_digital_in(n): sync() end``, a dwell ``sleep(s)``, a pulse an
output on, ``sleep``, off (the pulse's time adds to the cycle).
"""

from __future__ import annotations

import re

from robocell.errors import InputError
from robocell.export.cycle import CycleProgram, Dwell, JointMove, PulseOutput, SetOutput, Signal, WaitInput
from robocell.export.text import header_lines

#: Speed and acceleration of the move to the cycle's start (rad/s, rad/s²): slow, the
#: robot comes from wherever it stands.
START_SPEED, START_ACCELERATION = 0.25, 0.5


def _io(s: Signal) -> tuple[str, int]:
    if 0 <= s.index <= 7:
        return "standard", s.index
    if 8 <= s.index <= 15:
        return "configurable", s.index - 8
    raise InputError(
        f"URScript: signal {s.name} ({s.key}) has number {s.index}; a UR controller has standard "
        "digital I/O 0–7 and configurable 8–15 (written as configurable 0–7) — set its index in robot.io"
    )


def _out(s: Signal, on: bool) -> str:
    bank, n = _io(s)
    return f"set_{bank}_digital_out({n}, {'True' if on else 'False'})"


def _q(values: list[float]) -> str:
    return "[" + ", ".join(f"{v:.9f}" for v in values) + "]"


def urscript(prog: CycleProgram) -> str:
    """The cycle program as a URScript program (see the module docstring)."""
    if any(prog.prismatic) or len(prog.prismatic) != 6:
        raise InputError(
            f"URScript: robot {prog.robot} ({prog.model}) has {len(prog.prismatic)} joints"
            + (", some prismatic" if any(prog.prismatic) else "")
            + "; URScript's joint positions are those of a UR arm's six revolute joints"
        )
    name = "robocell_" + re.sub(r"[^A-Za-z0-9_]", "_", prog.robot)
    lines = [f"# {x}" for x in header_lines(prog, "rad", "URScript")]
    lines += [f"def {name}():"]
    body = ["# to the cycle's start (slowly: the robot comes from where it stands)"]
    body.append(f"movej({_q(prog.controller_q(prog.start))}, a={START_ACCELERATION}, v={START_SPEED}, r=0)")
    body += [f"{_out(x.signal, x.value)}  # {x.signal.name}: {x.words}" for x in prog.initial]
    body.append("while True:")
    loop: list[str] = []
    for step in prog.steps:
        loop.append(f"# {step.words}")
        for x in step.items:
            loop += _item(prog, x)
    body += ["  " + x for x in loop] + ["end"]
    lines += ["  " + x for x in body] + ["end", ""]
    return "\n".join(lines)


def _item(prog: CycleProgram, x: object) -> list[str]:
    if isinstance(x, JointMove):
        q = _q(prog.controller_q(x.q))
        return [f"movej({q}, a={x.a:.6f}, v={x.v:.6f}, t={x.duration:.6f}, r=0)  # {x.words}"]
    if isinstance(x, SetOutput):
        return [f"{_out(x.signal, x.value)}  # {x.signal.name}: {x.words}"]
    if isinstance(x, PulseOutput):
        return [
            f"{_out(x.signal, True)}  # {x.signal.name}: {x.words} (pulse)",
            f"sleep({x.length:.3f})",
            f"{_out(x.signal, False)}",
        ]
    if isinstance(x, WaitInput):
        bank, n = _io(x.signal)
        return [f"while not get_{bank}_digital_in({n}):  # {x.signal.name}: {x.words}", "  sync()", "end"]
    if isinstance(x, Dwell):
        return [f"sleep({x.seconds:.3f})  # {x.words}"]
    raise TypeError(type(x).__name__)


__all__ = ["urscript"]
