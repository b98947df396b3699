"""vfo_py.paper.reproduce: the paper's runs on several grounds into one folder per ground and one
report, each ground's Table 1 trace equal to the one experiment.run gives, the Rerun recording
with a prefix per ground, nothing written for a bad config."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vfo_py import config, experiment, paper
from vfo_py.trace import Trace

#: A short schedule (OFF, then ON) so that six runs take a second.
SHORT = {"experiment.warmup": 0.5, "experiment.duration": 2.0, "experiment.compensation_on": [[1.0, 2.0]]}


def _short_config() -> str:
    cfg = config.paper()
    config.apply_overrides(cfg, SHORT)
    return config.dumps(cfg)


def test_two_grounds_give_a_folder_each_one_report_and_the_runs_of_experiment_run(tmp_path: Path,
                                                                                  capsys: pytest.CaptureFixture[str]):
    text = _short_config()
    result = paper.reproduce(grounds=["A", "C"], config=text, seed=3, out=tmp_path, rerun=tmp_path / "all.rrd",
                             progress=False)
    assert capsys.readouterr().err == ""  # progress=False draws nothing
    assert list(result.grounds) == ["A", "C"] and result.report == tmp_path / "report.md"
    for ground in ("A", "C"):
        folder = tmp_path / ground
        names = {p.name for p in folder.iterdir()}
        assert {"trace.npz", "trace.csv", "summary.txt", "fig_paths.png", "fig_error_norms.png"} <= names
        saved = Trace.from_npz(folder / "trace.npz")
        direct = experiment.run(config=text, ground=ground, seed=3)
        for key in direct:
            np.testing.assert_array_equal(saved[key], direct[key])
        assert (folder / "summary.txt").read_text(encoding="utf-8") == direct.summary() + "\n"
        assert result.grounds[ground]["figures"]["error_norms"] == folder / "fig_error_norms.png"
        assert f"ground {ground}" in result.report.read_text(encoding="utf-8")
    assert result.rerun == tmp_path / "all.rrd" and result.rerun.stat().st_size > 0
    expected = "\n".join([*(result.grounds[g]["trace"].summary() + "\n" for g in ("A", "C")),
                          f"report: {result.report}  ({result.seconds:.1f} s)"])
    assert result.summary() == expected


def test_one_ground_writes_into_the_folder_itself(tmp_path: Path) -> None:
    result = paper.reproduce(grounds=["B"], config=_short_config(), out=tmp_path, progress=False)
    assert (tmp_path / "trace.npz").is_file() and not (tmp_path / "B").exists() and result.rerun is None


def test_a_bad_config_raises_before_anything_is_written(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="k1"):
        paper.reproduce(config="[controller]\nk1 = -1\n", out=tmp_path / "out", progress=False)
    assert not (tmp_path / "out").exists()
