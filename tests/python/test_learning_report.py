"""The skid memory's report section (vfo_py.learning_report) and the friction field binding it plots."""

from __future__ import annotations

import re

import numpy as np
import pytest

from vfo_py import _core, learning_report


def test_friction_factor_uniform_is_one_and_patchy_varies():
    uniform = _core.GroundParams(mu_variation=0.0)
    x, y = np.meshgrid(np.linspace(-1, 1, 30), np.linspace(-1, 1, 30))
    np.testing.assert_array_equal(_core.friction_factor(uniform, x, y), np.ones_like(x))
    c = _core.ground_preset("C")
    mu = _core.friction_factor(c, x, y)
    assert mu.shape == x.shape
    assert mu.min() >= 0.1 and mu.std() > 0.3 * c.mu_variation
    # The same field, point by point (no state between calls).
    np.testing.assert_array_equal(_core.friction_factor(c, x[3:5, 7], y[3:5, 7]), mu[3:5, 7])


def test_learning_section_on_c(tmp_path):
    text = learning_report.learning_section(tmp_path, grounds=("C",))
    row = re.search(r"^\| C \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|$",
                    text, re.M)
    assert row, text
    steady_off, steady_on, after_off, after_on, ratio_off, ratio_on = map(float, row.groups())
    assert steady_on < 0.8 * steady_off  # the memory learns C's patches
    assert after_on < steady_on  # and what is left after its first laps is less again
    assert after_on < 0.8 * after_off
    assert ratio_on < ratio_off
    budget = re.search(r"^\| C \| (\d+) % \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|$", text, re.M)
    assert budget, text
    share, floor, needed, reached = map(float, budget.groups())
    assert 0 < share < 100 and 0.0 < floor and reached == steady_on
    assert (tmp_path / "fig_learning_map.png").stat().st_size > 10_000
    assert (tmp_path / "fig_learning_laps.png").stat().st_size > 10_000
    assert "fig_learning_laps.png" in text and "fig_learning_map.png" in text


LAP = 2.03  # [s] the synthetic reference's lap, not a multiple of the frame period


def _circling_trace(direction: float) -> dict[str, np.ndarray]:
    """A Table 1 schedule on a reference that turns once every LAP s (either way) from its first frame
    at t >= 0 (t = 1/128 s); ‖e*‖ = that lap's index [mm] while ON, 1 m while OFF (never to be counted)."""
    t = (np.arange(-10 * 64, 80 * 64) + 0.5) / 64.0  # 64 Hz
    heading = direction * 2.0 * np.pi * t / LAP
    q_ref = np.column_stack([heading, np.cos(heading), np.sin(heading)])
    on = ((t >= 20) & (t < 40)) | ((t >= 60) & (t < 80))
    lap = np.where(t >= 0, np.floor((t - 1.0 / 128) / LAP), -1)
    e_norm = np.where(on, 1e-3 * np.maximum(lap, 0), 1.0)
    return {"t": t, "q_ref": q_ref, "compensation": on, "e_norm": e_norm, "lap": lap}


def test_laps_count_the_turns_of_the_reference_heading_either_way():
    for direction in (1.0, -1.0):
        trace = _circling_trace(direction)
        phase = (trace["t"] - 1.0 / 128) / LAP
        away = np.abs(phase - np.round(phase)) > 1e-6  # frames not on a lap's boundary
        np.testing.assert_array_equal(learning_report.laps(trace)[away], trace["lap"][away])


def test_per_lap_rms_keeps_the_complete_laps_that_are_at_least_half_on():
    rows = learning_report.per_lap_rms(_circling_trace(1.0))
    # Lap k spans [1/128 + k LAP, 1/128 + (k + 1) LAP): lap 9 is 15 % ON, 10-18 ON, 19 70 % ON; lap 29 is
    # 45 % ON, 30-38 ON; lap 39 is cut by the trace's end.
    assert [k for k, _, _ in rows] == [*range(10, 20), *range(30, 39)]
    for k, middle, rms in rows:
        assert rms == pytest.approx(1e-3 * k)
        assert middle == pytest.approx(1.0 / 128 + (k + 0.5) * LAP, abs=0.01)


def test_rms_after_learning_laps_leaves_out_the_first_laps_on_and_the_settle_window():
    trace = _circling_trace(1.0)
    t = trace["t"]
    # The laps entirely ON are 10-18 and 30-38; after 3 of them: from lap 13 (t = 1/128 + 13 LAP) on.
    # The steady window leaves out 2 s after each switch: t in [13 LAP, 40) and [62, 80).
    use = ((t >= 1.0 / 128 + 13 * LAP) & (t < 40)) | ((t >= 62) & (t < 80))
    expected = np.sqrt(np.mean(trace["e_norm"][use] ** 2))
    assert learning_report.rms_after_learning_laps(trace, n=3) == pytest.approx(expected, rel=1e-12)
    # 18 complete laps entirely ON (the last lap, 39, is cut by the trace's end): after 17 of them, lap 38
    # on; after 18, no figure.
    use = (t >= 1.0 / 128 + 38 * LAP) & (t < 80)
    last = np.sqrt(np.mean(trace["e_norm"][use] ** 2))
    assert learning_report.rms_after_learning_laps(trace, n=17) == pytest.approx(last, rel=1e-12)
    assert np.isnan(learning_report.rms_after_learning_laps(trace, n=18))


def test_a_path_whose_heading_does_not_accumulate_is_one_lap_and_draws_an_empty_panel(tmp_path):
    trace = _circling_trace(1.0)
    trace["q_ref"][:, 0] = 0.5 * np.sin(trace["t"])  # a heading that swings, as a lemniscate's
    assert set(learning_report.laps(trace)[trace["t"] >= 0]) == {0}
    assert learning_report.per_lap_rms(trace) == []
    assert np.isnan(learning_report.rms_after_learning_laps(trace))
    out = learning_report.laps_figure({"L": (trace, trace)}, tmp_path / "laps.png")  # no warning raised
    assert out.stat().st_size > 1_000


def _schedule_trace(transient: float, steady: float, off: float) -> dict[str, np.ndarray]:
    """Table 1 at 64 Hz: ‖e*‖ = `transient` over the first 2 s of each ON interval, `steady` over the
    rest of ON; while OFF, alternately 0.5 and 1.5 times `off` frame by frame (RMS off·√1.25, not its
    mean); the warm-up before t = 0 at 1 m: never counted."""
    t = (np.arange(-10 * 64, 80 * 64) + 0.5) / 64.0
    on = ((t >= 20) & (t < 40)) | ((t >= 60) & (t < 80))
    first = on & (((t >= 20) & (t < 22)) | ((t >= 60) & (t < 62)))
    wobble = np.where(np.arange(t.size) % 2 == 0, 0.5, 1.5)
    e = np.where(t < 0, 1.0, np.where(first, transient, np.where(on, steady, off * wobble)))
    return {"t": t, "compensation": on, "e_norm": e}


def test_transient_budget_is_the_share_floor_and_steady_state_the_ratio_needs():
    a, b, off = 0.02, 0.005, 0.04
    c = off * np.sqrt(1.25)  # the OFF frames' RMS
    budget = learning_report.transient_budget(_schedule_trace(a, b, off), ratio=0.2)
    n_t, n_r = 2 * 2 * 64, 2 * 18 * 64  # ON frames in the transients, in the rest
    n_on = n_t + n_r
    assert budget["transient_share"] == pytest.approx(a**2 * n_t / (a**2 * n_t + b**2 * n_r), rel=1e-12)
    assert budget["ratio_floor"] == pytest.approx(np.sqrt(a**2 * n_t / n_on) / c, rel=1e-12)
    assert budget["steady_for_ratio"] == pytest.approx(np.sqrt((0.2**2 * c**2 * n_on - a**2 * n_t) / n_r), rel=1e-12)
    # With the ratio the trace has, the steady state it needs is the one it has.
    ratio = np.sqrt((a**2 * n_t + b**2 * n_r) / n_on) / c
    assert learning_report.transient_budget(_schedule_trace(a, b, off), ratio=ratio)["steady_for_ratio"] == \
        pytest.approx(b, rel=1e-9)
    # Transients alone above the ratio: no steady state reaches it.
    assert np.isnan(learning_report.transient_budget(_schedule_trace(0.2, b, off), ratio=0.2)["steady_for_ratio"])
    # Nothing OFF, or a zero error OFF: undefined, never a division by zero.
    never_off = _schedule_trace(a, b, off)
    never_off["compensation"] = np.ones_like(never_off["compensation"])
    perfect_off = _schedule_trace(a, b, 0.0)
    for trace in (never_off, perfect_off):
        assert all(np.isnan(v) for v in learning_report.transient_budget(trace).values())
    # ON intervals shorter than the transient window: no steady state to ask of.
    short = _schedule_trace(a, b, off)
    short["compensation"] = ((short["t"] >= 20) & (short["t"] < 21)) | ((short["t"] >= 60) & (short["t"] < 61))
    brief = learning_report.transient_budget(short, ratio=0.2)
    assert brief["transient_share"] == 1.0 and np.isnan(brief["steady_for_ratio"])


def test_transient_budget_of_a_run_gives_back_its_own_steady_state():
    from vfo_py import experiment

    trace = experiment.run(config=learning_report._base_config(), ground="C", seed=1,
                           overrides={"learning.enabled": True})
    fig = learning_report._figures(trace)
    again = learning_report.transient_budget(trace, ratio=fig["ratio_on_off"])
    assert again["steady_for_ratio"] == pytest.approx(fig["steady_on"], rel=1e-9)
    assert 0.0 < fig["ratio_floor"] < fig["ratio_on_off"]
    assert 0.0 < fig["transient_share"] < 1.0
