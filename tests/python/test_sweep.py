"""vfo sweep: a tiny spec (2 seeds × 1 ground × 2 gains, 5 s runs) gives the cartesian table whose
rows equal the single runs of vfo_py.experiment.run, in order, and CSV/printed output."""

from __future__ import annotations

import csv

import pytest

from vfo_py import cli, experiment, sweep

SPEC = """
[sweep]
seeds = [4, 7]
grounds = ["B"]
base = "base.toml"
settle = 0.5

[sweep.grid]
"experiment.duration" = [5.0]
"controller.k1" = [1.5, 3.0]
"""

BASE = """
[experiment]
warmup = 2.0
compensation_on = [[1.0, 3.5]]
"""


@pytest.fixture
def spec_path(tmp_path):
    (tmp_path / "base.toml").write_text(BASE, encoding="utf-8")
    path = tmp_path / "sweep.toml"
    path.write_text(SPEC, encoding="utf-8")
    return path


def _expected(seed: int, k1: float) -> dict:
    trace = experiment.run(config=BASE, seed=seed, ground="B", overrides={"experiment.duration": 5.0, "controller.k1": k1})
    return {**trace.on_off_summary(settle=0.5), **trace.skid_summary()}


@pytest.mark.parametrize("executor", ["process", "thread"])
def test_rows_are_the_cartesian_product_and_equal_single_runs(spec_path, executor):
    rows = sweep.run_sweep(spec=spec_path, workers=2, progress=False, executor=executor)
    assert [(r["run"], r["seed"], r["ground"], r["controller.k1"]) for r in rows] == [
        (0, 4, "B", 1.5), (1, 4, "B", 3.0), (2, 7, "B", 1.5), (3, 7, "B", 3.0)
    ]
    for row in rows:
        assert row["experiment.duration"] == 5.0
        expected = _expected(row["seed"], row["controller.k1"])
        for key in (*sweep.SUMMARY_KEYS, *sweep.SKID_KEYS):
            assert row[key] == expected[key], key  # deterministic runs: bit-identical
        # base.toml took effect: ON in [1, 3.5) s, OFF in [0, 1) (no switch at t = 0: the warm-up is
        # OFF too) and in [3.5, 5); settle drops 0.5 s after each of the two switches.
        assert row["n_on"] == (2.5 - 0.5) * 64 and row["n_off"] == (1.0 + 1.5 - 0.5) * 64
        assert row["rms_on"] > 0.0 and row["mean_abs_lateral"] > 0.05  # ground B skids
    # The gain matters: a different k1 gives a different error.
    assert rows[0]["rms_off"] != rows[1]["rms_off"]


def test_cli_writes_csv_and_prints_table(spec_path, tmp_path, capsys):
    out = tmp_path / "summary.csv"
    assert cli.main(["sweep", str(spec_path), "--workers", "2", "--out", str(out), "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "controller.k1" in printed and "rms_on" in printed
    assert len([line for line in printed.splitlines() if line.strip().startswith(("0 ", "1 ", "2 ", "3 "))]) == 4
    with open(out, newline="", encoding="utf-8") as fh:
        table = list(csv.DictReader(fh))
    assert len(table) == 4
    assert [float(r["controller.k1"]) for r in table] == [1.5, 3.0, 1.5, 3.0]
    expected = _expected(7, 3.0)
    assert float(table[3]["rms_on"]) == expected["rms_on"]  # floats round-trip exactly
    # Each run's exact configuration is written beside the table and reproduces the run.
    from vfo_py import config, experiment, metrics

    written = config.load(tmp_path / "summary.configs" / "run_0003.toml")
    assert written.experiment.loop.vfo.k1 == 3.0 and written.seed == 7
    again = metrics.on_off(experiment.run(config=written), settle=0.5)
    assert again["rms_on"] == expected["rms_on"]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[sweep]\nseeds = []\n", "sweep.seeds"),
        ("[sweep]\ngrounds = 'A'\n", "sweep.grounds"),
        ("[sweep]\ncolour = 1\n", "sweep.colour"),
        ("[sweep.grid]\n'controller.k1' = 2.0\n", "controller.k1"),
        ("[sweep]\nsettle = -1.0\n", "sweep.settle"),
    ],
)
def test_bad_spec_is_rejected_with_its_key(text, message):
    with pytest.raises(ValueError, match=message.replace(".", r"\.")):
        sweep.load_spec(text + "\n")


def test_bad_config_key_fails_before_any_run():
    with pytest.raises(ValueError, match="controller.k9"):
        sweep.run_sweep(spec={"sweep": {"seeds": [1], "grid": {"controller.k9": [1.0]}}}, progress=False)


def test_cases_change_keys_together_and_equal_single_runs():
    cases = [{"controller.k1": 1.5, "controller.kp": 0.5}, {"controller.k1": 3.0, "controller.kp": 2.0}]
    spec = {"seeds": [4], "grounds": ["B"], "base": BASE, "cases": cases, "grid": {"experiment.duration": [5.0]}}
    rows = sweep.run_sweep(spec=spec, workers=2, progress=False, executor="thread")
    assert [(r["controller.k1"], r["controller.kp"]) for r in rows] == [(1.5, 0.5), (3.0, 2.0)]  # not 4 runs
    for row, case in zip(rows, cases):
        trace = experiment.run(config=BASE, seed=4, ground="B", overrides={**case, "experiment.duration": 5.0})
        assert row["rms_on"] == trace.on_off_summary()["rms_on"]  # base given as TOML text took effect


def test_bad_cases_are_rejected():
    with pytest.raises(ValueError, match=r"sweep\.cases"):
        sweep.load_spec({"sweep": {"cases": [1.0]}})
