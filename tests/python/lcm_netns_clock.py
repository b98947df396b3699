"""Scenarios of the frame-clock tests, run like those of lcm_netns.py: ``run_scenario(name,
out_dir)`` re-executes this file under ``unshare -n`` (a private network namespace whose ``lo``
carries 224.0.0.0/4; URL ttl=0), so no packet leaves the host. Each scenario writes
``result.json`` into ``out_dir``.

``stray_*``: vfo-station and a lock-step vfo-robot-sim (4x real time, 8 s of the circle) while
this process, on seeing a genuine frame, publishes stray frames on the vision channel.
``pause``: a real-time robot stopped 1 s with SIGSTOP, then SIGCONT.
"""

from __future__ import annotations

import json
import random
import signal
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import lcm_netns  # noqa: E402
from lcm_netns import URL, URL_RX, _start, _stop, program  # noqa: E402
from vfo_py import netns  # noqa: E402

FRAME_US = 15625  # [us] the simulated camera's period
STRAY_AFTER = 192  # the frame after which the one stray frame is injected (t = 3 s)


def run_scenario(name: str, out_dir: Path, timeout: float = 90.0) -> dict[str, Any]:
    """Runs scenario ``name`` of this file in a fresh network namespace; returns its result.json."""
    return lcm_netns.run_scenario(name, out_dir, timeout, script=__file__)


def _errors_by_frame(statuses: list[bytes]) -> dict[int, float]:
    """‖e*‖ of each frame the station tracked (its last status naming the frame)."""
    import vfo_lcm

    errors: dict[int, float] = {}
    for data in statuses:
        s = vfo_lcm.vfo_status_t.decode(data)
        if s.frame_sequence >= 0 and s.state == vfo_lcm.vfo_status_t.STATE_RUNNING:
            errors[s.frame_sequence] = s.error_norm
    return errors


def _stray_run(out: Path, tag: str, inject, speed: int = 4) -> dict[str, Any]:
    """A lock-step run at `speed` x real time; `inject(lc, frame, data)` is called on every
    genuine frame."""
    import lcm
    import vfo_lcm

    station = _start([program("vfo-station"), "--url", URL_RX, "-q"], out / f"{tag}_station.err")
    lc = lcm.LCM(URL_RX)
    statuses: list[bytes] = []
    last: list[tuple[int, int]] = []
    injected = [0]

    def on_vision(_channel: str, data: bytes) -> None:
        try:
            f = vfo_lcm.vision_pose_t.decode(data)
        except Exception:  # noqa: BLE001  (our own garbage)
            return
        # Genuine: a later frame of the robot's clock (ours are copies of an older frame, altered).
        if last and not (f.sequence > last[-1][0]
                         and f.utime - last[-1][1] == (f.sequence - last[-1][0]) * FRAME_US):
            return
        last.append((f.sequence, f.utime))
        injected[0] += inject(lc, f, data)

    lc.subscribe("VISION_POSE", on_vision)
    lc.subscribe("VFO_STATUS", lambda _c, data: statuses.append(data))
    end = time.monotonic() + 0.5
    while time.monotonic() < end:
        lc.handle_timeout(10)
    # URL_RX: the station answers every message with a status, so the robot's socket buffer must
    # hold the flood's (a lost command stalls a lock-step robot for its lockstep wait).
    sim = _start([program("vfo-robot-sim"), "--url", URL_RX, "--lockstep", "--speed", str(speed), "--duration", "8",
                  "--initial-offset", "0", "-0.05", "0.05", "-q", "--latency-report",
                  str(out / f"{tag}_sim.json")], out / f"{tag}_sim.err")
    end = time.monotonic() + 30.0
    while sim.poll() is None and time.monotonic() < end:
        lc.handle_timeout(10)
    sim_rc = sim.wait(timeout=5)
    end = time.monotonic() + 0.2
    while time.monotonic() < end:
        lc.handle_timeout(10)
    station_rc = _stop(station)
    s = vfo_lcm.vfo_status_t.decode(statuses[-1]) if statuses else None
    return {"sim_rc": sim_rc, "station_rc": station_rc, "injected": injected[0], "frames": len(last),
            "errors": _errors_by_frame(statuses),
            "sim": json.loads((out / f"{tag}_sim.json").read_text(encoding="utf-8")),
            "utime_rejected": s.utime_rejected if s else -1, "clock_reanchors": s.clock_reanchors if s else -1,
            "frames_received": s.frames_received if s else -1, "frames_accepted": s.frames_accepted if s else -1,
            "watchdog_trips": s.watchdog_trips if s else -1}


def _one_stray(early_us: int, valid: bool):
    """A stray frame with the next frame number, `early_us` ahead of frame STRAY_AFTER."""
    def inject(lc: Any, f: Any, _data: bytes) -> int:
        if f.sequence != STRAY_AFTER:
            return 0
        f.utime += early_us
        f.sequence += 1
        f.valid = 1 if valid else 0
        lc.publish("VISION_POSE", f.encode())
        return 1
    return inject


def _random_payloads(total: int, seed: int = 19):
    """`total` messages spread over the run: copies of the genuine frames with 1 to 3 random bits
    flipped (after the type fingerprint), one in ten wholly random bytes. The share per frame
    follows the frames left (this busy listener misses some of the robot's)."""
    rng = random.Random(seed)
    sent = [0]

    def inject(lc: Any, f: Any, data: bytes) -> int:
        left = max(1, 480 - f.sequence)  # frames of the 512 left, with a margin
        n = -(-(total - sent[0]) // left) if sent[0] < total else 0
        for _ in range(n):
            if rng.random() < 0.1:
                payload = rng.randbytes(len(data))
            else:
                b = bytearray(data)
                for _ in range(rng.randint(1, 3)):
                    i = rng.randrange(8, len(b))
                    b[i] ^= 1 << rng.randrange(8)
                payload = bytes(b)
            lc.publish("VISION_POSE", payload)
        sent[0] += n
        return n
    return inject


def _scenario_stray(out: Path) -> dict[str, Any]:
    runs = {"clean": _stray_run(out, "clean", lambda *_: 0)}
    for early in (200_000, 500_000, 900_000):
        runs[f"early_{early}"] = _stray_run(out, f"early_{early}", _one_stray(early, True))
    runs["invalid_500000"] = _stray_run(out, "invalid", _one_stray(500_000, False))
    return runs


def _scenario_random(out: Path) -> dict[str, Any]:
    # 2x real time: this process must keep up with the frames while it sends the flood.
    return {"clean": _stray_run(out, "clean", lambda *_: 0, speed=2),
            "random": _stray_run(out, "random", _random_payloads(20480), speed=2)}


def _scenario_pause(out: Path) -> dict[str, Any]:
    """Real-time robot for 5 s, stopped 1 s (SIGSTOP) 2 s after its first frame, then resumed."""
    import lcm
    import vfo_lcm

    station = _start([program("vfo-station"), "--url", URL_RX], out / "station.err")
    lc = lcm.LCM(URL_RX)
    events: list[tuple[float, str, bytes]] = []
    for ch in ("VISION_POSE", "MTV3_WHEEL_CMD"):
        lc.subscribe(ch, lambda c, data: events.append((time.monotonic(), c, data)))

    def spin(seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            lc.handle_timeout(5)

    spin(0.4)
    sim = _start([program("vfo-robot-sim"), "--url", URL, "--duration", "5", "--initial-offset", "0", "-0.05",
                  "0.05", "-q"], out / "sim.err")
    spin(2.0)
    sim.send_signal(signal.SIGSTOP)
    stopped = time.monotonic()
    spin(1.0)
    sim.send_signal(signal.SIGCONT)
    resumed = time.monotonic()
    end = time.monotonic() + 15.0
    while sim.poll() is None and time.monotonic() < end:
        lc.handle_timeout(5)
    sim_rc = sim.wait(timeout=5)
    spin(0.2)
    station_rc = _stop(station)
    frames, commands = [], []
    for t, ch, data in events:
        if ch == "VISION_POSE":
            f = vfo_lcm.vision_pose_t.decode(data)
            frames.append({"t": t, "sequence": f.sequence, "utime": f.utime})
        else:
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            commands.append({"t": t, "source": c.source, "frame_sequence": c.frame_sequence})
    return {"sim_rc": sim_rc, "station_rc": station_rc, "stopped": stopped, "resumed": resumed,
            "frames": frames, "commands": commands,
            "station_err": (out / "station.err").read_text(encoding="utf-8")}


SCENARIOS = {"stray": _scenario_stray, "random": _scenario_random, "pause": _scenario_pause}


if __name__ == "__main__":
    name, out_dir = sys.argv[1], Path(sys.argv[2])
    netns.setup_loopback()
    result = SCENARIOS[name](out_dir)
    (out_dir / "result.json").write_text(json.dumps(result), encoding="utf-8")
