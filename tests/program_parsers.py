"""Small parsers, written for the tests, of the robot-program constructs robocell emits
(URScript, RAPID, KRL): program structure, joint moves, digital outputs, waits on digital
inputs, dwells. Each returns a :class:`Program`: the events before the cycle loop and in
it, each ``(kind, …)``:

- ``("move", q, extra)`` — q as the controller counts it (rad for URScript; deg for RAPID
  and KRL), ``extra`` the move's speed data (URScript a, v, t; RAPID v_tcp, T; KRL the
  $VEL_AXIS/$ACC_AXIS in force);
- ``("set", signal, bool)``, ``("pulse", signal)``, ``("wait", signal)``, ``("dwell", s)``.

Signals are ``("out"|"in", number)`` for URScript and KRL (KRL names resolved through its
SIGNAL declarations) and names for RAPID. Anything else in a program (except comments and
blank lines) is an error: the parsers accept only what they know."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

NUM = r"[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?"


@dataclass
class Program:
    name: str
    setup: list[tuple[Any, ...]] = field(default_factory=list)
    loop: list[tuple[Any, ...]] = field(default_factory=list)


class ParseError(AssertionError):
    pass


def _floats(text: str) -> list[float]:
    return [float(x) for x in re.findall(NUM, text)]


# ---- URScript ---------------------------------------------------------------------------
def parse_urscript(text: str) -> Program:
    lines = [ln.split("#", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    m = re.fullmatch(r"def (\w+)\(\):", lines[0])
    if m is None or lines[-1] != "end":
        raise ParseError("URScript: expected def NAME(): … end")
    prog = Program(m.group(1))
    target = prog.setup
    i, body = 0, lines[1:-1]
    depth_loop = False
    while i < len(body):
        ln = body[i]
        if ln == "while True:":
            target, depth_loop = prog.loop, True
        elif ln == "end" and depth_loop:
            depth_loop = False
            target = []
        elif mv := re.fullmatch(rf"movej\(\[([^\]]*)\], a=({NUM}), v=({NUM})(?:, t=({NUM}))?, r=0\)", ln):
            q = _floats(mv.group(1))
            extra = {"a": float(mv.group(2)), "v": float(mv.group(3))}
            if mv.group(4):
                extra["t"] = float(mv.group(4))
            target.append(("move", q, extra))
        elif so := re.fullmatch(r"set_(standard|configurable)_digital_out\((\d+), (True|False)\)", ln):
            n = int(so.group(2)) + (8 if so.group(1) == "configurable" else 0)
            target.append(("set", ("out", n), so.group(3) == "True"))
        elif wi := re.fullmatch(r"while not get_(standard|configurable)_digital_in\((\d+)\):", ln):
            if body[i + 1] != "sync()" or body[i + 2] != "end":
                raise ParseError(f"URScript: a wait loop must be sync() end, at {ln}")
            n = int(wi.group(2)) + (8 if wi.group(1) == "configurable" else 0)
            target.append(("wait", ("in", n)))
            i += 2
        elif sl := re.fullmatch(rf"sleep\(({NUM})\)", ln):
            target.append(("dwell", float(sl.group(1))))
        else:
            raise ParseError(f"URScript: unknown line {ln!r}")
        i += 1
    return _fold_pulses(prog)


def _fold_pulses(prog: Program) -> Program:
    """URScript writes a pulse as on, sleep, off: fold it back into one event."""
    out: list[tuple[Any, ...]] = []
    k = 0
    ev = prog.loop
    while k < len(ev):
        e = ev[k]
        if (
            e[0] == "set"
            and e[2]
            and k + 2 < len(ev)
            and ev[k + 1][0] == "dwell"
            and ev[k + 2] == ("set", e[1], False)
        ):
            out.append(("pulse", e[1]))
            k += 3
            continue
        out.append(e)
        k += 1
    prog.loop = out
    return prog


# ---- RAPID ------------------------------------------------------------------------------
def parse_rapid(text: str) -> Program:
    lines = [ln.split("!", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    m = re.fullmatch(r"MODULE (\w+)", lines[0])
    if m is None or lines[-1] != "ENDMODULE":
        raise ParseError("RAPID: expected MODULE NAME … ENDMODULE")
    prog = Program(m.group(1))
    joints: dict[str, list[float]] = {}
    speeds: dict[str, list[float]] = {}
    procs: dict[str, list[tuple[Any, ...]]] = {}
    current: list[tuple[Any, ...]] | None = None
    for ln in lines[1:-1]:
        if jt := re.fullmatch(r"CONST jointtarget (\w+) := \[\[([^\]]*)\],\[([^\]]*)\]\];", ln):
            joints[jt.group(1)] = [v for v in _floats(jt.group(2)) if abs(v) < 9e8]
        elif sd := re.fullmatch(r"CONST speeddata (\w+) := \[([^\]]*)\];", ln):
            speeds[sd.group(1)] = _floats(sd.group(2))
        elif pr := re.fullmatch(r"PROC (\w+)\(\)", ln):
            current = procs.setdefault(pr.group(1), [])
        elif ln == "ENDPROC":
            current = None
        elif current is None:
            raise ParseError(f"RAPID: a statement outside a PROC: {ln!r}")
        elif ln in ("WHILE TRUE DO", "ENDWHILE"):
            current.append(("loop",) if ln.startswith("WHILE") else ("endloop",))
        elif call := re.fullmatch(r"(\w+);", ln):
            current.append(("call", call.group(1)))
        elif mv := re.fullmatch(rf"MoveAbsJ (\w+), (\w+)(?:\\T:=({NUM}))?, fine, tool0;", ln):
            spd = mv.group(2)
            extra = {"speed": speeds.get(spd, spd), "T": float(mv.group(3)) if mv.group(3) else None}
            current.append(("move", joints[mv.group(1)], extra))
        elif so := re.fullmatch(r"SetDO (\w+), ([01]);", ln):
            current.append(("set", so.group(1), so.group(2) == "1"))
        elif pu := re.fullmatch(rf"PulseDO \\PLength:=({NUM}), (\w+);", ln):
            current.append(("pulse", pu.group(2)))
        elif wd := re.fullmatch(r"WaitDI (\w+), 1;", ln):
            current.append(("wait", wd.group(1)))
        elif wt := re.fullmatch(rf"WaitTime ({NUM});", ln):
            current.append(("dwell", float(wt.group(1))))
        else:
            raise ParseError(f"RAPID: unknown line {ln!r}")
    main = procs["main"]
    if ("loop",) not in main:
        raise ParseError("RAPID: main has no WHILE TRUE loop")
    k = main.index(("loop",))
    prog.setup = main[:k]
    for e in main[k + 1 : main.index(("endloop",))]:
        if e[0] != "call":
            raise ParseError(f"RAPID: the loop does {e}")
        prog.loop += procs[e[1]]
    return prog


# ---- KRL --------------------------------------------------------------------------------
def parse_krl(src: str, dat: str) -> Program:
    axes: dict[str, list[float]] = {}
    dl = [ln.split(";", 1)[0].strip() for ln in dat.splitlines()]
    dl = [ln for ln in dl if ln]
    if not re.fullmatch(r"DEFDAT \w+", dl[0]) or dl[-1] != "ENDDAT":
        raise ParseError("KRL: the .dat must be DEFDAT NAME … ENDDAT")
    for ln in dl[1:-1]:
        ax = re.fullmatch(r"DECL AXIS (\w+)=\{([^}]*)\}", ln)
        if ax is None:
            raise ParseError(f"KRL .dat: unknown line {ln!r}")
        vals = dict(re.findall(rf"A(\d) ({NUM})", ax.group(2)))
        axes[ax.group(1)] = [float(vals[str(i)]) for i in range(1, len(vals) + 1)]
    lines = [ln.split(";", 1)[0].strip() for ln in src.splitlines()]
    lines = [ln for ln in lines if ln]
    m = re.fullmatch(r"DEF (\w+)\( \)", lines[0])
    if m is None or lines[-1] != "END":
        raise ParseError("KRL: expected DEF NAME( ) … END")
    prog = Program(m.group(1))
    signals: dict[str, tuple[str, int]] = {}
    vel: dict[int, int] = {}
    acc: dict[int, int] = {}
    target = prog.setup
    for ln in lines[1:-1]:
        if sg := re.fullmatch(r"SIGNAL (\w+) \$(IN|OUT)\[(\d+)\]", ln):
            signals[sg.group(1)] = ("in" if sg.group(2) == "IN" else "out", int(sg.group(3)))
        elif va := re.fullmatch(r"\$(VEL|ACC)_AXIS\[(\d)\]=(\d+)", ln):
            (vel if va.group(1) == "VEL" else acc)[int(va.group(2))] = int(va.group(3))
        elif ln == "LOOP":
            target = prog.loop
        elif ln == "ENDLOOP":
            target = []
        elif pt := re.fullmatch(r"PTP (\w+)", ln):
            target.append(("move", axes[pt.group(1)], {"vel": dict(vel), "acc": dict(acc)}))
        elif so := re.fullmatch(r"(\w+)=(TRUE|FALSE)", ln):
            target.append(("set", signals[so.group(1)], so.group(2) == "TRUE"))
        elif pu := re.fullmatch(rf"PULSE\((\w+), TRUE, ({NUM})\)", ln):
            target.append(("pulse", signals[pu.group(1)]))
        elif wf := re.fullmatch(r"WAIT FOR (\w+)", ln):
            target.append(("wait", signals[wf.group(1)]))
        elif ws := re.fullmatch(rf"WAIT SEC ({NUM})", ln):
            target.append(("dwell", float(ws.group(1))))
        else:
            raise ParseError(f"KRL: unknown line {ln!r}")
    return prog
