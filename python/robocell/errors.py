"""The exception hierarchy of robocell.

Every error robocell raises is a :class:`RobocellError`; each subclass also extends
the built-in that fits, so ordinary ``except ValueError`` clauses keep working.
Errors about a user's file carry ``file``, ``line``, ``column`` and ``path`` (the
field path, e.g. ``joints[1].limits``).
"""

from __future__ import annotations


class RobocellError(Exception):
    """Root of every robocell error."""

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        column: int | None = None,
        path: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.path = path


class ModelError(RobocellError, ValueError):
    """A description (robot, platform, net, motion plan, cell) is invalid."""


class InputError(RobocellError, ValueError):
    """An argument has the wrong shape, unit or value."""


class ArgumentTypeError(RobocellError, TypeError):
    """An argument has the wrong type (a string where a net is expected …)."""


class ConvergenceError(RobocellError, RuntimeError):
    """A numerical method failed where a result was required."""


class LimitError(RobocellError, RuntimeError):
    """A user-set bound (states, iterations, time) stopped the work."""


class RobocellWarning(UserWarning):
    """Root of every robocell warning: something was accepted that a user should know."""


class ModelWarning(RobocellWarning):
    """A description loaded with a caveat: data a strict check refuses (an inertia no
    rigid body has), or parts of a URDF dropped or held fixed. The message is the note,
    located like an error (``file:line:col: at `path`: …``)."""


__all__ = [
    "RobocellWarning",
    "ModelWarning",
    "RobocellError",
    "ModelError",
    "InputError",
    "ArgumentTypeError",
    "ConvergenceError",
    "LimitError",
]
