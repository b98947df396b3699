"""Sweep throughput: a 2-worker Dask LocalCluster vs the local process pool (2 workers) on the
same machine, 999 runs of 20 s each (seeds × grounds A–C; --duration for shorter runs; --quick:
300 runs, one repetition).

Each backend's steady-state throughput comes from two sweeps of the same runs, a fifth and the
whole: (N − N/5) / (T_N − T_N/5), so what a call costs beyond its runs (the workers' imports, the
last tasks' imbalance, shut-down) cancels. The pool's sweeps start their own pools (as `vfo sweep`
does: its start-up of about 0.2 s varies little and cancels); Dask's two run on one LocalCluster
started for them by the product's own code (``parallel.dask_client``, same settings as
``--dask-local``) and warmed up, because a LocalCluster's start-up (0.4–1 s) varies too much to
cancel. The fixed cost a ``--dask-local`` sweep pays beyond its runs (cluster start-up, the
workers' imports, shut-down) is measured separately, ``T - N/5 / rate`` of a fresh
``dask_local=2`` sweep of N/5 runs, and reported beside (``*_fixed_s``, the pool's likewise).
Each repetition measures the two backends' pairs back to back, the order flipped each time
(--reps, default 3); the throughput ratio is the median of the repetitions' Dask / pool ratios.
``other_cores``: CPU the machine's other processes used meanwhile [cores]; a repetition with more
than --quiet-cores (0.25) of it is set aside and run again (up to 2 × reps; ``loaded_reps``
counts them, ``quiet`` says whether the figures are from quiet repetitions only).

    python bench/python/bench_dask.py [--json out.json] [--quick] [--duration 20] [--reps 3] [--quiet-cores 0.25]
"""

from __future__ import annotations

import os
import statistics

from _common import arguments, emit, median_of, steady_rate, timed_sweep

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

    from vfo_py import parallel

    for backend in BACKENDS.values():  # untimed: page cache, first LocalCluster
        _sweep(6, args.duration, backend)
    small = runs // 5
    quiet, loaded = [], []
    for attempt in range(2 * reps):
        if len(quiet) >= reps:
            break
        rep: dict = {}
        for name in (list(BACKENDS) if attempt % 2 == 0 else list(reversed(BACKENDS))):
            if name == "pool_2":
                rep[name] = steady_rate(_sweep(small, args.duration, BACKENDS[name]), _sweep(runs, args.duration, BACKENDS[name]))
                continue
            with parallel.dask_client(dask_local=2) as client:
                on_cluster = {"scheduler": client.scheduler.address}
                _sweep(6, args.duration, on_cluster)  # untimed: the workers import vfo_py
                rep[name] = steady_rate(_sweep(small, args.duration, on_cluster), _sweep(runs, args.duration, on_cluster))
        fresh = _sweep(small, args.duration, BACKENDS["dask_local_2"])  # the whole --dask-local call
        rep["dask_local_2"]["fixed_s"] = fresh["s"] - small / rep["dask_local_2"]["runs_per_s"]
        rep["dask_local_2"]["fresh_small_s"] = fresh["s"]
        rep["dask_vs_pool_throughput"] = rep["dask_local_2"]["runs_per_s"] / rep["pool_2"]["runs_per_s"]
        rep["dask_vs_pool_wall"] = rep["pool_2"]["large_s"] / (rep["dask_local_2"]["fixed_s"] + runs / rep["dask_local_2"]["runs_per_s"])
        other = max(rep["pool_2"]["other_cores"], rep["dask_local_2"]["other_cores"], fresh["other_cores"])
        (quiet if other <= args.quiet_cores else loaded).append(rep)
    repetitions = quiet if len(quiet) >= reps else quiet + loaded
    measured = {"loaded": len(loaded), "quiet": len(quiet) >= reps}
    out = {"cores": os.cpu_count(), "runs": runs, "duration_s": args.duration, "reps": len(repetitions),
           "loaded_reps": measured["loaded"], "quiet": measured["quiet"],
           "method": "throughput = (N - N/5) / (T_N - T_N/5) (Dask on a running LocalCluster), median of alternated "
                     "repetitions; fixed cost = T - (N/5) / throughput of a whole N/5-run call"}
    for name in BACKENDS:
        mine = [rep[name] for rep in repetitions]
        out[f"{name}_runs_per_s"] = median_of(mine, "runs_per_s")
        out[f"{name}_fixed_s"] = median_of(mine, "fixed_s")
        out[f"{name}_s"] = median_of(mine, "large_s")
    # A whole --dask-local call of N runs: its fixed cost plus N at its steady rate (its N-run sweep
    # above ran on a cluster already up); the pool's is measured as such.
    out["dask_local_2_s"] = out["dask_local_2_fixed_s"] + runs / out["dask_local_2_runs_per_s"]
    out["dask_vs_pool_throughput"] = statistics.median(rep["dask_vs_pool_throughput"] for rep in repetitions)
    out["dask_vs_pool_wall"] = statistics.median(rep["dask_vs_pool_wall"] for rep in repetitions)
    out["other_cores_max"] = max(rep[name]["other_cores"] for rep in repetitions for name in BACKENDS)
    out["repetitions"] = repetitions
    emit(out, args.json)


if __name__ == "__main__":
    main()
