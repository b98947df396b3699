"""Scenarios of the real-time mode, lcm-spy and watchdog-replay tests, run like those of
lcm_netns.py: ``run_scenario(name, out_dir)`` re-executes this file under ``unshare -n`` (a
private network namespace whose ``lo`` carries 224.0.0.0/4; URL ttl=0), so no packet leaves the
host. Each scenario writes ``result.json`` into ``out_dir``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import lcm_netns  # noqa: E402
from lcm_netns import URL, URL_RX, Listener, _start, _stop, lcm_tool, program  # noqa: E402
from vfo_py import netns  # noqa: E402


def run_scenario(name: str, out_dir: Path, timeout: float = 90.0) -> dict[str, Any]:
    """Runs scenario ``name`` of this file in a fresh network namespace; returns its result.json."""
    return lcm_netns.run_scenario(name, out_dir, timeout, script=__file__)


def _thread_state(pid: int) -> dict[str, Any]:
    """Scheduling policy, priority and CPU affinity of every thread of `pid`, and its locked memory."""
    threads = {}
    for task in sorted(Path(f"/proc/{pid}/task").iterdir()):
        tid = int(task.name)
        threads[task.name] = {"policy": os.sched_getscheduler(tid), "priority": os.sched_getparam(tid).sched_priority,
                              "cpus": sorted(os.sched_getaffinity(tid))}
    status = Path(f"/proc/{pid}/status").read_text()
    vm_lck = next((int(ln.split()[1]) for ln in status.splitlines() if ln.startswith("VmLck:")), -1)
    return {"threads": threads, "vm_lck_kb": vm_lck}


def _tracking_frames(listener: Listener) -> int:
    import vfo_lcm

    frames = set()
    for _, _, data in listener.events:
        c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
        if c.frame_sequence >= 0 and c.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_TRACKING:
            frames.add(c.frame_sequence)
    return len(frames)


def _realtime_run(out: Path, tag: str, prefix: list[str], station_args: list[str]) -> dict[str, Any]:
    """A station (command prefixed by `prefix`) with `station_args`, a lock-step robot for 256
    frames at 4x real time; the station's threads sampled while it runs."""
    err = out / f"{tag}_station.err"
    station = _start(prefix + [program("vfo-station"), "--url", URL_RX, "-q", *station_args], err)
    listener = Listener(["MTV3_WHEEL_CMD"])
    listener.spin(0.5)
    sim = _start([program("vfo-robot-sim"), "--url", URL, "--lockstep", "--speed", "4", "--duration", "4",
                  "--initial-offset", "0", "-0.05", "0.05", "-q"], out / f"{tag}_sim.err")
    listener.spin(1.0)
    state = _thread_state(station.pid) if station.poll() is None else {"exited": station.returncode}
    listener.spin_until(sim, 20.0)
    listener.spin(0.2)
    sim_rc = sim.wait(timeout=5)
    station_rc = _stop(station)
    return {"sim_rc": sim_rc, "station_rc": station_rc, "state": state, "tracking_frames": _tracking_frames(listener),
            "station_err": err.read_text(encoding="utf-8")}


def _scenario_realtime(out: Path) -> dict[str, Any]:
    """vfo-station --realtime as root (SCHED_FIFO 42, pinned to CPU 0, memory locked), then as
    `nobody` without capabilities, RLIMIT_MEMLOCK 64 KiB and RLIMIT_RTPRIO 0 (every step refused)."""
    root = _realtime_run(out, "root", [], ["--realtime", "--rt-priority", "42", "--cpu", "0"])
    unprivileged = [shutil.which("prlimit") or "prlimit", "--memlock=65536:65536", "--rtprio=0:0",
                    shutil.which("setpriv") or "setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups",
                    "--inh-caps=-all", "--bounding-set=-all", "--"]
    nobody = _realtime_run(out, "nobody", unprivileged, ["--realtime", "--rt-priority", "42"])
    return {"root": root, "nobody": nobody}


def _scenario_spy_decode(out: Path) -> dict[str, Any]:
    """A vision_pose_t and a vfo_status_t published from Python; out/Decode.class (compiled by the
    test against vfo_types.jar) receives and prints them."""
    import lcm
    import vfo_lcm

    classpath = (out / "classpath.txt").read_text().strip()
    java = (out / "java.txt").read_text().strip()
    proc = subprocess.Popen([java, "-Djava.net.preferIPv4Stack=true", "-cp", classpath, "Decode", URL],
                            stdout=subprocess.PIPE, stderr=(out / "java.err").open("w"), text=True)
    ready = proc.stdout.readline()  # "ready": subscribed
    lc = lcm.LCM(URL)
    pose = vfo_lcm.vision_pose_t()
    pose.utime, pose.sequence, pose.theta, pose.x, pose.y, pose.valid, pose.quality = \
        1234567890123, 42, -0.625, 1.5, -2.25, 1, 0.75
    status = vfo_lcm.vfo_status_t()
    status.frame_sequence, status.error_norm, status.state = 7, 0.125, vfo_lcm.vfo_status_t.STATE_RUNNING
    for _ in range(20):  # until the Java side has both (it exits then)
        lc.publish("VISION_POSE", pose.encode())
        lc.publish("VFO_STATUS", status.encode())
        try:
            proc.wait(timeout=0.25)
            break
        except subprocess.TimeoutExpired:
            continue
    if proc.poll() is None:
        proc.kill()
    rest = proc.stdout.read()
    return {"ready": ready, "java_rc": proc.wait(), "java_out": rest,
            "java_err": (out / "java.err").read_text(encoding="utf-8")}


def _scenario_blackout_log(out: Path) -> dict[str, Any]:
    """lcm-logger, vfo-station and a real-time vfo-robot-sim whose camera goes dark for 0.6 s at
    t = 1 s (the station's watchdog trips on the wall clock and sends zero commands)."""
    log = out / "run.lcmlog"
    logger = _start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err", priority=True)
    station = _start([program("vfo-station"), "--url", URL_RX, "-q"], out / "station.err")
    time.sleep(0.5)
    sim = subprocess.run([program("vfo-robot-sim"), "--url", URL, "--duration", "2.5", "--blackout", "1.0:0.6",
                          "--initial-offset", "0", "-0.05", "0.05", "-q"], capture_output=True, text=True, timeout=30)
    time.sleep(0.3)
    station_rc = _stop(station)
    time.sleep(0.2)
    _stop(logger)
    return {"log": str(log), "sim_rc": sim.returncode, "station_rc": station_rc}


SCENARIOS = {"realtime": _scenario_realtime, "spy_decode": _scenario_spy_decode, "blackout_log": _scenario_blackout_log}


if __name__ == "__main__":
    name, out_dir = sys.argv[1], Path(sys.argv[2])
    netns.setup_loopback()
    result = SCENARIOS[name](out_dir)
    (out_dir / "result.json").write_text(json.dumps(result), encoding="utf-8")
