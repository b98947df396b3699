"""LCM benchmarks of vfo-station: latency and the highest sustained vision rate.

Everything runs inside a private network namespace (``unshare -n``, root): its ``lo`` is brought
up and 224.0.0.0/4 routed to it, and every URL has ttl=0, so no packet can leave the host (the
same set-up as tests/python/lcm_netns.py).

1. Round trip with the simulated robot: vfo-station (--latency-report) and vfo-robot-sim
   --lockstep paced at ``--sim-speed`` × 64 Hz for ``--sim-frames`` frames. The station reports
   frame receipt → command published (monotonic, in its LCM callback; and from the kernel's
   SO_TIMESTAMP of the datagram, which includes LCM's receive-thread hand-over); the robot
   reports frame published → its command received.
2. Rate sweep: bench/lcm/vfo_lcm_peer publishes frames of the paper's circle at a fixed rate with
   consecutive sequence numbers for ``--sweep-duration`` s per rate and checks that every frame
   gets its command (the command's frame_sequence); it stops at the first rate that misses one.
0. Stall probe (``--stall-probe`` s): vfo_lcm_peer sleeps 1 ms at a time and records how late it
   wakes, at the same priority: the machine's own scheduling stalls, which bound every p99 below.
3. Confirmation: ``--duration`` s (60) at 1 kHz (the target) and at the best rate of the sweep; if
   that misses a frame, the next lower rate of the sweep, and so on.
4. Round trip against its floor (``--echo``): vfo_lcm_peer at ``--rtt-rate`` against
   (a) bench/lcm/vfo_lcm_echo, a bare LCM peer that answers each frame with a wheel command of the
   station's size and nothing else, and (b) vfo-station; both at normal priority, then both
   real-time (the echo under chrt -f 50, the station with --realtime --rt-priority 50, the peer
   under chrt -f 50 in this pair). The four set-ups alternate for ``--rtt-rounds`` rounds of
   ``--rtt-duration`` s each, so a change of the machine's load hits all of them alike; p50/p99
   of the pooled round trips and the ratios station / echo. ``--rtt-only`` runs just this;
   ``--rtt-pin`` pins the real-time pair (responder on CPU 1, peer on CPU 0).

    python bench/lcm/run_lcm.py --bin-dir build/cpp/apps --peer build/bench/vfo_lcm_peer \
        [--echo build/bench/vfo_lcm_echo [--rtt-only]] [--duration 60] [--priority normal|fifo] [--json out.json]

Benchmarks, not tests: a missed target is reported, never an error.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

URL = "udpm://239.255.76.67:7667?ttl=0"
URL_RX = URL + "&recv_buf_size=4194304"  # as the integration tests: 4 MB receive buffers
FRAME_RATE = 64.0  # the paper's camera [Hz]


def _loadavg() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


PRIORITY: list[str] = []  # command prefix of every measured program (set by --priority)


def _prefix(priority: str) -> list[str]:
    """normal: as started; fifo: SCHED_FIFO priority 50 (chrt, root), as a station PC would run
    its control loop; LCM's receive threads inherit it."""
    if priority == "normal":
        return []
    if priority == "fifo":
        chrt = shutil.which("chrt")
        if chrt is None:
            raise RuntimeError("chrt (util-linux) is required for --priority fifo")
        return [chrt, "-f", "50"]
    raise ValueError(f"unknown priority {priority!r}")


def _start_station(bin_dir: Path, report: Path, log: Path) -> subprocess.Popen:
    return subprocess.Popen(PRIORITY + [str(bin_dir / "vfo-station"), "--url", URL_RX, "-q", "--latency-report", str(report)],
                            stdout=subprocess.DEVNULL, stderr=log.open("w"))


def _stop(proc: subprocess.Popen) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()


def _read_json(path: Path) -> dict[str, Any]:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        return {"error": str(e)}


def _udp_counters() -> dict[str, int]:
    lines = [ln.split() for ln in Path("/proc/net/snmp").read_text().splitlines() if ln.startswith("Udp:")]
    return dict(zip(lines[0][1:], map(int, lines[1][1:])))


def _delta(a: dict[str, int], b: dict[str, int]) -> dict[str, int]:
    return {k: b[k] - a.get(k, 0) for k in ("InDatagrams", "RcvbufErrors", "InErrors", "SndbufErrors") if k in b}


def _sim_round_trip(bin_dir: Path, tmp: Path, frames: int, speed: float) -> dict[str, Any]:
    station_rep, sim_rep = tmp / "sim_station.json", tmp / "sim_robot.json"
    udp0, load0 = _udp_counters(), _loadavg()
    station = _start_station(bin_dir, station_rep, tmp / "sim_station.err")
    time.sleep(0.5)
    duration = frames / FRAME_RATE
    t0 = time.monotonic()
    sim = subprocess.run(PRIORITY + [str(bin_dir / "vfo-robot-sim"), "--url", URL_RX, "--lockstep", "--speed", f"{speed:g}",
                          "--duration", f"{duration:.6f}", "--initial-offset", "0", "-0.1", "0.1", "-q",
                          "--latency-report", str(sim_rep)],
                         capture_output=True, text=True, timeout=duration / max(speed, 1e-3) + 120)
    wall = time.monotonic() - t0
    time.sleep(0.3)
    station_rc = _stop(station)
    return {"frames": frames, "speed": speed, "frame_rate_hz": FRAME_RATE * speed, "wall_s": wall,
            "sim_rc": sim.returncode, "station_rc": station_rc, "station": _read_json(station_rep),
            "round_trip": _read_json(sim_rep), "udp": _delta(udp0, _udp_counters()),
            "load_average_start": load0, "load_average_end": _loadavg()}


def _peer_run(bin_dir: Path, peer: Path, tmp: Path, rate: float, duration: float, tag: str) -> dict[str, Any]:
    station_rep, peer_rep = tmp / f"{tag}_station.json", tmp / f"{tag}_peer.json"
    udp0 = _udp_counters()
    station = _start_station(bin_dir, station_rep, tmp / f"{tag}_station.err")
    time.sleep(0.5)
    proc = subprocess.run(PRIORITY + [str(peer), "--url", URL_RX, "--rate", f"{rate:g}", "--duration", f"{duration:g}",
                           "--drain", "0.5", "--json", str(peer_rep)],
                          capture_output=True, text=True, timeout=duration + 60)
    station_rc = _stop(station)
    res = _read_json(peer_rep)
    res.update({"peer_rc": proc.returncode, "station_rc": station_rc, "station": _read_json(station_rep),
                "udp": _delta(udp0, _udp_counters())})
    if proc.stderr.strip():
        res["peer_stderr"] = proc.stderr[-1000:]
    ok = res.get("missing") == 0 and res.get("frames", 0) > 0 and res.get("duplicates", 1) == 0
    # The station's own view must agree: every frame received, none lost in transport.
    ok = ok and res.get("station_sequence_gaps", 1) == 0 and res.get("station_frames_accepted") == res.get("frames")
    res["no_missed_frame"] = bool(ok)
    print(f"  {tag}: {rate:g} Hz × {duration:g} s: frames {res.get('frames')} missing {res.get('missing')} "
          f"achieved {res.get('achieved_rate_hz', float('nan')):.1f} Hz, rtt p50 {1e6 * res.get('rtt_median_s', float('nan')):.0f} µs "
          f"p99 {1e6 * res.get('rtt_p99_s', float('nan')):.0f} µs max {1e6 * res.get('rtt_max_s', float('nan')):.0f} µs, "
          f"station p50 {1e6 * res['station'].get('median_s', float('nan')):.1f} µs p99 {1e6 * res['station'].get('p99_s', float('nan')):.1f} µs, "
          f"load {res.get('load_average_start')} → {res.get('load_average_end')}, ok {res['no_missed_frame']}", flush=True)
    return res


def _quantile(sorted_ns: list[int], p: float) -> float:
    """Nearest-rank quantile [ns → s] (as vfo_lcm_peer)."""
    if not sorted_ns:
        return float("nan")
    k = max(1, math.ceil(p * len(sorted_ns)))
    return 1e-9 * sorted_ns[min(len(sorted_ns), k) - 1]


#: The set-ups of the round-trip comparison: (name, responder, real-time).
RTT_SETUPS = (("echo", "echo", False), ("station", "station", False),
              ("echo_fifo", "echo", True), ("station_realtime", "station", True))


def _rtt_compare(bin_dir: Path, peer: Path, echo: Path, tmp: Path, rate: float, duration: float,
                 rounds: int, pin: bool = False) -> dict[str, Any]:
    """Section 4: the station's round trip beside a bare LCM echo's, alternating set-ups. `pin`:
    in the real-time pair the responder runs on CPU 1 and the peer on CPU 0."""
    fifo = _prefix("fifo")
    taskset = shutil.which("taskset") or "taskset"
    on_cpu = (lambda cpu: [taskset, "-c", str(cpu)]) if pin else (lambda cpu: [])
    samples: dict[str, list[int]] = {name: [] for name, _, _ in RTT_SETUPS}
    round_p50: dict[str, list[float]] = {name: [] for name, _, _ in RTT_SETUPS}
    inside_p50: dict[str, list[float]] = {name: [] for name, _, _ in RTT_SETUPS}  # receive -> published
    sent = {name: 0 for name, _, _ in RTT_SETUPS}
    notes: dict[str, str] = {}
    load0 = _loadavg()
    for r in range(rounds):
        for name, responder, rt in RTT_SETUPS:
            err = tmp / f"rtt_{name}_{r}.err"
            if responder == "echo":
                cmd = (on_cpu(1) + fifo if rt else []) + [str(echo), "--url", URL_RX]
            else:
                cmd = [str(bin_dir / "vfo-station"), "--url", URL_RX, "-q", "--latency-report",
                       str(tmp / f"rtt_{name}_{r}.json")] + (["--realtime", "--rt-priority", "50"] if rt else []) + \
                      (["--cpu", "1"] if rt and pin else [])
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err.open("w"))
            time.sleep(0.5)
            dump = tmp / f"rtt_{name}_{r}.txt"
            subprocess.run((on_cpu(0) + fifo if rt else []) + [str(peer), "--url", URL_RX, "--rate", f"{rate:g}",
                            "--duration", f"{duration:g}", "--drain", "0.2", "--rtt-dump", str(dump)],
                           capture_output=True, text=True, timeout=duration + 60)
            _stop(proc)
            if responder == "echo":
                words = err.read_text().split()
                if "median" in words:
                    inside_p50[name].append(1e-6 * float(words[words.index("median") + 1]))
            else:
                inside_p50[name].append(_read_json(tmp / f"rtt_{name}_{r}.json").get("median_s", float("nan")))
            values = [int(v) for v in dump.read_text().split()] if dump.exists() else []
            sent[name] += len(values)
            samples[name] += [v for v in values if v >= 0]
            round_p50[name].append(_quantile(sorted(v for v in values if v >= 0), 0.5))
            if rt and responder == "station" and r == 0:
                notes[name] = " | ".join(ln for ln in err.read_text().splitlines() if "real-time" in ln)
    out: dict[str, Any] = {"what": "vfo_lcm_peer frame published -> its command received (monotonic)",
                           "rate_hz": rate, "round_s": duration, "rounds": rounds, "pinned": pin, "load_average_start": load0}
    for name, _, _ in RTT_SETUPS:
        v = sorted(samples[name])
        out[name] = {"frames": sent[name], "answered": len(v), "p50_s": _quantile(v, 0.5),
                     "p99_s": _quantile(v, 0.99), "max_s": _quantile(v, 1.0), "round_p50_s": round_p50[name],
                     "responder_receive_to_published_p50_s": sorted(inside_p50[name])[len(inside_p50[name]) // 2]
                     if inside_p50[name] else float("nan")}
    for station, floor in (("station", "echo"), ("station_realtime", "echo_fifo")):
        out[f"{station}_over_{floor}_p50"] = out[station]["p50_s"] / out[floor]["p50_s"]
        out[f"{station}_over_{floor}_p99"] = out[station]["p99_s"] / out[floor]["p99_s"]
    out["station_realtime_over_echo_p50"] = out["station_realtime"]["p50_s"] / out["echo"]["p50_s"]
    out["station_realtime_stderr"] = notes.get("station_realtime", "")
    out["load_average_end"] = _loadavg()
    for name, _, _ in RTT_SETUPS:
        o = out[name]
        print(f"  rtt {name:17s}: p50 {1e6 * o['p50_s']:7.1f} µs  p99 {1e6 * o['p99_s']:7.1f} µs  "
              f"({o['answered']}/{o['frames']} answered; p50 per round "
              f"{' '.join(f'{1e6 * x:.0f}' for x in o['round_p50_s'])} µs; responder's callback entry -> "
              f"published {1e6 * o['responder_receive_to_published_p50_s']:.1f} µs)", flush=True)
    print(f"  station / echo p50 {out['station_over_echo_p50']:.2f}x, realtime pair "
          f"{out['station_realtime_over_echo_fifo_p50']:.2f}x", flush=True)
    return out


def inside(args: argparse.Namespace) -> dict[str, Any]:
    subprocess.run(["ip", "link", "set", "lo", "up"], check=True)
    subprocess.run(["ip", "route", "add", "224.0.0.0/4", "dev", "lo"], check=True)
    PRIORITY[:] = _prefix(args.priority)
    bin_dir, peer = Path(args.bin_dir), Path(args.peer)
    if args.rtt_only:
        with tempfile.TemporaryDirectory() as td:
            return {"url": URL_RX, "cpus": os.cpu_count(),
                    "rtt_compare": _rtt_compare(bin_dir, peer, Path(args.echo), Path(td), args.rtt_rate,
                                                args.rtt_duration, args.rtt_rounds, args.rtt_pin)}
    rates = [float(r) for r in args.rates.split(",")]
    out: dict[str, Any] = {"priority": args.priority, "url": URL_RX, "cpus": os.cpu_count(), "load_average_start": _loadavg(),
                           "duration_s": args.duration, "sweep_duration_s": args.sweep_duration}
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        if args.stall_probe > 0:
            probe = tmp / "probe.json"
            subprocess.run(PRIORITY + [str(peer), "--stall-probe", f"{args.stall_probe:g}", "--json", str(probe)],
                           capture_output=True, text=True, timeout=args.stall_probe + 30)
            out["stall_probe"] = _read_json(probe)
            print(f"  stall probe: {json.dumps(out['stall_probe'])}", flush=True)
        print(f"  round trip with vfo-robot-sim --lockstep ({args.sim_frames} frames at {args.sim_speed:g} × 64 Hz)", flush=True)
        out["sim"] = _sim_round_trip(bin_dir, tmp, args.sim_frames, args.sim_speed)
        sweep = []
        for r in rates:
            res = _peer_run(bin_dir, peer, tmp, r, args.sweep_duration, f"sweep{r:g}")
            sweep.append(res)
            if not res["no_missed_frame"]:
                break
        out["sweep"] = sweep
        passed = [s["rate_hz"] for s in sweep if s["no_missed_frame"]]
        confirm = [_peer_run(bin_dir, peer, tmp, 1000.0, args.duration, "confirm1000")]
        candidates = sorted((r for r in passed if r > 1000.0), reverse=True)
        for r in candidates:
            res = _peer_run(bin_dir, peer, tmp, r, args.duration, f"confirm{r:g}")
            confirm.append(res)
            if res["no_missed_frame"]:
                break
        out["confirm"] = confirm
        held = [c["rate_hz"] for c in confirm if c["no_missed_frame"]]
        out["sustained_rate_hz"] = max(held) if held else 0.0
        if args.echo:
            out["rtt_compare"] = _rtt_compare(bin_dir, peer, Path(args.echo), tmp, args.rtt_rate, args.rtt_duration,
                                              args.rtt_rounds, args.rtt_pin)
    out["load_average_end"] = _loadavg()
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin-dir", required=True, help="directory of vfo-station and vfo-robot-sim")
    p.add_argument("--peer", required=True, help="the vfo_lcm_peer binary (bench/CMakeLists.txt)")
    p.add_argument("--duration", type=float, default=60.0, help="confirmation runs [s]")
    p.add_argument("--sweep-duration", type=float, default=10.0, help="each rate of the sweep [s]")
    p.add_argument("--rates", default="1000,2000,5000,10000,20000,50000,100000", help="sweep rates [Hz], ascending")
    p.add_argument("--sim-frames", type=int, default=10240, help="lock-step frames with vfo-robot-sim")
    p.add_argument("--sim-speed", type=float, default=16.0, help="lock-step pacing: × 64 Hz (0: unpaced)")
    p.add_argument("--priority", choices=("normal", "fifo"), default="normal",
                   help="scheduling of station, robot and peer: normal, or SCHED_FIFO 50 (chrt -f 50)")
    p.add_argument("--stall-probe", type=float, default=10.0,
                   help="first, 1 ms sleeps for this long [s] to see how long the machine stalls us (0: none)")
    p.add_argument("--echo", help="bench/lcm/vfo_lcm_echo: also measure the round trip beside a bare LCM echo")
    p.add_argument("--rtt-only", action="store_true", help="only the round-trip comparison (needs --echo)")
    p.add_argument("--rtt-rate", type=float, default=200.0, help="round-trip comparison: frame rate [Hz]")
    p.add_argument("--rtt-duration", type=float, default=4.0, help="round-trip comparison: each run [s]")
    p.add_argument("--rtt-rounds", type=int, default=5, help="round-trip comparison: rounds of the four set-ups")
    p.add_argument("--rtt-pin", action="store_true",
                   help="round-trip comparison, real-time pair: responder on CPU 1, peer on CPU 0 (--cpu / taskset)")
    p.add_argument("--json", help="write the results here")
    p.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.inside:
        res = inside(args)
        text = json.dumps(res, indent=2) + "\n"
        if args.json:
            Path(args.json).write_text(text, encoding="utf-8")
        else:
            sys.stdout.write(text)
        return 0
    unshare = shutil.which("unshare")
    if unshare is None:
        print("run_lcm: unshare (util-linux) is required", file=sys.stderr)
        return 2
    if args.rtt_only and not args.echo:
        print("run_lcm: --rtt-only needs --echo", file=sys.stderr)
        return 2
    for exe in (Path(args.bin_dir) / "vfo-station", Path(args.bin_dir) / "vfo-robot-sim", Path(args.peer),
                *([Path(args.echo)] if args.echo else [])):
        if not exe.is_file():
            print(f"run_lcm: {exe} not found", file=sys.stderr)
            return 2
    cmd = [unshare, "-n", sys.executable, __file__, "--inside"] + sys.argv[1:]
    return subprocess.run(cmd).returncode


if __name__ == "__main__":
    sys.exit(main())
