"""Atomic file writes: every product file (traces, figures, reports, sweep tables) goes through
here, so that an error or a SIGINT in the middle of a write leaves the previous file (or none),
never a half-written one.

The data is written to a temporary file in the same directory (``.NAME.XXXXXXXX.tmp``), which
then replaces the target with :func:`os.replace` (atomic on POSIX within one file system); on
any exception, KeyboardInterrupt included, the temporary is removed and the target untouched.
This protects against interruption, not against power loss (no fsync).
"""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path
from typing import IO, Any, Iterator


def _temporary_beside(path: Path) -> Path:
    """Creates an empty temporary file next to `path` (mode 0666 less the umask, like open())."""
    for _ in range(100):
        tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
            return tmp
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name beside {path}")


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yields a temporary path to write (by any means: a library's ``save(path)``); on leaving
    the block without an exception it replaces `path`, otherwise it is removed. Parent folders
    are created."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temporary_beside(path)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", **kwargs: Any) -> Iterator[IO[Any]]:
    """``open(path, mode, **kwargs)`` for writing ("w" or "wb"), atomically (see the module doc)."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open mode must be 'w' or 'wb', got {mode!r}")
    with atomic_path(path) as tmp:
        with open(tmp, mode, **kwargs) as fh:
            yield fh


def write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> Path:
    """``Path(path).write_text(text)``, atomically. Returns the path."""
    with atomic_open(path, "w", encoding=encoding) as fh:
        fh.write(text)
    return Path(path)


def write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """``Path(path).write_bytes(data)``, atomically. Returns the path."""
    with atomic_open(path, "wb") as fh:
        fh.write(data)
    return Path(path)
