"""vfo-station and vfo-robot-sim as real processes on real LCM (UDP multicast on a private
network namespace's loopback; see lcm_netns.py). Needs root for ``unshare -n``: without it these
tests fail, they do not skip."""

from __future__ import annotations

import json
import re
import statistics
import sys
from pathlib import Path

import pytest

import vfo_lcm
from vfo_py import replay

sys.path.insert(0, str(Path(__file__).parent))
import lcm_netns  # noqa: E402

TIMEOUT = 0.1  # the station's default vision timeout [s]
FAULT_PERIOD = 1.0 / 20.0  # its default zero-command period in FAULT [s]


def _log_is_complete(result: dict) -> bool:
    """Did lcm-logger record every frame and command? UDP/LCM may lose messages on a loaded
    machine (LCM queues 30 messages per subscription, lcm-logger cannot raise it); that is a
    transport loss, not a replay error, and the run is repeated rather than compared."""
    import lcm

    frames = commands = 0
    for ev in lcm.EventLog(result["log"], "r"):
        frames += ev.channel == "VISION_POSE"
        commands += ev.channel == "MTV3_WHEEL_CMD"
    sim = result["sim_latency"]
    return frames == sim["frames"] + result["injected"] and commands >= sim["frames"]


@pytest.fixture(scope="module")
def loop_run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    for attempt in range(1, 4):
        out = tmp_path_factory.mktemp("loop")
        result = lcm_netns.run_scenario("loop", out)
        result["out"] = out
        result["attempts"] = attempt
        if _log_is_complete(result):
            break
        print(f"\nlcm-logger lost messages in attempt {attempt}; repeating the run")
    print(f"\nstation latency: {json.dumps(result['station_latency'])}\n"
          f"round-trip latency: {json.dumps(result['sim_latency'])}")
    return result


def test_closed_loop_converges_on_the_paper_circle(loop_run: dict) -> None:
    assert loop_run["sim_rc"] == 0, loop_run["sim_err"]
    assert loop_run["station_rc"] == 0
    r = replay.replay(log_path=loop_run["log"])
    t, e = r.status["t"], r.status["error_norm"]
    assert len(t) >= 1000  # 16 s at 64 Hz, every frame answered
    first = e[t < 0.2]
    last = e[t > t[-1] - 4.0]
    assert first.max() > 0.1  # started 14 cm off the reference
    assert statistics.fmean(last) < 0.03 and last.max() < 0.06
    # Lock-step: every frame got its command, none timed out on the robot.
    sim = loop_run["sim_latency"]
    assert sim["frames"] == 1024 and sim["commands"] >= 1024 and sim["command_timeouts"] == 0


def test_recorded_run_replays_bit_for_bit(loop_run: dict) -> None:
    r = replay.replay(log_path=loop_run["log"])
    print(r.summary())
    assert r.compared >= 1000
    assert r.max_abs_diff == 0.0 and r.mismatches == 0
    assert r.missing_in_replay == 0 and r.missing_in_log == 0
    assert r.exact


def test_malformed_and_foreign_vision_messages_are_counted_and_ignored(loop_run: dict) -> None:
    import lcm

    log = lcm.EventLog(loop_run["log"], "r")
    last = None
    for ev in log:
        if ev.channel == "VFO_STATUS":
            last = vfo_lcm.vfo_status_t.decode(ev.data)
    assert last is not None
    injected = loop_run["injected"]  # 6: empty, short, text, foreign type, truncated, NaN frame
    assert last.decode_errors == injected - 1 and last.frames_rejected == 1
    assert last.frames_accepted == 1024 and last.frames_received == 1024 + injected


def test_latency_over_1000_frames_is_small(loop_run: dict) -> None:
    st, rt = loop_run["station_latency"], loop_run["sim_latency"]
    assert st["count"] >= 1000 and rt["count"] >= 1000
    # Generous bounds (a loaded 2-core CI machine); the measured values are ~0.1 ms and ~0.3 ms.
    assert st["p99_s"] < 0.02  # receive → published inside the station
    assert rt["p99_s"] < 0.05  # frame published → its command received by the robot


def test_vision_loss_gives_zero_commands_fault_and_recovery(tmp_path: Path) -> None:
    res = lcm_netns.run_scenario("fault", tmp_path)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0
    frames, commands, statuses = res["frames"], res["commands"], res["statuses"]
    # The blackout: the largest gap between frames the station could see.
    gaps = [(b["t"] - a["t"], a, b) for a, b in zip(frames, frames[1:])]
    gap, before, after = max(gaps, key=lambda g: g[0])
    assert 0.4 < gap < 0.7
    wd = [c for c in commands if c["source"] == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_WATCHDOG
          and before["t"] < c["t"] < after["t"]]
    assert wd, "no zero command during the blackout"
    assert all(c["omega_left"] == 0.0 and c["omega_right"] == 0.0 for c in wd)
    assert wd[0]["t"] - before["t"] < TIMEOUT + 0.01  # at its deadline (measured 100.0–100.1 ms)
    # Published at a fixed rate while the fault lasts.
    periods = [b["t"] - a["t"] for a, b in zip(wd, wd[1:])]
    assert periods and abs(statistics.median(periods) - FAULT_PERIOD) < 0.01
    # The window ends 10 ms before the first frame after the blackout: the station's RUNNING status
    # answering that frame can reach the recorder a few µs before the frame itself does (two
    # sockets), which once made this window end on a RUNNING status.
    faults = [s for s in statuses if before["t"] + TIMEOUT + 0.02 < s["t"] < after["t"] - 0.01]
    assert faults and all(s["state"] == vfo_lcm.vfo_status_t.STATE_FAULT for s in faults)
    # Recovery: tracking commands again, RUNNING, one loop re-initialisation.
    later = [c for c in commands if c["t"] > after["t"] + 0.05 and c["frame_sequence"] >= 0]
    assert later and all(c["source"] == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_TRACKING for c in later)
    end = [s for s in statuses if s["t"] > after["t"] + 0.05 and s["state"] != vfo_lcm.vfo_status_t.STATE_IDLE]
    assert end and end[0]["state"] == vfo_lcm.vfo_status_t.STATE_RUNNING
    assert statuses[-1]["recoveries"] == 1 and statuses[-1]["watchdog_trips"] >= 1
    # Before the blackout no trip: the 0.4 s before the robot's first frame were WAITING, not FAULT.
    early = [s for s in statuses if s["t"] < before["t"]]
    assert early and all(s["watchdog_trips"] == 0 for s in early)
    assert all(s["state"] != vfo_lcm.vfo_status_t.STATE_FAULT for s in early)
    assert early[0]["state"] == vfo_lcm.vfo_status_t.STATE_WAITING
    # On stderr, when they happen: the trip, the return from it and the loop's re-initialisation,
    # one line each, then the summary on exit.
    err = res["station_err"].splitlines()
    trip = [ln for ln in err if "FAULT (trip 1)" in ln]
    assert len(trip) == 1 and "no valid frame within 0.100 s" in trip[0], res["station_err"]
    assert err.index(trip[0]) < min(i for i, ln in enumerate(err) if "recovered from FAULT" in ln)
    assert sum("loop re-initialised (recovery 1)" in ln for ln in err) == 1, res["station_err"]
    assert err[-1].startswith("[vfo-station] summary: frames "), res["station_err"]
    # Garbage injected during the run was counted, never answered.
    assert statuses[-1]["decode_errors"] == res["injected"] - 1
    assert statuses[-1]["frames_rejected"] == 1
    # SIGTERM: the last command is the stop command.
    assert commands[-1]["source"] == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_STOP
    assert commands[-1]["omega_left"] == 0.0 == commands[-1]["omega_right"]


def test_logplayer_into_a_live_station_reproduces_the_commands(loop_run: dict, tmp_path: Path) -> None:
    (tmp_path / "source.txt").write_text(loop_run["log"])
    res = lcm_netns.run_scenario("logplayer", tmp_path)
    assert res["player_rc"] == 0
    import lcm

    recorded = {}
    for ev in lcm.EventLog(loop_run["log"], "r"):
        if ev.channel == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(ev.data)
            if c.frame_sequence >= 0:
                recorded[f"{c.frame_sequence}:{c.utime}"] = [c.omega_left, c.omega_right]
    live = res["live"]
    assert len(live) >= 1000
    assert set(live) == set(recorded)
    assert max(max(abs(a - b) for a, b in zip(live[k], recorded[k])) for k in live) == 0.0


def test_station_and_lockstep_robot_give_the_numbers_of_vfo_run(tmp_path: Path) -> None:
    """The same start-up and the same numbers in every shell: over real LCM the station's
    commands equal those of the simulation (`vfo run`) on the same config and seed, bit for bit
    (frame times are whole microseconds, 1/64 s = 15625 us, so nothing is rounded)."""
    from vfo_py import experiment

    text = (
        "[experiment]\nseed = 4\nwarmup = 0.0\nduration = 8.0\ncompensation_on = [[0.0, 8.0]]\n"
        "initial_offset = [0.05, -0.05, 0.05]\n[ground]\npreset = \"C\"\n"
    )
    (tmp_path / "config.toml").write_text(text, encoding="utf-8")
    result = lcm_netns.run_scenario("same_as_run", tmp_path)
    assert result["sim_rc"] == 0 and result["station_rc"] == 0
    trace = experiment.run(config=tmp_path / "config.toml")
    assert len(trace.t) == 512
    commands = result["commands"]
    # The listener may lose a datagram on a loaded machine; the station answers every frame.
    assert len(commands) >= 500
    for seq, (left, right) in commands.items():
        k = int(seq)
        assert (left, right) == (trace.omega_left[k], trace.omega_right[k]), f"frame {k}"


def test_unpaced_lockstep_runs_faster_than_real_time_and_both_programs_report(tmp_path: Path) -> None:
    """README: `--lockstep` with `--speed 0` is unpaced. 16 s of the circle (1024 frames, each
    answered over LCM) take well under 16 s of wall time; the robot prints its status line at that
    speed too (a final one at the end), and the station prints a summary on exit."""
    res = lcm_netns.run_scenario("unpaced", tmp_path)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0, res
    assert res["wall"] < 8.0, res["wall"]  # real time would be 16 s; typically well under 2 s
    sim_lines = [ln for ln in res["sim_err"].splitlines() if ln.startswith("[vfo-robot-sim] t ")]
    assert sim_lines and "frames 1024" in sim_lines[-1], res["sim_err"]
    summary = [ln for ln in res["station_err"].splitlines() if ln.startswith("[vfo-station] summary:")]
    assert len(summary) == 1, res["station_err"]
    assert "frames 1024 (accepted 1024, dropped 0, rejected 0" in summary[0], summary[0]
    assert re.search(r"latency p50 [0-9.]+ ms, p99 [0-9.]+ ms over 1024 frames", summary[0]), summary[0]
    # The one trip is the end of the robot's run (no frame for 100 ms before SIGINT), printed when it
    # happened, one line, after the last frame; nothing was printed as FAULT before the first frame.
    trips = int(re.search(r"trips (\d+)", summary[0]).group(1))
    trip_lines = [ln for ln in res["station_err"].splitlines() if "FAULT (trip" in ln]
    assert trips <= 1 and len(trip_lines) == trips, res["station_err"]
    assert all("after frame 1023" in ln and "no valid frame within 0.100 s" in ln for ln in trip_lines)
