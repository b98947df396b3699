"""Helpers of the Python benchmarks: timing with repetitions and medians, the paper experiment's
frames recorded from Python, the NumPy reference loop (tests/python/reference), sweep throughput
with start-up separated and the machine's other load beside it, JSON output."""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any, Callable

BENCH_DIR = Path(__file__).resolve().parents[1]
# The NumPy reference loop lives with the tests (tests/python/reference/numpy_loop.py).
TESTS_DIR = BENCH_DIR.parent / "tests" / "python"


def median_seconds(fn: Callable[[], Any], *, repeat: int, warmup: int = 1) -> tuple[float, list[float]]:
    """Median wall time of ``fn()`` over ``repeat`` calls after ``warmup`` untimed ones [s]."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), times


def numpy_loop():
    """The module ``reference.numpy_loop`` of tests/python (put on sys.path for it)."""
    if str(TESTS_DIR) not in sys.path:
        sys.path.insert(0, str(TESTS_DIR))
    from reference import numpy_loop as module

    return module


def record_paper_frames(*, ground: str = "A", seed: int | None = None) -> dict[str, Any]:
    """The frames the tracking loop receives in the 90 s paper experiment, from the core's one
    closed-loop simulation (``_core.ClosedLoopSim``, which ``run_experiment`` drives too).
    Returns the config, the frames [(t, θ, x, y, compensation)] (a dropped frame as its time and
    NaNs, as the loop's step_missing sees it), the C++ loop's (ω_L, ω_R, u1, u2) per frame, and
    the max deviation of u1 from run_experiment's trace (0: these are the experiment's frames)."""
    import numpy as np

    from vfo_py import _core, config, experiment

    cfg = config.paper()
    config.apply_overrides(cfg, {"ground.preset": ground, **({} if seed is None else {"experiment.seed": seed})})
    sim = _core.ClosedLoopSim(_core.make_trajectory(cfg.trajectory), cfg.experiment, cfg.seed)
    latency = cfg.experiment.sensor.latency_frames
    frames, outputs = [], []
    while not sim.done:
        step = sim.step()
        f = step.frame
        if f.valid:
            frame = (f.t, f.theta, f.x, f.y)
        else:
            frame = (step.t - sim.period * latency, math.nan, math.nan, math.nan)
        s = step.status
        frames.append((*frame, step.compensation))
        outputs.append((s.command.omega_left, s.command.omega_right, s.control.u1, s.control.u2))
    outputs = np.array(outputs)
    trace = experiment.run(config=cfg)
    return {
        "config": cfg,
        "frames": frames,
        "cpp": outputs,
        "trace_u1_deviation": float(np.max(np.abs(trace.u1 - outputs[:, 2]))),
    }


def arguments(description: str, extra: Callable[[argparse.ArgumentParser], None] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", default=None, help="write the results to this JSON file")
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (smoke run)")
    if extra is not None:
        extra(parser)
    return parser.parse_args()


def _cpu_snapshot() -> tuple[float, float, float]:
    # (wall, CPU of this process and its children, busy CPU of the whole machine) [s]: children
    # still running (a LocalCluster's workers) through psutil, reaped ones through os.times.
    t = os.times()
    live = 0.0
    try:
        import psutil

        for child in psutil.Process().children(recursive=True):
            try:
                c = child.cpu_times()
                live += c.user + c.system + c.children_user + c.children_system
            except psutil.Error:
                pass
    except ImportError:
        pass
    with open("/proc/stat", encoding="ascii") as fh:
        fields = [int(v) for v in fh.readline().split()[1:]]
    busy = sum(fields) - fields[3] - fields[4]  # all but idle and iowait
    return time.perf_counter(), t.user + t.system + t.children_user + t.children_system + live, busy / os.sysconf("SC_CLK_TCK")


def timed_sweep(run: Callable[[], int]) -> dict[str, float]:
    """Wall time of ``run()`` (returns its number of rows), with the CPU the machine spent on
    other processes meanwhile, in cores (this process and its children, running or joined, left
    out)."""
    w0, own0, busy0 = _cpu_snapshot()
    rows = run()
    w1, own1, busy1 = _cpu_snapshot()
    return {"s": w1 - w0, "runs": rows, "other_cores": max(0.0, (busy1 - busy0) - (own1 - own0)) / (w1 - w0)}


def steady_rate(small: dict[str, float], large: dict[str, float]) -> dict[str, float]:
    """Steady-state throughput [runs/s] from a small and a large sweep on the same backend,
    ``(N_large - N_small) / (T_large - T_small)``: the fixed cost of a call (pool or cluster
    start-up, the workers' imports, the last tasks' imbalance, shut-down) cancels. ``fixed_s`` is
    that cost, ``T_small - N_small / rate``; ``other_cores`` the larger of the two measurements'."""
    dt = large["s"] - small["s"]
    rate = (large["runs"] - small["runs"]) / dt if dt > 0 else math.inf
    return {"runs_per_s": rate, "fixed_s": small["s"] - small["runs"] / rate, "large_s": large["s"],
            "other_cores": max(small["other_cores"], large["other_cores"])}


def median_of(reps: list[dict[str, float]], key: str) -> float:
    return statistics.median(r[key] for r in reps)


def alternated(sides: dict[str, tuple[Callable[[], dict[str, float]], Callable[[], dict[str, float]]]], *,
               reps: int, quiet_cores: float = 0.25) -> dict[str, Any]:
    """Repetitions of :func:`steady_rate` for each side (name → its small and large sweep, each a
    :func:`timed_sweep`), sides measured in A-small, B-small, B-large, A-large order (the order
    flipped each repetition), so a drift of the machine's load hits both sides alike.

    A repetition during which the machine's other processes used more than ``quiet_cores`` is
    set aside and another one run, up to twice ``reps`` in all; if fewer than ``reps`` were
    quiet, all are used. Returns ``{"used": [rep, ...], "loaded": n set aside, "quiet":
    whether only quiet ones are used}``, each rep ``{side: steady_rate(...)}``.
    """
    names = list(sides)
    quiet, loaded = [], []
    for attempt in range(2 * reps):
        if len(quiet) >= reps:
            break
        order = names if attempt % 2 == 0 else names[::-1]
        small = {name: sides[name][0]() for name in order}
        large = {name: sides[name][1]() for name in reversed(order)}
        rep = {name: steady_rate(small[name], large[name]) for name in names}
        (quiet if max(r["other_cores"] for r in rep.values()) <= quiet_cores else loaded).append(rep)
    enough = len(quiet) >= reps
    return {"used": quiet if enough else quiet + loaded, "loaded": len(loaded), "quiet": enough}


def emit(results: dict[str, Any], path: str | None) -> None:
    for key, value in results.items():
        print(f"{key:>44}: {value}")
    if path:
        Path(path).write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
