"""What every exported program says about itself: the header comment lines."""

from __future__ import annotations

import math

from robocell.export.cycle import CycleProgram


def header_lines(prog: CycleProgram, angle: str, language: str) -> list[str]:
    """The header of a program: what it is, its units and joint map, its signals, its time."""
    deg = angle == "deg"
    lin = "mm" if deg else "m"
    off = [
        (o * 1000 if pr else math.degrees(o)) if deg else o
        for o, pr in zip(prog.joint_offset, prog.prismatic, strict=True)
    ]
    out = [
        f"robocell: the cell cycle of robot {prog.robot} ({prog.model}) in {language}",
        f"cell: {prog.cell}" + (f" ({prog.source})" if prog.source else ""),
        f"joints {', '.join(prog.joint_names)}: {angle} (revolute), {lin} (prismatic); "
        f"controller value = sign * robot-file value + offset, sign {prog.joint_sign}, "
        f"offset {[round(x, 6) for x in off]}",
        f"planned cycle time {prog.cycle_time:.3f} s (waits included); this program's moves and dwells "
        f"{prog.program_time:.3f} s per cycle",
        "signals (robot.io in the cell file):",
    ]
    out += [
        f"  {s.name}: {'input' if s.direction == 'in' else 'output'} {s.index} ({s.key})"
        for s in prog.signals
    ]
    out += prog.notes
    return out


__all__ = ["header_lines"]
