"""The 90 s paper experiment driven from Python: vfo_py.experiment.run (config handling, the C++
run, the Trace) against the bare binding call _core.run_experiment, interleaved in one process.

    python bench/python/bench_experiment.py [--json out.json] [--quick]
"""

from __future__ import annotations

import statistics
import time

from _common import arguments, emit


def main() -> None:
    args = arguments(__doc__)
    from vfo_py import _core, config, experiment
    from vfo_py.trace import Trace

    repeat = 3 if args.quick else 11
    results = {}
    for ground in ("A", "C"):
        cfg = config.paper()
        config.set_value(cfg, "ground.preset", ground)
        trajectory = _core.make_trajectory(cfg.trajectory)
        run_times, bare_times = [], []
        experiment.run(ground=ground)  # warm-up
        for _ in range(repeat):  # interleaved, so both see the same machine load
            t0 = time.perf_counter()
            experiment.run(ground=ground)
            t1 = time.perf_counter()
            signals = _core.run_experiment(trajectory, cfg.experiment, int(cfg.seed))
            t2 = time.perf_counter()
            run_times.append(t1 - t0)
            bare_times.append(t2 - t1)
        results[f"experiment_run_{ground}_ms"] = statistics.median(run_times) * 1e3
        results[f"core_run_experiment_{ground}_ms"] = statistics.median(bare_times) * 1e3
        results[f"python_overhead_{ground}_pct"] = (statistics.median(run_times) / statistics.median(bare_times) - 1) * 100
    # Where the Python overhead goes.
    t0 = time.perf_counter()
    for _ in range(20):
        experiment.resolve_config(None)
    results["resolve_config_ms"] = (time.perf_counter() - t0) / 20 * 1e3
    counters = signals.pop("counters")
    t0 = time.perf_counter()
    for _ in range(20):
        Trace(signals, {"seed": 1})
    results["trace_construction_ms"] = (time.perf_counter() - t0) / 20 * 1e3
    del counters
    emit(results, args.json)


if __name__ == "__main__":
    main()
