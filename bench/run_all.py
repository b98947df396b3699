"""Runs every benchmark and writes bench/results.json and bench/RESULTS.md.

Builds nothing: it runs the Google Benchmark binary ``vfo_bench`` (JSON output) of an existing
build and the Python benchmarks of bench/python with the interpreter that runs this script (which
must import ``vfo_py``). Benchmarks, not tests: a missed target is reported, never an error.

    python bench/run_all.py [--cpp-bench build/cpp/bench/vfo_bench] [--quick] [--skip-lcm]
        [--before-bench build/base/bench/vfo_bench]
        [--lcm-duration 60] [--lcm-priority normal,fifo]

The LCM section (bench/lcm/run_lcm.py, root: it runs vfo-station, vfo-robot-sim and
bench/lcm/vfo_lcm_peer in a private network namespace) runs by default; --skip-lcm leaves it out.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

BENCH = Path(__file__).resolve().parent
ROOT = BENCH.parent
PY_BENCHES = ("bench_loop", "bench_experiment", "bench_sweep", "bench_dask")
LCM_RUNNER = BENCH / "lcm" / "run_lcm.py"
FRAMES_90S = 5760  # 90 s at 64 Hz
SIMULATED_S = 90.0


def _run(cmd: list[str], **kw: Any) -> str:
    print("$", " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, text=True, stdout=subprocess.PIPE, **kw).stdout


def _machine(cpp_bench: Path) -> dict[str, Any]:
    info: dict[str, Any] = {"date": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    try:
        lscpu = subprocess.run(["lscpu"], text=True, capture_output=True, check=True).stdout
        fields = dict(line.split(":", 1) for line in lscpu.splitlines() if ":" in line)
        info["cpu"] = fields.get("Model name", "?").strip()
        info["cpus"] = int(fields.get("CPU(s)", "0").strip() or 0)
        info["threads_per_core"] = int(fields.get("Thread(s) per core", "1").strip() or 1)
    except (OSError, subprocess.CalledProcessError, ValueError):
        info["cpu"], info["cpus"] = platform.processor() or "?", os.cpu_count()
    cache = cpp_bench.parent.parent / "CMakeCache.txt"
    compiler = "?"
    if cache.exists():
        text = cache.read_text(encoding="utf-8", errors="replace")
        m = re.search(r"^CMAKE_CXX_COMPILER:\w+=(.+)$", text, re.M)
        build_type = re.search(r"^CMAKE_BUILD_TYPE:\w+=(.*)$", text, re.M)
        if m:
            try:
                compiler = subprocess.run([m.group(1), "--version"], text=True, capture_output=True).stdout.splitlines()[0]
            except (OSError, IndexError):
                compiler = m.group(1)
        info["build_type"] = build_type.group(1) if build_type else "?"
    info["compiler"] = compiler
    info["python"] = platform.python_version()
    try:
        import numpy

        info["numpy"] = numpy.__version__
    except ImportError:
        pass
    info["load_average_start"] = os.getloadavg()[0]
    return info


def _cpp(cpp_bench: Path, quick: bool, bench_filter: str | None = None) -> tuple[dict[str, dict[str, float]], dict[str, Any]]:
    # Repetitions in random order across benchmarks: a burst of load on the shared machine then
    # spreads over a figure and its floor instead of hitting one of them (the law/floor ratio of a
    # sequential run moved from 1.1× to 1.7× with the load).
    cmd = [str(cpp_bench), "--benchmark_format=json", f"--benchmark_repetitions={1 if quick else 7}",
           "--benchmark_report_aggregates_only=true", f"--benchmark_min_time={0.05 if quick else 0.5}",
           "--benchmark_enable_random_interleaving=true"]
    if bench_filter:
        cmd.append(f"--benchmark_filter={bench_filter}")
    data = json.loads(_run(cmd))
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    out: dict[str, dict[str, float]] = {}
    for b in data["benchmarks"]:
        if quick:
            if b.get("run_type") != "iteration":
                continue
            name, kind = b["name"], "median"
        else:
            if b.get("run_type") != "aggregate":
                continue
            name, kind = b["run_name"], b["aggregate_name"]
        entry = out.setdefault(name, {})
        if kind == "cv":  # relative spread of the repetitions [-]
            entry["cv"] = b["real_time"]
            continue
        entry[f"{kind}_ns"] = b["real_time"] * scale[b["time_unit"]]
        if kind == "median":  # counters of the stddev/cv aggregates are spreads, not values
            entry["cpu_median_ns"] = b["cpu_time"] * scale[b["time_unit"]]
            for counter in ("substeps", "frames"):
                if counter in b:
                    entry[counter] = b[counter]
    return out, data.get("context", {})


def _alternate(before_bench: Path, cpp_bench: Path, quick: bool, rounds: int = 3) -> tuple[dict, dict]:
    """The before/after benchmarks (BEFORE_FILTER) of the two builds in alternation, `rounds` times
    each (before, after, before, …): a change of load then hits both sides, not one. Returns, per
    build, each benchmark's median over the rounds of its CPU-time medians."""
    runs: dict[str, list[dict[str, dict[str, float]]]] = {"before": [], "after": []}
    for _ in range(1 if quick else rounds):
        runs["before"].append(_cpp(before_bench, quick, BEFORE_FILTER)[0])
        runs["after"].append(_cpp(cpp_bench, quick, BEFORE_FILTER)[0])
    out: dict[str, dict[str, dict[str, float]]] = {}
    for side, results in runs.items():
        merged: dict[str, dict[str, float]] = {}
        for name in results[0]:
            values = [r[name]["cpu_median_ns"] for r in results if "cpu_median_ns" in r.get(name, {})]
            if values:
                merged[name] = {"cpu_median_ns": statistics.median(values), "rounds": len(values),
                                "cpu_medians_ns": values}
        out[side] = merged
    return out["before"], out["after"]


def _python(name: str, quick: bool) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{name}.json"
        cmd = [sys.executable, str(BENCH / "python" / f"{name}.py"), "--json", str(path)] + (["--quick"] if quick else [])
        sys.stdout.write(_run(cmd, cwd=BENCH / "python"))
        return json.loads(path.read_text(encoding="utf-8"))


def _targets(cpp: dict[str, dict[str, float]], py: dict[str, dict[str, Any]], lcm: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    med = lambda name: cpp[name]["median_ns"]  # noqa: E731
    exp_a_ms = med("BM_PaperExperiment_90s/A") / 1e6
    exp_worst_ms = max(med(f"BM_PaperExperiment_90s/{g}") for g in "ABC") / 1e6
    loop_ns = med("BM_TrackingLoop_step")
    lp, ex, sw = py["bench_loop"], py["bench_experiment"], py["bench_sweep"]
    python_slower = (ex["experiment_run_A_ms"] / exp_a_ms - 1.0) * 100.0
    numpy_vs_cpp_loop = lp["numpy_loop_90s_s"] / (loop_ns * 1e-9 * lp["frames"])
    numpy_vs_cpp_experiment = lp["numpy_loop_90s_s"] / (exp_a_ms / 1e3)
    sweep_s = min(sw["sweep_process_s"], sw["sweep_thread_s"])
    rows = [
        ("tracking-loop step (filters + estimator + controller + wheel mapping), C++", f"{loop_ns:.0f} ns", "≤ 300 ns", loop_ns <= 300),
        ("heap allocations per tracking-loop step and per plant step", "0 (tests/cpp NoAllocation, PlantNoAllocation)", "0", True),
        ("90 s paper experiment, C++ (ground A; worst of A–C)", f"{exp_a_ms:.1f} ms ({SIMULATED_S / exp_a_ms * 1e3:.0f}× real time); worst {exp_worst_ms:.1f} ms", "≤ 50 ms (≥ 1,800×)", exp_worst_ms <= 50),
        # Judged in-process (experiment.run interleaved with the bare C++ call): the vfo_bench
        # figure comes from another process at another time and moves with the machine's load.
        ("the same experiment driven from Python (experiment.run vs the bare C++ call, interleaved in one process; vs vfo_bench)",
         f"{ex['python_overhead_A_pct']:+.1f} %; {python_slower:+.1f} %", "≤ 5 % slower", ex["python_overhead_A_pct"] <= 5),
        ("C++ vs the NumPy loop, same 5,760 frames (loop vs loop; whole C++ experiment vs NumPy loop)", f"{numpy_vs_cpp_loop:.0f}×; {numpy_vs_cpp_experiment:.1f}×", "≥ 200×", numpy_vs_cpp_loop >= 200),
        ("tracking-loop step called from Python (step_command; step with status copy)", f"{lp['python_step_command_ns'] / 1e3:.2f} µs; {lp['python_step_ns'] / 1e3:.2f} µs", "≤ 1.5 µs", lp["python_step_command_ns"] <= 1500),
        (f"{sw['runs']}-run sweep on 2 workers (processes; threads)", f"{sw['sweep_process_s']:.1f} s; {sw['sweep_thread_s']:.1f} s", "≤ 20 s", sweep_s <= 20),
    ] + (_lcm_targets(lcm) if lcm else [])
    return [{"figure": f, "measured": m, "target": t, "met": bool(ok)} for f, m, t, ok in rows] + [
        {"derived": {"python_slower_pct": python_slower, "numpy_vs_cpp_loop": numpy_vs_cpp_loop,
                     "numpy_vs_cpp_experiment": numpy_vs_cpp_experiment, "realtime_factor_A": SIMULATED_S / exp_a_ms * 1e3,
                     "numpy_agrees_1e-9": lp["numpy_agrees_1e-9"], "numpy_max_abs_diff": lp["numpy_vs_cpp_max_abs_diff"]}}
    ]


# The speed targets as ratios measured in one run: each figure against a floor timed beside
# it (bench/cpp/bench_floors.cpp; the single-worker rate; the process pool), and the plant and the
# experiment against the same benchmarks of a reference build of the code before (--before-bench).
BEFORE_FILTER = "VfoLaw|Mtv3Plant_advance|PaperExperiment|TrackingLoop_step"


def _ratios(cpp: dict[str, dict[str, float]], before: dict[str, dict[str, float]],
            py: dict[str, dict[str, Any]], after: dict[str, dict[str, float]] | None = None) -> list[dict[str, Any]]:
    """One row per target: figure, its floor (what and its time), the figure's time, ratio, target,
    met. Times are CPU-time medians [ns] for C++; the sweeps' are steady-state throughputs [runs/s]."""
    cpu = lambda d, name: d.get(name, {}).get("cpu_median_ns")  # noqa: E731
    rows: list[dict[str, Any]] = []

    def add(figure: str, floor: str, floor_value: float | None, value: float | None, ratio: float | None,
            target: str, met: bool, unit: str = "ns") -> None:
        rows.append({"figure": figure, "floor": floor, "floor_value": floor_value, "value": value, "unit": unit,
                     "ratio": ratio, "target": target, "met": bool(met)})

    floor, law = cpu(cpp, "BM_VfoLaw_floor"), cpu(cpp, "BM_VfoLaw_controller")
    if floor and law:
        add("`VfoController::compute`", "plain-doubles (10)–(20), no Eigen, no status (`BM_VfoLaw_floor`)",
            floor, law, law / floor, "≤ 1.2×", law / floor <= 1.2)
    floor, loop = cpu(cpp, "BM_TrackingLoop_floor"), cpu(cpp, "BM_TrackingLoop_observer")
    if floor and loop:
        add("`TrackingLoop` step, `observer` estimator (`BM_TrackingLoop_observer`)",
            "sum of plain-doubles parts: circle reference, 3 Kalman axes, observer, law, wheel mapping "
            "(`BM_TrackingLoop_floor`)", floor, loop, loop / floor, "≤ 1.25×", loop / floor <= 1.25)
    for name, label in [(f"BM_Mtv3Plant_advance_1ms/{g}", f"`Mtv3Plant` 1 ms step, ground {g}") for g in ("A", "B", "C", "A_uniform")] + \
            [(f"BM_PaperExperiment_90s/{g}", f"90 s paper experiment, ground {g}") for g in "ABC"]:
        b, a = cpu(before, name), cpu(after or cpp, name)
        if b and a and name.endswith("A_uniform"):
            # Not a target: ground A with its friction field switched off, to show the step
            # without the field (the grid's share of the speed-up).
            add(label + " (field off: diagnostic)", "the same benchmark of the code before (--before-bench), "
                "the two builds run in alternation", b, a, b / a, "—", True)
        elif b and a:
            add(label, "the same benchmark of the code before (--before-bench), the two builds run in alternation",
                b, a, b / a, "≥ 2× faster", b / a >= 2.0)
    # The sweeps: steady-state throughputs [runs/s] (start-up and shut-down cancel, shown beside
    # as the fixed cost of a call), the two sides measured alternately and the median ratio taken.
    sw = py.get("bench_sweep", {})
    if "single_worker_runs_per_s" in sw:
        eff = sw["process_parallel_efficiency"]
        add(f"{sw['runs']}-run sweep on 2 workers (process pool), steady-state throughput; fixed cost per sweep "
            f"(start-up, shut-down) {sw.get('process_2_fixed_s', math.nan):.2f} s beside 1 worker's "
            f"{sw.get('single_worker_fixed_s', math.nan):.2f} s",
            f"2 × the single-worker rate, same runs and method, alternated (median of {sw.get('reps', 1)}"
            f"{'' if sw.get('quiet', True) else ', not all quiet'}; other load ≤ {sw.get('other_cores_max', math.nan):.2f} cores)", 2.0 * sw["single_worker_runs_per_s"],
            sw.get("process_2_runs_per_s"), eff, "parallel efficiency ≥ 90 % (throughput)", eff >= 0.9, unit="runs/s")
    dk = py.get("bench_dask", {})
    if "dask_vs_pool_throughput" in dk:
        share = dk["dask_vs_pool_throughput"]
        add(f"{dk['runs']:,} runs of {dk.get('duration_s', 20.0):g} s on a 2-worker Dask LocalCluster, steady-state "
            f"throughput; fixed cost per sweep {dk.get('dask_local_2_fixed_s', math.nan):.2f} s beside the pool's "
            f"{dk.get('pool_2_fixed_s', math.nan):.2f} s (a whole `--dask-local` sweep ≈ {dk.get('dask_local_2_s', math.nan):.1f} s, "
            f"the pool's {dk.get('pool_2_s', math.nan):.1f} s)",
            f"the process pool, 2 workers, same runs, alternated (median of {dk.get('reps', 1)}"
            f"{'' if dk.get('quiet', True) else ', not all quiet'}; other load ≤ {dk.get('other_cores_max', math.nan):.2f} cores)", dk.get("pool_2_runs_per_s"),
            dk.get("dask_local_2_runs_per_s"), share, "≥ 90 % of its throughput", share >= 0.9, unit="runs/s")
    return rows


def _ratios_markdown(ratios: list[dict[str, Any]], before_bench: str | None, cpu_name: str) -> list[str]:
    if not ratios:
        return []

    def show(value: float | None, unit: str) -> str:
        if value is None:
            return ""
        if unit == "s":
            return f"{value:.1f} s"
        if unit == "us":
            return f"{value:.1f} µs"
        if unit == "runs/s":
            return f"{value:.0f} runs/s"
        return f"{value / 1e6:.2f} ms" if value > 1e6 else f"{value:.1f} ns"

    def ratio(r: dict[str, Any]) -> str:
        return f"{r['ratio'] * 100:.0f} %" if "%" in r["target"] else f"{r['ratio']:.2f}×"

    lines = ["", "## Speed ratios", "",
             f"CPU: {cpu_name}. Each figure and its floor are measured in this one run, side by side; C++ times are "
             "CPU-time medians (the machine is shared: CPU time moves less than wall time with the load), the sweeps "
             "steady-state throughputs (runs/s from a small and a large sweep on the same backend, so start-up and "
             "shut-down cancel; their fixed cost is given beside). Ratio: figure / floor for the law and the loop; before / after for the plant and the "
             "experiment; efficiency or throughput share for the sweeps. "
             f"Before: {'`' + before_bench + '`' if before_bench else 'not run (--before-bench)'}.", "",
             "| figure | floor | floor time | figure time | ratio | target | met |", "|---|---|---|---|---|---|---|"]
    for r in ratios:
        lines.append(f"| {r['figure']} | {r['floor']} | {show(r['floor_value'], r['unit'])} | {show(r['value'], r['unit'])} | "
                     f"{ratio(r)} | {r['target']} | {'yes' if r['met'] else '**no**'} |")
    return lines


def _lcm(bin_dir: Path, peer: Path, quick: bool, duration: float, priorities: list[str]) -> dict[str, Any]:
    """bench/lcm/run_lcm.py once per scheduling priority; {priority: its result}."""
    out: dict[str, Any] = {}
    missing = [str(x) for x in (bin_dir / "vfo-station", bin_dir / "vfo-robot-sim", peer) if not x.is_file()]
    if missing:
        # e.g. `make bench` builds only vfo_bench: build the targets vfo-station vfo-robot-sim vfo_lcm_peer too.
        print(f"run_all: LCM benchmarks left out, not built: {', '.join(missing)}", file=sys.stderr)
        return {p: {"error": "not built: " + ", ".join(missing)} for p in priorities}
    for prio in priorities:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "lcm.json"
            cmd = [sys.executable, str(LCM_RUNNER), "--bin-dir", str(bin_dir), "--peer", str(peer),
                   "--duration", f"{duration:g}", "--priority", prio, "--json", str(path)]
            if quick:
                cmd += ["--sweep-duration", "2", "--sim-frames", "1024"]
            print("$", " ".join(cmd), flush=True)
            if subprocess.run(cmd).returncode != 0 or not path.exists():
                out[prio] = {"error": "run_lcm.py failed"}
                continue
            out[prio] = json.loads(path.read_text(encoding="utf-8"))
    return out


def _us(x: float) -> str:
    return f"{x * 1e6:,.0f} µs" if x >= 1e-4 else f"{x * 1e6:.1f} µs"


def _lcm_targets(lcm: dict[str, Any]) -> list[tuple[str, str, str, bool]]:
    rows = []
    for prio, r in lcm.items():
        if "error" in r:
            rows.append((f"LCM benchmarks ({prio})", r["error"], "", False))
            continue
        tag = "normal priority" if prio == "normal" else "SCHED_FIFO 50"
        c1 = r["confirm"][0]  # 1 kHz for --duration
        st = c1["station"]
        rows.append((f"vfo-station frame receipt → command published, inside the station ({c1['frames']:,} frames at "
                     f"1 kHz, {tag}; from the LCM callback entry, monotonic; and from the kernel SO_TIMESTAMP of the datagram)",
                     f"callback: p50 {_us(st['median_s'])}, p99 {_us(st['p99_s'])}, max {_us(st['max_s'])}; socket: p50 "
                     f"{_us(st['socket_median_s'])}, p99 {_us(st['socket_p99_s'])}, max {_us(st['socket_max_s'])}",
                     "p50 ≤ 20 µs, p99 ≤ 100 µs", st["median_s"] <= 20e-6 and st["p99_s"] <= 100e-6))
        sim = r["sim"]
        rt = sim["round_trip"]
        rows.append((f"round trip frame published → command received, vfo-robot-sim --lockstep peer "
                     f"({rt.get('count', 0):,} frames at {sim['frame_rate_hz']:g} Hz, {tag})",
                     f"p50 {_us(rt['median_s'])}, p99 {_us(rt['p99_s'])}, max {_us(rt['max_s'])}",
                     "p50 ≤ 150 µs, p99 ≤ 500 µs", rt["median_s"] <= 150e-6 and rt["p99_s"] <= 500e-6))
        rows.append((f"round trip frame published → command received, vfo_lcm_peer at 1 kHz ({c1['rtt_count']:,} frames, {tag})",
                     f"p50 {_us(c1['rtt_median_s'])}, p99 {_us(c1['rtt_p99_s'])}, max {_us(c1['rtt_max_s'])}",
                     "p50 ≤ 150 µs, p99 ≤ 500 µs", c1["rtt_median_s"] <= 150e-6 and c1["rtt_p99_s"] <= 500e-6))
        sweep = ", ".join(f"{s['rate_hz'] / 1e3:g} kHz {'ok' if s['no_missed_frame'] else 'missed ' + str(s['missing'])}"
                          for s in r["sweep"])
        confirm = ", ".join(f"{c['rate_hz'] / 1e3:g} kHz {'ok' if c['no_missed_frame'] else 'missed ' + str(c['missing'])}"
                            for c in r["confirm"])
        rate = r["sustained_rate_hz"]
        rows.append((f"highest vision rate with no missed frame for {r['duration_s']:g} s ({tag})",
                     f"{rate / 1e3:g} kHz (sweep {r['sweep_duration_s']:g} s each: {sweep}; {r['duration_s']:g} s: {confirm})",
                     "≥ 1 kHz for 60 s", rate >= 1000 and r["duration_s"] >= 60))
    return rows


def _lcm_markdown(lcm: dict[str, Any]) -> list[str]:
    lines = ["", "## LCM (vfo-station over UDP multicast on loopback, private network namespace, ttl=0)", "",
             "Peers: vfo-robot-sim --lockstep (sim) and bench/lcm/vfo_lcm_peer (fixed rate, open loop, frames of the "
             "paper's circle). rtt: frame published → its command received by the peer. station: LCM callback entry → "
             "command published (monotonic); socket: kernel SO_TIMESTAMP of the frame → command published. "
             "Missing: frames without their command.", "",
             ]
    for prio, r in lcm.items():
        sp = r.get("stall_probe")
        if sp and "max_s" in sp:
            lines.append(f"Stall probe ({prio}: {sp['sleeps']:,} sleeps of 1 ms in {sp['seconds']:g} s before the runs): oversleep "
                         f"p50 {_us(sp['median_s'])}, p99 {_us(sp['p99_s'])}, max {_us(sp['max_s'])}; "
                         f"{sp['over_1ms']} > 1 ms, {sp['over_5ms']} > 5 ms, {sp['over_20ms']} > 20 ms.")
            lines.append("")
    lines += ["| priority | run | rate | frames | missing | achieved rate | rtt p50 / p99 / p99.9 / max | station p50 / p99 / max "
             "| socket p50 / p99 / max | UDP rcvbuf errors | load avg start → end |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for prio, r in lcm.items():
        if "error" in r:
            lines.append(f"| {prio} | {r['error']} | | | | | | | | | |")
            continue
        sim = r["sim"]
        rt, st = sim["round_trip"], sim["station"]
        lines.append(f"| {prio} | sim lock-step | {sim['frame_rate_hz']:g} Hz | {rt.get('frames', 0):,} | "
                     f"{rt.get('frames', 0) - rt.get('count', 0)} | | {_us(rt['median_s'])} / {_us(rt['p99_s'])} / – / {_us(rt['max_s'])} | "
                     f"{_us(st['median_s'])} / {_us(st['p99_s'])} / {_us(st['max_s'])} | {_us(st['socket_median_s'])} / "
                     f"{_us(st['socket_p99_s'])} / {_us(st['socket_max_s'])} | {sim['udp'].get('RcvbufErrors', '?')} | "
                     f"{sim['load_average_start'][0]} → {sim['load_average_end'][0]} |")
        for kind, runs in (("sweep", r["sweep"]), ("confirm", r["confirm"])):
            for c in runs:
                st = c["station"]
                lines.append(f"| {prio} | {kind} {c['duration_s']:g} s | {c['rate_hz']:g} Hz | {c['frames']:,} | {c['missing']} | "
                             f"{c['achieved_rate_hz']:.1f} Hz | {_us(c['rtt_median_s'])} / {_us(c['rtt_p99_s'])} / "
                             f"{_us(c['rtt_p999_s'])} / {_us(c['rtt_max_s'])} | {_us(st['median_s'])} / {_us(st['p99_s'])} / "
                             f"{_us(st['max_s'])} | {_us(st['socket_median_s'])} / {_us(st['socket_p99_s'])} / "
                             f"{_us(st['socket_max_s'])} | {c['udp'].get('RcvbufErrors', '?')} | "
                             f"{c['load_average_start']:.2f} → {c['load_average_end']:.2f} |")
    return lines


def _lcm_rtt_ratios(bin_dir: Path, peer: Path, echo: Path, quick: bool) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The LCM row: the station's round trip (robot side: vfo_lcm_peer) against a bare LCM
    echo on the same URL and message sizes (bench/lcm/run_lcm.py --rtt-only); ratio rows and the
    raw result."""
    missing = [str(x) for x in (bin_dir / "vfo-station", peer, echo) if not x.is_file()]
    if missing:
        print(f"run_all: LCM round-trip ratio left out, not built: {', '.join(missing)}", file=sys.stderr)
        return [], {"error": "not built: " + ", ".join(missing)}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "rtt.json"
        cmd = [sys.executable, str(LCM_RUNNER), "--bin-dir", str(bin_dir), "--peer", str(peer), "--echo", str(echo),
               "--rtt-only", "--json", str(path)] + (["--rtt-rounds", "1", "--rtt-duration", "2"] if quick else [])
        print("$", " ".join(cmd), flush=True)
        if subprocess.run(cmd).returncode != 0 or not path.exists():
            return [], {"error": "run_lcm.py --rtt-only failed"}
        res = json.loads(path.read_text(encoding="utf-8"))["rtt_compare"]
    rows = []
    for station, floor, label in (("station_realtime", "echo_fifo", "--realtime, beside the echo under SCHED_FIFO 50"),
                                  ("station", "echo", "normal priority, beside the echo at normal priority")):
        for q in ("p50", "p99"):
            a, f = res[station][f"{q}_s"], res[floor][f"{q}_s"]
            rows.append({"figure": f"LCM round trip frame → command (vfo_lcm_peer at {res['rate_hz']:g} Hz), {q}: "
                                   f"vfo-station {label}",
                         "floor": "a bare LCM echo peer (bench/lcm/vfo_lcm_echo.cpp), same URL, sizes and priority",
                         "floor_value": 1e6 * f, "value": 1e6 * a, "unit": "us", "ratio": a / f,
                         "target": "≤ 1.2×" if q == "p50" else "—", "met": a / f <= 1.2 if q == "p50" else True})
    return rows, res


def _markdown(machine: dict[str, Any], cpp: dict[str, dict[str, float]], py: dict[str, dict[str, Any]], targets: list[dict[str, Any]], cmd: str,
              lcm: dict[str, Any] | None = None, ratio_lines: list[str] | None = None) -> str:
    lines = ["# vfo benchmark results", "", f"Written by `{cmd}` (bench/run_all.py). Medians; ratios from this one run. "
             "Benchmarks, not tests: CI does not fail on speed.", "", "| machine | |", "|---|---|"]
    for key in ("date", "cpu", "cpus", "threads_per_core", "compiler", "build_type", "python", "numpy", "load_average_start", "load_average_end"):
        if key in machine:
            lines.append(f"| {key} | {machine[key]} |")
    lines += ["", "## Targets", "", "| figure | measured | target | met |", "|---|---|---|---|"]
    for t in targets:
        if "figure" in t:
            lines.append(f"| {t['figure']} | {t['measured']} | {t['target']} | {'yes' if t['met'] else '**no**'} |")
    lines += ratio_lines or []
    derived = targets[-1]["derived"]
    lines += ["", f"NumPy loop (tests/python/reference/numpy_loop.py) vs C++ loop commands: max |Δ| = {derived['numpy_max_abs_diff']:.2e} (≤ 1e-9: {derived['numpy_agrees_1e-9']}).",
              "", "## C++ (Google Benchmark, `vfo_bench`)", "", "| benchmark | median (wall) | median (CPU) | cv of repetitions | notes |", "|---|---|---|---|---|"]
    for name, e in cpp.items():
        show = lambda ns: f"{ns / 1e6:.2f} ms" if ns > 1e6 else (f"{ns / 1e3:.2f} µs" if ns > 1e4 else f"{ns:.1f} ns")  # noqa: E731
        cpu = show(e["cpu_median_ns"]) if "cpu_median_ns" in e else ""
        spread = f"{e['cv'] * 100:.1f} %" if "cv" in e else ""
        notes = ", ".join(f"{k} {v:g}" for k, v in e.items() if k in ("substeps", "frames"))
        lines.append(f"| {name} | {show(e['median_ns'])} | {cpu} | {spread} | {notes} |")
    lines += ["", "## Python", "", "| benchmark | figure | value |", "|---|---|---|"]
    for bench, res in py.items():
        for key, value in res.items():
            shown = f"{value:.4g}" if isinstance(value, float) else str(value)
            lines.append(f"| {bench} | {key} | {shown} |")
    if lcm:
        lines += _lcm_markdown(lcm)
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cpp-bench", default=str(ROOT / "build" / "cpp" / "bench" / "vfo_bench"))
    parser.add_argument("--out-dir", default=str(BENCH))
    parser.add_argument("--quick", action="store_true", help="one repetition each (smoke run)")
    parser.add_argument("--skip-lcm", action="store_true", help="leave out the LCM benchmarks (bench/lcm)")
    parser.add_argument("--lcm-bin-dir", help="vfo-station and vfo-robot-sim (default: <build>/cpp/apps of --cpp-bench)")
    parser.add_argument("--lcm-peer", help="vfo_lcm_peer (default: next to --cpp-bench)")
    parser.add_argument("--lcm-duration", type=float, help="LCM confirmation runs [s] (default 60; --quick: 5)")
    parser.add_argument("--before-bench", help="vfo_bench of a reference build (e.g. an older commit): its plant, "
                        "experiment and law benchmarks run right after this build's, for the speed-up ratios")
    parser.add_argument("--lcm-priority", default="normal,fifo",
                        help="comma-separated: normal and/or fifo (SCHED_FIFO 50 via chrt) [default normal,fifo]")
    args = parser.parse_args()
    cpp_bench = Path(args.cpp_bench)
    if not cpp_bench.exists():
        print(f"run_all: {cpp_bench} not found; build with -DVFO_BUILD_BENCHMARKS=ON first", file=sys.stderr)
        return 2
    machine = _machine(cpp_bench)
    # C++ first and alone; then the Python benchmarks, each in its own process.
    cpp, context = _cpp(cpp_bench, args.quick)
    machine["benchmark_library_build_type"] = context.get("library_build_type", "?")
    before: dict[str, dict[str, float]] = {}
    after: dict[str, dict[str, float]] = {}
    if args.before_bench:
        before, after = _alternate(Path(args.before_bench), cpp_bench, args.quick)
    py = {name: _python(name, args.quick) for name in PY_BENCHES}
    ratios = _ratios(cpp, before, py, after)
    lcm: dict[str, Any] = {}
    if not args.skip_lcm:
        bin_dir = Path(args.lcm_bin_dir) if args.lcm_bin_dir else cpp_bench.parent.parent / "cpp" / "apps"
        peer = Path(args.lcm_peer) if args.lcm_peer else cpp_bench.parent / "vfo_lcm_peer"
        duration = args.lcm_duration if args.lcm_duration is not None else (5.0 if args.quick else 60.0)
        lcm = _lcm(bin_dir, peer, args.quick, duration, [p for p in args.lcm_priority.split(",") if p])
        rtt_rows, lcm_rtt = _lcm_rtt_ratios(bin_dir, peer, peer.parent / "vfo_lcm_echo", args.quick)
        ratios += rtt_rows
    machine["load_average_end"] = os.getloadavg()[0]
    targets = _targets(cpp, py, lcm)
    out = Path(args.out_dir)
    cmd = "python bench/run_all.py" + (" --quick" if args.quick else "") + (" --skip-lcm" if args.skip_lcm else "")
    if args.lcm_duration is not None and not args.skip_lcm:
        cmd += f" --lcm-duration {args.lcm_duration:g}"
    if args.before_bench:
        cmd += f" --before-bench {args.before_bench}"
    results = {"machine": machine, "command": cmd, "cpp": cpp, "python": py, "targets": targets, "ratios": ratios}
    if before:
        results["cpp_before"] = before
        results["cpp_after_alternated"] = after
    if lcm:
        results["lcm"] = lcm
        results["lcm_rtt"] = lcm_rtt
    (out / "results.json").write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    (out / "RESULTS.md").write_text(_markdown(machine, cpp, py, targets, cmd, lcm, _ratios_markdown(ratios, args.before_bench, machine.get('cpu', '?'))), encoding="utf-8")
    print(f"written {out / 'results.json'} and {out / 'RESULTS.md'}")
    for t in targets[:-1]:
        print(f"  {'met ' if t['met'] else 'MISS'} {t['figure']}: {t['measured']} (target {t['target']})")
    for r in ratios:
        shown = f"{r['ratio'] * 100:.0f} %" if "%" in r["target"] else f"{r['ratio']:.2f}x"
        print(f"  {'met ' if r['met'] else 'MISS'} {r['figure']}: {shown} (target {r['target']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
