"""vfo replay and the station's wall-clock watchdog (issue 11): the zero commands a station sends
because frames stopped arriving depend on its wall clock, not on the logged frames; the replay
counts them apart ("watchdog (wall-clock) commands, not recomputable: N") and stays exact on every
frame's command, those after the blackout included."""

from __future__ import annotations

import math
from pathlib import Path

import lcm
import pytest

import vfo_lcm
from lcm_netns_ops import run_scenario
from vfo_py import _core, replay

PERIOD_US = 15625
CH = replay.DEFAULT_CHANNELS


def _write_log_with_trip(path: Path, *, n: int = 160, dark: range = range(60, 100), watchdog_commands: int = 7) -> None:
    """Frames of the circle answered by StationCore; no frames for `dark`, during which the
    station's watchdog trips (check_watchdog on a wall clock) and sends zero commands. They take
    command sequence numbers as in vfo-station (one counter for every command), so the later
    commands' numbers are shifted by as many (the replay compares set-points, not numbers)."""
    core = _core.StationCore.from_config()
    log = lcm.EventLog(str(path), "w", overwrite=True)
    t = 0

    def write(channel: str, data: bytes) -> None:
        nonlocal t
        t += 10
        log.write_event(t, channel, data)

    write(CH["status"], core.status_bytes())
    shift = 0
    last_sequence = -1
    for k in range(n):
        now = k * PERIOD_US * 1e-6
        if k in dark:
            if k == dark.start + 10:
                assert core.check_watchdog(now)
                write(CH["status"], core.status_bytes())
                for j in range(watchdog_commands):
                    cmd = vfo_lcm.mtv3_wheel_cmd_t()
                    cmd.utime, cmd.sequence, cmd.frame_sequence = 10**15 + k * PERIOD_US, last_sequence + 1 + j, -1
                    cmd.source = vfo_lcm.mtv3_wheel_cmd_t.SOURCE_WATCHDOG
                    write(CH["command"], cmd.encode())
                shift = watchdog_commands
            continue
        f = vfo_lcm.vision_pose_t()
        phi = 3.1 * k * PERIOD_US * 1e-6
        f.utime, f.sequence, f.valid, f.quality = 10**15 + k * PERIOD_US, k, 1, 1.0
        f.theta, f.x, f.y = phi + math.pi / 2, 0.28 * math.cos(phi), 0.28 * math.sin(phi)
        write(CH["vision"], f.encode())
        if core.handle_vision(f.encode(), now):
            cmd = vfo_lcm.mtv3_wheel_cmd_t.decode(core.command_bytes())
            cmd.sequence += shift
            last_sequence = cmd.sequence
            write(CH["command"], cmd.encode())
        write(CH["status"], core.status_bytes())
    log.close()


def test_replay_counts_watchdog_commands_apart(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "trip.lcmlog"
    _write_log_with_trip(path)
    r = replay.replay(log_path=path)
    assert r.watchdog_commands == 7 and r.watchdog_trips == 1, r.summary()
    # Every frame's command, the ones after the blackout (stale: the loop re-initialised) too.
    assert r.compared == 120 and r.mismatches == 0 and r.missing_in_replay == 0 and r.exact, r.summary()
    assert replay.main([str(path)]) == 0
    out = capsys.readouterr().out
    assert "watchdog (wall-clock) commands, not recomputable: 7" in out and "mismatches 0" in out, out
    clean = tmp_path / "clean.lcmlog"
    _write_log_with_trip(clean, dark=range(0))
    rc = replay.replay(log_path=clean)
    assert (rc.watchdog_commands, rc.watchdog_trips, rc.compared) == (0, 0, 160), rc.summary()


def test_replay_of_a_live_blackout(tmp_path: Path) -> None:
    res = run_scenario("blackout_log", tmp_path)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0, res
    r = replay.replay(log_path=res["log"])
    # Two trips: the blackout (0.6 s dark, watchdog 0.1 s) and the end of the robot's run (the
    # station runs on 0.3 s); zero commands at the fault rate (20 Hz) while in FAULT: ~10 + ~5.
    assert r.watchdog_trips == 2 and 10 <= r.watchdog_commands <= 40, r.summary()
    assert r.exact and r.compared >= 90 and r.mismatches == 0, r.summary()
    assert "watchdog (wall-clock) commands, not recomputable: " in r.summary()
