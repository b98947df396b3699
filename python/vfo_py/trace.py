"""One recorded experiment (Michałek et al., AMCS 2009, Sec. 4.3) and its error / skid metrics.

A :class:`Trace` holds the signals the experiment runner records at the 64 Hz vision rate, one
row per frame, plus free-form metadata (ground, seed, config TOML text, trajectory, version).
Time ``t`` is measured from the end of the warm-up, so ``t >= 0`` is Table 1's time axis and
warm-up samples have ``t < 0``; every metric uses the ``t >= 0`` samples only. The metrics are
defined in :mod:`vfo_py.metrics`; the methods here call them on this trace.

Symbols follow the paper: ``e_norm`` is ‖e*‖ (position error norm, Figs. 4, 9, 14), ``e_theta``
is e_θ (Figs. 5, 10, 15), ``v_s_local_*`` is [v_sx^l, v_sy^l] = Rᵀ(θ) v_s* (longitudinal,
lateral; Figs. 6, 11, 16).

This module needs numpy only (pandas for :meth:`Trace.to_pandas`, matplotlib for the figures of
:meth:`Trace.write_products`); it does not import the compiled core.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator, Mapping

import numpy as np

from vfo_py import _core, metrics
from vfo_py.atomic import atomic_open
from vfo_py.metrics import Interval

if TYPE_CHECKING:
    import pandas

__all__ = ["Interval", "Trace", "REQUIRED_SIGNALS", "OPTIONAL_SIGNALS", "META_KEY", "COMPONENT_LABELS",
           "SIGNAL_UNITS", "CSV_DIGITS", "PRODUCT_PATTERNS"]

#: The signals a trace may lack (a station log records no plant truth; older traces lack the rest).
_OPTIONAL = ("theta_a", "e_a", "wheel_speeds", "wheel_scale", "omega_s_est_raw", "v_s_est_raw",
             "v_s_local_est_raw", "frame_valid")
#: The core's list of recorded signals (ExperimentTrace::for_each_signal): name, columns, units,
#: component labels, boolean.
_CORE_SIGNALS = _core.trace_signals()
#: e_theta is e's θ column as a scalar signal of its own (the paper's Figs. 5, 10, 15).
_E_THETA = ("e_theta", 1, ("rad",), (), False)


def _row(columns: int, components: tuple[str, ...]) -> tuple[int, ...]:
    return (columns,) if components else ()


def _signals() -> list[tuple[str, int, tuple[str, ...], tuple[str, ...], bool]]:
    out = []
    for signal in _CORE_SIGNALS:
        out.append(signal)
        if signal[0] == "e_norm":
            out.append(_E_THETA)
    return out


#: Required signals and the shape of one row (() for a scalar per frame).
REQUIRED_SIGNALS: dict[str, tuple[int, ...]] = {
    name: _row(cols, comps) for name, cols, _, comps, _ in _signals() if name not in _OPTIONAL}

#: Row shapes checked when these optional signals are present.
OPTIONAL_SIGNALS: dict[str, tuple[int, ...]] = {
    name: _row(cols, comps) for name, cols, _, comps, _ in _signals() if name in _OPTIONAL}

#: Boolean signals (stored as bool, written to CSV as 0/1).
BOOL_SIGNALS = tuple(name for name, _, _, _, boolean in _signals() if boolean)

#: Names of the files a run's product folder holds (:meth:`Trace.write_products`; ``vfo paper``
#: adds its path figure and report), as glob patterns: an existing folder of only these is replaced.
PRODUCT_PATTERNS: tuple[str, ...] = ("trace.npz", "trace.csv", "summary.txt", "fig_*.png", "report.md",
                                     "skid_map.txt")

#: npz key holding the metadata as a JSON string.
META_KEY = "meta_json"

#: Component labels of the vector signals (columns ``q_theta``, ``v_s_est_x``, ``wheel_speeds_left``).
COMPONENT_LABELS: dict[str, tuple[str, ...]] = {name: comps for name, _, _, comps, _ in _signals() if comps}

#: Unit of every recorded signal (one per component for the poses); ``-``: dimensionless or 0/1.
SIGNAL_UNITS: dict[str, str | tuple[str, ...]] = {
    name: units[0] if len(units) == 1 else units for name, _, units, _, _ in _signals()}

#: Significant digits of the CSV numbers (well below the vision noise, ~1e-4 m).
CSV_DIGITS = 9


def _check_npz(path: Path) -> None:
    """Raises ValueError unless `path` is a zip of ``.npy`` members, each holding exactly the
    bytes its header's shape and dtype call for (an npz is a zip: a member's uncompressed size is
    in the archive's directory)."""
    import zipfile

    try:
        with zipfile.ZipFile(path) as archive:
            for info in archive.infolist():
                with archive.open(info) as member:
                    version = np.lib.format.read_magic(member)
                    read_header = {(1, 0): np.lib.format.read_array_header_1_0,
                                   (2, 0): np.lib.format.read_array_header_2_0}.get(version)
                    if read_header is None:
                        raise ValueError(f"member {info.filename!r}: .npy format {version} is not read here")
                    shape, _, dtype = read_header(member)
                    if dtype.hasobject:
                        raise ValueError(f"member {info.filename!r} holds Python objects")
                    need = int(np.prod(shape, dtype=object)) * dtype.itemsize
                    have = info.file_size - member.tell()
                    if need != have:
                        raise ValueError(f"member {info.filename!r}: its header asks for {need} bytes, it holds {have}")
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, SyntaxError) as exc:
        raise ValueError(f"{path}: not a vfo trace (.npz): {exc}") from None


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
        with atomic_open(path, "wb") as fh:
            np.savez_compressed(fh, **self._signals, **{META_KEY: np.array(json.dumps(self._meta))})
        return path

    @classmethod
    def from_npz(cls, path: str | os.PathLike) -> "Trace":
        """Loads a trace written by :meth:`to_npz` (``allow_pickle=False``).

        Raises:
            ValueError: as for the constructor, if ``meta_json`` is not valid JSON, or if the
                file is not an npz archive of arrays whose headers agree with their sizes
                (checked before anything is read: a crafted header cannot make it allocate).
        """
        _check_npz(Path(path))
        with np.load(Path(path), allow_pickle=False) as z:
            signals = {k: z[k] for k in z.files if k != META_KEY}
            meta: dict[str, Any] = {}
            if META_KEY in z.files:
                try:
                    meta = json.loads(str(z[META_KEY][()]))
                except json.JSONDecodeError as exc:
                    raise ValueError(f"{path}: {META_KEY!r} is not valid JSON: {exc}") from None
        return cls(signals, meta)

    def columns(self) -> list[tuple[str, str, np.ndarray]]:
        """The trace as flat columns: ``(name, unit, values)``, one per scalar component.

        The naming rule of the CSV and of :meth:`to_pandas`: a scalar signal keeps its name
        (``e_norm``), a vector signal gives ``<signal>_<component>`` with the labels of
        :data:`COMPONENT_LABELS` (``q_theta``, ``v_s_est_raw_x``, ``wheel_speeds_left``) or the
        index. Units come from :data:`SIGNAL_UNITS` (``?`` for a signal not listed there). A
        scalar signal that is the same data as a component of that name (``e_theta``, the θ
        component of ``e``) is one column.

        Raises:
            ValueError: two different signals would give the same column name.
        """
        cols: dict[str, tuple[str, np.ndarray]] = {}
        for key, arr in self._signals.items():
            unit = SIGNAL_UNITS.get(key, "?")
            if arr.ndim == 1:
                parts = [(key, unit if isinstance(unit, str) else "?", arr)]
            else:
                flat = arr.reshape(len(self), -1)
                labels = COMPONENT_LABELS.get(key)
                if labels is None or len(labels) != flat.shape[1]:
                    labels = tuple(str(i) for i in range(flat.shape[1]))
                units = unit if isinstance(unit, tuple) and len(unit) == len(labels) else (unit,) * len(labels)
                parts = [(f"{key}_{label}", u if isinstance(u, str) else "?", flat[:, i])
                         for i, (label, u) in enumerate(zip(labels, units))]
            for name, u, values in parts:
                if name in cols:
                    if not np.array_equal(cols[name][1], values, equal_nan=values.dtype.kind == "f"):
                        raise ValueError(f"column name {name!r} is given by two different signals")
                    continue
                cols[name] = (u, values)
        return [(name, u, values) for name, (u, values) in cols.items()]

    def csv_columns(self) -> list[str]:
        """CSV header: ``<column> [<unit>]`` for each of :meth:`columns`, e.g. ``q_theta [rad]``."""
        return [f"{name} [{unit}]" for name, unit, _ in self.columns()]

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Writes one header line (:meth:`csv_columns`) and one row per frame, numbers with
        :data:`CSV_DIGITS` significant digits, booleans as 0/1.

        Metadata is not written (use :meth:`to_npz`, which is also the exact format). Returns the path.
        """
        path = Path(path)
        cols = self.columns()
        table = np.column_stack([v.astype(float) for _, _, v in cols]) if cols else np.empty((len(self), 0))
        header = ",".join(f"{name} [{unit}]" for name, unit, _ in cols)
        with atomic_open(path, "w", encoding="utf-8") as fh:
            np.savetxt(fh, table, delimiter=",", header=header, comments="", fmt=f"%.{CSV_DIGITS}g")
        return path

    def write_products(self, out: str | os.PathLike, *, figures: bool = True, ground: str | None = None,
                       show_warmup: bool = False, summary_extra: str = "",
                       skid_map: Any = None) -> dict[str, Any]:
        """Writes the products of a run into the folder ``out``: ``trace.npz`` (:meth:`to_npz`),
        ``trace.csv`` (:meth:`to_csv`), ``summary.txt`` (:meth:`summary`, then ``summary_extra``
        if given), with ``figures`` the five time plots (:func:`vfo_py.plots.write_figures`,
        titled with ``ground``: default the metadata's) and, given a ``skid_map``
        (:class:`vfo_py._core.SkidMemory`), its map file ``skid_map.txt`` (the format of
        ``[learning] map_file``).

        The files are written into a temporary folder that then takes ``out``'s place as a whole
        (:func:`vfo_py.atomic.atomic_directory`): ``out`` holds one run's products, all or none,
        whatever interrupts the writing. An existing ``out`` is replaced only if it holds nothing
        but products (:data:`PRODUCT_PATTERNS`).

        Returns:
            ``{"trace": path, "csv": path, "summary": path, "figures": {name: path}}`` (no
            figures: an empty dict), and ``"skid_map": path`` when one was given.

        Raises:
            ValueError: ``out`` exists and holds other files, or is not a directory.
        """
        from vfo_py import atomic, plots

        out = Path(out)
        with atomic.atomic_directory(out, replaces=PRODUCT_PATTERNS) as tmp:
            self.to_npz(tmp / "trace.npz")
            self.to_csv(tmp / "trace.csv")
            text = self.summary() + "\n" + (summary_extra.rstrip("\n") + "\n" if summary_extra else "")
            atomic.write_text(tmp / "summary.txt", text)
            label = str(self._meta.get("ground", "")) if ground is None else ground
            drawn = plots.write_figures(self, tmp, ground=label, show_warmup=show_warmup) if figures else {}
            if skid_map is not None:
                skid_map.save(str(tmp / "skid_map.txt"))
        written = {"trace": out / "trace.npz", "csv": out / "trace.csv", "summary": out / "summary.txt",
                   "figures": {name: out / path.name for name, path in drawn.items()}}
        if skid_map is not None:
            written["skid_map"] = out / "skid_map.txt"
        return written

    def to_pandas(self) -> "pandas.DataFrame":
        """The trace as a DataFrame: one row per frame, the columns of :meth:`columns` (booleans
        stay bool), units in ``df.attrs["units"]`` and the metadata in ``df.attrs["meta"]``.

        Raises:
            ImportError: pandas is not installed (``pip install 'vfo[pandas]'``).
        """
        try:
            import pandas
        except ImportError as exc:
            raise ImportError("Trace.to_pandas needs pandas: pip install 'vfo[pandas]' "
                              "(make install installs it)") from exc
        cols = self.columns()
        df = pandas.DataFrame({name: np.array(values) for name, _, values in cols})
        df.attrs["units"] = {name: unit for name, unit, _ in cols}
        df.attrs["meta"] = self.meta
        return df

    # ------------------------------------------------------------------ intervals and metrics
    # The definitions live in vfo_py.metrics; these methods are the same functions on this trace.

    def intervals(self, *, include_warmup: bool = False) -> list[Interval]:
        """:func:`vfo_py.metrics.intervals`: runs of one compensator state over ``t >= 0``
        (``include_warmup``: the whole trace), e.g. [0, 20) OFF, [20, 40) ON, ... for Table 1."""
        return metrics.intervals(self._signals, include_warmup=include_warmup)

    def interval_metrics(self, *, settle: float = metrics.DEFAULT_SETTLE) -> list[dict[str, Any]]:
        """:func:`vfo_py.metrics.interval_metrics`: per-interval ‖e*‖, e_θ and skid statistics
        over the window (``settle`` s left out after each compensator switch)."""
        return metrics.interval_metrics(self._signals, settle=settle)

    def time_since_switch(self) -> np.ndarray:
        """:func:`vfo_py.metrics.time_since_switch`: per frame, the time since the last
        compensator switch [s] (inf before the first)."""
        return metrics.time_since_switch(self._signals)

    def on_off_summary(self, *, settle: float = metrics.DEFAULT_SETTLE) -> dict[str, float]:
        """:func:`vfo_py.metrics.on_off`: ‖e*‖ over all ON vs all OFF frames of the window.

        Raises:
            ValueError: ``settle`` negative or not finite.
        """
        return metrics.on_off(self._signals, settle=settle)

    def skid_summary(self) -> dict[str, float]:
        """:func:`vfo_py.metrics.skid`: skid-slip levels over ``t >= 0``."""
        return metrics.skid(self._signals)

    def summary(self, *, settle: float = metrics.DEFAULT_SETTLE) -> str:
        """Fixed-width text table: one row per interval, then the ON and OFF line with
        ``ratio_on_off`` (RMS ON / RMS OFF, lower is better) and the skid levels.

        ‖e*‖ and e_θ statistics use the window of ``settle`` (named in the header and below the
        table); the skid levels use every frame with ``t >= 0``.
        """
        win = metrics.window_name(settle)
        rms_col, max_col = f"RMS|e*| {win} [m]", f"max|e*| {win} [m]"
        head = f"{'interval [s]':>16} {'comp':>4} {'frames':>6} {rms_col:>12} " \
               f"{max_col:>12} {'mean|e_th| [rad]':>16} {'mean v_sy^l [m/s]':>17}"
        lines = []
        g = self._meta.get("ground")
        if g is not None:
            lines.append(f"ground {g}")
        lines += [head, "-" * len(head)]
        for r in self.interval_metrics(settle=settle):
            span = f"[{r['start']:g}, {r['end']:g})"
            lines.append(
                f"{span:>16} {'ON' if r['compensation'] else 'OFF':>4} {r['n']:>6d} "
                f"{r['rms_e']:>{len(rms_col)}.4f} {r['max_e']:>{len(max_col)}.4f} "
                f"{r['mean_abs_e_theta']:>16.4f} {_known(r['mean_v_sy_local_true'], 17)}"
            )
        lines.append("-" * len(head))
        lines.append(metrics.window_text(settle))
        o = self.on_off_summary(settle=settle)

        def num(value: float, spec: str, unit: str = "") -> str:  # a state with no frames has no figure
            return f"{value:{spec}}{unit}" if np.isfinite(value) else "n/a"

        lines.append(
            f"OFF {win}: RMS {num(o['rms_off'], '.4f', ' m')}, max {num(o['max_off'], '.4f', ' m')} ({o['n_off']} frames) | "
            f"ON {win}: RMS {num(o['rms_on'], '.4f', ' m')}, max {num(o['max_on'], '.4f', ' m')} ({o['n_on']} frames) | "
            f"ratio_on_off (RMS ON / OFF) {num(o['ratio_on_off'], '.2f')}"
        )
        k = self.skid_summary()
        if np.isnan(self._signals["v_s_local_true"]).all():  # a station's log: no true skid in it
            lines.append(f"true skid: not recorded (a simulation knows it) | max |e_th| {k['max_abs_e_theta']:.4f} rad")
        else:
            lines.append(
                f"lateral skid |v_sy^l| (t >= 0): mean {k['mean_abs_lateral']:.4f} m/s, peak "
                f"{k['max_abs_lateral']:.4f} m/s | mean v_sx^l {k['mean_longitudinal']:.4f} m/s | "
                f"max |e_th| {k['max_abs_e_theta']:.4f} rad"
            )
        return "\n".join(lines)


def _known(x: float, width: int) -> str:
    """``x`` as a table cell (4 decimals), "n/a" for a statistic of a signal not recorded (NaN)."""
    return f"{'n/a':>{width}}" if np.isnan(x) else f"{x:>{width}.4f}"
