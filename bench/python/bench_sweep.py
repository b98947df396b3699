"""200 runs of the 90 s paper experiment with vfo_py.sweep (25 seeds × grounds A, B × four k1),
on 2 workers, with processes and with threads.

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
    emit(results, args.json)


if __name__ == "__main__":
    main()
