"""vfo-station and vfo-robot-sim refuse bad command-line and TOML values before they open LCM
(malformed channels, an overflowing clock, the CLI values): exit code 2, one line on stderr naming the value,
nothing written. Every run uses memq:// (no network) and is stopped by a timeout if it starts."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from lcm_netns import program


def _run(name: str, args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([program(name), "--url", "memq://", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=20)


def _assert_refused(res: subprocess.CompletedProcess[str], *words: str) -> None:
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2, res.stderr
    assert len(lines) == 1, res.stderr
    assert res.stdout == ""
    for w in words:
        assert w in lines[0], lines[0]


@pytest.mark.parametrize(
    ("args", "words"),
    [
        # An invalid regex once segfaulted; a channel both published and subscribed self-loops.
        (["--vision-channel", "["], ["vision_channel", "not a valid LCM channel pattern"]),
        (["--station-command-channel", "(x"], ["station_command_channel"]),
        (["--status-channel", "VISION_POSE"], ["matches status_channel"]),
        (["--vision-channel", ".*"], ["matches command_channel"]),
        # The CLI values.
        (["--watchdog-timeout", "nan"], ["watchdog_timeout", "nan"]),
        (["--watchdog-timeout", "-5"], ["watchdog_timeout", "-5"]),
        (["--watchdog-timeout", "1e300"], ["watchdog_timeout"]),
        # An option that overrides a config key has that key's range ([0.02, 60] s).
        (["--watchdog-timeout", "1e-12"], ["lcm.watchdog_timeout", "1e-12", "[0.02, 60.0]"]),
        (["--watchdog-timeout", "3600"], ["lcm.watchdog_timeout", "3600", "[0.02, 60.0]"]),
        (["--vision-channel", ""], ["--vision-channel", "must not be empty"]),
        (["--status-channel", ""], ["--status-channel", "must not be empty"]),
        (["--url", ""], ["--url", "must not be empty"]),
        (["--key-file", ""], ["--key-file", "must not be empty"]),
        (["--config", "/dev/zero"], ["/dev/zero", "larger than 1048576 bytes"]),
        (["--fault-rate", "1e12"], ["fault_rate", "[0.1, 1000]"]),
        (["--latency-report", "no-such-dir/report.json"], ["latency_report", "cannot write"]),
        (["--no-such-option"], ["--no-such-option"]),
    ],
)
def test_station_refuses_bad_values(tmp_path: Path, args: list[str], words: list[str]) -> None:
    _assert_refused(_run("vfo-station", args, tmp_path), *words)
    assert list(tmp_path.iterdir()) == []


def test_station_refuses_bad_channel_and_guard_in_the_toml(tmp_path: Path) -> None:
    cfg = tmp_path / "bad.toml"
    cfg.write_text('[lcm]\nvision_channel = "["\n', encoding="utf-8")
    _assert_refused(_run("vfo-station", ["--config", str(cfg)], tmp_path), "vision_channel")
    cfg.write_text("[station]\nresync_frames = 1\n", encoding="utf-8")
    _assert_refused(_run("vfo-station", ["--config", str(cfg)], tmp_path), "station.resync_frames", "1 is outside the plausible range [2.0, 1000.0]")
    assert [p.name for p in tmp_path.iterdir()] == ["bad.toml"]


@pytest.mark.parametrize(
    ("args", "toml", "words"),
    [
        # The utime once overflowed; dt = 1e-12 spun at 100 % and ignored SIGINT.
        (["--start-utime", "9223372036854775807"], None, ["RobotSimParams.start_utime"]),
        ([], "[robot]\ndt = 1e-12\n", ["Mtv3Params.dt", "[1e-05, 0.001]"]),
        (["--command-channel", ".*"], None, ["matches vision_channel"]),
        (["--command-channel", "["], None, ["command_channel", "not a valid LCM channel pattern"]),
        (["--speed", "1e-300"], None, ["--speed"]),
        (["--speed", "1e300"], None, ["--speed", "got 1e+300"]),
        # A negative seed or start utime used to mean "the default" without a word.
        (["--seed", "-5"], None, ["--seed", "-5"]),
        (["--start-utime", "-5"], None, ["--start-utime", "-5"]),
        (["--initial-offset", "nan", "nan", "nan"], None, ["initial_offset[0]", "finite", "nan"]),
        (["--initial-offset", "0", "1e308", "0"], None,
         ["--initial-offset", "experiment.initial_offset[1]", "[-100.0, 100.0]"]),
        (["--vision-channel", ""], None, ["--vision-channel", "must not be empty"]),
        (["--wheel-state-channel", ""], None, ["--wheel-state-channel", "must not be empty"]),
        (["--config", "/dev/zero"], None, ["/dev/zero", "larger than 1048576 bytes"]),
        (["--blackout", "a:b"], None, ["--blackout", "START:DURATION", "a:b"]),
        (["--duration", "1e300"], None, ["RobotSimParams.duration"]),
        (["--latency-report", "no-such-dir/rt.json"], None, ["latency_report", "cannot write"]),
    ],
)
def test_robot_sim_refuses_bad_values(tmp_path: Path, args: list[str], toml: str | None,
                                      words: list[str]) -> None:
    if toml is not None:
        (tmp_path / "bad.toml").write_text(toml, encoding="utf-8")
        args = [*args, "--config", str(tmp_path / "bad.toml")]
    _assert_refused(_run("vfo-robot-sim", args, tmp_path), *words)
    assert [p.name for p in tmp_path.iterdir()] == (["bad.toml"] if toml is not None else [])


@pytest.mark.parametrize("name", ["vfo-station", "vfo-robot-sim"])
def test_programs_refuse_unauthenticated_traffic_off_the_host_unless_told(tmp_path: Path, name: str) -> None:
    # memq:// with a ttl: the rule reads the URL's ttl; were it not refused, nothing would leave
    # the process (a udpm URL of ttl 1 would reach the host's network).
    url = "memq://?ttl=1"
    res = subprocess.run([program(name), "--url", url, "-q"], cwd=tmp_path, capture_output=True, text=True,
                         timeout=20)
    _assert_refused(res, "ttl=1", "leaves the host", "--key-file", "--insecure")
    # --insecure lets it through to the next check.
    listened = "--vision-channel" if name == "vfo-station" else "--command-channel"
    res = subprocess.run([program(name), "--url", url, "--insecure", listened, "[", "-q"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=20)
    _assert_refused(res, listened[2:].replace("-", "_"), "not a valid LCM channel pattern")


@pytest.mark.parametrize("name", ["vfo-station", "vfo-robot-sim"])
def test_programs_refuse_a_key_file_that_others_may_read(tmp_path: Path, name: str) -> None:
    key = tmp_path / "run.key"
    key.write_bytes(bytes(range(32)))
    key.chmod(0o644)
    _assert_refused(_run(name, ["--key-file", str(key)], tmp_path), str(key), "mode 0644", "chmod 600")
