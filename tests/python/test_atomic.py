"""Atomic product files: vfo_py.atomic writes a temporary beside the target and
replaces it; an error or a KeyboardInterrupt in the middle of a write leaves the previous file
intact and no temporary behind; a run's products take their folder's place as a whole, so
SIGTERM, SIGHUP or SIGINT to a running `vfo run` leaves its folder one run's or none."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from vfo_py import atomic, cli, csv_table, plots, report, sweep
from vfo_py.trace import Trace

from conftest import make_synthetic_trace
from stop_signals import start_vfo


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@pytest.mark.parametrize("interrupt", [RuntimeError, KeyboardInterrupt])
def test_an_interrupted_write_keeps_the_previous_file_and_leaves_no_temporary(tmp_path, interrupt):
    target = tmp_path / "report.md"
    atomic.write_text(target, "old complete text\n")
    with pytest.raises(interrupt):
        with atomic.atomic_open(target, "w", encoding="utf-8") as fh:
            fh.write("new text, half writ")
            fh.flush()
            assert target.read_text(encoding="utf-8") == "old complete text\n"  # not yet replaced
            raise interrupt()
    assert target.read_text(encoding="utf-8") == "old complete text\n"
    assert _leftovers(tmp_path) == []
    # Without a previous file: none afterwards either.
    fresh = tmp_path / "new.csv"
    with pytest.raises(interrupt):
        with atomic.atomic_path(fresh) as tmp:
            tmp.write_text("partial")
            raise interrupt()
    assert not fresh.exists() and _leftovers(tmp_path) == []
    # A completed write replaces the file, keeping the usual permissions (umask applied).
    atomic.write_text(target, "new\n")
    assert target.read_text(encoding="utf-8") == "new\n"
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_trace_figure_report_and_sweep_writers_are_atomic(tmp_path, monkeypatch):
    trace = make_synthetic_trace(n=640, n_warmup=64)
    npz = trace.to_npz(tmp_path / "trace.npz")
    csv = trace.to_csv(tmp_path / "trace.csv")
    before = {p: p.read_bytes() for p in (npz, csv)}

    def interrupted_savez(fh, **arrays):  # writes a few bytes, then Ctrl-C
        fh.write(b"PK\x03\x04 partial")
        raise KeyboardInterrupt

    monkeypatch.setattr(np, "savez_compressed", interrupted_savez)
    with pytest.raises(KeyboardInterrupt):
        trace.to_npz(npz)
    monkeypatch.undo()

    def interrupted_savetxt(fh, *args, **kwargs):
        fh.write("q_theta [rad],")
        raise KeyboardInterrupt

    monkeypatch.setattr(np, "savetxt", interrupted_savetxt)
    with pytest.raises(KeyboardInterrupt):
        trace.to_csv(csv)
    monkeypatch.undo()
    assert {p: p.read_bytes() for p in (npz, csv)} == before
    assert Trace.from_npz(npz).t.shape == trace.t.shape

    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    png = plots.save_figure(fig, tmp_path / "fig.png")
    good_png = png.read_bytes()
    assert good_png.startswith(b"\x89PNG")

    def interrupted_savefig(path, **kwargs):
        Path(path).write_bytes(b"\x89PNG half")
        raise KeyboardInterrupt

    monkeypatch.setattr(fig, "savefig", interrupted_savefig)
    with pytest.raises(KeyboardInterrupt):
        plots.save_figure(fig, png)
    assert png.read_bytes() == good_png

    rows = [{"run": 0, "k": 1.0, "config": "x = 1\n"}, {"run": 1, "k": 2.0, "config": "x = 2\n"}]
    table = sweep.write_csv(rows, tmp_path / "sweep.csv")
    good_table = table.read_bytes()

    class Boom(Exception):
        pass

    def failing_value(value):
        raise Boom

    monkeypatch.setattr(csv_table, "_value", failing_value)
    with pytest.raises(Boom):
        sweep.write_csv(rows, table)
    assert table.read_bytes() == good_table
    assert _leftovers(tmp_path) == []
    assert report.atomic is atomic  # report.md goes through the same helper


def _one_runs_products(folder: Path, names: set[str], scratch: Path) -> None:
    """``folder`` holds exactly ``names``, every figure whole, and its table, CSV and summary are
    those of one run: the CSV and the summary are recomputed from the npz (runs of other seeds
    differ in every one of them)."""
    import matplotlib.image

    assert {p.name for p in folder.iterdir()} == names
    for p in folder.glob("*.png"):
        assert matplotlib.image.imread(p).ndim == 3, p
    trace = Trace.from_npz(folder / "trace.npz")
    assert trace.to_csv(scratch / "check.csv").read_bytes() == (folder / "trace.csv").read_bytes()
    assert (folder / "summary.txt").read_text(encoding="utf-8") == trace.summary() + "\n"


def _start_run(config: Path, out: Path, seed: int) -> tuple[subprocess.Popen, float]:
    return start_vfo(["run", str(config), "--out", str(out), "--seed", str(seed), "--force"])  # D of an earlier run


def test_a_stop_signal_at_any_moment_of_vfo_run_leaves_its_folder_one_runs_or_none(tmp_path):
    """`vfo run --out D` on a 4 s configuration, stopped by SIGTERM, SIGHUP or SIGINT at seeded
    random moments of its run (simulation, then writing the files): never a traceback, one line
    and 128 + the signal's number; no temporary anywhere; D absent (a first run) or complete and
    of one run (D held another seed's run before: never a mix of two)."""
    import random

    config = tmp_path / "short.toml"
    config.write_text("[experiment]\nwarmup = 0.5\nduration = 4.0\ncompensation_on = [[1.0, 3.0]]\n",
                      encoding="utf-8")
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    reference = tmp_path / "reference"
    proc, ready = _start_run(config, reference, seed=100)
    _, err = proc.communicate(timeout=120)
    span = time.monotonic() - ready  # from the handlers on to the end
    assert proc.returncode == 0, err
    names = {p.name for p in reference.iterdir()}
    assert {"trace.npz", "trace.csv", "summary.txt"} < names and len(names) == 8, names

    rng = random.Random(19)
    stops = [signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGTERM]
    interrupted = 0
    for k, sig in enumerate(stops):
        fresh = k < 2
        out = tmp_path / ("fresh" if fresh else "reference")  # D absent, then D of an earlier run
        share = rng.uniform(0.0, 0.9)
        for attempt in range(4):  # a run that ended before its signal: again, the signal sooner
            if fresh and out.exists():
                shutil.rmtree(out)
            proc, ready = _start_run(config, out, seed=10 * k + attempt + 1)
            time.sleep(share * span)
            proc.send_signal(sig)
            _, err = proc.communicate(timeout=120)
            assert "Traceback" not in err, (sig.name, err)
            if proc.returncode != 0:
                interrupted += 1
                assert proc.returncode == 128 + sig, (sig.name, proc.returncode, err)
                assert err == f"vfo: interrupted by {sig.name}, nothing more written\n", err
            else:  # this machine runs faster than the reference run showed
                span = min(span, time.monotonic() - ready)
                share *= 0.5
            leftovers = [str(p) for p in tmp_path.rglob("*.tmp")]
            assert leftovers == [], (sig.name, leftovers)
            if not (fresh and proc.returncode != 0 and not out.exists()):  # else: stopped before the folder took its place
                _one_runs_products(out, names, scratch)
            if proc.returncode != 0:
                break
    assert interrupted >= 3, "the signals arrived after most runs had finished: the test checked little"


def test_an_output_folder_of_other_files_is_never_replaced(tmp_path):
    trace = make_synthetic_trace(n=640, n_warmup=64)
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("my own notes\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"holds files that are not a run's products \(notes.txt\)"):
        trace.write_products(out, figures=False)
    assert [p.name for p in out.iterdir()] == ["notes.txt"] and _leftovers(tmp_path) == []
    # A folder of an earlier run's products is replaced as a whole, in its place.
    written = trace.write_products(tmp_path / "run", figures=False)
    (tmp_path / "run" / "fig_gone.png").write_bytes(b"an older run's figure")
    again = trace.write_products(tmp_path / "run", figures=False)
    assert again == written and sorted(p.name for p in (tmp_path / "run").iterdir()) == [
        "summary.txt", "trace.csv", "trace.npz"]
    assert _leftovers(tmp_path) == []


def test_an_exception_while_writing_the_products_leaves_the_earlier_folder_whole(tmp_path, monkeypatch):
    trace = make_synthetic_trace(n=640, n_warmup=64)
    out = tmp_path / "run"
    trace.write_products(out, figures=False)
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def interrupted_summary(*args, **kwargs):
        raise KeyboardInterrupt

    other = make_synthetic_trace(n=320, n_warmup=64)
    monkeypatch.setattr(atomic, "write_text", interrupted_summary)
    with pytest.raises(KeyboardInterrupt):
        other.write_products(out, figures=False)  # trace.npz and trace.csv written, then Ctrl-C
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("command", [["run", "CONFIG"], ["replay", "LOG"], ["compare", "--seeds", "1"]])
def test_a_command_refuses_an_output_folder_of_other_files_before_it_works(tmp_path, command, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("my own notes\n", encoding="utf-8")
    config = tmp_path / "short.toml"
    config.write_text("", encoding="utf-8")
    log = tmp_path / "run.lcmlog"
    log.write_bytes(b"")
    args = [{"CONFIG": str(config), "LOG": str(log)}.get(a, a) for a in command]
    start = time.perf_counter()
    assert cli.main([*args, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "exists and is not empty" in err and "--force" in err, err
    assert cli.main([*args, "--out", str(out), "--force"]) == 2  # --force never deletes other files
    assert time.perf_counter() - start < 2.0  # refused at once, not after the runs
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "holds files that are not a run's products (notes.txt)" in err, err
    assert [p.name for p in out.iterdir()] == ["notes.txt"]
