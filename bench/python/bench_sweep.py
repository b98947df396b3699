"""200 runs of the 90 s paper experiment with vfo_py.sweep (25 seeds × grounds A, B × four k1),
on 2 workers, with processes and with threads; and the single-worker run rate of the same sweep
(one process, a fifth of the runs), the floor of the parallel efficiency of issue 13: 2 workers
should reach ≥ 90 % of twice it.

    python bench/python/bench_sweep.py [--json out.json] [--quick]
"""

from __future__ import annotations

import os
import time

from _common import arguments, emit


def spec(seeds: int) -> dict:
    return {"sweep": {"seeds": list(range(1, seeds + 1)), "grounds": ["A", "B"], "grid": {"controller.k1": [1.5, 2.0, 2.5, 3.0]}}}


def main() -> None:
    args = arguments(__doc__)
    from vfo_py import sweep

    seeds = 2 if args.quick else 25
    results = {"cpus": os.cpu_count(), "workers": 2}
    for executor in ("process", "thread"):
        t0 = time.perf_counter()
        rows = sweep.run_sweep(spec=spec(seeds), workers=2, progress=False, executor=executor)
        elapsed = time.perf_counter() - t0
        results["runs"] = len(rows)
        results[f"sweep_{executor}_s"] = elapsed
        results[f"sweep_{executor}_per_run_ms"] = elapsed / len(rows) * 1e3
    # One worker process (pool start-up included, as above), the same kind of runs.
    t0 = time.perf_counter()
    single = sweep.run_sweep(spec=spec(max(1, seeds // 5)), workers=1, progress=False)
    results["single_worker_runs"] = len(single)
    results["single_worker_runs_per_s"] = len(single) / (time.perf_counter() - t0)
    results["process_parallel_efficiency"] = (results["runs"] / results["sweep_process_s"]) / (
        2 * results["single_worker_runs_per_s"])
    emit(results, args.json)


if __name__ == "__main__":
    main()
