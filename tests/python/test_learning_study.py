"""tools/learning_study.py: its rows are the Table 1 figures of vfo_py with learning off and on,
and its verdict is theirs."""

from __future__ import annotations

import contextlib
import io
import re
import sys
from pathlib import Path

from vfo_py import config, experiment, metrics

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
import learning_study  # noqa: E402


def _steady_and_ratio(ground: str, overrides: dict, learning: bool) -> tuple[float, float]:
    trace = experiment.run(config=config.recommended(), ground=ground, seed=1,
                           overrides={**overrides, "learning.enabled": learning})
    steady = metrics.on_off(trace, settle=2.0)["rms_on"]
    whole = metrics.on_off(trace, settle=0.0)
    return steady, whole["rms_on"] / whole["rms_off"]


def test_a_row_is_the_run_with_learning_off_and_on_and_its_verdict_follows():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert learning_study.main(["--case", "C uniform"]) == 0
    rows = [line for line in out.getvalue().splitlines() if line.startswith("| C uniform")]
    assert len(rows) == 1, out.getvalue()
    numbers = [float(x) for x in re.findall(r"\d+\.\d+", rows[0].split("|", 3)[3])]
    off = _steady_and_ratio("C", {"ground.mu_variation": 0.0}, False)
    on = _steady_and_ratio("C", {"ground.mu_variation": 0.0}, True)
    assert numbers[:4] == [round(1e3 * off[0], 2), round(1e3 * on[0], 2), round(off[1], 3), round(on[1], 3)]
    no_worse = on[0] <= 1.005 * off[0] and on[1] <= 1.005 * off[1]
    assert rows[0].rstrip().endswith("| yes |" if no_worse else "| **no** |")


def test_an_unknown_case_is_one_line_and_exit_2(capsys):
    assert learning_study.main(["--case", "no such floor"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "C uniform" in err


def test_a_robot_off_the_path_either_way_is_not_compared():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        learning_study.main(["--case", "C field seed 1"])
    row = next(line for line in out.getvalue().splitlines() if line.startswith("| C field seed 1"))
    steady = [float(x) for x in re.findall(r"\d+\.\d+", row.split("|", 3)[3])][:2]
    assert min(steady) > 1e3 * metrics.LOST_RMS and row.rstrip().endswith("| lost either way |")
