"""Sweep throughput: the local process pool vs a 2-worker Dask LocalCluster on the same machine,
1,000 runs of 20 s each (seeds × grounds; --quick: 60), and the pool's parallel efficiency
against one worker.

    python bench/python/bench_dask.py [--json out.json] [--quick]
"""

from __future__ import annotations

import os
import time

from _common import arguments, emit


def spec(runs: int) -> str:
    seeds = list(range(1, runs // 3 + 1))
    return (f"[sweep]\nseeds = {seeds}\ngrounds = ['A', 'B', 'C']\n"
            "[sweep.grid]\n'experiment.duration' = [20.0]\n'experiment.warmup' = [0.0]\n"
            "'experiment.compensation_on' = [[[10.0, 20.0]]]\n")


def timed(**kwargs) -> tuple[float, int]:
    from vfo_py import sweep

    started = time.perf_counter()
    rows = sweep.run_sweep(progress=False, **kwargs)
    return time.perf_counter() - started, len(rows)


def main() -> None:
    args = arguments(__doc__)
    runs = 60 if args.quick else 1000
    text = spec(runs)
    one, n1 = timed(spec=spec(max(30, runs // 10)), workers=1)
    pool, n = timed(spec=text, workers=2)
    dask, nd = timed(spec=text, dask_local=2)
    assert n == nd
    single_rate = n1 / one
    emit({
        "cores": os.cpu_count(), "runs": n, "single_worker_runs_per_s": single_rate,
        "pool_2_s": pool, "pool_2_runs_per_s": n / pool, "pool_parallel_efficiency": (n / pool) / (2 * single_rate),
        "dask_local_2_s": dask, "dask_local_2_runs_per_s": nd / dask, "dask_vs_pool_throughput": (nd / dask) / (n / pool),
    }, args.json)


if __name__ == "__main__":
    main()
