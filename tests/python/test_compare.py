"""vfo compare (vfo_py.compare): the runs, the aggregation over seeds, the files, on a small grid."""

from __future__ import annotations

import csv

import pytest

from vfo_py import compare


def test_a_small_comparison_writes_tables_and_figures_and_compensation_helps(tmp_path):
    rows = compare.run_compare(grounds=("B",), seeds=(1, 2), trajectories=("circle",), trackers=("vfo", "ramsete"),
                               warmup=1.0, duration=6.0, workers=2, progress=False)
    assert len(rows) == 2 * 2 * 2  # seeds × trackers × ON/OFF
    summary = compare.aggregate(rows)
    assert [(e["tracker"], e["compensation"], e["seeds"]) for e in summary] == [
        ("vfo", True, 2), ("vfo", False, 2), ("ramsete", True, 2), ("ramsete", False, 2)]
    by = {(e["tracker"], e["compensation"]): e for e in summary}
    for tracker in ("vfo", "ramsete"):  # ground B skids: the skid-corrected reference must pay off
        assert by[(tracker, True)]["rms_e_mean"] < 0.5 * by[(tracker, False)]["rms_e_mean"], tracker
    paths = compare.write(rows, tmp_path)
    assert paths["fig_B"].stat().st_size > 10_000
    with open(paths["summary_csv"], encoding="utf-8") as fh:
        assert len(list(csv.DictReader(fh))) == 4
    md = paths["summary_md"].read_text(encoding="utf-8")
    assert "| B | circle | vfo | ON |" in md and "±" in md
    # Every run here holds the circle (RMS well below metrics.LOST_RMS): none counted as lost.
    assert all(e["lost"] == 0 and e["rms_e_mean"] < 0.5 * compare.LOST_RMS for e in summary)
    assert md.count("| 0/2 |") == 4 and "lost (RMS > 100 mm)" in md


def test_unknown_names_are_rejected():
    with pytest.raises(ValueError, match="trajectory 'spiral'"):
        compare.expand(grounds=("A",), seeds=(1,), trajectories=("spiral",), trackers=("vfo",))
    with pytest.raises(ValueError, match="tracker 'pid'"):
        compare.expand(grounds=("A",), seeds=(1,), trajectories=("circle",), trackers=("pid",))
