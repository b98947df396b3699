"""vfo replay and the station's wall-clock watchdog: the zero commands a station sends
because frames stopped arriving depend on its wall clock, not on the logged frames; the replay
counts them apart ("watchdog (wall-clock) commands, not recomputable: N") and stays exact on every
frame's command, those after the blackout included."""

from __future__ import annotations

from pathlib import Path

import pytest

from lcm_netns_ops import run_scenario
from station_logs import write_station_log
from vfo_py import replay


def _write_log_with_trip(path: Path, *, n: int = 160, dark: range = range(60, 100), watchdog_commands: int = 7) -> None:
    """Frames of the circle answered by StationCore on a clock; no frames for `dark`, during which
    the station's watchdog trips and sends `watchdog_commands` zero commands."""
    write_station_log(path, n=n, dark=dark, watchdog_commands=watchdog_commands, clock=True)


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
