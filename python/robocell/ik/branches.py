"""Closed-form IK branches as words: Robotics Toolbox's ``ikine_a`` config strings.

robocell numbers a closed-form solution by three root choices (``AnalyticSolutions
.branches``): bit 0 the first root (shoulder: q1, or the radius root), bit 1 the second
(elbow), bit 2 the wrist flip. RTB's Puma 560 ``ikine_a(T, config)`` names the same
eight solutions with one letter per choice (Paul & Zhang, "Computationally efficient
kinematics for manipulators with spherical wrists", IJRR 5(2), 1986):

======  =======================================  =====================================
letter  RTB meaning (Puma 560)                   robocell bits
======  =======================================  =====================================
r / l   right / left arm: the wrist centre in    bit 0 = 0 / 1
        front of / behind the shoulder along x1
u / d   elbow up / down (above / below the       bit 1 = bit 0 / bit 1 ≠ bit 0
        shoulder–wrist line)
n / f   wrist not flipped / flipped              bit 2 = 0 / 1
        (q5 ≤ 0 / q5 ≥ 0 with Corke's twists)
======  =======================================  =====================================

The correspondence is checked geometrically on the zoo's ``puma560`` (tests/test_rtb.py).
On other arms the letters name the same root choices; whether "left" there is the
arm's left depends on its DH signs (e.g. the IRB 140's x1 points the other way), so
read them as labels of the branch, not as a geometric claim.

A config string takes letters in any order or the words (``"left up noflip"``,
``"right-down"``); a choice it leaves out takes RTB's default, the first of each pair
in RTB's order ``l``, ``u``, ``n``.
"""

from __future__ import annotations

import re

from robocell.errors import InputError

#: (letter for bit value 0, letter for 1) of the shoulder and wrist choices.
PAIRS = (("r", "l"), ("u", "d"), ("n", "f"))
WORDS = {"right": "r", "left": "l", "up": "u", "down": "d", "noflip": "n", "flip": "f"}
LETTER_WORDS = {v: k for k, v in WORDS.items()}
#: RTB's default letter of each choice the string leaves out.
DEFAULTS = ("l", "u", "n")


def branch_name(bits: int, words: bool = False) -> str:
    """The config string of branch ``bits`` (0–7): e.g. 0 → ``"run"``, 5 → ``"ldf"``;
    ``words=True`` → ``"right up noflip"``."""
    if isinstance(bits, bool) or not isinstance(bits, int) or not 0 <= bits <= 7:
        raise InputError(
            f"branch = {bits!r}; a branch number is 0–7 (bit 0 shoulder, bit 1 elbow, bit 2 wrist)"
        )
    b0, b1, b2 = bits & 1, (bits >> 1) & 1, (bits >> 2) & 1
    letters = (PAIRS[0][b0], "u" if b1 == b0 else "d", PAIRS[2][b2])
    return " ".join(LETTER_WORDS[c] for c in letters) if words else "".join(letters)


def _letters(name: str) -> list[str]:
    text = name.strip().lower()
    tokens = [t for t in re.split(r"[\s,;_-]+", text) if t]
    if len(tokens) == 1 and tokens[0] not in WORDS:
        return list(tokens[0])
    out = []
    for t in tokens:
        if t not in WORDS:
            raise InputError(
                f"branch `{name}`: `{t}` is not one of {', '.join(WORDS)} (or letters like 'lun')"
            )
        out.append(WORDS[t])
    return out


def branch_bits(name: str | int) -> int:
    """The branch number of a config string (``"lun"``, ``"rdf"``, ``"left up"``…); a
    number 0–7 is returned unchanged."""
    if isinstance(name, int) and not isinstance(name, bool):
        branch_name(name)  # range check
        return name
    if not isinstance(name, str):
        raise InputError(f"branch = {name!r}; give a number 0–7 or a config string like 'lun'")
    chosen: list[str | None] = [None, None, None]
    for c in _letters(name):
        k = next((i for i, pair in enumerate(PAIRS) if c in pair), None)
        if k is None:
            raise InputError(f"branch `{name}`: `{c}` is not a config letter; use r/l, u/d, n/f")
        if chosen[k] is not None and chosen[k] != c:
            raise InputError(f"branch `{name}` names both `{chosen[k]}` and `{c}`")
        chosen[k] = c
    shoulder, elbow, wrist = (c if c is not None else d for c, d in zip(chosen, DEFAULTS, strict=True))
    b0 = PAIRS[0].index(shoulder)
    b1 = b0 if elbow == "u" else 1 - b0
    b2 = PAIRS[2].index(wrist)
    return b0 | (b1 << 1) | (b2 << 2)


__all__ = ["branch_name", "branch_bits"]
