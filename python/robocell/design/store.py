"""Resumable results of a design search: one SQLite file (the standard library's
``sqlite3``) with every evaluated candidate, written as each result arrives.

The search is deterministic for its seed (robocell.design.search), so a search started
again on the same store proposes the same candidates in the same order; each one found
in the store is taken from it instead of being planned again. The store remembers a
fingerprint of the cell and its ``design:`` block and refuses another cell's results.
"""

from __future__ import annotations

import json
import sqlite3
from os import PathLike
from pathlib import Path

from robocell.design.objective import Evaluation
from robocell.errors import InputError


class Store:
    """Evaluations by (candidate key, stage) in ``path`` (created when missing)."""

    def __init__(self, path: str | PathLike[str], fingerprint: str) -> None:
        self.path = Path(path)
        self.db = sqlite3.connect(str(self.path))
        self.db.execute("CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value TEXT)")
        self.db.execute(
            "CREATE TABLE IF NOT EXISTS evaluations ("
            "key TEXT, stage TEXT, seq INTEGER, data TEXT, PRIMARY KEY (key, stage))"
        )
        row = self.db.execute("SELECT value FROM meta WHERE name = 'fingerprint'").fetchone()
        if row is None:
            self.db.execute("INSERT INTO meta VALUES ('fingerprint', ?)", (fingerprint,))
        elif row[0] != fingerprint:
            self.db.close()
            raise InputError(
                f"{self.path} holds the results of another cell or design block; "
                "use another --out, or --force to start afresh"
            )
        self.db.commit()

    def get(self, key: str, stage: str) -> Evaluation | None:
        row = self.db.execute(
            "SELECT data FROM evaluations WHERE key = ? AND stage = ?", (key, stage)
        ).fetchone()
        return Evaluation.from_dict(json.loads(row[0])) if row else None

    def put(self, ev: Evaluation) -> None:
        seq = self.db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
        self.db.execute(
            "INSERT OR REPLACE INTO evaluations VALUES (?, ?, ?, ?)",
            (ev.key, ev.stage, seq, json.dumps(ev.to_dict())),
        )
        self.db.commit()

    def count(self) -> int:
        return int(self.db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0])

    def close(self) -> None:
        self.db.close()
