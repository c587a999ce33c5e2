"""The one careful way robocell reads a user's file on the Python side (docs/limits.md).

Every file is read with its size checked first, NUL bytes and non-UTF-8 bytes located
(``file:line:col``); YAML/JSON goes through the Rust located-document reader
(``robocell-doc``: nesting depth, node count and YAML alias expansion bounded), so an
error anywhere names ``file:line:col: at field.path``. :class:`Doc` gives typed access
to fields — numbers, counts, lists, matrices, names from a set, mappings whose unknown
fields are errors listing the valid names — each failing at the field's position.
CSV tables (:func:`read_table`) are bounded the same way and located to the cell.
"""

from __future__ import annotations

import csv
import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robocell import _native
from robocell.errors import ModelError

#: Largest file read, in bytes (the Rust reader's default; docs/limits.md). Raise with
#: the environment variable ``ROBOCELL_MAX_FILE_BYTES``.
MAX_FILE_BYTES = 64 * 1024 * 1024
#: Most rows and columns of a CSV table.
MAX_TABLE_ROWS = 1_000_000
MAX_TABLE_COLUMNS = 256
#: Longest piece of the input echoed in a message, in characters.
MAX_ECHO = 40


def clip(token: object) -> str:
    """``token`` as echoed in a message: whole when short, cut with its length when long."""
    s = str(token)
    return s if len(s) <= MAX_ECHO else f"{s[: MAX_ECHO // 2]}… ({len(s)} characters)"


def max_file_bytes() -> int:
    """The file size limit, raised by ``ROBOCELL_MAX_FILE_BYTES`` where set."""
    raw = os.environ.get("ROBOCELL_MAX_FILE_BYTES", "")
    return int(raw) if raw.isdigit() else MAX_FILE_BYTES


def _line_col(text: str, at: int) -> tuple[int, int]:
    before = text[:at]
    return before.count("\n") + 1, at - (before.rfind("\n") + 1) + 1


def located(file: str, line: int | None, column: int | None, path: str, message: str) -> ModelError:
    """A file error in the one robocell format ``file:line:col: at `path`: message``."""
    where = file + (f":{line}" if line else "") + (f":{column}" if line and column else "")
    shown = path if len(path) <= 80 else "…" + path[-80:]
    at = f"at `{shown}`: " if path else ""
    return ModelError(f"{where}: {at}{message}", file=file, line=line, column=column, path=path or None)


def read_text(path: str | os.PathLike[str], what: str = "file") -> tuple[str, str]:
    """(text, name) of a UTF-8 text file within the size limit; errors located."""
    p = Path(path)
    name = str(p)
    limit = max_file_bytes()
    try:
        with p.open("rb") as f:
            data = f.read(limit + 1)
    except OSError as err:
        raise ModelError(f"{name}: cannot read the {what}: {err.strerror}", file=name) from None
    if len(data) > limit:
        raise ModelError(
            f"{name}: the {what} is larger than the limit of {limit} bytes "
            "(raise it with ROBOCELL_MAX_FILE_BYTES)",
            file=name,
        )
    if data[:2] in (b"\xff\xfe", b"\xfe\xff"):
        raise ModelError(
            f"{name}: the {what} is UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8",
            file=name,
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        good = data[: err.start].decode("utf-8", errors="replace")
        line, col = _line_col(good, len(good))
        raise located(
            name,
            line,
            col,
            "",
            f"the {what} is not UTF-8 text (byte 0x{data[err.start]:02X}); save it as UTF-8",
        ) from None
    nul = text.find("\0")
    if nul >= 0:
        line, col = _line_col(text, nul)
        raise located(
            name,
            line,
            col,
            "",
            f"the {what} contains a NUL byte: it is binary (or UTF-16), not a UTF-8 text file",
        )
    return text, name


@dataclass
class Doc:
    """A located YAML/JSON document: ``value`` plus the position of every field path."""

    file: str
    value: Any
    marks: dict[str, tuple[int, int]]

    def error(self, path: str, message: str) -> ModelError:
        """An error at field ``path`` (the nearest enclosing recorded position)."""
        p = path
        while p and p not in self.marks:
            cut = max(p.rfind("."), p.rfind("["))
            p = p[:cut] if cut > 0 else ""
        pos = self.marks.get(p) if p else self.marks.get("")
        return located(self.file, pos[0] if pos else None, pos[1] if pos else None, path, message)

    # ---- typed access: every getter fails at the field's own position ----------------
    def mapping(
        self, path: str, value: Any, fields: Iterable[str], required: Iterable[str] = ()
    ) -> dict[str, Any]:
        """``value`` (found at ``path``) as a mapping with only ``fields``; ``required`` present."""
        valid = list(fields)
        if not isinstance(value, dict):
            raise self.error(path, f"expected a mapping with fields {', '.join(valid)}, got {_kind(value)}")
        for key in value:
            if key not in valid:
                raise self.error(
                    _join(path, key), f"unknown field `{clip(key)}`; valid fields: {', '.join(valid)}"
                )
        for key in required:
            if key not in value:
                raise self.error(path, f"missing field `{key}`")
        return value

    def number(self, path: str, value: Any, *, positive: bool = False, minimum: float | None = None) -> float:
        """A finite number (bools are not numbers)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(path, f"expected a number, got {_kind(value)}")
        x = float(value)
        if not math.isfinite(x):
            raise self.error(path, f"`{clip(value)}` is too large: it overflows a double")
        if positive and x <= 0:
            raise self.error(path, f"must be > 0, got {x:g}")
        if minimum is not None and x < minimum:
            raise self.error(path, f"must be ≥ {minimum:g}, got {x:g}")
        return x

    def count(self, path: str, value: Any, minimum: int, maximum: int, option: str = "") -> int:
        """A whole number in [minimum, maximum]; ``option`` names how to raise the maximum."""
        if isinstance(value, float) and value.is_integer() and abs(value) < 2**63:
            value = int(value)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(path, f"expected a whole number ≥ {minimum}, got {_kind(value)}")
        if value < minimum:
            raise self.error(path, f"must be ≥ {minimum}, got {value}")
        if value > maximum:
            raise self.error(
                path,
                f"{clip(value)} is too large: the limit is {maximum}" + (f" ({option})" if option else ""),
            )
        return value

    def numbers(self, path: str, value: Any, length: int | None = None) -> list[float]:
        """A list of finite numbers, ``length`` of them when given."""
        if not isinstance(value, list):
            raise self.error(path, f"expected a list of numbers, got {_kind(value)}")
        if length is not None and len(value) != length:
            raise self.error(path, f"has {len(value)} values, expected {length}")
        return [self.number(f"{path}[{i}]", v) for i, v in enumerate(value)]

    def matrix(self, path: str, value: Any, columns: int | None = None) -> list[list[float]]:
        """A list of rows of finite numbers, all of one length (``columns`` when given)."""
        if not isinstance(value, list):
            raise self.error(path, f"expected a list of rows, got {_kind(value)}")
        rows = [
            self.numbers(f"{path}[{i}]", r) if isinstance(r, list) else [self.number(f"{path}[{i}]", r)]
            for i, r in enumerate(value)
        ]
        width = columns if columns is not None else (len(rows[0]) if rows else 0)
        for i, r in enumerate(rows):
            if len(r) != width:
                raise self.error(f"{path}[{i}]", f"has {len(r)} values, {path}[0] has {width}")
        return rows

    def choice(self, path: str, value: Any, options: Sequence[str]) -> str:
        """One name of ``options``."""
        if value is None:
            raise self.error(path, f"missing; give one of {', '.join(options)}")
        if not isinstance(value, str) or value not in options:
            raise self.error(path, f"{_kind(value)} is not one of {', '.join(options)}")
        return value


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"`{value}`".lower()
    if isinstance(value, (int, float, str)):
        return f"`{clip(value)}`"
    return "a list" if isinstance(value, list) else "a mapping"


def read_document(path: str | os.PathLike[str], what: str = "file") -> Doc:
    """A YAML/JSON file read by the bounded located reader."""
    text, name = read_text(path, what)
    return parse_document(text, name)


def parse_document(text: str, name: str) -> Doc:
    """YAML/JSON text read by the bounded located reader."""
    value_json, marks = _native.parse_document_located(text, name)
    return Doc(name, json.loads(value_json), dict(marks))


@dataclass
class Table:
    """A CSV table of numbers: the header's names and, per data row, its line and values."""

    file: str
    header: list[str]
    rows: list[tuple[int, list[float]]]

    def error(self, line: int | None, message: str) -> ModelError:
        return located(self.file, line, None, "", message)


def read_table(path: str | os.PathLike[str], what: str = "CSV file") -> Table:
    """A numeric CSV table: one header row, then rows with exactly one value per column.

    Blank lines and lines starting with ``#`` are skipped. Each error names the line
    and the column's name: text in a numeric cell, a non-finite value, a ragged row.
    """
    text, name = read_text(path, what)
    lines = [
        (n, s)
        for n, s in enumerate(text.splitlines(), start=1)
        if s.strip() and not s.lstrip().startswith("#")
    ]
    if not lines:
        raise ModelError(f"{name}: the {what} is empty; it needs a header row", file=name)
    if len(lines) > MAX_TABLE_ROWS + 1:
        raise ModelError(f"{name}: {len(lines) - 1} rows, more than the limit of {MAX_TABLE_ROWS}", file=name)
    # One line, one row: a numeric table has no quoted line breaks, and a stray quote
    # must not swallow the lines after it.
    parsed = [next(csv.reader([s])) for _, s in lines]
    head_line = lines[0][0]
    header = [h.strip() for h in parsed[0]]
    if len(header) > MAX_TABLE_COLUMNS:
        raise located(
            name, head_line, None, "", f"{len(header)} columns, more than the limit of {MAX_TABLE_COLUMNS}"
        )
    if any(not h for h in header) or len(set(header)) != len(header):
        raise located(name, head_line, None, "", "the header must name every column once")
    table = Table(name, header, [])
    for (n, _), cells in zip(lines[1:], parsed[1:], strict=True):
        if len(cells) != len(header):
            raise located(
                name,
                n,
                None,
                "",
                f"the row has {len(cells)} values, the header names {len(header)} columns "
                f"({', '.join(clip(h) for h in header)})",
            )
        table.rows.append((n, [_cell(name, n, header[k], c) for k, c in enumerate(cells)]))
    return table


def _cell(name: str, line: int, column: str, cell: str) -> float:
    try:
        x = float(cell)
    except ValueError:
        raise located(
            name, line, None, "", f"column `{clip(column)}`: `{clip(cell.strip())}` is not a number"
        ) from None
    if not math.isfinite(x):
        raise located(
            name, line, None, "", f"column `{clip(column)}`: `{clip(cell.strip())}` is not a finite number"
        )
    return x
