"""Every snippet and command of README.md is run, here or by a named test.

README.md is read when the test runs (tests/python/readme_blocks.py), never a copy: each ```python
block is executed, in order in one namespace, in a temporary folder; each command of a shell
block is either run here, as written, in that folder (RUN: the quick `vfo` commands, with `vfo` as
`python -m vfo_py` and the C++ programs from VFO_BIN_DIR or PATH), or listed in MAPPED with the
test that exercises it (LCM programs, hour-long jobs, commands that need a display, a cluster or
a network namespace). A README command that is neither fails the test, and so does a MAPPED entry
whose test does not exist or whose command the README no longer has.
"""

from __future__ import annotations

import ast
import contextlib
import io
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path

import pytest
from readme_blocks import python_blocks, shell_commands

ROOT = Path(__file__).resolve().parents[2]
TESTS = ROOT / "tests" / "python"

#: `vfo` subcommands quick enough to run as the README writes them (seconds each).
RUN_SUBCOMMANDS = {"run", "paper", "plot", "config", "keygen", "vision"}

#: README command → the tests (path::function) that run it or what it does. A command is matched
#: after shlex normalisation (quotes and spacing as shlex.join writes them).
MAPPED: dict[str, tuple[str, ...]] = {
    "make demo": ("test_paper.py::test_two_grounds_give_a_folder_each_one_report_and_the_runs_of_experiment_run",
                  "test_report.py::test_report_has_the_theory_check_and_the_differences_from_the_paper",
                  "test_compare.py::test_a_small_comparison_writes_tables_and_figures_and_compensation_helps"),
    # `make test` is the run this test is part of.
    "make test": ("test_readme.py::test_every_readme_command_is_run_here_or_by_a_named_test",),
    "vfo compare --seeds 1 2 3 --out results/compare":
        ("test_compare.py::test_a_small_comparison_writes_tables_and_figures_and_compensation_helps",),
    "vfo-station --config configs/paper.toml":
        ("test_lcm_integration.py::test_closed_loop_converges_on_the_paper_circle",),
    "vfo-robot-sim --config configs/paper.toml --initial-offset 0 -0.1 0.1":
        ("test_lcm_integration.py::test_closed_loop_converges_on_the_paper_circle",),
    "lcm-logger -f run.lcmlog": ("test_lcm_integration.py::test_recorded_run_replays_bit_for_bit",),
    "vfo replay run.lcmlog --out results/replay":
        ("test_replay_config.py::test_the_replay_of_a_logged_table1_run_gives_the_products_of_vfo_run",
         "test_lcm_integration.py::test_recorded_run_replays_bit_for_bit",
         "test_replay.py::test_replay_writes_the_experiment_figures_and_table"),
    "vfo-station --config robot.toml":
        ("test_station_map.py::test_the_station_saves_its_map_the_replay_rebuilds_it_and_a_second_run_starts_from_it",),
    "vfo replay run.lcmlog --config my.toml":
        ("test_replay_config.py::test_a_config_file_that_differs_is_named_key_by_key_and_exits_1",),
    "lcm-logplayer -e '^(VISION_POSE|VFO_COMMAND)$' run.lcmlog":
        ("test_lcm_integration.py::test_logplayer_into_a_live_station_reproduces_the_commands",),
    "vfo cmd start": ("test_station_command.py::test_table1_over_lcm_gives_the_numbers_of_vfo_run",
                      "test_station_command.py::test_vfo_cmd_exits_0_on_accepted_1_on_refused_3_without_an_answer"),
    "vfo-station --config configs/paper.toml --wait-start":
        ("test_station_command.py::test_table1_over_lcm_gives_the_numbers_of_vfo_run",),
    "vfo schedule configs/paper.toml": ("test_station_command.py::test_table1_over_lcm_gives_the_numbers_of_vfo_run",),
    "vfo view": ("test_view.py::test_live_logger_logs_the_station_messages",),
    "vfo-robot-sim --config configs/paper.toml --lockstep --speed 4 --duration 90":
        ("test_station_command.py::test_table1_over_lcm_gives_the_numbers_of_vfo_run",),
    "vfo run configs/paper.toml --rerun run.rrd": ("test_cli_operator.py::test_run_writes_a_rerun_recording",),
    "vfo-station --config configs/paper.toml --key-file vfo.key":
        ("test_lcm_auth.py::test_authenticated_run_under_attack_gives_the_plain_runs_commands_bit_for_bit",),
    "vfo-robot-sim --config configs/paper.toml --key-file vfo.key":
        ("test_lcm_auth.py::test_authenticated_run_under_attack_gives_the_plain_runs_commands_bit_for_bit",),
    "vfo cmd comp-off --key-file vfo.key": ("test_lcm_auth.py::test_each_rejection_kind_is_counted",
                                            "test_lcm_auth.py::test_vfo_cmd_with_a_bad_key_file_is_one_line_and_exit_2"),
    "vfo replay run.lcmlog --key-file vfo.key":
        ("test_lcm_auth.py::test_authenticated_run_under_attack_gives_the_plain_runs_commands_bit_for_bit",),
    "vfo-station --config configs/paper.toml --realtime --rt-priority 50 --cpu 1":
        ("test_realtime.py::test_realtime_as_root_is_fifo_pinned_locked_and_tracks",
         "test_realtime.py::test_realtime_unprivileged_says_why_and_tracks"),
    "vfo spy --config configs/paper.toml": ("test_spy.py::test_spy_command_line_and_help",
                                            "test_spy.py::test_java_decodes_what_python_publishes"),
    "vfo-station": ("test_vision_lcm.py::test_rendered_camera_closes_the_loop_over_lcm",),
    "vfo-vision --source synthetic": ("test_vision_lcm.py::test_rendered_camera_closes_the_loop_over_lcm",),
    "vfo-robot-sim --camera synthetic --lockstep": ("test_vision_lcm.py::test_rendered_camera_closes_the_loop_over_lcm",),
    # Needs a set of board images and camera.yaml; the placeholder "X Y U V ..." is prose.
    "vfo calibrate intrinsics 'board_*.png' --out camera.yaml":
        ("test_vision.py::test_cli_calibrate_intrinsics_and_floor",),
    "vfo calibrate floor --intrinsics camera.yaml --point X Y U V ...":
        ("test_vision.py::test_cli_calibrate_intrinsics_and_floor",),
    # spec.toml, a head node HEAD and worker nodes are the reader's.
    "vfo sweep spec.toml --dask-local 4": ("test_sweep_dask.py::test_local_cluster_gives_the_same_table",),
    "dask scheduler --port 8786": ("test_sweep_dask.py::test_real_scheduler_and_two_workers_give_the_process_pool_table",),
    "dask worker tcp://HEAD:8786 --nthreads 1":
        ("test_sweep_dask.py::test_real_scheduler_and_two_workers_give_the_process_pool_table",),
    "vfo sweep spec.toml --scheduler tcp://HEAD:8786":
        ("test_sweep_dask.py::test_real_scheduler_and_two_workers_give_the_process_pool_table",),
    # A log of a station run, and the tuned config that tuning writes from it.
    "vfo tune run.lcmlog --quick --out results/tune": ("test_tune.py::test_cli_tune_on_an_lcm_log",),
    "vfo run results/tune/tune.toml --seed 1":
        ("test_tune.py::test_tune_toml_is_a_complete_config_that_vfo_run_reproduces_the_tuned_figure",),
    "vfo tune results/paper-run/trace.npz --scheduler tcp://HEAD:8786":
        ("test_sweep_dask.py::test_cli_tune_with_scheduler_writes_the_process_pool_fragment",),
    # Inside the test's private network namespaces.
    "python -m vfo_py.netrelay --a vs1 --b vr1 --delay 0.010 --jitter 0.005 --loss 0.05 --seed 1":
        ("test_netfault.py::test_relay_forwards_each_way_and_its_counts_match_what_arrives",),
}


def _runs_here(command: str) -> bool:
    words = shlex.split(command)
    return command not in MAPPED and len(words) > 1 and words[0] == "vfo" and words[1] in RUN_SUBCOMMANDS


def _test_exists(node: str) -> bool:
    path, _, name = node.partition("::")
    file = TESTS / path
    if not file.is_file():
        return False
    tree = ast.parse(file.read_text(encoding="utf-8"))
    return any(isinstance(n, ast.FunctionDef) and n.name == name for n in ast.walk(tree))


def _problems(commands: set[str]) -> list[str]:
    out = []
    unaccounted = sorted(c for c in commands if not _runs_here(c) and c not in MAPPED)
    if unaccounted:
        out.append("README.md commands neither run by test_readme.py nor in its MAPPED table: " + "; ".join(unaccounted))
    stale = sorted(c for c in MAPPED if c not in commands)
    if stale:
        out.append("MAPPED names commands README.md no longer has: " + "; ".join(stale))
    missing = sorted({t for tests in MAPPED.values() for t in tests if not _test_exists(t)})
    if missing:
        out.append("MAPPED names tests that do not exist: " + "; ".join(missing))
    return out


def test_every_readme_command_is_run_here_or_by_a_named_test() -> None:
    commands = {c.text for c in shell_commands()}
    assert len(commands) >= 10, "README.md lost its shell blocks? (readme_blocks found too few commands)"
    assert _problems(commands) == []


def test_an_unlisted_command_or_a_stale_entry_is_named() -> None:
    commands = {c.text for c in shell_commands()}
    assert any("vfo frobnicate --now" in p for p in _problems(commands | {"vfo frobnicate --now"}))
    assert any("make demo" in p for p in _problems(commands - {"make demo"}))


def test_the_block_reader_splits_commands_as_a_shell_does() -> None:
    text = ("Prose.\n\n```sh\nvfo run a.toml --out r   # a comment\n#   a comment line\n"
            "vfo-station --x \\\n  1 &\nvfo a 'q $x' && vfo b\n```\n\n    python -m m --k 1\n\n"
            "    diagram ──── box\n\n```python\nx = 1\n```\n")
    got = [(c.text, c.background, c.line) for c in shell_commands(text)]
    assert got == [("vfo run a.toml --out r", False, 4), ("vfo-station --x 1", True, 6),
                   ("vfo a 'q $x'", False, 8), ("vfo b", False, 8), ("python -m m --k 1", False, 11)]
    assert [b.text for b in python_blocks(text)] == ["x = 1\n"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One folder for the whole README, as a reader's clone: configs/ beside the outputs."""
    path = tmp_path_factory.mktemp("readme")
    (path / "configs").symlink_to(ROOT / "configs")
    return path


def _env() -> dict[str, str]:
    env = dict(os.environ, MPLBACKEND="Agg")
    bin_dir = os.environ.get("VFO_BIN_DIR")
    if bin_dir:
        env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
    return env


def test_every_python_snippet_runs(workdir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocks = python_blocks()
    assert blocks, "README.md has no ```python block"
    monkeypatch.chdir(workdir)
    namespace: dict[str, object] = {"__name__": "__readme__"}
    for block in blocks:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(block.text, f"README.md:{block.line}", "exec"), namespace)  # noqa: S102
        assert "nan" not in out.getvalue().lower().split(), f"README.md:{block.line} printed nan:\n{out.getvalue()}"


def _outputs(words: list[str]) -> list[str]:
    return [words[i + 1] for i, w in enumerate(words[:-1]) if w == "--out"]


def test_every_quick_command_runs_as_written(workdir: Path) -> None:
    """The quick commands, in README order (a later one may read what an earlier one wrote): exit 0,
    no traceback, and each --out written."""
    quick = [c for c in shell_commands() if _runs_here(c.text)]
    assert quick, "no README command is run here: is RUN_SUBCOMMANDS stale?"
    start = time.monotonic()
    for command in quick:
        words = shlex.split(command.text)
        proc = subprocess.run([sys.executable, "-m", "vfo_py", *words[1:]], cwd=workdir, env=_env(),
                              capture_output=True, text=True, timeout=120)
        where = f"README.md:{command.line}: {command.text}"
        assert proc.returncode == 0, f"{where}\nexit {proc.returncode}\n{proc.stderr[-2000:]}"
        assert "Traceback" not in proc.stderr, f"{where}\n{proc.stderr[-2000:]}"
        assert proc.stdout.strip() or proc.stderr.strip() or _outputs(words), f"{where}: printed nothing"
        for out in _outputs(words):
            target = workdir / out
            assert target.exists() and (target.is_file() or any(target.iterdir())), f"{where}: {out} not written"
    print(f"{len(quick)} README commands in {time.monotonic() - start:.1f} s")
