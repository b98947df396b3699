"""The process pool's parallel efficiency (the goal: 2 workers reach ≥ 90 % of twice the
single-worker rate): runs of the 90 s paper experiment (seeds × grounds A, B × four k1; --duration
for shorter runs) on one worker and on two, and the 200-run sweep's wall time on 2 processes and
on 2 threads.

Each rate is a steady-state throughput from two sweeps on the same backend, a small and a large
one: (N − n) / (T_N − T_n), so the pool's start-up, the workers' imports, the tail and the
shut-down cancel the same way for one worker and for two (``*_fixed_s`` is that cost). Same runs
per worker: one worker 24 and 104 runs, two workers 40 and 200 (with --duration shorter than 90 s,
that many times more, so each large sweep still takes about 5 s: the fixed cost varies by tens of ms). The two are measured alternately
(_common.alternated: one-small, two-small, two-large, one-large, flipped each time), --reps times
(default 3), the efficiency is the median of the repetitions' ``rate_2 / (2 × rate_1)``.
``other_cores``: CPU the machine's other processes used meanwhile [cores] (on 2 cores, any of it
comes straight off the 2-worker rate); a repetition with more than --quiet-cores (0.25) of it is
set aside and run again (up to 2 × reps; ``loaded_reps``, ``quiet`` as in bench_dask.py).

    python bench/python/bench_sweep.py [--json out.json] [--quick (one repetition)] [--duration S] [--reps 3]
                                       [--quiet-cores 0.25]
"""

from __future__ import annotations

import os
import statistics

from _common import alternated, arguments, emit, median_of, timed_sweep

#: backend → (its options, seeds of the small sweep, seeds of the large one); 8 runs per seed.
BACKENDS = {"single_worker": ({"workers": 1}, 3, 13), "process_2": ({"workers": 2}, 5, 25)}


def spec(seeds: int, duration: float | None) -> dict:
    grid: dict = {"controller.k1": [1.5, 2.0, 2.5, 3.0]}
    if duration is not None:
        grid.update({"experiment.duration": [duration], "experiment.warmup": [0.0],
                     "experiment.compensation_on": [[[duration / 2, duration]]]})
    return {"sweep": {"seeds": list(range(1, seeds + 1)), "grounds": ["A", "B"], "grid": grid}}


def _sweep(seeds: int, duration: float | None, **backend) -> dict[str, float]:
    from vfo_py import sweep

    return timed_sweep(lambda: len(sweep.run_sweep(spec=spec(seeds, duration), progress=False, **backend)))


def main() -> None:
    def extra(parser):
        parser.add_argument("--duration", type=float, default=None, help="simulated seconds per run (default: the 90 s paper experiment)")
        parser.add_argument("--reps", type=int, default=None, help="alternations of 1 and 2 workers (default 3)")
        parser.add_argument("--quiet-cores", type=float, default=0.25, help="other load above which a repetition is run again")

    args = arguments(__doc__, extra)
    reps = args.reps or (1 if args.quick else 3)
    _sweep(1, args.duration, workers=2)  # untimed: page cache
    more = max(1, round(90.0 / args.duration)) if args.duration else 1
    sides = {name: (lambda b=backend, n=small * more: _sweep(n, args.duration, **b),
                    lambda b=backend, n=large * more: _sweep(n, args.duration, **b))
             for name, (backend, small, large) in BACKENDS.items()}
    measured = alternated(sides, reps=reps, quiet_cores=args.quiet_cores)
    repetitions = measured["used"]
    for rep in repetitions:
        rep["efficiency"] = rep["process_2"]["runs_per_s"] / (2 * rep["single_worker"]["runs_per_s"])
    seeds = BACKENDS["process_2"][2] * more
    thread = _sweep(seeds, args.duration, workers=2, executor="thread")
    out = {"cpus": os.cpu_count(), "workers": 2, "runs": seeds * 8, "duration_s": args.duration or 90.0,
           "reps": len(repetitions), "loaded_reps": measured["loaded"], "quiet": measured["quiet"],
           "method": "rate = (N - n) / (T_N - T_n), median of alternated repetitions"}
    for name in BACKENDS:
        mine = [rep[name] for rep in repetitions]
        out[f"{name}_runs_per_s"] = median_of(mine, "runs_per_s")
        out[f"{name}_fixed_s"] = median_of(mine, "fixed_s")
    out["sweep_process_s"] = median_of([rep["process_2"] for rep in repetitions], "large_s")
    out["sweep_process_per_run_ms"] = out["sweep_process_s"] / out["runs"] * 1e3
    out["sweep_thread_s"] = thread["s"]
    out["sweep_thread_per_run_ms"] = thread["s"] / thread["runs"] * 1e3
    out["process_parallel_efficiency"] = statistics.median(rep["efficiency"] for rep in repetitions)
    out["other_cores_max"] = max(rep[name]["other_cores"] for rep in repetitions for name in BACKENDS)
    out["repetitions"] = repetitions
    emit(out, args.json)


if __name__ == "__main__":
    main()
