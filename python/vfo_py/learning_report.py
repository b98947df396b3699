"""The skid memory's section of the demo report (``[learning]``): the Table 1 run per
ground with the memory off and on, and the map it learned on C beside the plant's friction field."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from vfo_py import _core, config, experiment, metrics

STEADY_SETTLE = 2.0  # [s] the issue's steady-state window: 2 s after each switch left out


def _base_config() -> Any:
    """The recommended configuration (main's name) or, before it, the defaults (the observer)."""
    return getattr(config, "recommended", config.defaults)()


def _figures(trace: Any) -> dict[str, float]:
    steady = metrics.on_off(trace, settle=STEADY_SETTLE)
    whole = metrics.on_off(trace, settle=0.0)
    return {"steady_on": steady["rms_on"], "ratio_on_off": whole["rms_on"] / whole["rms_off"]}


def learned_map(ground: str, seed: int, path: Path) -> tuple[dict[str, float], dict[str, float], dict[str, Any]]:
    """Table 1 on ``ground`` without and with learning; the map the second run learned (arrays())."""
    off = _figures(experiment.run(config=_base_config(), ground=ground, seed=seed))
    on_trace = experiment.run(config=_base_config(), ground=ground, seed=seed,
                              overrides={"learning.enabled": True, "learning.save_file": str(path)})
    params = _core.LearningParams(enabled=True, map_file=str(path))
    arrays = _core.SkidMemory(params, 0.0, 0.0).arrays()
    return off, _figures(on_trace), arrays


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
    """Markdown of the learning section; writes its figure into ``results``."""
    rows, arrays = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for g in grounds:
            off, on, a = learned_map(g, seed, Path(tmp) / f"skid_map_{g}.txt")
            rows.append((g, off, on))
            if g == map_ground:
                arrays = a
    lines = [
        "## Learning the skid along the repeated path (`[learning]`)",
        "",
        "The recommended configuration with the skid memory off and on (`learning.enabled = true`, "
        f"its defaults), Table 1, vision seed {seed}. Steady-state RMS ON: ‖e*‖ with the compensator "
        f"ON, {STEADY_SETTLE:g} s after each switch left out; ratio_on_off = RMS ON / RMS OFF over the "
        "whole intervals (lower is better). The memory learns from the start of the warm-up.",
        "",
        "| ground | steady RMS ON, off [mm] | steady RMS ON, learning [mm] | ratio_on_off, off | "
        "ratio_on_off, learning |",
        "|---|---:|---:|---:|---:|",
    ]
    for g, off, on in rows:
        lines.append(f"| {g} | {1e3 * off['steady_on']:.2f} | {1e3 * on['steady_on']:.2f} | "
                     f"{off['ratio_on_off']:.3f} | {on['ratio_on_off']:.3f} |")
    if arrays is not None:
        fig = map_figure(arrays, map_ground, results / "fig_learning_map.png")
        lines += ["", f"The map learned on {map_ground} (right) beside the plant's friction field (left):", "",
                  f"![learned skid map]({fig.name})"]
    return "\n".join(lines) + "\n"


def append_to_report(results: Path) -> str:
    """learning_section() appended to ``results``/report.md (``make demo``)."""
    from vfo_py import atomic

    text = learning_section(results)
    report = results / "report.md"
    previous = report.read_text(encoding="utf-8") if report.exists() else ""
    atomic.write_text(report, previous + "\n" + text)
    return text
