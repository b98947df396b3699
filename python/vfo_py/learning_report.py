"""The skid memory's section of the demo report (``[learning]``): the Table 1 run per
ground with the memory off and on, and the map it learned on C beside the plant's friction field."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from vfo_py import _core, config, experiment, metrics

STEADY_SETTLE = 2.0  # [s] the steady-state window: the loop's transient after each switch left out


def _base_config() -> Any:
    """The recommended configuration (main's name) or, before it, the defaults (the observer)."""
    return getattr(config, "recommended", config.defaults)()


LEARNING_LAPS = 3  # laps ON the memory learns before the "after learning" figure counts


def laps(trace: Any) -> np.ndarray:
    """Per frame, the lap of the reference it lies in (0 from t = 0): the reference heading's turns
    since t = 0, so a circle driven either way or at any speed counts its own laps; -1 before t = 0.
    A path whose heading does not accumulate (a lemniscate, a line) is one lap."""
    t = np.asarray(trace["t"])
    heading = np.unwrap(np.asarray(trace["q_ref"])[:, 0])
    start = int(np.searchsorted(t, 0.0, side="left"))
    if start >= len(t):
        return np.full(len(t), -1)
    turns = np.floor(np.abs(heading - heading[start]) / (2.0 * np.pi)).astype(int)
    return np.where(t >= 0.0, turns, -1)


def per_lap_rms(trace: Any) -> list[tuple[int, float, float]]:
    """(lap, time of its middle [s], RMS ‖e*‖ over its compensator-ON frames [m]) for every complete
    lap (the trace's last lap, cut by its end, left out) that is at least half ON."""
    lap, t, e, on = laps(trace), np.asarray(trace["t"]), np.asarray(trace["e_norm"]), np.asarray(trace["compensation"])
    out = []
    for k in range(int(lap.max()) if lap.size else 0):
        in_lap = lap == k
        m = in_lap & on
        if m.sum() >= 0.5 * in_lap.sum() > 0:
            out.append((k, float(t[in_lap].mean()), float(np.sqrt(np.mean(e[m] ** 2)))))
    return out


def rms_after_learning_laps(trace: Any, *, n: int = LEARNING_LAPS) -> float:
    """Steady-state RMS ‖e*‖ ON (the figure of _figures) once the memory has had ``n`` complete laps ON
    to learn: the ON frames of the steady window from the (n + 1)-th complete, entirely ON lap on [m].
    NaN if the run has no such lap."""
    lap, on = laps(trace), np.asarray(trace["compensation"]) & (np.asarray(trace["t"]) >= 0.0)
    on_laps = np.unique(lap[on])
    # Laps entirely ON (the lap of a switch is partly OFF) and complete (not the last, cut by the
    # trace's end), in order: learning counts those.
    last = lap.max() if lap.size else -1
    full = [k for k in on_laps if k < last and np.all(on[lap == k])]
    if len(full) <= n:
        return float("nan")
    use = metrics.window_mask(trace, settle=STEADY_SETTLE) & on & (lap >= full[n])
    e = np.asarray(trace["e_norm"])[use]
    return float(np.sqrt(np.mean(e ** 2))) if e.size else float("nan")


RATIO_TARGET = 0.2  # the ratio_on_off the learning section measures the transients against


def transient_budget(trace: Any, *, ratio: float = RATIO_TARGET) -> dict[str, float]:
    """How much of ratio_on_off the switch-on transients hold: ON frames within STEADY_SETTLE s of a
    switch against the rest of ON (frames t >= 0).

    Returns ``transient_share``, their share of ON's squared error; ``ratio_floor``, the ratio_on_off
    that would be left with a zero error everywhere else ON (no steady-state improvement goes below
    it); ``steady_for_ratio``, the steady-state RMS ON [m] at which ratio_on_off would be ``ratio``
    with the transients as they are (NaN if the transients alone are above it, or nothing is ON/OFF).
    """
    whole = metrics.window_mask(trace, settle=0.0)
    steady = metrics.window_mask(trace, settle=STEADY_SETTLE)
    comp = np.asarray(trace["compensation"], dtype=bool)
    sq = np.asarray(trace["e_norm"], dtype=float) ** 2
    on, off = whole & comp, whole & ~comp
    transient, rest = on & ~steady, on & steady
    nan = float("nan")
    if not (on.any() and off.any()):
        return {"transient_share": nan, "ratio_floor": nan, "steady_for_ratio": nan}
    s_transient, s_on = float(sq[transient].sum()), float(sq[on].sum())
    rms_off = float(np.sqrt(sq[off].mean()))
    if not rms_off > 0.0:
        return {"transient_share": nan, "ratio_floor": nan, "steady_for_ratio": nan}
    floor = float(np.sqrt(s_transient / on.sum()) / rms_off)
    room = ratio ** 2 * rms_off ** 2 * on.sum() - s_transient
    steady_needed = float(np.sqrt(room / rest.sum())) if room >= 0.0 and rest.any() else nan
    return {"transient_share": s_transient / s_on if s_on > 0.0 else nan, "ratio_floor": floor,
            "steady_for_ratio": steady_needed}


def _figures(trace: Any) -> dict[str, float]:
    steady = metrics.on_off(trace, settle=STEADY_SETTLE)
    whole = metrics.on_off(trace, settle=0.0)
    return {"steady_on": steady["rms_on"], "ratio_on_off": whole["ratio_on_off"],
            "after_laps": rms_after_learning_laps(trace), **transient_budget(trace)}


def learned_map(ground: str, seed: int, path: Path) -> tuple[dict[str, float], dict[str, float], dict[str, Any],
                                                           tuple[Any, Any]]:
    """Table 1 on ``ground`` without and with learning; the map the second run learned (arrays());
    the two traces."""
    off_trace = experiment.run(config=_base_config(), ground=ground, seed=seed)
    on_trace = experiment.run(config=_base_config(), ground=ground, seed=seed,
                              overrides={"learning.enabled": True, "learning.save_file": str(path)})
    params = _core.LearningParams(enabled=True, map_file=str(path))
    arrays = _core.SkidMemory(params, 0.0, 0.0).arrays()
    return _figures(off_trace), _figures(on_trace), arrays, (off_trace, on_trace)


def laps_figure(traces: Mapping[str, tuple[Any, Any]], out: Path) -> Path:
    """RMS ‖e*‖ per lap of the compensator-ON frames, learning off and on, one panel per ground; the
    ON intervals shaded (the memory learns and feeds only while the compensator is ON)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(traces), figsize=(4.2 * len(traces), 3.6), constrained_layout=True,
                             squeeze=False)
    for ax, (ground, (off, on)) in zip(axes[0], traces.items()):
        for iv in metrics.intervals(on):
            if iv.compensation:
                ax.axvspan(iv.start, iv.end, color="0.92", lw=0)
        for trace, label, style, colour in ((off, "observer alone", "o-", "C0"),
                                            (on, "with the skid memory", "s-", "C3")):
            rows = per_lap_rms(trace)
            # One line per ON interval (no line across the OFF gap).
            first = True
            for iv in metrics.intervals(trace):
                if not iv.compensation:
                    continue
                pts = [(tm, 1e3 * r) for _, tm, r in rows if iv.start <= tm < iv.end]
                if pts:
                    xs, ys = zip(*pts)
                    ax.plot(xs, ys, style, ms=3.5, lw=1.0, color=colour, label=label if first else None)
                    first = False
        ax.set_title(f"ground {ground}: RMS ‖e*‖ per lap, compensator ON", fontsize=10)
        ax.set_xlabel("t [s] (shaded: compensator ON)")
        ax.set_ylabel("RMS ‖e*‖ over the lap [mm]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        if ax.lines:  # a path whose heading does not accumulate has no laps to draw
            ax.legend(fontsize=8)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def map_figure(arrays: Mapping[str, Any], ground: str, out: Path) -> Path:
    """The learned lateral correction (mean over the headings, weighted by the passes) over the floor
    beside the plant's friction field μ/μ0 of ``ground``, cropped to where the memory learned."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x, y, w, v = arrays["x"], arrays["y"], arrays["weight"], arrays["value"]
    total = w.sum(axis=0)
    lateral = np.where(total > 0, (w * v[..., 1]).sum(axis=0) / np.where(total > 0, total, 1.0), np.nan)
    rows, cols = np.nonzero(total > 0)
    pad = 4
    r0, r1 = max(rows.min() - pad, 0), min(rows.max() + pad, len(y) - 1)
    c0, c1 = max(cols.min() - pad, 0), min(cols.max() + pad, len(x) - 1)
    extent = (x[c0], x[c1], y[r0], y[r1])
    fx, fy = np.meshgrid(np.linspace(x[c0], x[c1], 200), np.linspace(y[r0], y[r1], 200))
    mu = _core.friction_factor(_core.ground_preset(ground), fx, fy)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8), constrained_layout=True)
    im = axes[0].imshow(mu, origin="lower", extent=extent, cmap="viridis")
    fig.colorbar(im, ax=axes[0], label="μ(x, y) / μ0")
    axes[0].contour(x[c0:c1 + 1], y[r0:r1 + 1], (total[r0:r1 + 1, c0:c1 + 1] > 0).astype(float), levels=[0.5],
                    colors="k", linewidths=0.8)
    axes[0].set_title(f"ground {ground}: friction field (black: where the memory learned)", fontsize=10)
    lim = np.nanmax(np.abs(lateral[r0:r1 + 1, c0:c1 + 1]))
    im = axes[1].imshow(lateral[r0:r1 + 1, c0:c1 + 1], origin="lower", extent=extent, cmap="coolwarm",
                        vmin=-lim, vmax=lim)
    fig.colorbar(im, ax=axes[1], label="v_sy^l correction [m/s]")
    axes[1].set_title("learned lateral correction after Table 1 (robot frame)", fontsize=10)
    for ax in axes:
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def learning_section(results: Path, *, grounds: tuple[str, ...] = ("A", "B", "C"), seed: int = 1,
                     map_ground: str = "C") -> str:
    """Markdown of the learning section; writes its figures into ``results``."""
    rows, arrays, traces = [], None, {}
    with tempfile.TemporaryDirectory() as tmp:
        for g in grounds:
            off, on, a, pair = learned_map(g, seed, Path(tmp) / f"skid_map_{g}.txt")
            rows.append((g, off, on))
            traces[g] = pair
            if g == map_ground:
                arrays = a
    ordinal = {1: "2nd", 2: "3rd"}.get(LEARNING_LAPS, f"{LEARNING_LAPS + 1}th")
    lines = [
        "## Learning the skid along the repeated path (`[learning]`)",
        "",
        "The recommended configuration with the skid memory off and on (`learning.enabled = true`, "
        f"its defaults), Table 1, vision seed {seed}. Steady-state RMS ON: ‖e*‖ with the compensator "
        f"ON, {STEADY_SETTLE:g} s after each switch left out; after {LEARNING_LAPS} laps: the same from the "
        f"{ordinal} complete lap ON on (the memory learns and feeds only while the compensator is ON, from "
        "the first switch on; `learning.enabled` holds from the start of the warm-up); ratio_on_off = RMS ON "
        "/ RMS OFF over the whole intervals (lower is better).",
        "",
        "| ground | steady RMS ON, off [mm] | steady RMS ON, learning [mm] | "
        f"after {LEARNING_LAPS} laps, off [mm] | after {LEARNING_LAPS} laps, learning [mm] | ratio_on_off, off | "
        "ratio_on_off, learning |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for g, off, on in rows:
        lines.append(f"| {g} | {1e3 * off['steady_on']:.2f} | {1e3 * on['steady_on']:.2f} | "
                     f"{1e3 * off['after_laps']:.2f} | {1e3 * on['after_laps']:.2f} | "
                     f"{off['ratio_on_off']:.3f} | {on['ratio_on_off']:.3f} |")
    lines += ["", f"What the switch-on transients leave to learning (learning on): their share of ON's squared error "
              f"(the first {STEADY_SETTLE:g} s after each switch on), the ratio_on_off they alone would give with a "
              "zero error everywhere else ON (no steady-state gain goes below it), and the steady-state RMS ON at "
              f"which ratio_on_off would be {RATIO_TARGET:g} with the transients as they are, beside the one reached. "
              "Those first seconds hold the loop's recovery from the error the OFF interval left (and, on "
              "the paper's circle, one lap: on C the first crossing of the low-grip patch too); learning "
              "shortens the recovery little, so the ratio_on_off target mostly asks of the steady state.", "",
              "| ground | transients' share of ON's squared error | ratio_on_off from the transients alone | "
              f"steady RMS ON for ratio_on_off {RATIO_TARGET:g} [mm] | steady RMS ON reached [mm] |",
              "|---|---:|---:|---:|---:|"]
    for g, _off, on in rows:
        need = on["steady_for_ratio"]
        need_text = (f"{1e3 * need:.2f}" if np.isfinite(need) else
                     "— (transients alone above it)" if on["ratio_floor"] > RATIO_TARGET else "—")
        lines.append(f"| {g} | {100 * on['transient_share']:.0f} % | {on['ratio_floor']:.3f} | {need_text} | "
                     f"{1e3 * on['steady_on']:.2f} |")
    laps_fig = laps_figure(traces, results / "fig_learning_laps.png")
    lines += ["", "RMS ‖e*‖ per lap of the reference (the laps at least half ON): the memory learns over its "
              "first laps ON and keeps what it learned over the OFF interval; the first lap after each "
              "switch holds the loop's own transient.", "",
              f"![RMS per lap]({laps_fig.name})"]
    if arrays is not None:
        fig = map_figure(arrays, map_ground, results / "fig_learning_map.png")
        lines += ["", f"The map learned on {map_ground} (right) beside the plant's friction field (left). Where the "
                  "path crosses a low-grip patch and the wheels slide (skid angle above `learning.sliding_angle`), "
                  "and over half the Q window (`learning.q_length`) before it, the memory learns nothing: the gap "
                  "in the map, where much of what is left of the error on a patchy floor sits (with the loop's "
                  "recovery after it).", "", f"![learned skid map]({fig.name})"]
    return "\n".join(lines) + "\n"


def append_to_report(results: Path) -> str:
    """learning_section() appended to ``results``/report.md (``make demo``)."""
    from vfo_py import atomic

    text = learning_section(results)
    report = results / "report.md"
    previous = report.read_text(encoding="utf-8") if report.exists() else ""
    atomic.write_text(report, previous + "\n" + text)
    return text
