"""Sweep throughput: a 2-worker Dask LocalCluster vs the local process pool (2 workers) on the
same machine, 999 runs of 20 s each (seeds × grounds A–C; --duration for shorter runs; --quick:
300 runs, one repetition).

Each backend's steady-state throughput comes from two sweeps of the same runs, a fifth and the
whole: (N − N/5) / (T_N − T_N/5), so what a call costs beyond its runs (pool or LocalCluster
start-up, the workers' imports, the last tasks' imbalance, shut-down) cancels; that fixed cost is
reported beside it (``*_fixed_s``). The two backends are measured alternately (_common.alternated:
pool-small, Dask-small, Dask-large, pool-large, flipped each time, after an untimed warm-up of
each), --reps times (default 3), and the throughput ratio is the median of the repetitions'
Dask / pool ratios. ``other_cores``: CPU the machine's other processes used meanwhile [cores]; a
repetition with more than --quiet-cores (0.25) of it is set aside and run again (up to 2 × reps;
``loaded_reps`` counts them, ``quiet`` says whether the figures are from quiet repetitions only).

    python bench/python/bench_dask.py [--json out.json] [--quick] [--duration 20] [--reps 3] [--quiet-cores 0.25]
"""

from __future__ import annotations

import os
import statistics

from _common import alternated, arguments, emit, median_of, timed_sweep

BACKENDS = {"pool_2": {"workers": 2}, "dask_local_2": {"dask_local": 2}}


def spec(runs: int, duration: float) -> str:
    seeds = list(range(1, runs // 3 + 1))
    return (f"[sweep]\nseeds = {seeds}\ngrounds = ['A', 'B', 'C']\n"
            f"[sweep.grid]\n'experiment.duration' = [{duration!r}]\n'experiment.warmup' = [0.0]\n"
            f"'experiment.compensation_on' = [[[{duration / 2!r}, {duration!r}]]]\n")


def _sweep(runs: int, duration: float, backend: dict) -> dict[str, float]:
    from vfo_py import sweep

    text = spec(runs, duration)
    return timed_sweep(lambda: len(sweep.run_sweep(spec=text, progress=False, **backend)))


def main() -> None:
    def extra(parser):
        parser.add_argument("--duration", type=float, default=20.0, help="simulated seconds per run (default 20)")
        parser.add_argument("--reps", type=int, default=None, help="alternations of the two backends (default 3)")
        parser.add_argument("--quiet-cores", type=float, default=0.25, help="other load above which a repetition is run again")

    args = arguments(__doc__, extra)
    runs = 300 if args.quick else 999
    reps = args.reps or (1 if args.quick else 3)
    import distributed  # noqa: F401  (imported once, outside the timings)

    for backend in BACKENDS.values():  # untimed: page cache, first LocalCluster
        _sweep(6, args.duration, backend)
    sides = {name: (lambda b=backend: _sweep(runs // 5, args.duration, b), lambda b=backend: _sweep(runs, args.duration, b))
             for name, backend in BACKENDS.items()}
    measured = alternated(sides, reps=reps, quiet_cores=args.quiet_cores)
    repetitions = measured["used"]
    for rep in repetitions:
        rep["dask_vs_pool_throughput"] = rep["dask_local_2"]["runs_per_s"] / rep["pool_2"]["runs_per_s"]
        rep["dask_vs_pool_wall"] = rep["pool_2"]["large_s"] / rep["dask_local_2"]["large_s"]
    out = {"cores": os.cpu_count(), "runs": runs, "duration_s": args.duration, "reps": len(repetitions),
           "loaded_reps": measured["loaded"], "quiet": measured["quiet"],
           "method": "throughput = (N - N/5) / (T_N - T_N/5), median of alternated repetitions"}
    for name in BACKENDS:
        mine = [rep[name] for rep in repetitions]
        out[f"{name}_runs_per_s"] = median_of(mine, "runs_per_s")
        out[f"{name}_fixed_s"] = median_of(mine, "fixed_s")
        out[f"{name}_s"] = median_of(mine, "large_s")
    out["dask_vs_pool_throughput"] = statistics.median(rep["dask_vs_pool_throughput"] for rep in repetitions)
    out["dask_vs_pool_wall"] = statistics.median(rep["dask_vs_pool_wall"] for rep in repetitions)
    out["other_cores_max"] = max(rep[name]["other_cores"] for rep in repetitions for name in BACKENDS)
    out["repetitions"] = repetitions
    emit(out, args.json)


if __name__ == "__main__":
    main()
