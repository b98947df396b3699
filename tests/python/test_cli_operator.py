"""The vfo program as an operator uses it: --version, help on every option, one-line errors
with exit status 2, sub-commands parsed by their own module (--help, options in any order),
--rerun recordings."""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

from vfo_py import __version__, cli


def _vfo(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "vfo_py", *args], capture_output=True, text=True, timeout=120)


def test_version() -> None:
    res = _vfo("--version")
    assert res.returncode == 0 and res.stdout.strip() == f"vfo {__version__}"


def test_every_option_has_help() -> None:
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    missing = [f"{name} {a.dest}" for name, p in sub.choices.items() for a in p._actions
               if not isinstance(a, argparse._HelpAction) and not a.help]
    assert not missing
    assert {"view", "cmd", "schedule", "replay", "sweep"} <= set(sub.choices)


@pytest.mark.parametrize("args, message", [
    (("run", "nope.toml"), "vfo: error: no config file at nope.toml"),
    (("plot", "nope.npz"), "vfo: error: no trace file at nope.npz"),
    (("schedule", "nope.toml"), "vfo: error: no config file at nope.toml"),
])
def test_missing_file_is_one_line_and_exit_2(args, message) -> None:
    res = _vfo(*args)
    assert res.returncode == 2
    assert res.stderr.strip() == message and "Traceback" not in res.stderr


@pytest.mark.parametrize("command, expected", [("sweep", "usage: vfo sweep"), ("replay", "usage: vfo replay")])
def test_delegated_help(command, expected, capsys) -> None:
    with pytest.raises(SystemExit) as exc:
        cli.main([command, "--help"])
    assert exc.value.code == 0 and capsys.readouterr().out.startswith(expected)


def test_replay_options_before_the_log(tmp_path: Path, capsys) -> None:
    """Options in any order: before the positional argument (a REMAINDER parser refused these)."""
    assert cli.main(["replay", "--ground", "B", "--config", "nope.toml", str(tmp_path / "none.lcmlog")]) == 2
    assert "no LCM log at" in capsys.readouterr().err


def test_run_writes_a_rerun_recording(tmp_path: Path) -> None:
    import rerun as rr

    cfg = tmp_path / "short.toml"
    cfg.write_text("[experiment]\nwarmup = 0.0\nduration = 0.5\ncompensation_on = [[0.25, 0.5]]\n", encoding="utf-8")
    rrd = tmp_path / "run.rrd"
    assert cli.main(["run", str(cfg), "--out", str(tmp_path / "out"), "--no-plots", "--rerun", str(rrd)]) == 0
    entities = {c.entity_path for c in rr.chunk.RrdReader(rrd).stream().to_chunks()}
    assert {"/error/e_norm", "/control/u1", "/path/robot"} <= entities
    header = (tmp_path / "out" / "trace.csv").read_text().splitlines()[0]
    assert header.startswith("t [s],q_theta [rad],q_x [m]")


@pytest.mark.parametrize("program", ["vfo-station", "vfo-robot-sim"])
def test_programs_print_their_version(program) -> None:
    sys.path.insert(0, str(Path(__file__).parent))
    import lcm_netns

    res = subprocess.run([lcm_netns.program(program), "--version"], capture_output=True, text=True, timeout=30)
    assert res.returncode == 0 and res.stdout.strip() == f"{program} {__version__}"


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--ground", "D"], "invalid choice: 'D'"),  # argparse's error: usage and one error line
        (["--config", "BAD"], "VfoParams.k1 must be finite and > 0, got -1"),
    ],
)
def test_paper_with_a_bad_ground_or_config_draws_nothing_and_writes_nothing(tmp_path: Path, args, words) -> None:
    # `vfo paper --ground D` once drew half a progress bar before the error and left an
    # empty output directory.
    (tmp_path / "bad.toml").write_text("[controller]\nk1 = -1\n", encoding="utf-8")
    args = [str(tmp_path / "bad.toml") if a == "BAD" else a for a in args]
    proc = _vfo("paper", *args, "--out", str(tmp_path / "out"))
    assert proc.returncode == 2, proc.stderr
    assert words in proc.stderr and "simulating" not in proc.stderr + proc.stdout, proc.stderr
    assert proc.stderr.strip().splitlines()[-1].startswith("vfo")
    assert not (tmp_path / "out").exists()
