"""Table 1 over LCM through rendered camera frames, against the same run on the noise model.

For each estimator kind (the paper's δ scheme, the observer) the paper's experiment (configs/paper.toml:
ground A, the circle, warm-up, compensator OFF/ON every 20 s) runs twice through the programs, inside a
private network namespace (vfo_py.netns; nothing leaves the host):

- **rendered**: ``vfo-robot-sim --camera synthetic --lockstep`` publishes the true pose of each
  exposure on VISION_TRUTH, ``vfo-vision --source synthetic`` renders the 640×480 frame, detects the
  ``[vision]`` marker and publishes VISION_POSE, ``vfo-station --wait-start`` tracks on it;
- **noise model**: ``vfo-robot-sim --lockstep`` publishes VISION_POSE from its noise model, the same station.

``vfo schedule`` drives the station through the Table 1 schedule (the compensator switches in frame
time). The figure of each run is the station's own ‖e*‖ (VFO_STATUS error_norm, what an operator
sees), RMS over the ON and the OFF frames of t ≥ 0, and ``ratio_on_off`` = RMS ON / RMS OFF (lower is
better); the rendered run also gives the true ‖e*‖ (VISION_TRUTH against the status's reference). The
target: the rendered ``ratio_on_off`` within 10 % of the noise model's.

    PYTHONPATH=python VFO_BIN_DIR=build/cpp/cpp/apps python tools/vision_table1_lcm.py          # 90 s runs
    ... tools/vision_table1_lcm.py --warmup 1 --duration 6 --on 3:6                             # a short one
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Sequence

from vfo_py import netns

URL = netns.URL_LOCAL
URL_RX = URL + netns.RECV_BUF
ESTIMATORS = ("paper", "observer")
MODES = ("noise_model", "rendered")
TOLERANCE = 0.10  # the target: rendered ratio_on_off within 10 % of the noise model's


def config_text(*, estimator: str, warmup: float | None, duration: float | None,
                on: Sequence[tuple[float, float]] | None) -> str:
    """The paper's configuration (the defaults) with the estimator kind and, when given, a shorter schedule."""
    lines = ["[experiment]"]
    if warmup is not None:
        lines.append(f"warmup = {float(warmup)!r}")
    if duration is not None:
        lines.append(f"duration = {float(duration)!r}")
    if on is not None:
        lines.append("compensation_on = [" + ", ".join(f"[{float(a)!r}, {float(b)!r}]" for a, b in on) + "]")
    lines += ["[estimator]", f'kind = "{estimator}"', ""]
    return "\n".join(lines)


# ---------------------------------------------------------------- inside the namespace


def _start(args: list[str], log: Path) -> subprocess.Popen:
    # nice -10 (root of the namespace): a descheduled program must not overflow LCM's queues.
    return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=log.open("w"), preexec_fn=lambda: os.nice(-10))


def _stop(proc: subprocess.Popen) -> int:
    if proc.poll() is None:
        proc.send_signal(2)  # SIGINT: the programs' clean exit
    return proc.wait(timeout=10)


def run_one(cfg: Path, *, rendered: bool, speed: float, out: Path) -> dict[str, Any]:
    """One lock-step run of `cfg` through the programs; per answered frame (its Table 1 index k):
    compensation, the station's ‖e*‖, the reference and, rendered, the true pose."""
    import lcm
    import vfo_lcm

    from vfo_py import config as config_io

    c = config_io.load(cfg)
    period = 1.0 / c.experiment.sensor.rate
    frames = int(round((c.experiment.schedule.warmup + c.experiment.schedule.duration) / period))
    tag = f"{cfg.stem}_{'rendered' if rendered else 'noise'}"
    # The robot paces the lock-step run and waits up to 1 s for each command; the station's vision
    # watchdog gets the same 1 s (its real-time 0.1 s would stop the robot whenever a loaded machine
    # pauses vfo-vision's rendering that long: a FAULT that is no part of the experiment).
    station = _start([netns.program("vfo-station"), "--config", str(cfg), "--url", URL_RX, "--wait-start",
                      "--watchdog-timeout", "1.0", "-q"],
                     out / f"{tag}_station.err")
    vision = None
    if rendered:
        vision = _start([netns.program("vfo-vision"), "--config", str(cfg), "--url", URL_RX, "--source", "synthetic",
                         "-q"], out / f"{tag}_vision.err")
    lc = lcm.LCM(URL_RX)
    statuses: dict[int, tuple] = {}
    truths: dict[int, tuple] = {}

    def on_status(_: str, data: bytes) -> None:
        s = vfo_lcm.vfo_status_t.decode(data)
        if s.frame_sequence >= 0 and s.state == s.STATE_RUNNING and s.frame_sequence not in statuses:
            statuses[s.frame_sequence] = (s.tau, s.compensation, s.error_norm, s.reference[1], s.reference[2])

    def on_truth(_: str, data: bytes) -> None:
        m = vfo_lcm.vision_pose_t.decode(data)
        truths[m.sequence] = (m.x, m.y)

    lc.subscribe(c.lcm.status_channel, on_status).set_queue_capacity(4096)
    lc.subscribe("VISION_TRUTH", on_truth).set_queue_capacity(4096)
    time.sleep(0.3)
    schedule = subprocess.Popen([sys.executable, "-m", "vfo_py", "schedule", str(cfg), "--url", URL_RX],
                                stdout=subprocess.PIPE, stderr=(out / f"{tag}_schedule.err").open("w"), text=True,
                                preexec_fn=lambda: os.nice(-10))
    schedule.stdout.readline()  # "station started": START answered
    sim = _start([netns.program("vfo-robot-sim"), "--config", str(cfg), "--url", URL, "--lockstep", "--speed",
                  str(speed), "--duration", repr(frames * period), "-q", *(["--camera", "synthetic"] if rendered else [])],
                 out / f"{tag}_sim.err")
    started = time.monotonic()
    while sim.poll() is None and time.monotonic() - started < 20.0 + 3.0 * frames * period:
        lc.handle_timeout(10)
    end = time.monotonic() + 0.3
    while time.monotonic() < end:
        lc.handle_timeout(10)
    sim_rc = sim.wait(timeout=5)
    schedule_out, _ = schedule.communicate(timeout=15)
    rc = {"sim": sim_rc, "schedule": schedule.returncode, "station": _stop(station),
          "vision": _stop(vision) if vision is not None else 0}
    rows = []
    for seq, (tau, comp, e, rx, ry) in sorted(statuses.items()):
        truth = truths.get(seq)
        e_true = math.hypot(rx - truth[0], ry - truth[1]) if truth is not None else math.nan
        rows.append([int(round(tau / period)), int(comp), e, e_true])
    return {"rc": rc, "frames": frames, "period": period, "warmup": c.experiment.schedule.warmup, "rows": rows,
            "schedule_out": schedule_out[-400:], "wall_s": time.monotonic() - started}


def _inside(out: Path, speed: float, estimators: Sequence[str]) -> None:
    netns.setup_loopback()
    result = {}
    for est in estimators:
        for mode in MODES:
            result[f"{est}/{mode}"] = run_one(out / f"{est}.toml", rendered=mode == "rendered", speed=speed, out=out)
    (out / "result.json").write_text(json.dumps(result), encoding="utf-8")


# ---------------------------------------------------------------- the figures


def figures(run: dict[str, Any]) -> dict[str, Any]:
    """RMS ON, RMS OFF and ratio_on_off (station's ‖e*‖, and true ‖e*‖ where known) over t ≥ 0."""
    out: dict[str, Any] = {"answered": len(run["rows"]), "frames": run["frames"]}
    for name, col in (("station", 2), ("true", 3)):
        sums = {0: [0.0, 0], 1: [0.0, 0]}
        for k, comp, *errors in run["rows"]:
            e = errors[col - 2]
            if -run["warmup"] + k * run["period"] >= 0.0 and math.isfinite(e):
                sums[comp][0] += e * e
                sums[comp][1] += 1
        if sums[0][1] and sums[1][1]:
            on, off = (math.sqrt(sums[c][0] / sums[c][1]) for c in (1, 0))
            out[name] = {"rms_on": on, "rms_off": off, "ratio_on_off": on / off}
    return out


def simulated(cfg: Path) -> dict[str, float]:
    """The noise-model run without the transport: vfo run's loop (ClosedLoopSim) on `cfg`, the
    station's ‖e*‖ of each frame (over lock-step LCM the noise-model run repeats it bit for bit:
    tests/python/test_station_command.py) — a check that no frame was lost or late."""
    import numpy as np

    from vfo_py import _core
    from vfo_py import config as config_io

    c = config_io.load(cfg)
    sim = _core.ClosedLoopSim(_core.make_trajectory(c.trajectory), c.experiment, int(c.seed))
    period = 1.0 / c.experiment.sensor.rate
    rows = []
    for k in range(sim.frames):
        step = sim.step()
        t = -c.experiment.schedule.warmup + k * period
        e = float(np.hypot(*np.asarray(step.status.control.e).ravel()[1:]))
        rows.append([k, int(_core.compensation_at(c.experiment.schedule, t)), e, math.nan])
    return figures({"rows": rows, "frames": sim.frames, "period": period, "warmup": c.experiment.schedule.warmup})


def run(*, out: Path, estimators: Sequence[str] = ESTIMATORS, warmup: float | None = None,
        duration: float | None = None, on: Sequence[tuple[float, float]] | None = None, speed: float = 2.0,
        timeout: float = 3600.0) -> dict[str, dict[str, Any]]:
    """All runs (in a private network namespace); {"paper/rendered": figures, ...} plus per estimator
    "relative_difference" = rendered ratio_on_off / noise-model ratio_on_off − 1 (station's ‖e*‖)."""
    out.mkdir(parents=True, exist_ok=True)
    for est in estimators:
        (out / f"{est}.toml").write_text(config_text(estimator=est, warmup=warmup, duration=duration, on=on),
                                         encoding="utf-8")
    proc = netns.run_private(__file__, ["--inside", str(out), "--speed", repr(speed), "--estimators", *estimators],
                             timeout=timeout)
    (out / "helper.log").write_text(proc.stdout + proc.stderr, encoding="utf-8")
    if proc.returncode != 0:
        raise RuntimeError(f"vision_table1_lcm failed (rc {proc.returncode}):\n{proc.stdout}\n{proc.stderr[-3000:]}")
    raw = json.loads((out / "result.json").read_text(encoding="utf-8"))
    result: dict[str, dict[str, Any]] = {}
    for key, r in raw.items():
        late = re.search(r"frames with a state other than the schedule's (\d+)", r["schedule_out"])
        result[key] = {**figures(r), "rc": r["rc"], "wall_s": r["wall_s"], "schedule_out": r["schedule_out"],
                       "late_frames": int(late.group(1)) if late else -1}
    for est in estimators:
        result[f"{est}/simulated"] = simulated(out / f"{est}.toml")
        noise, rendered = result[f"{est}/noise_model"], result[f"{est}/rendered"]
        result[est] = {"relative_difference": rendered["station"]["ratio_on_off"] / noise["station"]["ratio_on_off"] - 1}
    return result


def table(result: dict[str, dict[str, Any]], estimators: Sequence[str] = ESTIMATORS) -> str:
    lines = ["| estimator | vision | frames answered (late) | RMS ON [mm] | RMS OFF [mm] | ratio_on_off | true ratio_on_off |"
             " vs noise model |",
             "|---|---|---|---|---|---|---|---|"]
    for est in estimators:
        for mode in (*MODES, "simulated"):
            r = result[f"{est}/{mode}"]
            s, t = r["station"], r.get("true")
            rel = f"{100 * result[est]['relative_difference']:+.1f} %" if mode == "rendered" else ""
            true = f"{t['ratio_on_off']:.3f}" if t else "–"
            what = "noise model, no LCM (vfo run)" if mode == "simulated" else mode.replace("_", " ")
            lines.append(f"| {est} | {what} | {r['answered']}/{r['frames']} ({r.get('late_frames', 0)}) | {1e3 * s['rms_on']:.2f} "
                         f"| {1e3 * s['rms_off']:.2f} | {s['ratio_on_off']:.3f} | {true} | {rel} |")
    return "\n".join(lines)


def _interval(text: str) -> tuple[float, float]:
    a, b = text.split(":")
    return float(a), float(b)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--inside", default=None, help=argparse.SUPPRESS)
    ap.add_argument("--estimators", nargs="+", choices=ESTIMATORS, default=list(ESTIMATORS))
    ap.add_argument("--warmup", type=float, default=None, help="[s] warm-up (default: the paper's)")
    ap.add_argument("--duration", type=float, default=None, help="[s] recorded time (default: the paper's 80 s)")
    ap.add_argument("--on", type=_interval, action="append", default=None, metavar="START:END",
                    help="[s] an interval with the compensator ON (repeat; default: the paper's)")
    ap.add_argument("--speed", type=float, default=2.0, help="lock-step pace: x real time (0: unpaced)")
    ap.add_argument("--out", default=None, help="folder of the configs, logs and result.json (default: a temporary one)")
    args = ap.parse_args(argv)
    if args.inside:
        _inside(Path(args.inside), args.speed, args.estimators)
        return 0
    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="vision_table1_lcm_"))
    result = run(out=out, estimators=args.estimators, warmup=args.warmup, duration=args.duration, on=args.on,
                 speed=args.speed)
    print(table(result, args.estimators))
    print(f"(station's ‖e*‖ over t >= 0; late: frames run in another compensator state than the schedule's "
          f"(vfo schedule's switch overtaken by the next frame); ratio_on_off = RMS ON / RMS OFF; target: rendered within "
          f"{100 * TOLERANCE:.0f} % of the noise model; logs in {out})")
    ok = all(abs(result[e]["relative_difference"]) <= TOLERANCE for e in args.estimators)
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
