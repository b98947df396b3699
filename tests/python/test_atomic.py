"""Atomic product files: vfo_py.atomic writes a temporary beside the target and
replaces it; an error or a KeyboardInterrupt in the middle of a write leaves the previous file
intact and no temporary behind, and SIGINT to a running `vfo run` leaves only complete files."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from vfo_py import atomic, csv_table, plots, report, sweep
from vfo_py.trace import Trace

from conftest import make_synthetic_trace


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


def _complete(folder: Path) -> list[str]:
    """Checks every file of a `vfo run` output folder; returns the names checked."""
    import matplotlib.image

    names = []
    for p in sorted(folder.iterdir()):
        names.append(p.name)
        if p.suffix == ".png":
            assert matplotlib.image.imread(p).ndim == 3, p
        elif p.suffix == ".npz":
            assert len(Trace.from_npz(p)) > 0, p
        elif p.suffix == ".csv":
            lines = p.read_text(encoding="utf-8").splitlines()
            assert lines and all(ln.count(",") == lines[0].count(",") for ln in lines), p
        elif p.name == "summary.txt":
            assert p.read_text(encoding="utf-8").endswith("\n"), p
        else:
            pytest.fail(f"unexpected file {p.name} (a temporary left behind?)")
    return names


def test_sigint_during_vfo_run_leaves_only_complete_files(tmp_path):
    """`vfo run` on a 4 s configuration, interrupted by SIGINT at several moments of its
    writing phase (after trace.npz appears, then after each further file)."""
    config = tmp_path / "short.toml"
    config.write_text("[experiment]\nwarmup = 0.5\nduration = 4.0\ncompensation_on = [[1.0, 3.0]]\n",
                      encoding="utf-8")
    interrupted = 0
    for files_before_sigint in (1, 3, 5, 7):
        out = tmp_path / f"out{files_before_sigint}"
        proc = subprocess.Popen([sys.executable, "-m", "vfo_py", "run", str(config), "--out", str(out)],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        end = time.monotonic() + 120
        while proc.poll() is None and time.monotonic() < end:
            done = [p for p in out.iterdir() if not p.name.endswith(".tmp")] if out.is_dir() else []
            if len(done) >= files_before_sigint:
                proc.send_signal(signal.SIGINT)
                break
            time.sleep(0.005)
        _, err = proc.communicate(timeout=60)
        interrupted += proc.returncode != 0
        names = _complete(out)
        assert "trace.npz" in names, (names, err)
    assert interrupted >= 2, "SIGINT arrived after every run had finished: the test checked nothing"
