"""Real-time mode of vfo-station: --realtime locks memory, runs SCHED_FIFO at
--rt-priority and pins to --cpu, and tracks; a process that may not do so prints one line per
refused step and tracks all the same. Bad values are refused before anything starts."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from lcm_netns import program
from lcm_netns_ops import run_scenario

FRAMES = 256  # 4 s of the circle at 64 Hz


@pytest.fixture(scope="module")
def realtime(tmp_path_factory: pytest.TempPathFactory) -> dict:
    assert os.geteuid() == 0, "the real-time tests compare a privileged with an unprivileged station: run as root"
    return run_scenario("realtime", tmp_path_factory.mktemp("realtime"))


def test_realtime_as_root_is_fifo_pinned_locked_and_tracks(realtime: dict) -> None:
    r = realtime["root"]
    assert r["sim_rc"] == 0 and r["station_rc"] == 0, r
    assert r["tracking_frames"] >= FRAMES - 2, r["tracking_frames"]
    threads = r["state"]["threads"]
    assert len(threads) >= 1
    for t in threads.values():  # LCM's threads too
        assert (t["policy"], t["priority"], t["cpus"]) == (os.SCHED_FIFO, 42, [0]), threads
    assert r["state"]["vm_lck_kb"] > 1000, r["state"]
    lines = r["station_err"].strip().splitlines()
    assert "[vfo-station] real-time: memory locked, SCHED_FIFO 42, pinned to CPU 0" in lines, lines
    assert not any("failed" in ln or "not set" in ln for ln in lines), lines


def test_realtime_unprivileged_says_why_and_tracks(realtime: dict) -> None:
    r = realtime["nobody"]
    assert r["sim_rc"] == 0 and r["station_rc"] == 0, r
    assert r["tracking_frames"] >= FRAMES - 2, r["tracking_frames"]
    for t in r["state"]["threads"].values():
        assert t["policy"] == os.SCHED_OTHER, r["state"]
    assert r["state"]["vm_lck_kb"] == 0, r["state"]
    lines = [ln for ln in r["station_err"].splitlines() if "real-time" in ln]
    assert len(lines) == 3, lines  # one per refused step, then what holds
    assert "mlockall(MCL_CURRENT|MCL_FUTURE) failed" in lines[0] and "RLIMIT_MEMLOCK 64 KiB" in lines[0], lines
    assert "SCHED_FIFO priority 42 not set: Operation not permitted" in lines[1] and "CAP_SYS_NICE" in lines[1], lines
    assert lines[2] == "[vfo-station] real-time: nothing applied", lines


@pytest.mark.parametrize(("name", "args", "word"), [
    ("vfo-station", ["--realtime", "--rt-priority", "0"], "--rt-priority"),
    ("vfo-station", ["--realtime", "--rt-priority", "100"], "--rt-priority"),
    ("vfo-station", ["--rt-priority", "10"], "--realtime"),
    ("vfo-station", ["--cpu", "1"], "--realtime"),
    ("vfo-robot-sim", ["--realtime", "--cpu", "-1"], "--cpu"),
])
def test_realtime_bad_values_refused(tmp_path: Path, name: str, args: list[str], word: str) -> None:
    res = subprocess.run([program(name), "--url", "memq://", *args], cwd=tmp_path, capture_output=True, text=True,
                         timeout=20)
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2 and len(lines) == 1 and word in lines[0], res.stderr
    assert "real-time" not in res.stderr


def test_realtime_in_help() -> None:
    for name in ("vfo-station", "vfo-robot-sim"):
        out = subprocess.run([program(name), "--help"], capture_output=True, text=True, timeout=20).stdout
        assert "--realtime" in out and "--rt-priority" in out and "--cpu" in out, out
