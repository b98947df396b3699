"""parallel.map_parallel's chunking: ChunkPlan hands out every index once, in order, in chunks
bounded by the work per task and shrinking to one call at the end; the task stream never has
more than IN_FLIGHT_PER_WORKER tasks per worker pending and cancels them when closed; results
and failures land at their own index whatever the chunking; Ctrl-C keeps the finished rows."""

from __future__ import annotations

import math
import pickle
import random
import time

import pytest

from vfo_py import parallel
from vfo_py.sweep import CONFIG_KEY


def _drain(plan: parallel.ChunkPlan, per_call: float) -> list[range]:
    chunks = []
    while (chunk := plan.next()) is not None:
        chunks.append(chunk)
        plan.record(len(chunk), per_call * len(chunk))
    return chunks


@pytest.mark.parametrize("n", [0, 1, 7, 200, 1001])
@pytest.mark.parametrize("workers", [1, 2, 3])
def test_plan_covers_every_index_exactly_once_in_order(n, workers):
    chunks = _drain(parallel.ChunkPlan(n, workers, task_seconds=0.1), per_call=0.006)
    assert [i for c in chunks for i in c] == list(range(n))
    assert all(len(c) >= 1 for c in chunks)


def test_plan_sizes_by_measured_time_and_shrinks_towards_the_end():
    # 1,000 calls of 6 ms on 2 workers, 0.5 s per task, share 2 (ceil(left / 4)): nothing measured
    # -> 1 call; then min(ceil(999 / 4) = 250, round(0.5 / 0.006) = 83) = 83 nine times (left
    # 1000 - 1 - 747 = 252), then ceil(left / 4): 63, 48, 36, 27, 20, 15, 11, 8, 6, 5, 4, but never
    # under round(TAIL_FRACTION 0.05 × 0.5 / 0.006) = 4 calls: 4, 4 (left 9 -> 5 -> 1), and the last call.
    plan = parallel.ChunkPlan(1000, 2, task_seconds=0.5)
    sizes = [len(c) for c in _drain(plan, per_call=0.006)]
    assert parallel.TAIL_FRACTION == 0.05
    assert sizes == [1] + [83] * 9 + [63, 48, 36, 27, 20, 15, 11, 8, 6, 5, 4, 4, 4, 1]
    assert len(sizes) < 30  # far fewer round trips than calls


def test_plan_without_a_time_is_guided_only_and_validates():
    plan = parallel.ChunkPlan(100, 2, task_seconds=0.1)
    assert len(plan.next()) == 1
    plan.record(1, 0.0)  # a call too fast to time: no cap from the time
    assert len(plan.next()) == math.ceil(99 / 4)
    for bad, message in (({"n": -1, "workers": 2}, "n must be"), ({"n": 3, "workers": 0}, "workers must be"),
                         ({"n": 3, "workers": 2, "task_seconds": 0.0}, "task_seconds must be"),
                         ({"n": 3, "workers": 2, "share": 0}, "share must be")):
        with pytest.raises(ValueError, match=message):
            parallel.ChunkPlan(**bad)


class _FakeBackend(parallel._Backend):
    """Runs a task when it is submitted and finishes pending tasks in a seeded random order,
    recording the most tasks ever pending."""

    def __init__(self, slots: int, seed: int = 1):
        self.task_seconds = 0.05
        self._slots = slots
        self._rng = random.Random(seed)
        self.pending: dict[int, object] = {}
        self.most_pending = 0
        self.cancelled: list[int] = []
        self._next = 0

    def submit(self, fn, *args):
        handle = self._next
        self._next += 1
        self.pending[handle] = fn(*args)
        self.most_pending = max(self.most_pending, len(self.pending))
        return handle

    def wait(self, handles):
        assert sorted(handles) == sorted(self.pending)
        picked = self._rng.sample(handles, k=self._rng.randint(1, len(handles)))
        return [(h, self.pending.pop(h)) for h in picked]

    def slots(self):
        return self._slots

    def cancel(self, handles):
        self.cancelled.extend(handles)

    def close(self):
        pass


def _square(i: int) -> int:
    return i * i


@pytest.mark.parametrize("slots", [1, 2, 5])
def test_stream_keeps_in_flight_bounded_and_returns_every_call(slots):
    backend = _FakeBackend(slots)
    n = 500
    plan = parallel.ChunkPlan(n, slots, task_seconds=0.05)
    seen = {}
    for chunk, outcome in parallel._stream(backend, _square, [(i,) for i in range(n)], plan):
        assert len(outcome) == len(chunk)
        for i, value in zip(chunk, outcome):
            assert i not in seen
            seen[i] = value
    assert seen == {i: i * i for i in range(n)}
    assert backend.most_pending == parallel.IN_FLIGHT_PER_WORKER * slots  # reached, never exceeded
    assert backend.cancelled == []


def test_stream_cancels_the_pending_tasks_when_closed():
    backend = _FakeBackend(2)
    stream = parallel._stream(backend, _square, [(i,) for i in range(100)], parallel.ChunkPlan(100, 2))
    next(stream)
    left = sorted(backend.pending)
    assert left  # tasks still in flight
    stream.close()
    assert sorted(backend.cancelled) == left


def _fails_on_multiples_of_7(i: int) -> int:
    if i % 7 == 0:
        raise ValueError(f"bad call {i}")
    return 3 * i


@pytest.mark.parametrize("task_seconds", [1e-4, 10.0])  # chunks of about one call; chunks from the guide only
def test_results_and_failures_land_at_their_index_whatever_the_chunking(monkeypatch, task_seconds):
    monkeypatch.setitem(parallel.TASK_SECONDS, "pool", task_seconds)
    failures: list[tuple[int, str]] = []
    out = parallel.map_parallel(_fails_on_multiples_of_7, [(i,) for i in range(300)], workers=3, executor="thread",
                                progress=False, failures=failures)
    assert out == [None if i % 7 == 0 else 3 * i for i in range(300)]
    assert sorted(failures) == [(i, f"ValueError: bad call {i}") for i in range(0, 300, 7)]


def test_ctrl_c_keeps_the_finished_chunks(monkeypatch):
    monkeypatch.setitem(parallel.TASK_SECONDS, "pool", 10.0)
    finished = []

    def interrupt_after_two_chunks(i: int) -> str:
        finished.append(i)
        if len(finished) == 2:
            raise KeyboardInterrupt  # as a Ctrl-C in the caller's loop
        return ""

    args = [(i,) for i in range(400)]
    out = parallel.map_parallel(_square, args, workers=2, executor="thread", describe=interrupt_after_two_chunks)
    kept = [i for i, v in enumerate(out) if v is not None]
    assert 0 < len(kept) < len(args)
    assert all(out[i] == i * i for i in kept)



def test_ctrl_c_is_raised_again_when_every_result_is_needed(monkeypatch):
    monkeypatch.setitem(parallel.TASK_SECONDS, "pool", 10.0)

    def interrupt(i: int) -> str:
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        parallel.map_parallel(_square, [(i,) for i in range(400)], workers=2, executor="thread", describe=interrupt,
                              keep_partial=False)

def _config_text(seed: int, ground: str, lines: int = 300) -> str:
    body = [f"key_{i} = {i * 0.25!r}" for i in range(lines)]
    return "\n".join(["[experiment]", f"seed = {seed}", "[ground]", f"preset = {ground!r}", *body]) + "\n"


def test_long_texts_of_a_chunk_go_back_as_changed_lines_and_come_back_identical():
    results = [
        {"rms_on": 0.1, CONFIG_KEY: _config_text(1, "A")},
        {"rms_on": 0.2, CONFIG_KEY: _config_text(2, "B")},
        parallel._Failed("ValueError: bad"),
        {"rms_on": 0.3, CONFIG_KEY: _config_text(3, "A", lines=310)},  # other line count: sent whole
        {"rms_on": 0.4, CONFIG_KEY: _config_text(1, "A")},  # same as the first: no changed line
        {"rms_on": 0.5, CONFIG_KEY: _config_text(4, "C").rstrip("\n") + "\r\n", "short": "x"},
        42,
    ]
    packed = parallel._pack_texts(results)
    assert isinstance(packed[1][CONFIG_KEY], parallel._Lines)
    assert sorted(packed[1][CONFIG_KEY].changed) == [1, 3]  # the seed and preset lines
    assert isinstance(packed[3][CONFIG_KEY], str) and packed[4][CONFIG_KEY].changed == {}
    assert results[1][CONFIG_KEY].startswith("[experiment]")  # the worker's own results untouched
    unpacked = parallel._unpack_texts(packed)
    assert unpacked[2] is results[2] and unpacked[6] == 42
    assert [r for r in unpacked if isinstance(r, dict)] == [r for r in results if isinstance(r, dict)]
    # A chunk of 20 runs: one whole configuration and 19 of two lines each.
    chunk = [{"rms_on": 0.1 * i, CONFIG_KEY: _config_text(i, "ABC"[i % 3])} for i in range(20)]
    assert len(pickle.dumps(parallel._pack_texts(chunk))) < len(pickle.dumps(chunk)) / 10
    assert parallel._unpack_texts(pickle.loads(pickle.dumps(parallel._pack_texts(chunk)))) == chunk


def test_ctrl_c_on_a_local_cluster_returns_the_finished_chunks_promptly():
    # The Dask path: the pending futures are cancelled and the cluster closed, without waiting
    # for the calls not yet run (a builtin function: nothing to import in the workers).
    finished = []

    def interrupt_after_two_chunks(i: int) -> str:
        finished.append(i)
        if len(finished) == 2:
            raise KeyboardInterrupt
        return ""

    started = time.monotonic()
    out = parallel.map_parallel(pow, [(i, 2) for i in range(20000)], dask_local=2, describe=interrupt_after_two_chunks)
    kept = [i for i, v in enumerate(out) if v is not None]
    assert 0 < len(kept) < 20000 and all(out[i] == i * i for i in kept)
    assert time.monotonic() - started < 30.0


def test_a_progress_callable_hears_every_chunk_in_order_of_completion():
    heard: list[tuple[int, int, str]] = []
    out = parallel.map_parallel(_square, [(i,) for i in range(50)], workers=2, executor="thread",
                                progress=lambda done, total, item: heard.append((done, total, item)),
                                describe=lambda i: f"item {i}")
    assert out == [i * i for i in range(50)]
    assert [h[0] for h in heard] == sorted({h[0] for h in heard}) and heard[-1][:2] == (50, 50)
    assert all(total == 50 and item.startswith("item ") for _, total, item in heard)


def test_dask_client_needs_exactly_one_backend():
    for bad in ({}, {"scheduler": "tcp://127.0.0.1:1", "dask_local": 1}, {"dask_local": 0}):
        with pytest.raises(ValueError), parallel.dask_client(**bad):
            pass


def test_one_dask_client_serves_several_calls_and_is_closed_after_the_block():
    with parallel.dask_client(dask_local=1) as client:
        address = client.scheduler.address
        first = parallel.map_parallel(pow, [(i, 2) for i in range(5)], scheduler=address, progress=False)
        second = parallel.map_parallel(pow, [(i, 3) for i in range(5)], scheduler=address, progress=False)
        assert client.status == "running"  # map_parallel closed its own client, not this one
    assert first == [i * i for i in range(5)] and second == [i ** 3 for i in range(5)]
    assert client.status == "closed"
