"""Scenarios of the operator tests (acknowledged commands, a normal end, a logged Table 1 run),
run like those of lcm_netns.py: ``run_scenario(name, out_dir)`` re-executes this file under
``unshare -n`` (a private network namespace whose ``lo`` carries 224.0.0.0/4; URL ttl=0), so no
packet leaves the host. Each scenario writes ``result.json`` into ``out_dir``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import lcm_netns  # noqa: E402
from lcm_netns import URL, URL_RX, _start, _stop, lcm_tool, program  # noqa: E402
from vfo_py import netns  # noqa: E402


def run_scenario(name: str, out_dir: Path, timeout: float = 90.0) -> dict[str, Any]:
    """Runs scenario ``name`` of this file in a fresh network namespace; returns its result.json."""
    return lcm_netns.run_scenario(name, out_dir, timeout, script=__file__)


def _vfo(*args: str) -> dict[str, Any]:
    proc = subprocess.run([program("vfo"), *args], capture_output=True, text=True, timeout=30)
    return {"rc": proc.returncode, "out": proc.stdout, "err": proc.stderr}


def _scenario_cmd_acks(out: Path) -> dict[str, Any]:
    """vfo-station --wait-start with a key (out/good.key); `vfo cmd` with that key, another key
    (out/bad.key), no key, and on a channel no station listens to; then STOP, then SIGINT."""
    good, bad = str(out / "good.key"), str(out / "bad.key")
    station = _start([program("vfo-station"), "--url", URL_RX, "--wait-start", "--key-file", good],
                     out / "station.err")
    time.sleep(0.5)
    runs = {
        "good": _vfo("cmd", "comp-on", "--url", URL, "--key-file", good),
        "bad_key": _vfo("cmd", "start", "--url", URL, "--key-file", bad),
        "no_key": _vfo("cmd", "start", "--url", URL),
        "nobody": _vfo("cmd", "start", "--url", URL, "--key-file", good, "--station-command-channel", "NOBODY",
                       "--timeout", "0.3"),
        "stop": _vfo("cmd", "stop", "--url", URL, "--key-file", good),
    }
    time.sleep(0.2)
    station_rc = _stop(station)
    return {"runs": runs, "station_rc": station_rc, "station_err": (out / "station.err").read_text(encoding="utf-8")}


def _scenario_end_of_run(out: Path) -> dict[str, Any]:
    """vfo-station (autostart) and vfo-robot-sim --lockstep for out/duration.txt seconds of the
    config (out/config.toml; exactly its warmup + duration: the vision ends with the run, shorter:
    a FAULT); then SIGINT. With an out/log.txt present, lcm-logger records it all in run.lcmlog."""
    cfg = str(out / "config.toml")
    log = out / "run.lcmlog"
    logger = (_start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err", priority=True)
              if (out / "log.txt").exists() else None)
    station = _start([program("vfo-station"), "--config", cfg, "--url", URL_RX], out / "station.err", priority=True)
    time.sleep(0.4)
    sim = subprocess.run([program("vfo-robot-sim"), "--config", cfg, "--url", URL, "--lockstep", "--speed", "4",
                          "--duration", (out / "duration.txt").read_text().strip(), "-q"],
                         capture_output=True, text=True, timeout=60)
    time.sleep(0.4)  # past the 100 ms watchdog: the run is complete (or a trip)
    station_rc = _stop(station)
    if logger is not None:
        time.sleep(0.2)
        _stop(logger)
    return {"sim_rc": sim.returncode, "station_rc": station_rc, "log": str(log),
            "station_err": (out / "station.err").read_text(encoding="utf-8")}


def _scenario_schedule_log(out: Path) -> dict[str, Any]:
    """lcm-logger, vfo-station --wait-start, `vfo schedule` and vfo-robot-sim --lockstep on one
    config (out/config.toml, the robot for out/duration.txt s): the LCM log of a Table 1 run."""
    cfg = str(out / "config.toml")
    log = out / "run.lcmlog"
    logger = _start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err", priority=True)
    station = _start([program("vfo-station"), "--config", cfg, "--url", URL_RX, "--wait-start", "-q"],
                     out / "station.err", priority=True)
    time.sleep(0.3)
    schedule = subprocess.Popen([program("vfo"), "schedule", cfg, "--url", URL_RX], stdout=subprocess.PIPE,
                                stderr=(out / "schedule.err").open("w"), text=True, preexec_fn=lambda: os.nice(-10))
    first = schedule.stdout.readline()  # "station started"
    # Real time (15.6 ms a frame): the switch for frame k, sent on the status of frame k − 1,
    # must reach the station before frame k; at 2x a loaded machine lost that race once in a while.
    sim = subprocess.run([program("vfo-robot-sim"), "--config", cfg, "--url", URL, "--lockstep", "--speed", "1",
                          "--duration", (out / "duration.txt").read_text().strip(), "-q"],
                         capture_output=True, text=True, timeout=60)
    schedule_out, _ = schedule.communicate(timeout=15)
    time.sleep(0.3)
    station_rc = _stop(station)
    time.sleep(0.2)
    _stop(logger)
    return {"log": str(log), "sim_rc": sim.returncode, "station_rc": station_rc, "schedule_rc": schedule.returncode,
            "schedule_out": first + schedule_out}


SCENARIOS = {"cmd_acks": _scenario_cmd_acks, "end_of_run": _scenario_end_of_run, "schedule_log": _scenario_schedule_log}


if __name__ == "__main__":
    name, out_dir = sys.argv[1], Path(sys.argv[2])
    netns.setup_loopback()
    result = SCENARIOS[name](out_dir)
    (out_dir / "result.json").write_text(json.dumps(result), encoding="utf-8")
