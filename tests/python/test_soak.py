"""30 s soak: vfo-robot-sim --lockstep --speed 0 against vfo-station in a private
network namespace (tools/soak.py; `make soak` runs the 1 h version). The station must keep up
without a non-finite command or status error, and neither program may grow: the resident set
after a 10 s warm-up may grow by less than 1 MB over the remaining 20 s (frames as fast as the
programs go, --speed 0; more than 1,000 asserted)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

_SOAK = Path(__file__).resolve().parents[2] / "tools" / "soak.py"


def _soak_module():
    spec = importlib.util.spec_from_file_location("vfo_soak", _SOAK)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_thirty_second_soak_has_flat_rss_and_no_nan() -> None:
    report = _soak_module().soak(seconds=30.0, window=5.0, warmup=10.0)
    assert report["alive_at_end"], report
    assert report["frames_accepted"] > 1000, report
    assert report["nan"] == 0 and report["nonfinite_commands"] == 0, report
    for name in ("station", "sim"):
        start, end = report["rss_start_kib"][name], report["rss_end_kib"][name]
        assert start > 0 and end - start < 1024, f"{name} RSS {start} -> {end} KiB: {report['windows']}"
