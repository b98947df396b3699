"""Helpers of the LCM integration tests: run vfo-station, vfo-robot-sim, lcm-logger and
lcm-logplayer as separate processes talking UDP multicast inside a private network namespace.

``run_scenario(name, out_dir)`` re-executes this file under ``unshare -n`` (root); inside, the
namespace's ``lo`` is brought up and 224.0.0.0/4 routed to it, so no packet can leave the host
(the URL also has ttl=0). The two-host scenarios (``netfault_*``) instead build the station and
robot namespaces of :func:`vfo_py.netns.two_hosts` inside it, joined through the impairment relay
(:mod:`vfo_py.netrelay`) or ``tc netem``. The scenario writes ``result.json`` into ``out_dir``. If
the namespace cannot be created the call raises: these tests must fail loudly, never skip.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from vfo_py import netns

URL = netns.URL_LOCAL
# Receivers ask for a 4 MB socket buffer: on a loaded CI machine a descheduled lcm-logger would
# otherwise lose datagrams (the default is ~200 kB, a fraction of a second of traffic).
URL_RX = URL + netns.RECV_BUF
PERIOD = 1.0 / 64.0


program = netns.program


def lcm_tool(name: str) -> str:
    """The lcm wheel's real binary (its PATH entry is a Python wrapper that does not forward
    signals to the binary it starts)."""
    import lcm

    real = Path(lcm.__file__).resolve().parent.parent / "bin" / name
    return str(real) if real.is_file() else program(name)


def run_scenario(name: str, out_dir: Path, timeout: float = 60.0, *, script: str | Path = __file__) -> dict[str, Any]:
    """Runs scenario ``name`` of `script` (this file, or another scenario file that uses its
    helpers) in a fresh network namespace; returns its result.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    proc = netns.run_private(script, [name, str(out_dir)], timeout=timeout)
    (out_dir / "helper.log").write_text(proc.stdout + proc.stderr, encoding="utf-8")
    if proc.returncode != 0:
        raise RuntimeError(f"scenario {name} failed (rc {proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return json.loads((out_dir / "result.json").read_text(encoding="utf-8"))


# ---------------------------------------------------------------- inside the namespace


def _start(args: list[str], log: Path, *, priority: bool = False) -> subprocess.Popen:
    """Starts a program; `priority` raises its scheduling priority (nice −10, root) so that a
    loaded machine does not deschedule it long enough for LCM's 30-message subscription queue
    (lcm-logger cannot change it) to overflow."""
    return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=log.open("w"),
                            preexec_fn=(lambda: os.nice(-10)) if priority else None)


def _stop(proc: subprocess.Popen, sig: int = signal.SIGINT, timeout: float = 5.0) -> int:
    if proc.poll() is None:
        proc.send_signal(sig)
    return proc.wait(timeout=timeout)


class Listener:
    """Records every message of the vfo channels with its monotonic receive time."""

    def __init__(self, channels: list[str]):
        import lcm

        self.lc = lcm.LCM(URL_RX)
        self.events: list[tuple[float, str, bytes]] = []
        for ch in channels:
            self.lc.subscribe(ch, self._on)

    def _on(self, channel: str, data: bytes) -> None:
        self.events.append((time.monotonic(), channel, data))

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.lc.handle_timeout(max(1, int(1e3 * min(0.01, end - time.monotonic()))))

    def spin_until(self, proc: subprocess.Popen, limit: float) -> None:
        end = time.monotonic() + limit
        while proc.poll() is None and time.monotonic() < end:
            self.lc.handle_timeout(10)


def _inject_bad_vision(lc: Any) -> int:
    """Publishes malformed and foreign messages on the vision channel; returns how many."""
    import vfo_lcm

    hb = vfo_lcm.heartbeat_t()
    hb.utime, hb.sequence = 1, 2
    nan = vfo_lcm.vision_pose_t()
    nan.utime, nan.sequence, nan.theta, nan.x, nan.y, nan.valid = 10**15, 0, math.nan, 0.0, 0.0, 1
    bad = [b"", b"\x00" * 3, b"garbage that is not an LCM message", hb.encode(), nan.encode()[:-3],
           nan.encode()]
    for data in bad:
        lc.publish("VISION_POSE", data)
    return len(bad)


def _scenario_loop(out: Path) -> dict[str, Any]:
    """Station + lock-step robot paced at 2x real time for 1024 frames (16 s of the circle, 8 s of
    wall time), recorded by lcm-logger;
    bad messages are injected on the vision channel before the robot starts."""
    import lcm

    log = out / "run.lcmlog"
    logger = _start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err",
                    priority=True)
    station = _start([program("vfo-station"), "--url", URL_RX, "--latency-report", str(out / "station_latency.json")],
                     out / "station.err")
    time.sleep(0.5)
    lc = lcm.LCM(URL)
    injected = _inject_bad_vision(lc)
    time.sleep(0.2)
    sim = subprocess.run([program("vfo-robot-sim"), "--url", URL, "--lockstep", "--speed", "2", "--duration", "16",
                          "--initial-offset", "0", "-0.1", "0.1", "-q",
                          "--latency-report", str(out / "sim_latency.json")],
                         capture_output=True, text=True, timeout=40)
    time.sleep(0.3)
    station_rc = _stop(station)
    time.sleep(0.2)
    _stop(logger)
    return {"log": str(log), "injected": injected, "sim_rc": sim.returncode, "sim_err": sim.stderr[-2000:],
            "station_rc": station_rc,
            "station_latency": json.loads((out / "station_latency.json").read_text()),
            "sim_latency": json.loads((out / "sim_latency.json").read_text())}


def _scenario_fault(out: Path) -> dict[str, Any]:
    """Real-time robot whose camera goes dark for 0.5 s at t = 1 s; bad vision messages are
    injected during the run. The listener records commands and statuses."""
    import vfo_lcm

    station = _start([program("vfo-station"), "--url", URL_RX], out / "station.err")  # not -q: its lines
    listener = Listener(["VISION_POSE", "MTV3_WHEEL_CMD", "VFO_STATUS"])
    listener.spin(0.4)
    sim = _start([program("vfo-robot-sim"), "--url", URL, "--duration", "2.5", "--blackout", "1.0:0.5",
                  "--initial-offset", "0", "-0.05", "0.05", "-q"], out / "sim.err")
    listener.spin(0.5)
    injected = _inject_bad_vision(listener.lc)
    listener.spin_until(sim, 10.0)
    listener.spin(0.2)
    sim_rc = sim.wait(timeout=5)
    # SIGTERM: the station must still send its stop command.
    station.send_signal(signal.SIGTERM)
    listener.spin(0.3)
    station_rc = station.wait(timeout=5)

    frames, commands, statuses = [], [], []
    for t, ch, data in listener.events:
        if ch == "VISION_POSE":
            try:
                f = vfo_lcm.vision_pose_t.decode(data)
            except Exception:  # noqa: BLE001  (the injected garbage)
                continue
            if math.isfinite(f.theta):
                frames.append({"t": t, "utime": f.utime, "sequence": f.sequence})
        elif ch == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            commands.append({"t": t, "source": c.source, "frame_sequence": c.frame_sequence,
                             "omega_left": c.omega_left, "omega_right": c.omega_right})
        elif ch == "VFO_STATUS":
            s = vfo_lcm.vfo_status_t.decode(data)
            statuses.append({"t": t, "state": s.state, "decode_errors": s.decode_errors,
                             "frames_rejected": s.frames_rejected, "recoveries": s.recoveries,
                             "watchdog_trips": s.watchdog_trips, "frames_received": s.frames_received})
    return {"injected": injected, "sim_rc": sim_rc, "station_rc": station_rc, "frames": frames,
            "commands": commands, "statuses": statuses,
            "station_err": (out / "station.err").read_text(encoding="utf-8")}


def _scenario_logplayer(out: Path) -> dict[str, Any]:
    """lcm-logplayer plays the vision frames and station commands of a recorded log (its path in
    out/source.txt) at 2x the recorded speed (4x real time) into a live station that answers on other channels."""
    import vfo_lcm

    source = (out / "source.txt").read_text().strip()
    station = _start([program("vfo-station"), "--url", URL_RX, "-q", "--command-channel", "LIVE_CMD",
                      "--status-channel", "LIVE_STATUS"], out / "station.err")
    listener = Listener(["LIVE_CMD"])
    listener.spin(0.4)
    player = _start([lcm_tool("lcm-logplayer"), "-s", "2", "-l", URL, "-e", "^(VISION_POSE|VFO_COMMAND)$", source],
                    out / "player.err")
    listener.spin_until(player, 20.0)
    listener.spin(0.3)
    _stop(station)
    live = {}
    for _, _, data in listener.events:
        c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
        if c.frame_sequence >= 0:
            live[f"{c.frame_sequence}:{c.utime}"] = [c.omega_left, c.omega_right]
    return {"player_rc": player.returncode, "live": live}


def _scenario_same_as_run(out: Path) -> dict[str, Any]:
    """vfo-station and vfo-robot-sim --lockstep on one config (out/config.toml, warm-up 0 and the
    compensator ON throughout, as a station runs); the listener keeps every wheel command."""
    import vfo_lcm

    cfg = str(out / "config.toml")
    station = _start([program("vfo-station"), "--config", cfg, "--url", URL_RX, "-q"], out / "station.err")
    listener = Listener(["MTV3_WHEEL_CMD"])
    listener.spin(0.4)
    sim = _start([program("vfo-robot-sim"), "--config", cfg, "--url", URL, "--lockstep", "--speed", "4",
                  "--duration", "8", "-q"], out / "sim.err")
    listener.spin_until(sim, 20.0)
    listener.spin(0.2)
    sim_rc = sim.wait(timeout=5)
    station_rc = _stop(station)
    commands = {}
    for _, _, data in listener.events:
        c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
        if c.frame_sequence >= 0:
            commands[str(c.frame_sequence)] = [c.omega_left, c.omega_right]
    return {"sim_rc": sim_rc, "station_rc": station_rc, "commands": commands}


def _scenario_tune_log(out: Path) -> dict[str, Any]:
    """vfo-station and vfo-robot-sim --lockstep on one config (out/config.toml) for 16 s of the
    circle (1024 frames) at 4x real time, recorded by lcm-logger: the LCM log that vfo tune reads."""
    cfg = str(out / "config.toml")
    log = out / "run.lcmlog"
    logger = _start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err", priority=True)
    station = _start([program("vfo-station"), "--config", cfg, "--url", URL_RX, "-q"], out / "station.err")
    time.sleep(0.5)
    sim = subprocess.run([program("vfo-robot-sim"), "--config", cfg, "--url", URL, "--lockstep", "--speed", "4",
                          "--duration", "16", "-q"], capture_output=True, text=True, timeout=30)
    time.sleep(0.3)
    station_rc = _stop(station)
    time.sleep(0.2)
    _stop(logger)
    return {"log": str(log), "sim_rc": sim.returncode, "sim_err": sim.stderr[-2000:], "station_rc": station_rc}


def _scenario_schedule(out: Path) -> dict[str, Any]:
    """vfo-station --wait-start, `vfo schedule` (START and the compensator switches in frame time)
    and vfo-robot-sim --lockstep on one config (out/config.toml), started once the station is
    RUNNING; the listener keeps every wheel command and status. A second `vfo view --save` records
    the run for Rerun (out/live.rrd)."""
    import vfo_lcm

    cfg = str(out / "config.toml")
    # The switch for frame k rides on the status of frame k-1 and must reach the station before
    # the robot's next frame: the three programs at raised priority (nice -10) and --speed 2
    # (7.8 ms a frame) keep a loaded CI machine from losing that race.
    station = _start([program("vfo-station"), "--config", cfg, "--url", URL_RX, "--wait-start", "-q"],
                     out / "station.err", priority=True)
    listener = Listener(["MTV3_WHEEL_CMD", "VFO_STATUS", "MTV3_WHEEL_STATE"])
    listener.spin(0.3)
    viewer = _start([program("vfo"), "view", "--url", URL_RX, "--save", str(out / "live.rrd"), "--duration", "30"],
                    out / "view.err")
    schedule = subprocess.Popen([program("vfo"), "schedule", cfg, "--url", URL_RX], stdout=subprocess.PIPE,
                                stderr=(out / "schedule.err").open("w"), text=True, preexec_fn=lambda: os.nice(-10))
    first = schedule.stdout.readline()  # "station started": START answered by a RUNNING status
    sim = _start([program("vfo-robot-sim"), "--config", cfg, "--url", URL, "--lockstep", "--speed", "2",
                  "--duration", str(float(out.joinpath("duration.txt").read_text())), "-q"], out / "sim.err",
                 priority=True)
    listener.spin_until(sim, 30.0)
    listener.spin(0.3)
    sim_rc = sim.wait(timeout=5)
    schedule_out, _ = schedule.communicate(timeout=15)
    station_rc = _stop(station)
    viewer_rc = _stop(viewer, timeout=15)
    commands, statuses, wheels = {}, {}, {}
    for _, ch, data in listener.events:
        if ch == "MTV3_WHEEL_STATE":
            w = vfo_lcm.mtv3_wheel_state_t.decode(data)
            wheels[str(w.sequence)] = [w.omega_left, w.omega_right]
        elif ch == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            if c.frame_sequence >= 0 and c.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_TRACKING:
                commands[str(c.frame_sequence)] = [c.omega_left, c.omega_right]
        else:
            s = vfo_lcm.vfo_status_t.decode(data)
            # The first status of a frame answers it; one after an operator command repeats it.
            if s.frame_sequence >= 0 and s.state == vfo_lcm.vfo_status_t.STATE_RUNNING \
                    and str(s.frame_sequence) not in statuses:
                statuses[str(s.frame_sequence)] = {"tau": s.tau, "error_norm": s.error_norm,
                                                   "compensation": s.compensation}
    return {"sim_rc": sim_rc, "station_rc": station_rc, "schedule_rc": schedule.returncode,
            "viewer_rc": viewer_rc, "schedule_out": first + schedule_out, "commands": commands,
            "statuses": statuses, "wheels": wheels}


def _scenario_station_runs(out: Path) -> dict[str, Any]:
    """Station runs recorded the usual way (out/kind.txt): ``logger_first``: lcm-logger, then a
    real-time vfo-robot-sim, then vfo-station 0.5 s later; ``restart``: the same with the station
    stopped after 1.2 s and a new one started 0.5 s later; ``two_runs``: station and lock-step
    robot, both stopped, then a new station and robot, all in one log."""
    kind = (out / "kind.txt").read_text().strip()
    log = out / "run.lcmlog"
    logger = _start([lcm_tool("lcm-logger"), "-q", "-l", URL_RX, "-f", str(log)], out / "logger.err",
                    priority=True)
    time.sleep(0.3)
    station_cmd = [program("vfo-station"), "--url", URL_RX, "-q"]
    rcs = []
    if kind == "two_runs":
        for k in range(2):
            station = _start(station_cmd, out / f"station{k}.err")
            time.sleep(0.4)
            sim = subprocess.run([program("vfo-robot-sim"), "--url", URL, "--lockstep", "--speed", "4",
                                  "--duration", "2", "--initial-offset", "0", "-0.05", "0.05", "-q"],
                                 capture_output=True, text=True, timeout=30)
            time.sleep(0.2)
            rcs += [sim.returncode, _stop(station)]
    else:
        sim = _start([program("vfo-robot-sim"), "--url", URL, "--duration", "3.5", "--initial-offset", "0",
                      "-0.05", "0.05", "-q"], out / "sim.err")
        time.sleep(0.5)
        station = _start(station_cmd, out / "station0.err")
        if kind == "restart":
            time.sleep(1.2)
            rcs.append(_stop(station))
            time.sleep(0.5)
            station = _start(station_cmd, out / "station1.err")
        rcs.append(sim.wait(timeout=15))
        time.sleep(0.2)
        rcs.append(_stop(station))
    time.sleep(0.3)
    _stop(logger)
    return {"log": str(log), "rcs": rcs}


def _scenario_unpaced(out: Path) -> dict[str, Any]:
    """vfo-station and vfo-robot-sim --lockstep --speed 0 for 16 s of the circle, neither quiet:
    the wall time of the robot's run and both programs' stderr (the station's after it exits)."""
    station = _start([program("vfo-station"), "--url", URL_RX], out / "station.err")
    time.sleep(0.4)
    t0 = time.monotonic()
    sim = subprocess.run([program("vfo-robot-sim"), "--url", URL_RX, "--lockstep", "--speed", "0",
                          "--duration", "16"], capture_output=True, text=True, timeout=60)
    wall = time.monotonic() - t0
    time.sleep(0.2)
    station_rc = _stop(station)
    return {"wall": wall, "sim_rc": sim.returncode, "sim_err": sim.stderr, "station_rc": station_rc,
            "station_err": (out / "station.err").read_text(encoding="utf-8")}


# ---------------------------------------------------------------- two hosts: network faults

URL_LINK = netns.URL_LINK + netns.RECV_BUF  # ttl=1: across one veth link


def _listen_main(channels: str, out_path: Path) -> None:
    """``--listen CHANNELS OUT``, run inside a station or robot namespace: records the decoded
    messages of the comma-separated channels with their monotonic receive time until SIGINT or
    SIGTERM, then writes them to OUT (JSON). CLOCK_MONOTONIC is shared by all namespaces."""
    import lcm
    import vfo_lcm

    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    events: dict[str, list[dict[str, Any]]] = {ch: [] for ch in channels.split(",")}

    def on(channel: str, data: bytes) -> None:
        t = time.monotonic()
        if channel == "VFO_STATUS":
            s = vfo_lcm.vfo_status_t.decode(data)
            events[channel].append({"t": t, "state": s.state, "error_norm": s.error_norm,
                                    "frame_sequence": s.frame_sequence, "tau": s.tau,
                                    "watchdog_trips": s.watchdog_trips, "frames_accepted": s.frames_accepted,
                                    "stale_frames": s.stale_frames, "sequence_gaps": s.sequence_gaps})
        elif channel == "MTV3_WHEEL_STATE":
            w = vfo_lcm.mtv3_wheel_state_t.decode(data)
            events[channel].append({"t": t, "omega": [w.omega_left, w.omega_right],
                                    "omega_cmd": [w.omega_left_cmd, w.omega_right_cmd],
                                    "watchdog_stopped": w.watchdog_stopped,
                                    "command_timeouts": w.command_timeouts})
        elif channel == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            events[channel].append({"t": t, "source": c.source, "frame_sequence": c.frame_sequence,
                                    "omega": [c.omega_left, c.omega_right]})

    lc = lcm.LCM(URL_LINK)
    for ch in events:
        lc.subscribe(ch, on)
    print("listening", file=sys.stderr, flush=True)
    interrupted = 0
    while not stop:
        try:
            lc.handle_timeout(10)
        except OSError:  # EINTR: the signal interrupted the wait (its handler runs next)
            interrupted += 1
            if interrupted > 100:
                raise
    out_path.write_text(json.dumps(events), encoding="utf-8")


def _raise_priority() -> None:
    """preexec_fn: nice −10 where allowed (root), so that a loaded machine does not deschedule
    the real-time programs and the relay (a delay no impairment asked for)."""
    try:
        os.nice(-10)
    except PermissionError:
        pass


def _wait_line(proc: subprocess.Popen, text: str, limit: float = 10.0) -> None:
    """Reads `proc`'s stderr until a line containing `text` (its ready signal)."""
    end = time.monotonic() + limit
    while time.monotonic() < end:
        line = proc.stderr.readline()
        if text in line:
            return
        if not line and proc.poll() is not None:
            break
    raise RuntimeError(f"{proc.args} did not report '{text}'")


def _scenario_netfault(out: Path) -> dict[str, Any]:
    """Station and real-time robot in two namespaces (vfo_py.netns.two_hosts), the link impaired
    by the userspace relay (params mode "relay") or by tc netem on both veth ends ("netem"):
    out/params.json gives delay, jitter [s], loss, seed, the robot's duration [s], config and an
    optional cut time [s after the robot starts]. Listeners on both sides record the station's
    statuses and the robot's wheel states and received commands."""
    params = json.loads((out / "params.json").read_text(encoding="utf-8"))
    netem_mode = params["mode"] == "netem"
    hosts = netns.two_hosts(direct=netem_mode)
    procs: list[subprocess.Popen] = []
    relay = None
    cut_time = None
    try:
        impairment = {k: params[k] for k in ("delay", "jitter", "loss")}
        if netem_mode:
            spec = netns.netem_args(**impairment)  # (netem's own `seed` needs iproute2 ≥ 6.5)
            netns.apply_netem(hosts.station, hosts.station_if, spec)
            netns.apply_netem(hosts.robot, hosts.robot_if, spec)
        else:
            relay = subprocess.Popen([sys.executable, "-m", "vfo_py.netrelay", "--a", hosts.wire_station_if,
                                      "--b", hosts.wire_robot_if, "--delay", str(params["delay"]),
                                      "--jitter", str(params["jitter"]), "--loss", str(params["loss"]),
                                      "--seed", str(params["seed"])],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     preexec_fn=_raise_priority)
            _wait_line(relay, "relay ready")
        listeners = []
        for ns, channels, name in ((hosts.station, "VFO_STATUS", "station"),
                                   (hosts.robot, "MTV3_WHEEL_STATE,MTV3_WHEEL_CMD", "robot")):
            p = ns.popen([sys.executable, __file__, "--listen", channels, str(out / f"{name}_events.json")],
                         stderr=subprocess.PIPE, text=True, preexec_fn=_raise_priority)
            procs.append(p)
            listeners.append(p)
            _wait_line(p, "listening")
        # ttl=1 crosses the veth link, but only between this test's own namespaces: --insecure.
        cfg = ["--config", params["config"]] if params.get("config") else []
        cfg.append("--insecure")
        station = hosts.station.popen([program("vfo-station"), *cfg, "--url", URL_LINK, "-q"],
                                      stderr=(out / "station.err").open("w"), preexec_fn=_raise_priority)
        procs.append(station)
        time.sleep(0.5)
        sim = hosts.robot.popen([program("vfo-robot-sim"), *cfg, "--url", URL_LINK, "--duration",
                                 str(params["duration"]), "-q"], stderr=(out / "sim.err").open("w"),
                                preexec_fn=_raise_priority)
        procs.append(sim)
        t_start = time.monotonic()
        if params.get("cut") is not None:
            time.sleep(max(0.0, t_start + params["cut"] - time.monotonic()))
            if netem_mode:
                netns.set_link(hosts.station, hosts.station_if, up=False)
                cut_time = time.monotonic()
            else:
                relay.send_signal(signal.SIGUSR1)
        sim_rc = sim.wait(timeout=params["duration"] + 30)
        time.sleep(0.3)
        station_rc = _stop(station)
        for p in listeners:
            _stop(p)
            err = p.stderr.read()
            if p.returncode != 0:
                raise RuntimeError(f"listener {p.args}: rc {p.returncode}: {err}")
        relay_counts = None
        if relay is not None:
            relay.send_signal(signal.SIGINT)
            stdout, _ = relay.communicate(timeout=10)
            relay_counts = json.loads(stdout.strip().splitlines()[-1])
            if relay_counts["cut_times"]:
                cut_time = relay_counts["cut_times"][0]
        return {"mode": params["mode"], "t_start": t_start, "cut_time": cut_time, "relay": relay_counts,
                "sim_rc": sim_rc, "station_rc": station_rc,
                "station": json.loads((out / "station_events.json").read_text(encoding="utf-8")),
                "robot": json.loads((out / "robot_events.json").read_text(encoding="utf-8")),
                "station_err": (out / "station.err").read_text(encoding="utf-8")[-2000:],
                "sim_err": (out / "sim.err").read_text(encoding="utf-8")[-2000:]}
    finally:
        for p in procs + ([relay] if relay is not None else []):
            if p.poll() is None:
                p.kill()
                p.wait(timeout=5)
        hosts.close()


def _scenario_netfault_path(out: Path) -> dict[str, Any]:
    """The relay alone: 2000 datagrams at 1 kHz from the station namespace to the robot one and
    500 back, impaired as out/params.json says; the counts each side saw and the relay's."""
    params = json.loads((out / "params.json").read_text(encoding="utf-8"))
    hosts = netns.two_hosts()
    try:
        relay = subprocess.Popen([sys.executable, "-m", "vfo_py.netrelay", "--a", "vs1", "--b", "vr1",
                                  "--delay", str(params["delay"]), "--jitter", str(params["jitter"]),
                                  "--loss", str(params["loss"]), "--reorder", str(params["reorder"]),
                                  "--seed", str(params["seed"])],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        _wait_line(relay, "relay ready")
        rx = [ns.popen([sys.executable, __file__, "--udp-recv", "2.0"], stdout=subprocess.PIPE, text=True)
              for ns in (hosts.robot, hosts.station)]
        time.sleep(0.3)
        tx = [hosts.station.popen([sys.executable, __file__, "--udp-send", "2000", "A"]),
              hosts.robot.popen([sys.executable, __file__, "--udp-send", "500", "B"])]
        for p in tx:
            p.wait(timeout=20)
        received = [json.loads(p.communicate(timeout=20)[0]) for p in rx]
        relay.send_signal(signal.SIGINT)
        counts = json.loads(relay.communicate(timeout=10)[0].strip().splitlines()[-1])
        return {"robot_side": received[0], "station_side": received[1], "relay": counts}
    finally:
        hosts.close()


def _udp_send(n: int, tag: str) -> None:
    """``--udp-send N TAG``: N datagrams "TAG <i>" to the LCM group at 1 kHz, TTL 1."""
    import socket

    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
    for i in range(n):
        s.sendto(f"{tag} {i}".encode(), (netns.GROUP, netns.PORT))
        time.sleep(0.001)


def _udp_recv(quiet: float) -> None:
    """``--udp-recv QUIET``: prints {tag: [sequence numbers in arrival order]} once nothing has
    arrived for QUIET seconds."""
    import socket
    import struct

    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind((netns.GROUP, netns.PORT))
    s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                 struct.pack("4s4s", socket.inet_aton(netns.GROUP), socket.inet_aton("0.0.0.0")))
    s.settimeout(quiet)
    seen: dict[str, list[int]] = {}
    try:
        while True:
            tag, i = s.recv(100).decode().split()
            seen.setdefault(tag, []).append(int(i))
    except socket.timeout:
        pass
    print(json.dumps(seen), flush=True)


SCENARIOS = {"netfault": _scenario_netfault, "netfault_path": _scenario_netfault_path, "unpaced": _scenario_unpaced, "station_runs": _scenario_station_runs, "schedule": _scenario_schedule, "tune_log": _scenario_tune_log, "same_as_run": _scenario_same_as_run, "loop": _scenario_loop, "fault": _scenario_fault, "logplayer": _scenario_logplayer}


if __name__ == "__main__":
    if sys.argv[1] == "--listen":
        _listen_main(sys.argv[2], Path(sys.argv[3]))
        sys.exit(0)
    if sys.argv[1] == "--udp-send":
        _udp_send(int(sys.argv[2]), sys.argv[3])
        sys.exit(0)
    if sys.argv[1] == "--udp-recv":
        _udp_recv(float(sys.argv[2]))
        sys.exit(0)
    name, out_dir = sys.argv[1], Path(sys.argv[2])
    netns.setup_loopback()
    result = SCENARIOS[name](out_dir)
    # Kernel UDP counters of the namespace (RcvbufErrors > 0: a receiver's socket buffer overflowed).
    lines = [ln.split() for ln in Path("/proc/net/snmp").read_text().splitlines() if ln.startswith("Udp:")]
    result["udp_counters"] = dict(zip(lines[0][1:], map(int, lines[1][1:])))
    (out_dir / "result.json").write_text(json.dumps(result), encoding="utf-8")
