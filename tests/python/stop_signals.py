"""Shared helper of the tests that stop a ``vfo`` command with a signal: start it, and know when
its main runs (its stop-signal handlers installed), so that a signal sent then tests vfo's
handling, not Python's start-up."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Sequence


def handles_sighup(pid: int) -> bool:
    """Whether process ``pid`` has a handler for SIGHUP (vfo's main is running: Python alone
    leaves SIGHUP at its default), from the caught-signal mask in /proc."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except FileNotFoundError:
        return False
    caught = next(line.split()[1] for line in status.splitlines() if line.startswith("SigCgt:"))
    return bool(int(caught, 16) & (1 << (signal.SIGHUP - 1)))


def start_vfo(args: Sequence[str]) -> tuple[subprocess.Popen, float]:
    """``vfo ARGS`` started (stderr piped); returns it once its main handles the stop signals,
    and that moment (``time.monotonic``)."""
    proc = subprocess.Popen([sys.executable, "-m", "vfo_py", *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    end = time.monotonic() + 60
    while not handles_sighup(proc.pid) and proc.poll() is None and time.monotonic() < end:
        time.sleep(0.002)
    return proc, time.monotonic()
