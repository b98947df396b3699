"""Rows of numbers as a CSV file: the one writer of the tables of ``vfo sweep`` and ``vfo compare``."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any, Mapping, Sequence

from vfo_py import atomic

__all__ = ["write_csv"]


def write_csv(rows: Sequence[Mapping[str, Any]], path: str | Path, *, leave_out: Sequence[str] = ()) -> Path:
    """Writes ``rows`` atomically: a header of the union of the rows' keys in first-seen order
    (``leave_out`` left out), then one line per row, ``""`` for a key a row lacks. Floats, lists
    and tuples are written as ``repr`` (floats round-trip exactly). Returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    columns = [c for c in dict.fromkeys(c for row in rows for c in row) if c not in leave_out]
    with atomic.atomic_open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_value(row.get(c, "")) for c in columns])
    return path


def _value(v: Any) -> Any:
    return repr(v) if isinstance(v, (float, list, tuple)) else v
