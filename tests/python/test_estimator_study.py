"""The estimator study of `make demo` (vfo_py.estimator_study): the observer beats the paper's δ
scheme on every ground and robot change, and the report section and figure are written."""

from __future__ import annotations

import pytest

from vfo_py import estimator_study, metrics


@pytest.fixture(scope="module")
def study():
    return estimator_study.run_study(seeds=1)


def test_observer_beats_the_papers_scheme_everywhere(study):
    for g in estimator_study.GROUNDS:
        paper = study["by_seed"][(g, "paper")]["mean"]
        observer = study["by_seed"][(g, "observer")]["mean"]
        # Measured (seed 1): paper 0.49, 0.39, 0.71; observer 0.21, 0.19, 0.29.
        assert observer < 0.7 * paper, g
        assert observer < 0.32, g
    robust = {(name, g, k): v for (_, name, g, k), v in study["robust"].items()}
    # Where the robot keeps the path, the observer is never worse than no compensation and beats
    # the paper's scheme; the one change under which it loses the path with either kind, ON or OFF,
    # is C with friction ×0.8 (μ0 0.39, below the circle's break-away grip): there both kinds'
    # errors exceed a third of the radius, and their ratio is not the estimator's.
    lost = {tuple(x) for x in study["lost"]}
    assert lost == {("friction ×0.8", "C")}
    for (name, g, k), v in robust.items():
        if (name, g) in lost:
            continue
        if k == "observer":
            assert v < 1.0, (name, g)  # never worse than without compensation
            assert v < robust[(name, g, "paper")], (name, g)
            assert study["robust_rms"][(name, g, k)][0] < metrics.LOST_RMS, (name, g)  # on the path when ON
    assert study["robust"] and len(robust) == 2 * 3 * 10


def test_kinematic_residuals(study):
    # Constant skid: the observer leaves the vision-noise floor; the paper's δ = 0.4 keeps 60 %.
    assert study["kinematic"][("observer", "constant")] < 0.002
    assert study["kinematic"][("paper", "constant")] > 0.03
    assert study["kinematic"][("observer", "per-lap")] < study["kinematic"][("paper", "per-lap")]


def test_markdown_and_figure(study, tmp_path):
    text = estimator_study.markdown(study)
    assert "| A |" in text and "wheel loop τ ×3" in text and "Lemniscate" in text
    assert "Lost: C with friction ×0.8" in text and "| friction ×0.8 |" in text
    row = next(line for line in text.splitlines() if line.startswith("| friction ×0.8 |"))
    assert row.endswith("| lost | lost |")
    png = estimator_study.write_figure(study, tmp_path / "fig.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
