"""Atomic file writes: every product file (traces, figures, reports, sweep tables) goes through
here, so that an error or a SIGINT in the middle of a write leaves the previous file (or none),
never a half-written one.

The data is written to a temporary file in the same directory (``.NAME.XXXXXXXX.tmp``), which
then replaces the target with :func:`os.replace` (atomic on POSIX within one file system); on
any exception, KeyboardInterrupt included, the temporary is removed and the target untouched.
This protects against interruption, not against power loss (no fsync).

A set of files that belong together (the products of one run) goes through
:func:`atomic_directory`: they are written into a temporary directory beside the target, which
then takes the target's place as a whole, so an output directory holds one run's files, all or
none. Temporaries are created and renamed with the stop signals held back
(:func:`vfo_py.signals.deferred`), so that a signal cannot fall between creating one and
recording its name.
"""

from __future__ import annotations

import contextlib
import fnmatch
import os
import secrets
import shutil
from pathlib import Path
from typing import IO, Any, Iterable, Iterator

from vfo_py.signals import deferred


def _temporary_beside(path: Path, *, directory: bool = False) -> Path:
    """Creates an empty temporary file (or directory) next to `path`, of mode 0666 (0777) less
    the umask, like open() (mkdir())."""
    for _ in range(100):
        tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp")
        try:
            if directory:
                os.mkdir(tmp, 0o777)
            else:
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
    tmp = None
    try:
        with deferred():
            tmp = _temporary_beside(path)
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with deferred(), contextlib.suppress(FileNotFoundError):
            if tmp is not None:
                os.unlink(tmp)
        raise


def _foreign_entries(path: Path, patterns: Iterable[str]) -> list[str]:
    """The entries of the directory ``path`` whose names match none of ``patterns``."""
    patterns = list(patterns)
    return sorted(p.name for p in path.iterdir()
                  if not (p.is_file() and any(fnmatch.fnmatchcase(p.name, pat) for pat in patterns)))


def check_replaceable(path: str | os.PathLike, *, replaces: Iterable[str] = ()) -> None:
    """Whether :func:`atomic_directory` may replace ``path`` (absent, or a directory of only files
    matching ``replaces``), for a command to check before its work rather than after.

    Raises:
        ValueError: ``path`` is not a directory, or holds other entries.
    """
    path = Path(path)
    if not (path.exists() or path.is_symlink()):
        return
    if not path.is_dir() or path.is_symlink():
        raise ValueError(f"{path}: exists and is not a directory")
    foreign = _foreign_entries(path, [*replaces, ".*.tmp"])  # .*.tmp: of a run killed with SIGKILL
    if foreign:
        shown = ", ".join(foreign[:5]) + (", ..." if len(foreign) > 5 else "")
        raise ValueError(f"{path}: holds files that are not a run's products ({shown}); "
                         "give a new or empty output directory")


@contextlib.contextmanager
def atomic_directory(path: str | os.PathLike, *, replaces: Iterable[str] = ()) -> Iterator[Path]:
    """Yields a new empty temporary directory beside ``path`` (``.NAME.XXXXXXXX.tmp``) to write
    into; on leaving the block without an exception it takes ``path``'s place as a whole,
    otherwise it is removed and ``path`` left as it was.

    An existing ``path`` is replaced only if it holds nothing but files whose names match the
    glob patterns ``replaces`` (an earlier run's products): a folder of other files is never
    deleted.

    Raises:
        ValueError: ``path`` exists and is not a directory, or holds other entries (checked
            before the block runs).
    """
    path = Path(path)
    check_replaceable(path, replaces=replaces)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = old = None
    try:
        with deferred():
            tmp = _temporary_beside(path, directory=True)
        yield tmp
        with deferred():
            if path.exists():
                old = _temporary_beside(path, directory=True)
                os.replace(path, old)  # an empty directory is replaced by a rename
            os.rename(tmp, path)
            tmp = None
            if old is not None:
                shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        with deferred():
            if tmp is not None:
                shutil.rmtree(tmp, ignore_errors=True)
            if old is not None and not path.exists():
                os.rename(old, path)  # the swap failed half-way: the previous run's folder back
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
