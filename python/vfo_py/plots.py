"""Figures of Michałek et al., AMCS 2009, Sec. 4.3, drawn from a :class:`~vfo_py.trace.Trace`.

Per ground (A, B, C ↔ paper Figs. 4–8, 9–13, 14–18): error norms, orientation error with the
skid-slip angle, local skid-slip estimates, angular slip, controls — each against time on the
Table 1 axis with the compensator-ON intervals shaded. Per ground also the long-term paths with
the compensator fixed ON beside fixed OFF (Figs. 19–21).

Uses matplotlib's object API (``Figure`` + ``FigureCanvasAgg``) only: no pyplot, no global
backend switch, safe in threads and headless runs.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Patch
from matplotlib.ticker import MultipleLocator

from vfo_py.atomic import atomic_path

if TYPE_CHECKING:  # annotations only: trace.py draws its figures through this module
    from vfo_py.trace import Trace

__all__ = [
    "FIGURE_NAMES",
    "ON_COLOR",
    "paper_figure_number",
    "plot_error_norms",
    "plot_orientation_error",
    "plot_local_skid",
    "plot_angular_slip",
    "plot_controls",
    "plot_paths",
    "save_figure",
    "write_figures",
    "write_path_figure",
]

#: Fill colour of the compensator-ON shading (opaque, drawn beneath the data).
ON_COLOR = "#d5f0d0"
ON_LABEL = "compensator ON"
_FIGSIZE = (9.0, 4.8)  # [in]
_DPI = 110

# Figure kind → paper figure numbers for grounds A, B, C.
_PAPER_FIGS = {
    "error_norms": (4, 9, 14),
    "orientation_error": (5, 10, 15),
    "local_skid": (6, 11, 16),
    "angular_slip": (7, 12, 17),
    "controls": (8, 13, 18),
    "paths": (19, 20, 21),
}


def _ground_letter(ground: str) -> str | None:
    m = re.match(r"^\s*(?:ground[\s_-]*)?([abc])(?:$|[\s_\-:(])", ground, flags=re.IGNORECASE)
    return m.group(1).upper() if m else None


def paper_figure_number(kind: str, ground: str) -> int | None:
    """The paper's figure number for a figure kind (``"error_norms"``, …, ``"paths"``) and ground
    (``"A"``, ``"b"``, ``"ground_C"``); None for other grounds."""
    letter = _ground_letter(ground)
    if kind not in _PAPER_FIGS:
        raise ValueError(f"unknown figure kind {kind!r}; expected one of {sorted(_PAPER_FIGS)}")
    return None if letter is None else _PAPER_FIGS[kind]["ABC".index(letter)]


def _is_paper_run(trace: Trace) -> bool:
    """Whether the trace may be a run the paper did: not a replayed log, and its trajectory (when
    recorded) a circle, the paper's reference. Other runs (a lemniscate, a line) have no paper
    figure to cite."""
    meta = trace.meta
    if meta.get("source") == "lcm log replay":
        return False
    return str(meta.get("trajectory", "circle")).startswith("circle")


def _title(kind: str, ground: str, what: str, trace: Trace) -> str:
    if not _is_paper_run(trace):
        return f"Ground {ground} — {what}"
    num = paper_figure_number(kind, ground)
    if num is not None:
        ref = f"cf. paper Fig. {num}"
    else:
        ref = "cf. paper Figs. " + ", ".join(str(n) for n in _PAPER_FIGS[kind])
    return f"Ground {ground} — {what} ({ref})"


def _new_figure(nrows: int = 1, ncols: int = 1, *, sharex: bool = True,
                figsize: tuple[float, float] = _FIGSIZE) -> tuple[Figure, list[Axes]]:
    fig = Figure(figsize=figsize, dpi=_DPI, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, sharex=sharex, squeeze=False)
    return fig, list(axes.ravel())


def _time_mask(trace: Trace, show_warmup: bool) -> np.ndarray:
    return np.ones(len(trace), dtype=bool) if show_warmup else trace.t >= 0.0


def _shade_on(ax: Axes, trace: Trace, show_warmup: bool) -> bool:
    """Shades the compensator-ON runs; returns whether any was drawn."""
    drew = False
    for start, end, on in trace.intervals(include_warmup=show_warmup):
        if on:
            ax.axvspan(start, end, facecolor=ON_COLOR, edgecolor="none", zorder=0)
            drew = True
    return drew


def _time_axes(axes: list[Axes], trace: Trace, show_warmup: bool,
               series: list[list[tuple[np.ndarray, dict]]]) -> None:
    """Draws ``series[i]`` = [(y, plot kwargs), ...] into ``axes[i]`` against t, shades, labels."""
    m = _time_mask(trace, show_warmup)
    t = trace.t[m]
    ivs = trace.intervals(include_warmup=show_warmup)
    t0 = ivs[0].start if ivs else (float(t[0]) if t.size else 0.0)
    t1 = ivs[-1].end if ivs else (float(t[-1]) if t.size else 1.0)
    for ax, lines in zip(axes, series):
        shaded = _shade_on(ax, trace, show_warmup)
        for y, kw in lines:
            y = np.asarray(y, dtype=float)[m]
            if not np.isfinite(y).any():
                continue  # a signal the source does not have (the truth in a replayed log): no legend entry
            ax.plot(t, y, **{"linewidth": 1.0, **kw})
        if show_warmup and t0 < 0.0:
            ax.axvline(0.0, color="0.3", linewidth=0.8, linestyle=":", zorder=1)
        ax.set_xlim(t0, t1 if t1 > t0 else t0 + 1.0)
        if t1 - t0 >= 40.0:
            ax.xaxis.set_major_locator(MultipleLocator(10.0))
        ax.grid(True, color="0.85", linewidth=0.6)
        ax.set_axisbelow(True)
        handles, labels = ax.get_legend_handles_labels()
        if shaded:
            handles.append(Patch(facecolor=ON_COLOR, edgecolor="0.6", label=ON_LABEL))
            labels.append(ON_LABEL)
        if handles:
            # Above the axes, right-aligned: never covers the data.
            ax.legend(handles, labels, loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=len(handles),
                      frameon=False, fontsize="small", borderaxespad=0.2, handlelength=1.8)
    axes[-1].set_xlabel("time t [s]" + (" (t < 0: warm-up)" if show_warmup and t0 < 0.0 else ""))


def plot_error_norms(trace: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """‖e*‖ [m] and ‖e*‖² [m²] against t (paper Figs. 4, 9, 14)."""
    fig, axes = _new_figure(2, 1)
    e = trace.e_norm
    _time_axes(axes, trace, show_warmup, [
        [(e, {"color": "C0", "label": r"$\|e^*\|$"})],
        [(e**2, {"color": "C3", "label": r"$\|e^*\|^2$"})],
    ])
    axes[0].set_ylabel(r"$\|e^*\|$ [m]")
    axes[1].set_ylabel(r"$\|e^*\|^2$ [m$^2$]")
    for ax in axes:
        ax.set_ylim(bottom=0.0)
    fig.suptitle(_title("error_norms", ground, "norms of position tracking error", trace))
    return fig


def plot_orientation_error(trace: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """e_θ and the true skid-slip angle δ_s [rad] against t (paper Figs. 5, 10, 15)."""
    fig, axes = _new_figure(1, 1)
    _time_axes(axes, trace, show_warmup, [[
        (trace.e_theta, {"color": "C0", "label": r"$e_\theta$"}),
        (trace.delta_s, {"color": "C3", "label": r"$\delta_s$ (true)", "linewidth": 0.8}),
    ]])
    axes[0].set_ylabel(r"$e_\theta$, $\delta_s$ [rad]")
    fig.suptitle(_title("orientation_error", ground, "orientation tracking error and skid-slip angle", trace))
    return fig


def plot_local_skid(trace: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """Local-frame driving skid-slip: estimates v̂_sx^l, v̂_sy^l (solid) and the true values
    (thin dashed) [m/s] against t (paper Figs. 6, 11, 16). The estimate drawn is the one before
    the cautious coefficients (δ = 1) when the trace has it, since only that one is comparable
    with the truth; the scaled one fed to the controller is drawn thin."""
    fig, axes = _new_figure(2, 1)
    true = trace.v_s_local_true
    thin = {"color": "k", "linewidth": 0.8, "linestyle": "--"}
    fed = {"linewidth": 0.6, "alpha": 0.7}
    rows: list[list] = [[], []]
    for i, (name, color) in enumerate(((r"sx", "C0"), (r"sy", "C3"))):
        if "v_s_local_est_raw" in trace:
            rows[i].append((trace.v_s_local_est_raw[:, i],
                            {"color": color, "label": rf"$\hat v^l_{{{name}}}$ (estimate, $\delta=1$)"}))
            rows[i].append((trace.v_s_local_est[:, i],
                            {**fed, "color": "C2", "label": rf"$\delta\,\hat v^l_{{{name}}}$ (fed to controller)"}))
        else:
            rows[i].append((trace.v_s_local_est[:, i], {"color": color, "label": rf"$\hat v^l_{{{name}}}$ (estimate)"}))
        rows[i].append((true[:, i], {**thin, "label": rf"$v^l_{{{name}}}$ (true)"}))
    _time_axes(axes, trace, show_warmup, rows)
    axes[0].set_ylabel("longitudinal\n" + r"$v^l_{sx}$ [m/s]")
    axes[1].set_ylabel("lateral\n" + r"$v^l_{sy}$ [m/s]")
    fig.suptitle(_title("local_skid", ground, "skid-slip velocity in the local frame", trace))
    return fig


def plot_angular_slip(trace: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """Angular slip: estimate ω̂_s (solid) and true ω_s (thin dashed) [rad/s] (Figs. 7, 12, 17)."""
    fig, axes = _new_figure(1, 1)
    row = []
    if "omega_s_est_raw" in trace:
        row.append((trace.omega_s_est_raw, {"color": "C0", "label": r"$\hat\omega_s$ (estimate, $\delta_\omega=1$)"}))
        row.append((trace.omega_s_est, {"color": "C2", "linewidth": 0.6, "alpha": 0.7,
                                        "label": r"$\delta_\omega\hat\omega_s$ (fed to controller)"}))
    else:
        row.append((trace.omega_s_est, {"color": "C0", "label": r"$\hat\omega_s$ (estimate)"}))
    row.append((trace.omega_s_true, {"color": "k", "linewidth": 0.8, "linestyle": "--", "label": r"$\omega_s$ (true)"}))
    _time_axes(axes, trace, show_warmup, [row])
    axes[0].set_ylabel(r"$\omega_s$ [rad/s]")
    fig.suptitle(_title("angular_slip", ground, "angular slip", trace))
    return fig


def plot_controls(trace: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """Controller outputs u1 [rad/s] and u2 [m/s] in stacked panels (paper Figs. 8, 13, 18)."""
    fig, axes = _new_figure(2, 1)
    _time_axes(axes, trace, show_warmup, [
        [(trace.u1, {"color": "C0", "label": r"$u_1$ (orienting)"})],
        [(trace.u2, {"color": "C3", "label": r"$u_2$ (pushing)"})],
    ])
    axes[0].set_ylabel(r"$u_1$ [rad/s]")
    axes[1].set_ylabel(r"$u_2$ [m/s]")
    fig.suptitle(_title("controls", ground, "control signals", trace))
    return fig


def _state_at_recorded(trace: Trace) -> set[bool]:
    return set(np.unique(trace.compensation[trace.t >= 0.0]).tolist())


def plot_paths(trace_on: Trace, trace_off: Trace, *, ground: str, show_warmup: bool = False) -> Figure:
    """Reference and robot position paths, compensator fixed ON (left) and OFF (right), in
    the x–y plane with equal aspect [m] (paper Figs. 19–21).

    Raises:
        ValueError: ``trace_on`` has OFF frames or ``trace_off`` has ON frames at t >= 0.
    """
    if False in _state_at_recorded(trace_on):
        raise ValueError("trace_on has compensator-OFF frames at t >= 0; expected a fixed-ON run")
    if True in _state_at_recorded(trace_off):
        raise ValueError("trace_off has compensator-ON frames at t >= 0; expected a fixed-OFF run")
    fig, axes = _new_figure(1, 2, sharex=False, figsize=(10.0, 5.4))
    everything = []
    for ax, tr, state in zip(axes, (trace_on, trace_off), ("ON", "OFF")):
        m = _time_mask(tr, show_warmup)
        ref, q = tr.q_ref[m], tr.q[m]
        ax.plot(ref[:, 1], ref[:, 2], color="C3", linewidth=1.2, label="reference", zorder=3)
        ax.plot(q[:, 1], q[:, 2], color="C0", linewidth=0.5, alpha=0.8, label="robot", zorder=2)
        rec = tr.t[m]
        span = rec[-1] - rec[0] + (tr.t[1] - tr.t[0] if len(tr) > 1 else 0.0) if rec.size else 0.0
        rms = tr.on_off_summary()["rms_on" if state == "ON" else "rms_off"]
        ax.set_title(f"compensator {state}  ({span:.0f} s, RMS " + r"$\|e^*\|$" + f" = {rms:.3f} m)",
                     fontsize="medium")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(True, color="0.85", linewidth=0.6)
        ax.set_axisbelow(True)
        ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.06), ncol=2, frameon=False,
                  fontsize="small", borderaxespad=0.0)
        everything.append(np.vstack([ref[:, 1:], q[:, 1:]]))
    pts = np.vstack(everything)
    if pts.size:
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-3) * 1.08
        for ax in axes:  # same square window on both panels
            ax.set_xlim(centre[0] - half, centre[0] + half)
            ax.set_ylim(centre[1] - half, centre[1] + half)
            ax.set_aspect("equal", adjustable="box")
    fig.suptitle(_title("paths", ground, "reference and robot position paths, long-term motion", trace_on))
    return fig


def save_figure(fig: Figure, path: str | os.PathLike) -> Path:
    """Writes ``fig`` as a PNG at ``path`` (parent folders created). Returns the path."""
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    return path


#: Per-ground time-plot name → plotting function, in paper order.
FIGURE_NAMES: dict[str, Callable[..., Figure]] = {
    "error_norms": plot_error_norms,
    "orientation_error": plot_orientation_error,
    "local_skid": plot_local_skid,
    "angular_slip": plot_angular_slip,
    "controls": plot_controls,
}


def write_figures(trace: Trace, out_dir: str | os.PathLike, *, ground: str, prefix: str = "",
                  show_warmup: bool = False) -> dict[str, Path]:
    """Writes the five per-ground time plots as ``<out_dir>/<prefix>fig_<name>.png``.

    Returns name → path for the names of :data:`FIGURE_NAMES`.
    """
    out_dir = Path(out_dir)
    out: dict[str, Path] = {}
    for name, plot in FIGURE_NAMES.items():
        fig = plot(trace, ground=ground, show_warmup=show_warmup)
        out[name] = save_figure(fig, out_dir / f"{prefix}fig_{name}.png")
    return out


def write_path_figure(trace_on: Trace, trace_off: Trace, out_path: str | os.PathLike, *,
                      ground: str, show_warmup: bool = False) -> Path:
    """Writes :func:`plot_paths` as a PNG at ``out_path``. Returns the path."""
    return save_figure(plot_paths(trace_on, trace_off, ground=ground, show_warmup=show_warmup), out_path)
