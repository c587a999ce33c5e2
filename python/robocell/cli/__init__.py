"""The ``robocell`` command.

Each subcommand lives in its own module in this package and exposes
``register(subparsers)``, which adds its parser and sets ``func`` — a callable
taking the parsed arguments and returning the exit status. Modules are found
automatically, so a capability adds its command without touching this file.

Every robocell error ends as one readable line on stderr and exit status 2; no
traceback reaches the user (set ``ROBOCELL_DEBUG=1`` to see one). A closed stdout
(``robocell … | head``) ends the command quietly with status 141.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
import warnings
from collections.abc import Sequence
from typing import Any

from robocell.errors import RobocellError, RobocellWarning

EXIT_USER_ERROR = 2


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser, with every subcommand module registered."""
    parser = argparse.ArgumentParser(
        prog="robocell",
        description="Design and verify robotic work cells (robot models, motion, dynamics, "
        "n-pods, Petri nets, cell planning).",
    )
    from robocell import __version__

    parser.add_argument("--version", action="version", version=f"robocell {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        register = getattr(module, "register", None)
        if register is not None:
            register(sub)
    return parser


#: Longest error line printed (a message that echoes input is clipped first; this is
#: the bound on the whole line).
MAX_ERROR_LINE = 2000


def _one_line(err: BaseException) -> str:
    """The error as one bounded line."""
    text = " ".join(str(err).split("\n"))
    return text if len(text) <= MAX_ERROR_LINE else text[: MAX_ERROR_LINE - 1] + "…"


def _one_line_warnings(show: Any) -> Any:
    """``warnings.showwarning`` printing robocell's warnings as one line each
    (``robocell: warning: …``) and the others through ``show``."""

    def _show(message: Any, category: type[Warning], *rest: Any, **kw: Any) -> None:
        if issubclass(category, RobocellWarning):
            print(f"robocell: warning: {_one_line(message)}", file=sys.stderr)
        else:
            show(message, category, *rest, **kw)

    return _show


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``robocell`` command; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    saved = warnings.showwarning
    warnings.showwarning = _one_line_warnings(saved)
    try:
        status = args.func(args)
        sys.stdout.flush()  # a closed pipe shows here, not at interpreter exit
    except BrokenPipeError:
        return _closed_pipe()
    except RobocellError as err:
        if os.environ.get("ROBOCELL_DEBUG"):
            raise
        print(f"robocell: error: {_one_line(err)}", file=sys.stderr)
        return EXIT_USER_ERROR
    except OSError as err:
        if os.environ.get("ROBOCELL_DEBUG"):
            raise
        print(f"robocell: error: {_one_line(err)}", file=sys.stderr)
        return EXIT_USER_ERROR
    except (MemoryError, RecursionError) as err:
        # The last line of defence (docs/limits.md): the readers' limits should stop a
        # hostile input long before; if one gets through, still one line, exit 2.
        if os.environ.get("ROBOCELL_DEBUG"):
            raise
        what = "out of memory" if isinstance(err, MemoryError) else "input nested too deeply"
        print(f"robocell: error: {what}; the input is too large (docs/limits.md)", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt:
        print("robocell: interrupted", file=sys.stderr)
        return 130
    finally:
        warnings.showwarning = saved
    return int(status or 0)


#: Exit status when the reader of stdout went away (``robocell … | head``): 128 + SIGPIPE.
EXIT_CLOSED_PIPE = 141


def _closed_pipe() -> int:
    """The reader closed stdout: stop quietly. stdout is pointed at the null device so
    the interpreter's last flush at exit cannot raise again (Python docs, "Note on
    SIGPIPE")."""
    # the real command, not a caller that replaced stdout
    if sys.stdout is not None and sys.stdout is sys.__stdout__:
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.__stdout__.fileno())
        except (OSError, ValueError):
            pass
    return EXIT_CLOSED_PIPE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
