"""Write (or check) the JSON Schemas of robocell's file formats, generated from the one
definition of each format: the Rust description types (robot, platform, platform motion,
net) and the pydantic models of the cell file.

``python -m robocell.schema_gen`` writes every ``schema/<name>.schema.json``;
``--check`` writes nothing and exits 1 when a committed file differs from what the
current code generates (``make lint`` runs it). ``--out FILE`` writes or checks the
robot schema only, at that path.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

from robocell import _native

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "schema"
DEFAULT = SCHEMA_DIR / "robot.schema.json"


def _pretty(text: str) -> str:
    return text.rstrip("\n") + "\n"


#: The robot file's ``configs`` field, read on the Python side (robocell/configs.py).
CONFIGS_SCHEMA = {
    "description": "Named joint configurations (e.g. qz, qr): name → one value per joint, in the "
    "file's units, inside the joint limits.",
    "type": "object",
    "propertyNames": {"pattern": "^[A-Za-z_][A-Za-z0-9_]*$"},
    "additionalProperties": {"type": "array", "items": {"type": "number"}},
}


def robot_schema_text() -> str:
    """The robot schema as written to the file (pretty JSON, trailing newline): the Rust
    description types plus the ``configs`` field."""
    schema = json.loads(_native.robot_schema())
    schema["properties"]["configs"] = CONFIGS_SCHEMA
    schema["properties"] = dict(sorted(schema["properties"].items()))
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def _cell_schema_text() -> str:
    from robocell.cell.description import Cell

    return json.dumps(Cell.model_json_schema(), indent=2, ensure_ascii=False) + "\n"


SCHEMAS: dict[str, Callable[[], str]] = {
    "robot": robot_schema_text,
    "platform": lambda: _pretty(_native.parallel_platform_schema()),
    "platform-motion": lambda: _pretty(_native.parallel_motion_schema()),
    "net": lambda: _pretty(_native.petri_net_schema()),
    "cell": _cell_schema_text,
}


def _check_or_write(out: Path, text: str, check: bool) -> bool:
    if check:
        current = out.read_text(encoding="utf-8") if out.is_file() else None
        if current != text:
            what = "missing" if current is None else "out of date"
            print(f"{out} is {what}; run `python -m robocell.schema_gen` and commit it", file=sys.stderr)
            return False
        print(f"{out} is up to date")
        return True
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    print(f"written {out}")
    return True


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robocell.schema_gen", description="file-format JSON Schemas")
    ap.add_argument("--out", type=Path, help="write/check only the robot schema, at this path")
    ap.add_argument("--check", action="store_true", help="exit 1 if a file is missing or out of date")
    args = ap.parse_args(argv)
    if args.out is not None:
        return 0 if _check_or_write(args.out, robot_schema_text(), args.check) else 1
    ok = True
    for name, make in SCHEMAS.items():
        ok &= _check_or_write(SCHEMA_DIR / f"{name}.schema.json", make(), args.check)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
