"""Where a command writes: the one rule of every ``vfo`` command that writes a folder or a file
(``run``, ``paper``, ``replay``, ``tune``, ``sweep``, ``compare``, the estimator study).

Outputs are never overwritten silently:

* without ``--out``, a command writes a new folder ``results/<command>-<YYYYmmdd-HHMMSS>``
  (``-2``, ``-3``, ... appended if that exists) and prints it;
* with ``--out PATH``, an existing non-empty folder (or an existing file) is refused, one line,
  exit 2, unless ``--force`` is given; even then a folder is replaced only if it holds nothing but
  a run's products (:func:`vfo_py.atomic.check_replaceable`): a folder of other files is never
  deleted.

The skid map a simulated run writes to ``[learning] save_file`` follows the same rule
(:func:`check_save_file`): an existing file is replaced only when it is the run's own
``map_file`` (a map that continues) or with ``--force``. (vfo-station, in contrast, always
writes its save_file: keeping the robot's map is its job.)

The folder's name uses the wall clock: it names the output, it is never data of a run.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any, Iterable

from vfo_py import atomic

__all__ = ["RESULTS", "new_folder", "check_output", "check_save_file", "add_arguments", "output_of"]

#: The folder under which a command without ``--out`` makes its new folder.
RESULTS = Path("results")


def new_folder(stem: str, *, parent: str | Path = RESULTS, now: float | None = None) -> Path:
    """A path ``parent/<stem>-<YYYYmmdd-HHMMSS>`` that does not exist yet (``-2``, ``-3``, ...
    appended when it does), local time ``now`` (default: the wall clock). Nothing is created."""
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(time.time() if now is None else now))
    base = Path(parent) / f"{stem}-{stamp}"
    path, n = base, 1
    while path.exists() or path.is_symlink():
        n += 1
        path = base.with_name(f"{base.name}-{n}")
    return path


def check_output(path: str | Path, *, force: bool = False, replaces: Iterable[str] | None = ()) -> Path:
    """Whether a command may write ``path``: absent, an empty folder, or (``force``) a folder of
    a run's products only (``replaces``: their glob patterns; None: the command checks the parts
    it replaces itself, before its work) or a file. Returns ``path``.

    Raises:
        ValueError: one line naming ``path``, the reason and ``--force``.
    """
    path = Path(path)
    if not (path.exists() or path.is_symlink()):
        return path
    if path.is_dir() and not path.is_symlink():
        if not any(path.iterdir()):
            return path
        if not force:
            raise ValueError(f"{path}: exists and is not empty; give a new --out, or --force to replace "
                             "a previous run's products")
        if replaces is not None:
            atomic.check_replaceable(path, replaces=replaces)
        return path
    if not force:
        raise ValueError(f"{path}: exists; give a new --out, or --force to replace it")
    if not path.is_file():
        raise ValueError(f"{path}: exists and is not a regular file")
    return path


def add_arguments(parser: argparse.ArgumentParser, *, stem: str, what: str = "output directory",
                  default: str | None = None) -> None:
    """``--out`` (default: a new ``results/<stem>-<time>`` folder, or ``default`` if given) and
    ``--force``, with the rule in their help."""
    shown = default if default is not None else f"a new {RESULTS}/{stem}-<YYYYmmdd-HHMMSS>"
    parser.add_argument("--out", default=default, metavar="PATH",
                        help=f"{what} (default: {shown}); an existing non-empty one is refused without --force")
    parser.add_argument("--force", action="store_true",
                        help="replace an existing --out that holds a previous run's products")
    parser.set_defaults(_output_stem=stem)


def output_of(args: argparse.Namespace, *, replaces: Iterable[str] | None = ()) -> Path:
    """The checked output path of parsed :func:`add_arguments` options: ``--out`` (checked with
    :func:`check_output`) or a new folder named after the command.

    Raises:
        ValueError: ``--out`` exists and may not be written (one line).
    """
    if args.out is None:
        return new_folder(args._output_stem)
    return check_output(args.out, force=args.force, replaces=replaces)


def check_save_file(config: Any, *, force: bool = False) -> None:
    """Whether a simulated run of ``config`` (an ExperimentConfig) may write its skid map to
    ``[learning] save_file``: learning off, no save_file, a file that does not exist yet, the
    run's own ``map_file`` (the map continues), or ``force``. The folder is checked by the run
    itself, before it starts.

    Raises:
        ValueError: one line naming the file and ``--force``.
    """
    learning = config.experiment.loop.learning
    if force or not (learning.enabled and learning.save_file):
        return
    save = Path(learning.save_file)
    if not (save.exists() or save.is_symlink()):
        return
    if learning.map_file and save.resolve() == Path(learning.map_file).resolve():
        return
    raise ValueError(f"learning.save_file {save}: exists and is not the run's learning.map_file; give another "
                     "save_file, or --force to replace it")

