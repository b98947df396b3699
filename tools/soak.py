"""Soak run: vfo-robot-sim --lockstep --speed 0 and vfo-station for a wall-clock
duration in a private network namespace (``unshare -n``, ``lo`` only, 224.0.0.0/4 routed to it,
ttl=0: no packet leaves the namespace), reporting per window the frames, the NaN count (non-finite
commands or status errors seen, plus the station's own nonfinite_commands counter), the error RMS
and the resident set size (VmRSS from /proc/PID/status) of both programs.

    python tools/soak.py --seconds 3600 --window 300 [--out results/soak.json]

``soak(seconds=..., window=...)`` returns the same report as a dict (the 60 s pytest uses it).
The programs are found like the LCM tests find them (VFO_BIN_DIR first, then PATH).
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

from vfo_py import atomic, netns

URL = netns.URL_LOCAL
URL_RX = URL + netns.RECV_BUF


def rss_kib(pid: int) -> int:
    """VmRSS of process `pid` [KiB] (0 once it has exited)."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def soak(*, seconds: float, window: float, warmup: float = 5.0) -> dict[str, Any]:
    """Runs the soak in a fresh network namespace and returns its report (see the module doc)."""
    with tempfile.TemporaryDirectory(prefix="vfo-soak-") as tmp:
        out = Path(tmp) / "report.json"
        proc = netns.run_private(__file__, ["--inside", "--seconds", str(seconds), "--window", str(window),
                                            "--warmup", str(warmup), "--out", str(out)],
                                 timeout=seconds + 120, capture=False)
        if proc.returncode != 0:
            raise RuntimeError(f"soak failed in its namespace (rc {proc.returncode})")
        return json.loads(out.read_text(encoding="utf-8"))


def _inside(seconds: float, window: float, warmup: float) -> dict[str, Any]:
    import lcm
    import vfo_lcm

    netns.setup_loopback()
    station = subprocess.Popen([netns.program("vfo-station"), "--url", URL_RX, "-q"], stdout=subprocess.DEVNULL)
    time.sleep(0.5)
    sim = subprocess.Popen([netns.program("vfo-robot-sim"), "--url", URL_RX, "--lockstep", "--speed", "0",
                            "--duration", "0", "-q"], stdout=subprocess.DEVNULL)
    lc = lcm.LCM(URL_RX)
    state: dict[str, Any] = {"nan": 0, "sq": 0.0, "n": 0, "sq_all": 0.0, "n_all": 0, "last": None}

    def on_status(_channel: str, data: bytes) -> None:
        s = vfo_lcm.vfo_status_t.decode(data)
        state["last"] = s
        e = s.error_norm
        if not (math.isfinite(e) and all(math.isfinite(v) for v in s.error)):
            state["nan"] += 1
            return
        state["sq"] += e * e
        state["n"] += 1
        state["sq_all"] += e * e
        state["n_all"] += 1

    def on_command(_channel: str, data: bytes) -> None:
        c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
        if not (math.isfinite(c.omega_left) and math.isfinite(c.omega_right)):
            state["nan"] += 1

    lc.subscribe("VFO_STATUS", on_status)
    lc.subscribe("MTV3_WHEEL_CMD", on_command)

    def spin(until: float) -> None:
        while time.monotonic() < until:
            lc.handle_timeout(10)

    t0 = time.monotonic()
    spin(t0 + min(warmup, seconds))
    rss_start = {"station": rss_kib(station.pid), "sim": rss_kib(sim.pid)}
    windows = []
    end = t0 + seconds
    accepted_before = int(state["last"].frames_accepted) if state["last"] else 0
    while time.monotonic() < end and station.poll() is None and sim.poll() is None:
        state.update(sq=0.0, n=0)
        spin(min(end, time.monotonic() + window))
        last = state["last"]
        accepted = int(last.frames_accepted) if last else 0
        windows.append({
            "t": round(time.monotonic() - t0, 1),
            "frames": accepted - accepted_before,
            "frames_accepted": accepted,
            "statuses": state["n"],
            "error_rms": math.sqrt(state["sq"] / state["n"]) if state["n"] else None,
            "nan": state["nan"],
            "nonfinite_commands": int(last.nonfinite_commands) if last else 0,
            "rss_kib": {"station": rss_kib(station.pid), "sim": rss_kib(sim.pid)},
        })
        accepted_before = accepted
        print(json.dumps(windows[-1]), flush=True)
    alive = station.poll() is None and sim.poll() is None
    rss_end = {"station": rss_kib(station.pid), "sim": rss_kib(sim.pid)}
    for proc in (sim, station):
        if proc.poll() is None:
            proc.send_signal(2)
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()
    last = state["last"]
    return {
        "seconds": seconds, "window": window, "warmup": warmup, "alive_at_end": alive,
        "frames_accepted": int(last.frames_accepted) if last else 0,
        "frames_rejected": int(last.frames_rejected) if last else 0,
        "nan": state["nan"], "nonfinite_commands": int(last.nonfinite_commands) if last else 0,
        "error_rms": math.sqrt(state["sq_all"] / state["n_all"]) if state["n_all"] else None,
        "rss_start_kib": rss_start, "rss_end_kib": rss_end, "windows": windows,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3600.0, help="wall-clock duration [s]")
    parser.add_argument("--window", type=float, default=300.0, help="report window [s]")
    parser.add_argument("--warmup", type=float, default=5.0, help="RSS start taken after this [s]")
    parser.add_argument("--out", type=Path, help="write the report (JSON) here")
    parser.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.inside:
        report = _inside(args.seconds, args.window, args.warmup)
    else:
        report = soak(seconds=args.seconds, window=args.window, warmup=args.warmup)
        print(json.dumps({k: v for k, v in report.items() if k != "windows"}, indent=1))
    if args.out:
        atomic.write_text(args.out, json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
