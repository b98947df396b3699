"""Runs every benchmark and writes bench/results.json and bench/RESULTS.md.

Builds nothing: it runs the Google Benchmark binary ``vfo_bench`` (JSON output) of an existing
build and the Python benchmarks of bench/python with the interpreter that runs this script (which
must import ``vfo_py``). Benchmarks, not tests: a missed target is reported, never an error.

    python bench/run_all.py [--cpp-bench build/cpp/bench/vfo_bench] [--quick]
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

BENCH = Path(__file__).resolve().parent
ROOT = BENCH.parent
PY_BENCHES = ("bench_loop", "bench_experiment", "bench_sweep")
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


def _cpp(cpp_bench: Path, quick: bool) -> tuple[dict[str, dict[str, float]], dict[str, Any]]:
    cmd = [str(cpp_bench), "--benchmark_format=json", f"--benchmark_repetitions={1 if quick else 7}",
           "--benchmark_report_aggregates_only=true", f"--benchmark_min_time={0.05 if quick else 0.5}"]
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


def _python(name: str, quick: bool) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{name}.json"
        cmd = [sys.executable, str(BENCH / "python" / f"{name}.py"), "--json", str(path)] + (["--quick"] if quick else [])
        sys.stdout.write(_run(cmd, cwd=BENCH / "python"))
        return json.loads(path.read_text(encoding="utf-8"))


def _targets(cpp: dict[str, dict[str, float]], py: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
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
    ]
    return [{"figure": f, "measured": m, "target": t, "met": bool(ok)} for f, m, t, ok in rows] + [
        {"derived": {"python_slower_pct": python_slower, "numpy_vs_cpp_loop": numpy_vs_cpp_loop,
                     "numpy_vs_cpp_experiment": numpy_vs_cpp_experiment, "realtime_factor_A": SIMULATED_S / exp_a_ms * 1e3,
                     "numpy_agrees_1e-9": lp["numpy_agrees_1e-9"], "numpy_max_abs_diff": lp["numpy_vs_cpp_max_abs_diff"]}}
    ]


def _markdown(machine: dict[str, Any], cpp: dict[str, dict[str, float]], py: dict[str, dict[str, Any]], targets: list[dict[str, Any]], cmd: str) -> str:
    lines = ["# vfo benchmark results", "", f"Written by `{cmd}` (bench/run_all.py). Medians; ratios from this one run. "
             "Benchmarks, not tests: CI does not fail on speed.", "", "| machine | |", "|---|---|"]
    for key in ("date", "cpu", "cpus", "threads_per_core", "compiler", "build_type", "python", "numpy", "load_average_start", "load_average_end"):
        if key in machine:
            lines.append(f"| {key} | {machine[key]} |")
    lines += ["", "## Targets", "", "| figure | measured | target | met |", "|---|---|---|---|"]
    for t in targets:
        if "figure" in t:
            lines.append(f"| {t['figure']} | {t['measured']} | {t['target']} | {'yes' if t['met'] else '**no**'} |")
    derived = targets[-1]["derived"]
    lines += ["", f"NumPy loop vs C++ loop commands: max |Δ| = {derived['numpy_max_abs_diff']:.2e} (≤ 1e-9: {derived['numpy_agrees_1e-9']}).",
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
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cpp-bench", default=str(ROOT / "build" / "cpp" / "bench" / "vfo_bench"))
    parser.add_argument("--out-dir", default=str(BENCH))
    parser.add_argument("--quick", action="store_true", help="one repetition each (smoke run)")
    args = parser.parse_args()
    cpp_bench = Path(args.cpp_bench)
    if not cpp_bench.exists():
        print(f"run_all: {cpp_bench} not found; build with -DVFO_BUILD_BENCHMARKS=ON first", file=sys.stderr)
        return 2
    machine = _machine(cpp_bench)
    # C++ first and alone; then the Python benchmarks, each in its own process.
    cpp, context = _cpp(cpp_bench, args.quick)
    machine["benchmark_library_build_type"] = context.get("library_build_type", "?")
    py = {name: _python(name, args.quick) for name in PY_BENCHES}
    machine["load_average_end"] = os.getloadavg()[0]
    targets = _targets(cpp, py)
    out = Path(args.out_dir)
    cmd = "python bench/run_all.py" + (" --quick" if args.quick else "")
    results = {"machine": machine, "command": cmd, "cpp": cpp, "python": py, "targets": targets}
    (out / "results.json").write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    (out / "RESULTS.md").write_text(_markdown(machine, cpp, py, targets, cmd), encoding="utf-8")
    print(f"written {out / 'results.json'} and {out / 'RESULTS.md'}")
    for t in targets[:-1]:
        print(f"  {'met ' if t['met'] else 'MISS'} {t['figure']}: {t['measured']} (target {t['target']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
