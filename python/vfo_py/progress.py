"""A dependency-free text progress bar on stderr."""

from __future__ import annotations

import sys
from typing import TextIO


class ProgressBar:
    """``update(done, total, label)`` redraws ``label [#####.....] done/total``; ``close()`` ends the line."""

    def __init__(self, *, total: int, label: str = "", width: int = 30, stream: TextIO | None = None):
        self.total = max(int(total), 1)
        self.label = label
        self.width = width
        self.stream = stream if stream is not None else sys.stderr
        self.update(0, self.total, "")

    def update(self, done: int, total: int | None = None, item: str = "") -> None:
        total = self.total if total is None else max(int(total), 1)
        filled = int(round(self.width * min(done, total) / total))
        bar = "#" * filled + "." * (self.width - filled)
        self.stream.write(f"\r{self.label:>10} [{bar}] {done}/{total} {item:<20}")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\n")
        self.stream.flush()
