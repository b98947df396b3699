"""Scenario of test_vision_lcm.py, run inside a private network namespace (lcm_netns.run_scenario):
vfo-station, vfo-vision --source synthetic and vfo-robot-sim --camera synthetic as three processes
on real LCM. The robot publishes the true pose of each exposure on VISION_TRUTH; vfo-vision renders,
detects and publishes VISION_POSE; the station tracks the paper's circle on it unchanged."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).parent))
import lcm_netns  # noqa: E402
from lcm_netns import URL, URL_RX, Listener, _start, _stop, program  # noqa: E402

from vfo_py import netns  # noqa: E402


def _scenario_vision(out: Path) -> dict[str, Any]:
    station = _start([program("vfo-station"), "--url", URL_RX, "-q"], out / "station.err")
    vision = _start([program("vfo-vision"), "--url", URL_RX, "--source", "synthetic", "-q",
                     "--latency-report", str(out / "vision_latency.json")], out / "vision.err", priority=True)
    listener = Listener(["VISION_POSE", "VISION_TRUTH", "VFO_STATUS"])
    time.sleep(0.5)
    sim = subprocess.Popen([program("vfo-robot-sim"), "--url", URL, "--camera", "synthetic", "--lockstep",
                            "--speed", "1", "--duration", "6", "--initial-offset", "0", "-0.05", "0.05", "-q"],
                           stderr=subprocess.PIPE, text=True)
    listener.spin_until(sim, 60.0)
    listener.spin(0.3)
    sim_rc = sim.wait(timeout=5)
    vision_rc = _stop(vision)
    station_rc = _stop(station)
    import vfo_lcm

    truths: dict[int, list[float]] = {}
    poses: dict[int, list[float]] = {}
    errors: list[float] = []
    for _, channel, data in listener.events:
        if channel == "VISION_TRUTH":
            m = vfo_lcm.vision_pose_t.decode(data)
            truths[m.sequence] = [m.utime, m.theta, m.x, m.y]
        elif channel == "VISION_POSE":
            m = vfo_lcm.vision_pose_t.decode(data)
            poses[m.sequence] = [m.utime, m.theta, m.x, m.y, m.valid]
        elif channel == "VFO_STATUS":
            s = vfo_lcm.vfo_status_t.decode(data)
            if s.state == s.STATE_RUNNING and s.t > 3.0:
                errors.append(s.error_norm)
    return {"sim_rc": sim_rc, "vision_rc": vision_rc, "station_rc": station_rc, "sim_err": sim.stderr.read()[-2000:],
            "truths": truths, "poses": poses, "late_errors": errors,
            "vision_latency": json.loads((out / "vision_latency.json").read_text())}


SCENARIOS = {"vision": _scenario_vision}

if __name__ == "__main__":
    name, out_dir = sys.argv[1], Path(sys.argv[2])
    netns.setup_loopback()
    (out_dir / "result.json").write_text(json.dumps(SCENARIOS[name](out_dir)), encoding="utf-8")
