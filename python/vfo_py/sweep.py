"""Many experiments at once: seeds × grounds × a parameter grid, run in parallel, one summary table.

A sweep is described by a TOML file::

    [sweep]
    seeds = [1, 2, 3]
    grounds = ["A", "B", "C"]
    base = "configs/paper.toml"   # optional; relative to the spec file's folder, else to the cwd
    settle = 2.0                  # optional [s] left out after each switch (default metrics.DEFAULT_SETTLE)

    [sweep.grid]                  # optional; config keys → lists of values
    "controller.k1" = [1.0, 2.0]
    "estimator.delta_y" = [0.2, 0.4]

    [[sweep.cases]]               # optional; sets of keys that change together (one run each)
    "estimator.skid_rate" = 0.01
    "estimator.yaw_skid_rate" = 0.05
    [[sweep.cases]]
    "estimator.skid_rate" = 0.04
    "estimator.yaw_skid_rate" = 0.2

``base`` may also be TOML text (a string with a newline) instead of a path.

Every combination (seed, ground, case, one value per grid key) is one run of
:func:`vfo_py.experiment.run`, summarised by :func:`summary_row` (:func:`vfo_py.metrics.on_off`
over the ``settle`` window and :func:`vfo_py.metrics.skid`, the numbers ``Trace.summary()`` and the
report print) into one row. Rows come back in the order of the cartesian product
(seeds outermost, then grounds, then cases, then the grid keys in file order), whatever order the workers
finish in. Runs are independent and deterministic, so a row depends only on its own parameters.

Backends: a local process pool (default), threads, or Dask distributed (``--scheduler`` for a
running cluster, ``--dask-local N`` for a LocalCluster); each run is deterministic, so the rows
are the same on every backend. Results stream back as they finish; a failed run is reported with
its parameters and the rest continue; on Ctrl-C the finished rows are kept.

Workers are processes by default: each run spends a few milliseconds in Python (config,
trace, summaries) that threads would serialise on the GIL, while the C++ part releases it
(see bench/RESULTS.md for the measured comparison).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import multiprocessing
import sys
import time
from concurrent.futures import FIRST_COMPLETED, Executor, ProcessPoolExecutor, ThreadPoolExecutor
from concurrent.futures import wait as futures_wait
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping, Sequence

from vfo_py import atomic, metrics

__all__ = ["load_spec", "expand", "summary_row", "ChunkPlan", "map_parallel", "run_sweep", "write_csv", "write_configs", "format_table", "main"]

#: metrics.on_off keys kept in a row (``settle`` is the spec's, the same for every row).
SUMMARY_KEYS = ("settle", "rms_on", "rms_off", "ratio", "max_on", "max_off", "ratio_max", "n_on", "n_off")
#: metrics.skid keys kept in a row.
SKID_KEYS = (
    "mean_abs_lateral", "max_abs_lateral", "mean_lateral", "mean_longitudinal",
    "mean_abs_lateral_est", "max_abs_lateral_est", "mean_lateral_est", "mean_longitudinal_est",
    "max_abs_e_theta", "max_abs_delta_s", "mean_abs_omega_s",
)
#: Columns of the printed table (the CSV has every column).
PRINTED = ("rms_on", "rms_off", "ratio", "max_abs_e_theta", "mean_abs_lateral", "mean_abs_lateral_est")

_SPEC_KEYS = {"seeds", "grounds", "base", "settle", "grid", "cases"}
#: Row entry holding the run's full configuration as TOML (not a CSV or table column).
CONFIG_KEY = "config"


def load_spec(spec: str | Path | Mapping[str, Any]) -> dict[str, Any]:
    """A validated spec from a TOML path, TOML text or parsed data (the ``[sweep]`` table or the
    whole document). Returns ``seeds``, ``grounds``, ``base`` (TOML text of the base config or
    None), ``settle``, ``grid`` (key → list of values, in file order) and ``cases`` (a list of
    key → value tables; ``[{}]`` when the spec has none).

    Raises:
        ValueError: unreadable file, TOML error, or a missing/ill-typed entry (named).
    """
    folder = Path.cwd()
    if isinstance(spec, Mapping):
        data: Mapping[str, Any] = spec
    else:
        text = str(spec)
        if isinstance(spec, Path) or ("\n" not in text and text.endswith(".toml")):
            path = Path(spec)
            try:
                text = path.read_text(encoding="utf-8")
            except OSError as err:
                raise ValueError(f"cannot read sweep spec {path}: {err}") from err
            folder = path.resolve().parent
        from vfo_py import _core  # the project's one TOML reader (toml++)

        try:
            data = _core.parse_toml(text)
        except ValueError as err:
            raise ValueError(f"sweep spec: {err}") from err
    table = data.get("sweep", data)
    if not isinstance(table, Mapping):
        raise ValueError("sweep spec: [sweep] must be a table")
    unknown = sorted(set(table) - _SPEC_KEYS)
    if unknown:
        raise ValueError(f"sweep spec: unknown key(s) sweep.{', sweep.'.join(unknown)} (expected {sorted(_SPEC_KEYS)})")

    seeds = table.get("seeds", [1])
    if not (isinstance(seeds, list) and seeds and all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds)):
        raise ValueError(f"sweep.seeds must be a non-empty list of integers >= 0, got {seeds!r}")
    grounds = table.get("grounds", ["A"])
    if not (isinstance(grounds, list) and grounds and all(isinstance(g, str) for g in grounds)):
        raise ValueError(f"sweep.grounds must be a non-empty list of preset names, got {grounds!r}")
    settle = table.get("settle", metrics.DEFAULT_SETTLE)
    try:
        settle = metrics.check_settle(settle)
    except ValueError:
        raise ValueError(f"sweep.settle must be a number >= 0 [s], got {settle!r}") from None
    grid = table.get("grid", {})
    if not isinstance(grid, Mapping):
        raise ValueError("sweep.grid must be a table of config keys to lists of values")
    grid = _flatten(grid)
    for key, values in grid.items():
        if not (isinstance(values, list) and values):
            raise ValueError(f"sweep.grid.{key!r} must be a non-empty list of values, got {values!r}")

    cases = table.get("cases", [{}])
    if not (isinstance(cases, list) and cases and all(isinstance(c, Mapping) for c in cases)):
        raise ValueError(f"sweep.cases must be a non-empty list of tables of config keys to values, got {cases!r}")
    cases = [_flatten(c) for c in cases]

    base_text = None
    base = table.get("base")
    if isinstance(base, str) and "\n" in base:
        base_text = base
    elif base is not None:
        if not isinstance(base, str):
            raise ValueError(f"sweep.base must be a path string or TOML text, got {base!r}")
        path = Path(base)
        if not path.is_absolute() and (folder / path).exists():
            path = folder / path
        try:
            base_text = path.read_text(encoding="utf-8")
        except OSError as err:
            raise ValueError(f"sweep.base: cannot read {path}: {err}") from err
    return {"seeds": list(seeds), "grounds": list(grounds), "base": base_text, "settle": float(settle), "grid": grid,
            "cases": cases}


def _flatten(grid: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    # "controller.k1" = [...] and [sweep.grid.controller] k1 = [...] both give "controller.k1".
    out: dict[str, Any] = {}
    for key, value in grid.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(_flatten(value, f"{name}."))
        else:
            out[name] = value
    return out


def expand(spec: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The runs of a loaded spec: dicts with ``seed``, ``ground`` and ``overrides``, in table order."""
    keys = list(spec["grid"])
    runs = []
    for seed, ground, case, *values in itertools.product(spec["seeds"], spec["grounds"], spec.get("cases", [{}]),
                                                          *(spec["grid"][k] for k in keys)):
        runs.append({"seed": seed, "ground": ground, "overrides": {**case, **dict(zip(keys, values))}})
    return runs


def summary_row(trace: Any, *, settle: float = metrics.DEFAULT_SETTLE) -> dict[str, Any]:
    """The metrics of one run as a row: :data:`SUMMARY_KEYS` of :func:`vfo_py.metrics.on_off`
    over the ``settle`` window, then :data:`SKID_KEYS` of :func:`vfo_py.metrics.skid`."""
    on_off = metrics.on_off(trace, settle=settle)
    skid = metrics.skid(trace)
    row: dict[str, Any] = {k: on_off[k] for k in SUMMARY_KEYS}
    row.update({k: skid[k] for k in SKID_KEYS})
    return row


def _run_one(base: str | None, seed: int, ground: str, overrides: Mapping[str, Any], settle: float) -> dict[str, Any]:
    # Top level so that a process pool can pickle it; returns only plain numbers.
    from vfo_py import experiment

    trace = experiment.run(config=base, seed=seed, ground=ground, overrides=overrides)
    # The exact configuration this run used (the C++ writer's TOML), kept beside the numbers.
    return {**summary_row(trace, settle=settle), CONFIG_KEY: trace.meta["config"]}


def _run_batch(fn: Callable[..., Any], jobs: Sequence[Sequence[Any]]) -> tuple[list[Any], float]:
    # One task of several calls; an exception is returned in its call's place, not raised. Also
    # returns the seconds the calls took in the worker (for ChunkPlan.record: no queueing, no transfer).
    out: list[Any] = []
    started = time.perf_counter()
    for job in jobs:
        try:
            out.append(fn(*job))
        except Exception as err:  # noqa: BLE001
            out.append(_Failed(f"{type(err).__name__}: {err}", err))
    seconds = time.perf_counter() - started
    return _pack_texts(out), seconds


#: A text value of a result dict at least this long [characters] goes back as the lines in which
#: it differs from the same key's text in the chunk's first result (see _pack_texts).
PACK_MIN_CHARS = 1024


class _Lines:
    """A text sent as its differences from a reference text of the same number of lines:
    ``{line index: line}`` (picklable; _unpack_texts rebuilds it exactly)."""

    __slots__ = ("changed",)

    def __init__(self, changed: dict[int, str]):
        self.changed = changed


def _pack_texts(out: list[Any]) -> list[Any]:
    # The runs of a sweep return their configuration as TOML (about 9 KB, most of a result), and
    # the configurations of one chunk differ in a few lines (seed, ground, grid keys): send each
    # long text of a dict result as its changed lines against the first result's, which cuts a
    # chunk's transfer and unpickling in the parent about tenfold. Other values are left alone.
    reference: dict[str, list[str]] = {}
    packed: list[Any] = []
    for result in out:
        if isinstance(result, dict):
            entry = None
            for key, value in result.items():
                if not (isinstance(value, str) and len(value) >= PACK_MIN_CHARS):
                    continue
                lines = value.split("\n")
                ref = reference.get(key)
                if ref is None:
                    reference[key] = lines
                elif len(ref) == len(lines):
                    if entry is None:
                        entry = dict(result)
                    entry[key] = _Lines({i: line for i, (line, base) in enumerate(zip(lines, ref)) if line != base})
            if entry is not None:
                result = entry
        packed.append(result)
    return packed


def _unpack_texts(packed: list[Any]) -> list[Any]:
    # The inverse of _pack_texts: every text bit-identical to the one the worker returned.
    reference: dict[str, list[str]] = {}
    out: list[Any] = []
    for result in packed:
        if isinstance(result, dict):
            entry = None
            for key, value in result.items():
                if isinstance(value, _Lines):
                    lines = list(reference[key])
                    for i, line in value.changed.items():
                        lines[i] = line
                    if entry is None:
                        entry = dict(result)
                    entry[key] = "\n".join(lines)
                elif isinstance(value, str) and len(value) >= PACK_MIN_CHARS and key not in reference:
                    reference[key] = value.split("\n")
            if entry is not None:
                result = entry
        out.append(result)
    return out


class _Failed:
    """A call that raised, as map_parallel hands it back (picklable: the message and, where it
    pickles, the exception)."""

    def __init__(self, message: str, error: BaseException | None = None):
        self.message = message
        self.error = error


#: Work per task once a call's time is known [s], per backend: a task costs the parent (which
#: shares the cores with the workers) about 0.3 ms of CPU in the process pool and 5-8 ms in Dask
#: (client, scheduler, transfer: measured on a 2-worker LocalCluster), so either stays under 1 %
#: of the workers' time while results still stream back several times a second.
TASK_SECONDS = {"pool": 0.1, "dask": 1.0}
#: The smallest chunk, as a fraction of the backend's TASK_SECONDS: the last chunks need not be
#: smaller than this for the workers to finish together (within that much work).
TAIL_FRACTION = 0.05
#: Tasks submitted and not yet finished, per worker: one running and one queued behind it, so a
#: worker starts its next task without waiting on a round trip through the parent.
IN_FLIGHT_PER_WORKER = 2


class ChunkPlan:
    """Consecutive index ranges of ``n`` calls for ``workers`` workers, handed out one at a time
    by :meth:`next` (guided self-scheduling).

    Each chunk is at most ``1 / (share × workers)`` of the calls not yet handed out, so chunks
    shrink towards the end and the workers finish together; once :meth:`record` has measured
    calls, a chunk is also at most ``task_seconds`` of work (long sweeps still stream back) and at
    least ``TAIL_FRACTION × task_seconds`` (the tail costs few round trips), never less than one
    call. While nothing is measured a chunk is one call: the first tasks time the calls (and warm
    the workers up) at the cost of a few round trips only.
    """

    def __init__(self, n: int, workers: int, *, task_seconds: float = TASK_SECONDS["pool"], share: int = 2):
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"n must be an integer >= 0, got {n!r}")
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
        if not task_seconds > 0.0:
            raise ValueError(f"task_seconds must be > 0 [s], got {task_seconds!r}")
        if isinstance(share, bool) or not isinstance(share, int) or share < 1:
            raise ValueError(f"share must be an integer >= 1, got {share!r}")
        self.n = n
        self.workers = workers
        self.task_seconds = float(task_seconds)
        self.share = share
        self._next = 0
        self._calls = 0
        self._seconds = 0.0

    @property
    def handed_out(self) -> int:
        """Calls handed out so far."""
        return self._next

    def next(self) -> range | None:
        """The next chunk of indices, or None when every call is handed out."""
        left = self.n - self._next
        if left <= 0:
            return None
        size = -(-left // (self.share * self.workers))  # ceil
        if self._calls == 0:
            size = 1
        elif self._seconds > 0.0:
            per_call = self._seconds / self._calls
            size = min(max(size, round(TAIL_FRACTION * self.task_seconds / per_call)),
                       round(self.task_seconds / per_call), left)
            size = max(1, size)
        chunk = range(self._next, self._next + size)
        self._next += size
        return chunk

    def record(self, calls: int, seconds: float) -> None:
        """``calls`` calls took ``seconds`` of work in a worker (sizes the next chunks)."""
        if calls > 0 and seconds >= 0.0:
            self._calls += calls
            self._seconds += seconds


def map_parallel(
    fn: Callable[..., Any],
    args: Sequence[Sequence[Any]],
    *,
    workers: int = 2,
    progress: bool = True,
    executor: str = "process",
    scheduler: str | None = None,
    dask_local: int | None = None,
    label: str = "runs",
    describe: Callable[[int], str] | None = None,
    failures: list[tuple[int, str]] | None = None,
) -> list[Any]:
    """``[fn(*a) for a in args]`` across a pool, in the order of ``args`` whatever order the
    workers finish in, with a progress bar on stderr (``describe(i)`` names the finished item).

    Backends: a local process pool (default; ``fn`` must be a module-level function, the workers
    are spawned), threads, or Dask distributed (``scheduler`` address or a ``dask_local``
    LocalCluster of single-threaded processes). Calls go in chunks (:class:`ChunkPlan`: the
    backend's :data:`TASK_SECONDS` of work each, smaller towards the end so the workers finish together),
    at most :data:`IN_FLIGHT_PER_WORKER` tasks per worker submitted at a time. Results stream back
    as each chunk finishes. With ``failures`` a call that raises leaves None in its place and
    ``(index, message)`` is appended, the others continue; without it the first error is raised.
    On Ctrl-C the calls not yet finished are cancelled and their places stay None.
    """
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    if executor not in ("process", "thread"):
        raise ValueError(f"executor must be 'process' or 'thread', got {executor!r}")
    if scheduler is not None and dask_local is not None:
        raise ValueError("give either scheduler or dask_local, not both")
    if dask_local is not None and (isinstance(dask_local, bool) or not isinstance(dask_local, int) or dask_local < 1):
        raise ValueError(f"dask_local must be an integer >= 1, got {dask_local!r}")
    results: list[Any] = [None] * len(args)
    backend: _Backend
    if scheduler is not None or dask_local is not None:
        client = _dask_client(scheduler=scheduler, workers=dask_local)
        try:
            backend = _DaskBackend(client, local=dask_local)
        except BaseException:
            client.close()
            raise
    else:
        backend = _PoolBackend(executor, workers)
    bar = None
    if progress:
        from vfo_py.progress import ProgressBar

        bar = ProgressBar(total=len(args), label=label)
    done = 0
    stream = _stream(backend, fn, args, ChunkPlan(len(args), backend.slots(), task_seconds=backend.task_seconds))
    try:
        for chunk, outcome in stream:
            for i, result in zip(chunk, outcome):
                if isinstance(result, _Failed):
                    if failures is None:
                        raise result.error if result.error is not None else RuntimeError(result.message)
                    failures.append((i, result.message))
                else:
                    results[i] = result
            done += len(chunk)
            if bar is not None:
                bar.update(done, len(args), describe(chunk[-1]) if describe else "")
    except KeyboardInterrupt:
        pass
    finally:
        stream.close()  # cancels the pending tasks
        if bar is not None:
            bar.close()
        backend.close()
    return results


def _stream(backend: "_Backend", fn: Callable[..., Any], args: Sequence[Sequence[Any]],
            plan: ChunkPlan) -> Iterator[tuple[range, list[Any]]]:
    """(chunk, the outcome of each of its calls) as the tasks finish. Keeps up to
    IN_FLIGHT_PER_WORKER tasks per worker submitted and refills before handing finished chunks
    back, so the workers never wait on the caller. A task that failed as a whole (a lost worker)
    gives a _Failed per call of its chunk. On exit (done, an error, Ctrl-C) the tasks still
    pending are cancelled."""
    pending: dict[Any, range] = {}

    def refill() -> None:
        while len(pending) < IN_FLIGHT_PER_WORKER * plan.workers:
            chunk = plan.next()
            if chunk is None:
                return
            pending[backend.submit(_run_batch, fn, [args[i] for i in chunk])] = chunk

    try:
        refill()
        while pending:
            finished = [(pending.pop(task), outcome) for task, outcome in backend.wait(list(pending))]
            for chunk, outcome in finished:
                if not isinstance(outcome, BaseException):
                    plan.record(len(chunk), outcome[1])
            plan.workers = backend.slots()
            refill()
            for chunk, outcome in finished:
                if isinstance(outcome, BaseException):
                    yield chunk, [_Failed(f"{type(outcome).__name__}: {outcome}", outcome)] * len(chunk)
                else:
                    yield chunk, _unpack_texts(outcome[0])
    finally:
        backend.cancel(list(pending))


class _Backend:
    """Where map_parallel's tasks run: ``submit`` returns a handle, ``wait`` blocks until at
    least one of the given handles finished and returns ``(handle, result or exception)`` for
    the finished ones, ``slots`` is the number of calls that run at once, ``task_seconds`` the
    work to put in one task."""

    task_seconds: float

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        raise NotImplementedError

    def wait(self, handles: list[Any]) -> list[tuple[Any, Any]]:
        raise NotImplementedError

    def slots(self) -> int:
        raise NotImplementedError

    def cancel(self, handles: list[Any]) -> None:
        for handle in handles:
            handle.cancel()

    def close(self) -> None:
        raise NotImplementedError


class _PoolBackend(_Backend):
    def __init__(self, executor: str, workers: int):
        self.task_seconds = TASK_SECONDS["pool"]
        self._workers = workers
        self._pool: Executor
        if executor == "process":
            # spawn: no fork of a process that may hold threads; each worker imports vfo_py once.
            self._pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
        else:
            self._pool = ThreadPoolExecutor(max_workers=workers)

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        return self._pool.submit(fn, *args)

    def wait(self, handles: list[Any]) -> list[tuple[Any, Any]]:
        done, _ = futures_wait(handles, return_when=FIRST_COMPLETED)
        out = []
        for future in done:
            try:
                out.append((future, future.result()))
            except Exception as err:  # noqa: BLE001  (a lost worker: its calls are reported)
                out.append((future, err))
        return out

    def slots(self) -> int:
        return self._workers

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class _DaskBackend(_Backend):
    """Futures of a Dask client; results are gathered by the client's event loop as they finish
    (``as_completed(with_results=True)``), so the caller only picks them up."""

    def __init__(self, client: Any, *, local: int | None):
        from distributed import as_completed

        self.task_seconds = TASK_SECONDS["dask"]
        self._client = client
        self._done = as_completed(loop=client.loop, with_results=True, raise_errors=False)
        self._slots = local or 0
        self._checked = -1.0
        if not self._slots:
            self._refresh(wait=True)

    def _refresh(self, *, wait: bool = False) -> None:
        # A running cluster may gain or lose workers: its thread count, at most once a second.
        now = time.monotonic()
        if now - self._checked < 1.0:
            return
        self._checked = now
        threads = sum(self._client.nthreads().values())
        if not threads and wait:
            self._client.wait_for_workers(1)
            threads = sum(self._client.nthreads().values())
        self._slots = max(1, threads)

    def submit(self, fn: Callable[..., Any], *args: Any) -> Any:
        future = self._client.submit(fn, *args, pure=False)
        self._done.add(future)
        return future

    def wait(self, handles: list[Any]) -> list[tuple[Any, Any]]:
        batch = [next(self._done)]
        while self._done.has_ready():
            batch.append(next(self._done))
        # An erred future comes with (type, exception, traceback), a cancelled one with its exception.
        return [(f, r[1] if f.status == "error" else r) for f, r in batch]

    def slots(self) -> int:
        if self._checked >= 0.0:
            self._refresh()
        return self._slots

    def cancel(self, handles: list[Any]) -> None:
        if handles:
            self._client.cancel(handles)

    def close(self) -> None:
        self._client.close()


def run_sweep(
    *,
    spec: str | Path | Mapping[str, Any],
    workers: int = 2,
    progress: bool = True,
    executor: str = "process",
    scheduler: str | None = None,
    dask_local: int | None = None,
    failures: list[dict[str, Any]] | None = None,
) -> list[dict[str, Any]]:
    """Runs every combination of a sweep spec and returns one row per run.

    Args:
        spec: a TOML path or text, or parsed data (see the module docstring).
        workers, executor, scheduler, dask_local: the backend (see :func:`map_parallel`); the
            Dask workers need the same ``vfo`` package installed.
        progress: draw a progress bar on stderr.
        failures: if given, a run that raises is appended here as ``{"run", "seed", "ground",
            overrides..., "error"}`` and the others continue; otherwise the first error is raised.
    Returns:
        Rows in cartesian order: ``run``, ``seed``, ``ground``, one entry per grid key, then the
        :data:`SUMMARY_KEYS` and :data:`SKID_KEYS` metrics and :data:`CONFIG_KEY`. Every run is
        deterministic: the same row whatever the backend. On Ctrl-C the rows finished so far are
        returned (fewer rows than runs).
    Raises:
        ValueError: a bad spec or backend, or a bad config key/value (named).
    """
    loaded = load_spec(spec)
    runs = expand(loaded)
    # Fail fast, in this process, on a bad key or value: build the first run's config once.
    _check_config(loaded, runs[0])
    lost: list[tuple[int, str]] = []
    results = map_parallel(
        _run_one,
        [(loaded["base"], r["seed"], r["ground"], r["overrides"], loaded["settle"]) for r in runs],
        workers=workers, progress=progress, executor=executor, scheduler=scheduler, dask_local=dask_local,
        label="sweep", describe=lambda i: f"seed {runs[i]['seed']} {runs[i]['ground']}",
        failures=lost if failures is not None else None,
    )
    heads = [{"run": i, "seed": r["seed"], "ground": r["ground"], **r["overrides"]} for i, r in enumerate(runs)]
    if failures is not None:
        failures.extend({**heads[i], "error": message} for i, message in sorted(lost))
    return [{**heads[i], **result} for i, result in enumerate(results) if result is not None]


def add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    """``--workers``, and ``--scheduler`` / ``--dask-local`` for Dask (shared by the programs that
    run through :func:`map_parallel`: vfo sweep, vfo compare)."""
    parser.add_argument("--workers", type=int, default=2, help="parallel runs of the local pool (default 2)")
    backend = parser.add_mutually_exclusive_group()
    backend.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                         help="run on this Dask scheduler's workers (same vfo installed there)")
    backend.add_argument("--dask-local", type=int, default=None, metavar="N", help="run on a local Dask cluster of N workers")


#: Dask settings of the LocalCluster of ``dask_local`` (quieter housekeeping, see _dask_client).
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "200ms",
    "distributed.admin.system-monitor.interval": "2s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def _dask_client(*, scheduler: str | None, workers: int | None) -> Any:
    """A Dask distributed client: connected to `scheduler`, or to a new LocalCluster of `workers`
    single-threaded processes (the runs hold the GIL for their Python part)."""
    try:
        from distributed import Client, LocalCluster
    except ImportError as err:  # pragma: no cover - the test extra installs it
        raise ValueError("a Dask backend needs the 'distributed' package (pip install 'vfo[dask]')") from err
    if scheduler is not None:
        return Client(scheduler)
    # The scheduler serves HTTP (health, metrics) even without a dashboard, by default on
    # 0.0.0.0:8787: an ephemeral loopback port instead (no clash with another cluster, nothing
    # reachable from outside).
    import dask

    # Fewer housekeeping wake-ups in a cluster we own (its workers inherit this config): the
    # 10 ms statistical profiler, the 20 ms event-loop tick, the system and memory monitors cost
    # a worker about 7 % of a run's CPU time and the parent (scheduler) a third of its own.
    with dask.config.set(LOCAL_CLUSTER_CONFIG):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address="127.0.0.1:0", host="127.0.0.1")
    client = Client(cluster)
    client.close = _closing_cluster(client.close, cluster)  # type: ignore[method-assign]
    return client


def _closing_cluster(close: Any, cluster: Any) -> Any:
    def both(*args: Any, **kwargs: Any) -> Any:
        result = close(*args, **kwargs)
        cluster.close()
        return result

    return both


def _check_config(spec: Mapping[str, Any], run: Mapping[str, Any]) -> None:
    from vfo_py import config as config_io
    from vfo_py import experiment

    cfg = experiment.resolve_config(spec["base"])
    config_io.set_value(cfg, "ground.preset", run["ground"])
    for key, value in run["overrides"].items():
        config_io.set_value(cfg, key, value)


def write_csv(rows: Sequence[Mapping[str, Any]], path: str | Path) -> Path:
    """Writes the rows (header from the first row; floats round-trip exactly). Returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # Cases may set different keys: the union of all rows' keys, the configuration left out.
    columns = [c for c in dict.fromkeys(c for row in rows for c in row) if c != CONFIG_KEY]
    with atomic.atomic_open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_csv_value(row.get(c, "")) for c in columns])
    return path


def _csv_value(v: Any) -> Any:
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return repr(v)
    return v


def format_table(rows: Sequence[Mapping[str, Any]]) -> str:
    """Fixed-width text: run, seed, ground, the grid keys and the :data:`PRINTED` metrics, under a
    line naming the ‖e*‖ window of ``rms_*`` (:func:`vfo_py.metrics.window_text`)."""
    if not rows:
        return "(no runs)"
    fixed = {"run", "seed", "ground", CONFIG_KEY, *SUMMARY_KEYS, *SKID_KEYS}
    grid_keys = [k for k in dict.fromkeys(c for row in rows for c in row) if k not in fixed]
    columns = ["run", "seed", "ground", *grid_keys, *PRINTED]
    cells = [[_cell(row.get(c, "")) for c in columns] for row in rows]
    widths = [max(len(c), *(len(r[i]) for r in cells)) for i, c in enumerate(columns)]
    windows = sorted({row["settle"] for row in rows})
    lines = [f"rms_on, rms_off, ratio: {metrics.window_text(w)}" for w in windows]
    lines += [" ".join(c.rjust(w) for c, w in zip(columns, widths)), " ".join("-" * w for w in widths)]
    lines += [" ".join(v.rjust(w) for v, w in zip(r, widths)) for r in cells]
    return "\n".join(lines)


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}" if abs(v) >= 1e4 or (v != 0 and abs(v) < 1e-3) else f"{v:.4f}"
    return str(v)


def main(argv: Sequence[str] | None = None) -> int:
    """``vfo sweep SPEC.toml [--workers N] [--out summary.csv] [--executor process|thread]
    [--scheduler tcp://HOST:PORT | --dask-local N] [--no-progress]``."""
    parser = argparse.ArgumentParser(prog="vfo sweep", description="run seeds x grounds x a parameter grid and summarise")
    parser.add_argument("spec", help="sweep TOML file ([sweep] seeds, grounds, base, settle; [sweep.grid])")
    parser.add_argument("--out", default=None, help="CSV file for the summary table (configs beside it)")
    parser.add_argument("--executor", choices=("process", "thread"), default="process", help="local pool kind")
    add_backend_arguments(parser)
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    failures: list[dict[str, Any]] = []
    rows = run_sweep(spec=Path(args.spec), workers=args.workers, progress=not args.no_progress,
                     executor=args.executor, scheduler=args.scheduler, dask_local=args.dask_local, failures=failures)
    print(format_table(rows))
    for f in failures:
        print(f"run {f['run']} failed ({', '.join(f'{k}={v}' for k, v in f.items() if k not in ('run', 'error'))}): "
              f"{f['error']}", file=sys.stderr)
    if args.out and rows:
        print(f"written {write_csv(rows, args.out)} and {write_configs(rows, Path(args.out).with_suffix('.configs'))}")
    total = len(expand(load_spec(Path(args.spec))))
    if len(rows) + len(failures) < total:
        print(f"interrupted: {len(rows)} of {total} runs kept", file=sys.stderr)
    return 1 if failures or len(rows) < total else 0


def write_configs(rows: Sequence[Mapping[str, Any]], folder: str | Path) -> Path:
    """Writes each run's exact configuration as ``folder/run_NNNN.toml`` (``run`` numbers as in
    the CSV); each file reproduces its run with ``vfo run``. Returns the folder."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for row in rows:
        atomic.write_text(folder / f"run_{int(row['run']):04d}.toml", row[CONFIG_KEY])
    return folder


if __name__ == "__main__":
    sys.exit(main())
