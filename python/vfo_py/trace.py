"""One recorded experiment (Michałek et al., AMCS 2009, Sec. 4.3) and its error / skid metrics.

A :class:`Trace` holds the signals the experiment runner records at the 64 Hz vision rate, one
row per frame, plus free-form metadata (ground, seed, config TOML text, trajectory, version).
Time ``t`` is measured from the end of the warm-up, so ``t >= 0`` is Table 1's time axis and
warm-up samples have ``t < 0``; every metric here uses the ``t >= 0`` samples only.

Symbols follow the paper: ``e_norm`` is ‖e*‖ (position error norm, Figs. 4, 9, 14), ``e_theta``
is e_θ (Figs. 5, 10, 15), ``v_s_local_*`` is [v_sx^l, v_sy^l] = Rᵀ(θ) v_s* (longitudinal,
lateral; Figs. 6, 11, 16).

This module needs numpy only; it does not import the compiled core.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any, Iterator, Mapping, NamedTuple

import numpy as np

__all__ = ["Interval", "Trace", "REQUIRED_SIGNALS", "META_KEY"]

#: Required signals and the shape of one row (() for a scalar per frame).
REQUIRED_SIGNALS: dict[str, tuple[int, ...]] = {
    "t": (),
    "q": (3,),
    "q_ref": (3,),
    "e": (3,),
    "e_norm": (),
    "e_theta": (),
    "delta_s": (),
    "u1": (),
    "u2": (),
    "omega_left": (),
    "omega_right": (),
    "H_norm": (),
    "omega_s_true": (),
    "omega_s_est": (),
    "v_s_true": (2,),
    "v_s_est": (2,),
    "v_s_local_true": (2,),
    "v_s_local_est": (2,),
    "compensation": (),
}

#: Row shapes checked when these optional signals are present.
OPTIONAL_SIGNALS: dict[str, tuple[int, ...]] = {
    "theta_a": (),
    "e_a": (),
    "wheel_speeds": (2,),
    "omega_s_est_raw": (),
    "v_s_est_raw": (2,),
    "v_s_local_est_raw": (2,),
    "frame_valid": (),
}

#: Boolean signals (stored as bool, written to CSV as 0/1).
BOOL_SIGNALS = ("compensation", "frame_valid")

#: npz key holding the metadata as a JSON string.
META_KEY = "meta_json"

# Component labels used for CSV column names (``q_theta``, ``v_s_est_x``, ``wheel_speeds_left``).
_COMPONENT_LABELS: dict[str, tuple[str, ...]] = {
    "q": ("theta", "x", "y"),
    "q_ref": ("theta", "x", "y"),
    "e": ("theta", "x", "y"),
    "v_s_true": ("x", "y"),
    "v_s_est": ("x", "y"),
    "v_s_local_true": ("x", "y"),
    "v_s_local_est": ("x", "y"),
    "wheel_speeds": ("left", "right"),
}


class Interval(NamedTuple):
    """A maximal run of frames with one compensator state: times [start, end) in s."""

    start: float  # time of the first frame [s]
    end: float  # time of the first frame of the next run, or last frame + dt [s]
    compensation: bool  # compensator ON during the run


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if x.size else math.nan


def _max(x: np.ndarray) -> float:
    return float(np.max(x)) if x.size else math.nan


def _mean(x: np.ndarray) -> float:
    return float(np.mean(x)) if x.size else math.nan


def _ratio(num: float, den: float) -> float:
    if math.isnan(num) or math.isnan(den) or den == 0.0:
        return math.nan
    return num / den


class Trace:
    """Signals of one experiment, one row per vision frame, and its metadata.

    Args:
        signals: name → array with a leading dimension N shared by all. Must contain
            :data:`REQUIRED_SIGNALS` (``e_theta`` may be omitted and is then taken as
            ``e[:, 0]``); extra signals are kept. Arrays are copied and made read-only.
        meta: JSON-serialisable metadata (e.g. ``ground``, ``seed``, ``config``, ``trajectory``,
            ``version``).

    Raises:
        ValueError: a required signal is missing, an array has the wrong shape or a length
            different from ``t``, a name is not usable as an attribute, ``t`` is not finite
            and non-decreasing, or ``meta`` is not JSON-serialisable. The message names the key.
    """

    def __init__(self, signals: Mapping[str, np.ndarray], meta: Mapping[str, Any] | None = None):
        data: dict[str, np.ndarray] = {}
        for key, value in signals.items():
            if not isinstance(key, str) or not key.isidentifier() or key.startswith("_"):
                raise ValueError(f"signal name {key!r} is not a public Python identifier")
            if key == META_KEY or hasattr(Trace, key):
                raise ValueError(f"signal name {key!r} clashes with a Trace attribute")
            arr = np.array(value)  # copy
            if arr.dtype.kind not in "biuf":
                raise ValueError(f"signal {key!r} has non-numeric dtype {arr.dtype}")
            data[key] = arr

        if "e_theta" not in data and "e" in data and data["e"].ndim == 2 and data["e"].shape[1] >= 1:
            data["e_theta"] = data["e"][:, 0].copy()

        missing = [k for k in REQUIRED_SIGNALS if k not in data]
        if missing:
            raise ValueError(f"trace is missing required signal(s): {', '.join(missing)}")

        t = data["t"]
        if t.ndim != 1:
            raise ValueError(f"signal 't' must be 1-D, got shape {t.shape}")
        n = t.shape[0]
        for key, arr in data.items():
            if arr.ndim == 0 or arr.shape[0] != n:
                raise ValueError(
                    f"signal {key!r} has length {arr.shape[0] if arr.ndim else 'scalar'}, "
                    f"expected {n} (the length of 't')"
                )
            row = {**OPTIONAL_SIGNALS, **REQUIRED_SIGNALS}.get(key)
            if row is not None and arr.shape[1:] != row:
                raise ValueError(f"signal {key!r} has shape {arr.shape}, expected {(n, *row)}")
        t = t.astype(float)
        if not np.all(np.isfinite(t)):
            raise ValueError("signal 't' contains non-finite values")
        if n > 1 and np.any(np.diff(t) < 0.0):
            raise ValueError("signal 't' is not non-decreasing")
        data["t"] = t
        for key in BOOL_SIGNALS:
            if key in data:
                data[key] = data[key].astype(bool)
        for arr in data.values():
            arr.setflags(write=False)

        meta_dict = dict(meta) if meta is not None else {}
        try:
            json.dumps(meta_dict)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"meta is not JSON-serialisable: {exc}") from None

        self._signals = data
        self._meta = meta_dict

    # ------------------------------------------------------------------ container access

    def __getattr__(self, name: str) -> np.ndarray:
        # Only called when normal lookup fails, i.e. for signal names.
        signals = self.__dict__.get("_signals")
        if signals is not None and name in signals:
            return signals[name]
        raise AttributeError(f"Trace has no signal {name!r}")

    def __getitem__(self, key: str) -> np.ndarray:
        return self._signals[key]

    def __contains__(self, key: object) -> bool:
        return key in self._signals

    def __iter__(self) -> Iterator[str]:
        return iter(self._signals)

    def __len__(self) -> int:
        return int(self._signals["t"].shape[0])

    def __repr__(self) -> str:
        return f"Trace(n={len(self)}, ground={self._meta.get('ground')!r}, signals={len(self._signals)})"

    def keys(self) -> list[str]:
        """Signal names, in insertion order."""
        return list(self._signals)

    @property
    def meta(self) -> dict[str, Any]:
        """A copy of the metadata."""
        return json.loads(json.dumps(self._meta))

    @property
    def signals(self) -> dict[str, np.ndarray]:
        """A shallow dict of the (read-only) signal arrays."""
        return dict(self._signals)

    # ------------------------------------------------------------------ I/O

    def to_npz(self, path: str | os.PathLike) -> Path:
        """Writes all signals and ``meta_json`` (the metadata as JSON) to a compressed npz.

        The file is written at exactly ``path`` (no ``.npz`` suffix is added). Returns the path.
        """
        path = Path(path)
        with open(path, "wb") as fh:
            np.savez_compressed(fh, **self._signals, **{META_KEY: np.array(json.dumps(self._meta))})
        return path

    @classmethod
    def from_npz(cls, path: str | os.PathLike) -> "Trace":
        """Loads a trace written by :meth:`to_npz` (``allow_pickle=False``).

        Raises:
            ValueError: as for the constructor, or if ``meta_json`` is not valid JSON.
        """
        with np.load(Path(path), allow_pickle=False) as z:
            signals = {k: z[k] for k in z.files if k != META_KEY}
            meta: dict[str, Any] = {}
            if META_KEY in z.files:
                try:
                    meta = json.loads(str(z[META_KEY][()]))
                except json.JSONDecodeError as exc:
                    raise ValueError(f"{path}: {META_KEY!r} is not valid JSON: {exc}") from None
        return cls(signals, meta)

    def csv_columns(self) -> list[str]:
        """CSV header: one column per scalar component, e.g. ``q_theta, q_x, q_y, v_s_est_x``.

        Components are labelled by :data:`_COMPONENT_LABELS` (θ/x/y for poses, x/y for the
        skid-slip vectors, left/right for wheel speeds) or by index. Where a label would repeat
        another signal's name (``e_theta`` of ``e`` vs the ``e_theta`` signal), the component
        column is ``<key>_<index>_<label>`` (``e_0_theta``).
        """
        cols: list[str] = []
        for key, arr in self._signals.items():
            if arr.ndim == 1:
                cols.append(key)
                continue
            width = int(np.prod(arr.shape[1:]))
            labels = _COMPONENT_LABELS.get(key)
            if labels is None or len(labels) != width:
                labels = tuple(str(i) for i in range(width))
            for i, label in enumerate(labels):
                name = f"{key}_{label}"
                if name in self._signals and not label.isdigit():
                    name = f"{key}_{i}_{label}"
                cols.append(name)
        if len(set(cols)) != len(cols):
            dup = sorted({c for c in cols if cols.count(c) > 1})
            raise ValueError(f"CSV column name(s) collide: {', '.join(dup)}")
        return cols

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Writes one header line and one row per frame; booleans as 0/1, floats round-trip exact.

        Metadata is not written (use :meth:`to_npz`). Returns the path.
        """
        path = Path(path)
        cols = self.csv_columns()
        blocks = [arr.reshape(len(self), -1).astype(float) for arr in self._signals.values()]
        table = np.hstack(blocks) if blocks else np.empty((len(self), 0))
        np.savetxt(path, table, delimiter=",", header=",".join(cols), comments="", fmt="%.17g")
        return path

    # ------------------------------------------------------------------ intervals and metrics

    def _dt(self) -> float:
        t = self._signals["t"]
        d = np.diff(t)
        return float(np.median(d)) if d.size else 0.0

    def _run_slices(self, *, include_warmup: bool) -> list[tuple[slice, bool]]:
        t = self._signals["t"]
        comp = self._signals["compensation"]
        first = 0 if include_warmup else int(np.searchsorted(t, 0.0, side="left"))
        n = len(t)
        if first >= n:
            return []
        change = np.flatnonzero(comp[first + 1 :] != comp[first:-1]) + first + 1
        bounds = [first, *change.tolist(), n]
        return [(slice(a, b), bool(comp[a])) for a, b in zip(bounds[:-1], bounds[1:])]

    def intervals(self, *, include_warmup: bool = False) -> list[Interval]:
        """Contiguous runs of one compensator state over ``t >= 0`` (or the whole trace).

        Each is ``(start, end, compensation_on)``; ``end`` is the time of the next run's first
        frame, and for the last run the last frame time plus the median frame period, so a
        Table 1 run at 64 Hz gives [0, 20) OFF, [20, 40) ON, [40, 60) OFF, [60, 80) ON.
        """
        t = self._signals["t"]
        dt = self._dt()
        out = []
        for sl, on in self._run_slices(include_warmup=include_warmup):
            end = float(t[sl.stop]) if sl.stop < len(t) else float(t[sl.stop - 1]) + dt
            out.append(Interval(float(t[sl.start]), end, on))
        return out

    def interval_metrics(self) -> list[dict[str, Any]]:
        """Per interval of :meth:`intervals`: error and skid statistics.

        Keys: ``start``, ``end`` [s], ``compensation`` (bool), ``n`` (frames), ``rms_e``,
        ``max_e``, ``mean_e`` (‖e*‖ [m]), ``mean_abs_e_theta``, ``max_abs_e_theta`` [rad],
        ``mean_v_sx_local_true``, ``mean_v_sy_local_true``, ``mean_abs_v_sy_local_true``,
        ``mean_v_sx_local_est``, ``mean_v_sy_local_est`` [m/s].
        """
        s = self._signals
        rows = []
        for (sl, on), iv in zip(self._run_slices(include_warmup=False), self.intervals()):
            e = s["e_norm"][sl]
            et = np.abs(s["e_theta"][sl])
            vt = s["v_s_local_true"][sl]
            ve = s["v_s_local_est"][sl]
            rows.append(
                {
                    "start": iv.start,
                    "end": iv.end,
                    "compensation": on,
                    "n": int(e.size),
                    "rms_e": _rms(e),
                    "max_e": _max(e),
                    "mean_e": _mean(e),
                    "mean_abs_e_theta": _mean(et),
                    "max_abs_e_theta": _max(et),
                    "mean_v_sx_local_true": _mean(vt[:, 0]),
                    "mean_v_sy_local_true": _mean(vt[:, 1]),
                    "mean_abs_v_sy_local_true": _mean(np.abs(vt[:, 1])),
                    "mean_v_sx_local_est": _mean(ve[:, 0]),
                    "mean_v_sy_local_est": _mean(ve[:, 1]),
                }
            )
        return rows

    def time_since_switch(self) -> np.ndarray:
        """Per frame, the time since the last compensator switch [s] (inf before the first).

        Switches are detected over the whole trace, so a change of state between the last
        warm-up frame and ``t = 0`` counts as a switch at ``t = 0``.
        """
        t = self._signals["t"]
        comp = self._signals["compensation"]
        out = np.full(len(t), np.inf)
        switches = np.flatnonzero(comp[1:] != comp[:-1]) + 1
        if switches.size:
            idx = np.searchsorted(switches, np.arange(len(t)), side="right") - 1
            has = idx >= 0
            out[has] = t[has] - t[switches[idx[has]]]
        return out

    def on_off_summary(self, *, settle: float = 0.0) -> dict[str, float]:
        """‖e*‖ over all ON frames vs all OFF frames with ``t >= 0``.

        Args:
            settle: frames less than ``settle`` seconds after a compensator switch are left out
                (the transient after toggling) [s]; must be >= 0.

        Returns:
            ``rms_on``, ``rms_off``, ``max_on``, ``max_off`` [m], ``ratio`` = rms_off / rms_on,
            ``ratio_max`` = max_off / max_on, ``n_on``, ``n_off`` (frames used), ``settle``.
            Statistics of an empty set and ratios with a zero/undefined denominator are NaN.

        Raises:
            ValueError: ``settle`` negative or not finite.
        """
        if not (math.isfinite(settle) and settle >= 0.0):
            raise ValueError(f"settle must be a finite value >= 0 [s], got {settle}")
        s = self._signals
        use = (s["t"] >= 0.0) & (self.time_since_switch() >= settle)
        on = use & s["compensation"]
        off = use & ~s["compensation"]
        e = s["e_norm"]
        out = {
            "rms_on": _rms(e[on]),
            "rms_off": _rms(e[off]),
            "max_on": _max(e[on]),
            "max_off": _max(e[off]),
            "n_on": int(on.sum()),
            "n_off": int(off.sum()),
            "settle": float(settle),
        }
        out["ratio"] = _ratio(out["rms_off"], out["rms_on"])
        out["ratio_max"] = _ratio(out["max_off"], out["max_on"])
        return out

    def skid_summary(self) -> dict[str, float]:
        """Skid-slip level over ``t >= 0`` (cf. Sec. 4.3: lateral skid ~0.1 m/s mean, ~0.2 peak).

        Returns ``mean_abs_lateral``, ``max_abs_lateral``, ``mean_lateral``, ``mean_longitudinal``
        (true v_s^l [m/s]), the same for the estimates with suffix ``_est``, ``max_abs_e_theta``
        and ``max_abs_delta_s`` [rad], ``mean_abs_omega_s`` [rad/s].
        """
        s = self._signals
        m = s["t"] >= 0.0
        vt = s["v_s_local_true"][m]
        ve = s["v_s_local_est"][m]
        return {
            "mean_abs_lateral": _mean(np.abs(vt[:, 1])),
            "max_abs_lateral": _max(np.abs(vt[:, 1])),
            "mean_lateral": _mean(vt[:, 1]),
            "mean_longitudinal": _mean(vt[:, 0]),
            "mean_abs_lateral_est": _mean(np.abs(ve[:, 1])),
            "max_abs_lateral_est": _max(np.abs(ve[:, 1])),
            "mean_lateral_est": _mean(ve[:, 1]),
            "mean_longitudinal_est": _mean(ve[:, 0]),
            "max_abs_e_theta": _max(np.abs(s["e_theta"][m])),
            "max_abs_delta_s": _max(np.abs(s["delta_s"][m])),
            "mean_abs_omega_s": _mean(np.abs(s["omega_s_true"][m])),
        }

    def summary(self, *, settle: float = 0.0) -> str:
        """Fixed-width text table: one row per interval, then the ON/OFF line and skid levels."""
        head = f"{'interval [s]':>16} {'comp':>4} {'frames':>6} {'RMS|e*| [m]':>12} " \
               f"{'max|e*| [m]':>12} {'mean|e_th| [rad]':>16} {'mean v_sy^l [m/s]':>17}"
        lines = []
        g = self._meta.get("ground")
        if g is not None:
            lines.append(f"ground {g}")
        lines += [head, "-" * len(head)]
        for r in self.interval_metrics():
            span = f"[{r['start']:g}, {r['end']:g})"
            lines.append(
                f"{span:>16} {'ON' if r['compensation'] else 'OFF':>4} {r['n']:>6d} "
                f"{r['rms_e']:>12.4f} {r['max_e']:>12.4f} {r['mean_abs_e_theta']:>16.4f} "
                f"{r['mean_v_sy_local_true']:>17.4f}"
            )
        lines.append("-" * len(head))
        o = self.on_off_summary(settle=settle)
        lines.append(
            f"OFF: RMS {o['rms_off']:.4f} m, max {o['max_off']:.4f} m ({o['n_off']} frames) | "
            f"ON: RMS {o['rms_on']:.4f} m, max {o['max_on']:.4f} m ({o['n_on']} frames) | "
            f"OFF/ON RMS ratio {o['ratio']:.2f}" + (f" (settle {settle:g} s)" if settle else "")
        )
        k = self.skid_summary()
        lines.append(
            f"lateral skid |v_sy^l|: mean {k['mean_abs_lateral']:.4f} m/s, peak "
            f"{k['max_abs_lateral']:.4f} m/s | mean v_sx^l {k['mean_longitudinal']:.4f} m/s | "
            f"max |e_th| {k['max_abs_e_theta']:.4f} rad"
        )
        return "\n".join(lines)
