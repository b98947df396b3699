"""The one engine for many runs: ``[fn(*a) for a in args]`` on a local process or thread pool or
on Dask distributed, results in order whatever order the workers finish in, streamed back as they
finish, with a progress bar. Every multi-run feature goes through :func:`map_parallel`: ``vfo
sweep`` (:mod:`vfo_py.sweep`), ``vfo tune``'s search, ``vfo compare``, the estimator study and the
paper's runs (:func:`vfo_py.experiment.paper_runs_all_grounds`, on threads).

Calls go in chunks (:class:`ChunkPlan`, guided self-scheduling sized by the measured call time), a
few tasks per worker in flight. :func:`dask_client` is the Dask client of the ``scheduler`` /
``dask_local`` options, for callers that share one cluster between several calls
(``scheduler=client.scheduler.address``).

Workers are processes by default: each run spends a few milliseconds in Python (config, trace,
summaries) that threads would serialise on the GIL, while the C++ part releases it (see
bench/RESULTS.md for the measured comparison).
"""

from __future__ import annotations

import argparse
import contextlib
import multiprocessing
import time
from concurrent.futures import FIRST_COMPLETED, Executor, ProcessPoolExecutor, ThreadPoolExecutor
from concurrent.futures import wait as futures_wait
from typing import Any, Callable, Iterator, Sequence

__all__ = ["ChunkPlan", "map_parallel", "dask_client", "add_backend_arguments", "TASK_SECONDS", "TAIL_FRACTION",
           "IN_FLIGHT_PER_WORKER", "LOCAL_CLUSTER_CONFIG"]

#: A progress report: (calls done, calls in all, what finished last).
Progress = Callable[[int, int, str], None]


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
    progress: bool | Progress = True,
    executor: str = "process",
    scheduler: str | None = None,
    dask_local: int | None = None,
    label: str = "runs",
    describe: Callable[[int], str] | None = None,
    failures: list[tuple[int, str]] | None = None,
    keep_partial: bool = True,
) -> list[Any]:
    """``[fn(*a) for a in args]`` across a pool, in the order of ``args`` whatever order the
    workers finish in. ``progress``: True draws a progress bar on stderr, a callable is called
    ``progress(done, total, describe(i))`` as chunks finish (``describe(i)`` names the last item).

    Backends: a local process pool (default; ``fn`` must be a module-level function, the workers
    are spawned), threads, or Dask distributed (``scheduler`` address or a ``dask_local``
    LocalCluster of single-threaded processes). Calls go in chunks (:class:`ChunkPlan`: the
    backend's :data:`TASK_SECONDS` of work each, smaller towards the end so the workers finish together),
    at most :data:`IN_FLIGHT_PER_WORKER` tasks per worker submitted at a time. Results stream back
    as each chunk finishes. With ``failures`` a call that raises leaves None in its place and
    ``(index, message)`` is appended, the others continue; without it the first error is raised.
    On Ctrl-C the calls not yet finished are cancelled and their places stay None (with
    ``keep_partial`` False the KeyboardInterrupt is raised again once they are cancelled: for
    callers that need every result).
    """
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    if executor not in ("process", "thread"):
        raise ValueError(f"executor must be 'process' or 'thread', got {executor!r}")
    _check_dask(scheduler=scheduler, dask_local=dask_local)
    results: list[Any] = [None] * len(args)
    backend: _Backend
    if scheduler is not None or dask_local is not None:
        client = _open_client(scheduler=scheduler, workers=dask_local)
        try:
            backend = _DaskBackend(client, local=dask_local)
        except BaseException:
            client.close()
            raise
    else:
        backend = _PoolBackend(executor, workers)
    bar = None
    report: Progress | None = progress if callable(progress) else None
    if progress is True:
        from vfo_py.progress import ProgressBar

        bar = ProgressBar(total=len(args), label=label)
        report = bar.update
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
            if report is not None:
                report(done, len(args), describe(chunk[-1]) if describe else "")
    except KeyboardInterrupt:
        if not keep_partial:
            raise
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


def add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    """``--workers``, and ``--scheduler`` / ``--dask-local`` for Dask: the options of every program
    that runs through :func:`map_parallel` (vfo sweep, vfo tune, vfo compare)."""
    parser.add_argument("--workers", type=int, default=2, help="parallel runs of the local pool (default 2)")
    backend = parser.add_mutually_exclusive_group()
    backend.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                         help="run on this Dask scheduler's workers (same vfo installed there)")
    backend.add_argument("--dask-local", type=int, default=None, metavar="N", help="run on a local Dask cluster of N workers")


#: Dask settings of the LocalCluster of ``dask_local`` (quieter housekeeping, see _open_client).
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "200ms",
    "distributed.admin.system-monitor.interval": "2s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def _check_dask(*, scheduler: str | None, dask_local: int | None) -> None:
    if scheduler is not None and dask_local is not None:
        raise ValueError("give either scheduler or dask_local, not both")
    if dask_local is not None and (isinstance(dask_local, bool) or not isinstance(dask_local, int) or dask_local < 1):
        raise ValueError(f"dask_local must be an integer >= 1, got {dask_local!r}")


@contextlib.contextmanager
def dask_client(*, scheduler: str | None = None, dask_local: int | None = None) -> Iterator[Any]:
    """A ``distributed.Client`` for the ``with`` block: connected to ``scheduler``, or to a
    LocalCluster of ``dask_local`` single-threaded worker processes started for the block (the
    cluster :func:`map_parallel` starts for ``dask_local``, same settings) and closed after it.
    Pass ``scheduler=client.scheduler.address`` to several :func:`map_parallel` calls to run them
    all on one cluster.

    Raises:
        ValueError: both or neither of ``scheduler`` and ``dask_local``, a bad ``dask_local``, or
            no ``distributed`` package.
    """
    _check_dask(scheduler=scheduler, dask_local=dask_local)
    if scheduler is None and dask_local is None:
        raise ValueError("give a scheduler address or dask_local")
    client = _open_client(scheduler=scheduler, workers=dask_local)
    try:
        yield client
    finally:
        client.close()


def _open_client(*, scheduler: str | None, workers: int | None) -> Any:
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

