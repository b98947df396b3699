"""vfo-station keeps what the skid memory learned (``[learning] save_file``), in a private network
namespace: a station with learning on runs a short lock-step schedule with vfo-robot-sim and saves
its map at the run's end; ``vfo replay`` of the log reproduces the commands and writes the
identical map into its --out folder, leaving the station's file untouched; a second station
started from that map begins with a non-empty memory and saves again when its run ends in a
FAULT. Also the simulation shell: ``vfo run`` honours save_file and never replaces another file."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

import vfo_lcm
from vfo_py import _core, cli, experiment, replay

sys.path.insert(0, str(Path(__file__).resolve().parent))

import station_netns  # noqa: E402

# 3 s of the paper's circle (≈ 1.5 laps at 0.93 m/s on r = 0.3 m), the compensator ON throughout,
# on C (friction patches): the memory learns from the first lap on.
BASE = ("[experiment]\nseed = 3\nwarmup = 0.0\nduration = 3.0\ncompensation_on = [[0.0, 3.0]]\n"
        "initial_offset = [0.0, -0.03, 0.03]\n[ground]\npreset = \"C\"\n[learning]\nenabled = true\n")


def _station_run(out: Path, config: str, duration: str) -> dict:
    out.mkdir(parents=True)
    (out / "config.toml").write_text(config, encoding="utf-8")
    (out / "duration.txt").write_text(duration, encoding="utf-8")
    (out / "log.txt").write_text("record", encoding="utf-8")
    res = station_netns.run_scenario("end_of_run", out)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0, res["station_err"]
    return res


def _memory(path: Path) -> _core.SkidMemory:
    return _core.SkidMemory(_core.LearningParams(enabled=True, map_file=str(path)), 0.0, 0.0)


def _statuses(log: Path) -> list:
    events, _ = replay._read_events(log)
    return [vfo_lcm.vfo_status_t.decode(d) for c, d in events if c == "VFO_STATUS"]


def test_the_station_saves_its_map_the_replay_rebuilds_it_and_a_second_run_starts_from_it(tmp_path: Path) -> None:
    robot = tmp_path / "robot"
    robot.mkdir()
    saved = robot / "skid_map.txt"
    # Run 1: empty memory; the vision ends with the run (3 s): "run complete", the map saved.
    res = _station_run(tmp_path / "run1", BASE + f'save_file = "{saved}"\n', "3")
    err = res["station_err"]
    assert "run complete after frame 191" in err, err
    assert err.count("skid map saved to") == 1, err  # the SIGINT after it: nothing tracked since
    text = saved.read_bytes()
    first = _memory(saved)
    weights = first.arrays()["weight"]
    assert (weights > 0).sum() > 100, (weights > 0).sum()  # learned along 1.5 laps of path
    assert os.listdir(robot) == ["skid_map.txt"]  # no temporary left
    last = _statuses(Path(res["log"]))[-1]
    assert (last.map_saves, last.map_save_failures, last.map_hash) == (1, 0, 0)
    # Over LCM the station's loop is vfo run's bit for bit: the simulation of the same config learns
    # the same map, byte for byte.
    sim_map = tmp_path / "sim_map.txt"
    experiment.run(config=tmp_path / "run1" / "config.toml", overrides={"learning.save_file": str(sim_map)})
    assert sim_map.read_bytes() == text

    # The replay: the same commands, the same map in its --out, the robot's file untouched.
    stamp = saved.stat().st_mtime_ns
    out = tmp_path / "replay1"
    assert replay.main([res["log"], "--out", str(out)]) == 0
    assert (out / "skid_map.txt").read_bytes() == text
    assert saved.read_bytes() == text and saved.stat().st_mtime_ns == stamp
    assert os.listdir(robot) == ["skid_map.txt"]

    # Run 2 from that map, into the same file; the robot stops after 2 s of the 3 s run: a FAULT,
    # and what was learned until then is saved (learning starts learning.settle after the switch
    # ON and a Q-window later).
    start = tmp_path / "start_map.txt"
    shutil.copyfile(saved, start)
    res2 = _station_run(tmp_path / "run2", BASE + f'map_file = "{saved}"\nsave_file = "{saved}"\n', "2")
    err2 = res2["station_err"]
    assert "FAULT (trip 1)" in err2 and err2.count("skid map saved to") == 1, err2
    statuses = _statuses(Path(res2["log"]))
    on = [s for s in statuses if s.state == vfo_lcm.vfo_status_t.STATE_RUNNING and s.compensation == 1]
    assert len(on) > 50
    assert on[0].memory_confidence > 0.0, [s.memory_confidence for s in on[:5]]
    assert on[0].map_hash == _core.memory_hash(first) != 0
    assert statuses[-1].map_saves == 1
    assert saved.read_bytes() != text  # the second run's map replaced the first
    second = _memory(saved).arrays()["weight"]
    assert second.sum() > weights.sum() * 0.5  # it kept the first run's places (forgetting is slow)

    # Replaying run 2 now: map_file has changed since (the station rewrote it): named, not exact.
    r = replay.replay(log_path=res2["log"])
    assert r.mismatches == 0 or not r.map_matches
    assert not r.map_matches and not r.exact
    assert "NOT the map the station started from" in r.summary()
    # With the starting map under another name it is exact, and its map is the one the station saved.
    cfg = tmp_path / "replay2.toml"
    logged = replay.log_config(log_path=res2["log"])
    cfg.write_text(logged.replace(f'map_file = "{saved}"', f'map_file = "{start}"'), encoding="utf-8")
    out2 = tmp_path / "replay2"
    assert replay.main([res2["log"], "--config", str(cfg), "--out", str(out2)]) == 0
    assert (out2 / "skid_map.txt").read_bytes() == saved.read_bytes()


def test_vfo_run_honours_save_file_and_never_replaces_another_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    saved = tmp_path / "sim_map.txt"
    config = tmp_path / "c.toml"
    config.write_text(BASE.replace("duration = 3.0", "duration = 2.0") + f'save_file = "{saved}"\n', encoding="utf-8")
    assert cli.main(["run", str(config), "--out", str(tmp_path / "a"), "--no-plots"]) == 0
    text = saved.read_bytes()
    assert (_memory(saved).arrays()["weight"] > 0).sum() > 50
    # Again: save_file exists and is not the run's map_file: refused before the run, one line.
    assert cli.main(["run", str(config), "--out", str(tmp_path / "b"), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "learning.save_file" in err and "--force" in err and err.count("\n") == 1, err
    assert saved.read_bytes() == text and not (tmp_path / "b").exists()
    # A save_file that is its map_file continues the map: allowed. --force replaces another file.
    config.write_text(config.read_text() + f'map_file = "{saved}"\n', encoding="utf-8")
    assert cli.main(["run", str(config), "--out", str(tmp_path / "c"), "--no-plots"]) == 0
    assert saved.read_bytes() != text
    # A folder that does not exist: refused before the run, naming the key.
    config.write_text(BASE + f'save_file = "{tmp_path / "nowhere" / "m.txt"}"\n', encoding="utf-8")
    assert cli.main(["run", str(config), "--out", str(tmp_path / "d"), "--no-plots"]) == 2
    assert "LearningParams.save_file" in capsys.readouterr().err
