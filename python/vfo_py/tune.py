"""``vfo tune``: filter noises from a recorded run, then the skid-slip estimator's parameters by
simulation (issue "compensation without hand tuning", point 2).

1. **Noises from the data.** The recording's measured frames (the vision poses of an LCM log, or
   for a simulated trace the frames the simulator's own :class:`vfo_py._core.VisionSensor`
   produced, rebuilt bit for bit from the trace's true pose, seed and config) give, per axis θ, x, y:

   * σy, the measurement noise of (28), by the difference-based variance estimator of Rice (1984)
     and Hall, Kay & Titterington (1990, Biometrika 77(3):521–528): the k-th difference
     Δᵏy = Δᵏs + Δᵏε of a smooth pose s plus white noise ε has E[(Δᵏy)²] ≈ C(2k, k)·σy²
     once Δᵏs is negligible, so σ̂y² = mean((Δᵏy)²) / C(2k, k). k = :data:`DIFFERENCE_ORDER` (4):
     at 64 Hz the robot's own motion leaves < 0.2 % of the variance there (orders 3 to 6 are
     reported as a check). No motion model enters, so σy is not confounded with process noise.
   * σa, the acceleration process noise of (27), by maximum likelihood on the innovations of
     the filter itself (the prediction-error decomposition of the Gaussian likelihood:
     Schweppe 1965, IEEE Trans. IT-11(1):61–70; Harvey 1989, *Forecasting, structural time
     series models and the Kalman filter*, §3.4): ℓ(σa) = −½ Σₖ (log Sₖ + νₖ²/Sₖ) over the
     innovations νₖ (variances Sₖ) of :class:`vfo_py._core.KalmanAxis` run with σy = σ̂y and
     the recording's σq, σv, maximised over log σa (grid, then golden section). Its 95 %
     interval is the profile-likelihood one, ℓ ≥ ℓmax − χ²₁(0.95)/2. x and y share one
     [filter.position]: their likelihoods are summed.
   * Consistency checks (Bar-Shalom, Li & Kirubarajan 2001, §5.4; Mehra 1970, IEEE Trans.
     AC-15(2):175–184): the mean normalised innovation squared (NIS, 1 for a consistent filter)
     and the lag-1 autocorrelation of the normalised innovations (0 for a white sequence), for
     the recording's filter and for the estimated one.

2. **The estimator's parameters** are chosen on the simulator configured like the recording
   (its TOML, its ground, with the camera noise and the filter noises set to the estimates), by
   the smallest mean RMS ‖e*‖ over the compensator-ON frames over the seeds (``rms_on`` of
   :func:`vfo_py.metrics.on_off`, whole intervals). Why ``rms_on`` and not the OFF/ON ratio:
   the compensator's job is the error while it is ON, and the OFF error barely depends on the
   estimator, so the ratio only adds the OFF intervals' noise to the objective. Kind ``paper``:
   a cyclic coordinate search of δω, δx, δy over a grid in [0, 1]; kind ``observer``: one
   "bandwidth" scale of its random-walk rates (skid, yaw skid, coefficient, drift) on a log grid,
   the measurement side (position/heading noise) following the estimated σy. Every candidate
   set runs as one :func:`vfo_py.sweep.run_sweep`, with its progress bar, on the sweep's backend
   (:func:`vfo_py.sweep.map_parallel`: the process pool, or Dask with ``scheduler`` /
   ``dask_local``; a ``dask_local`` cluster is started once for the whole search).

3. :func:`tune` writes ``tune.toml`` (the changed keys only, commented) and ``tune.md`` (noise
   estimates against the configured truth when known, the search table).
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import statistics
from math import comb
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence

import numpy as np

from vfo_py import _core, atomic
from vfo_py import config as config_io
from vfo_py.trace import Trace

__all__ = [
    "Recording", "AxisNoise", "NoiseEstimate", "SearchResult", "TuneResult",
    "recording_from_trace", "recording_from_log", "load_recording", "estimate_noise",
    "simulation_config", "search", "fragment_toml", "report_markdown", "tune",
    "DIFFERENCE_ORDER", "OBSERVER_RATE_KEYS", "PAPER_KEYS",
]

#: Order k of the difference-based σy estimator.
DIFFERENCE_ORDER = 4
#: Innovations left out at the start while the filter forgets its diffuse P0 [frames].
BURN_IN = 32
#: χ²₁(0.95) / 2: the profile-likelihood drop that bounds a 95 % interval.
_CHI2_HALF = 1.920729
#: The observer's random-walk rates scaled together by the "bandwidth" search.
OBSERVER_RATE_KEYS = ("estimator.skid_rate", "estimator.yaw_skid_rate", "estimator.coefficient_rate",
                      "estimator.drift_rate")
#: The paper estimator's cautious coefficients (30)–(32).
PAPER_KEYS = ("estimator.delta_omega", "estimator.delta_x", "estimator.delta_y")
_PAPER_GRID = (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)
_PAPER_GRID_QUICK = (0.2, 0.45, 0.7)
_OBSERVER_GRID = tuple(2.0 ** e for e in range(-4, 5))  # 1/16 … 16
_OBSERVER_GRID_QUICK = (0.25, 1.0, 4.0)
#: --quick: a short schedule (OFF for the first 4 s, then ON) instead of the recording's.
_QUICK_SCHEDULE = {"experiment.warmup": 2.0, "experiment.duration": 16.0, "experiment.compensation_on": [[4.0, 16.0]]}
_AXES = ("theta", "x", "y")


# ---------------------------------------------------------------------------- the recording


@dataclasses.dataclass(frozen=True)
class Recording:
    """The measured frames of a run and the configuration it ran with.

    Attributes:
        t: frame exposure times [s], increasing.
        pose: (N, 3) measured [θ (wrapped), x, y] [rad, m, m]; NaN where ``valid`` is False.
        valid: the frame carried a pose.
        config_text: the run's TOML (as the C++ writer prints it).
        source: what the frames came from (for the report).
        truth: the configured camera noise ``{"theta": σ, "position": σ}`` when the run was
            simulated from ``config_text`` (a trace, or a log of vfo-robot-sim), else None.
    """

    t: np.ndarray
    pose: np.ndarray
    valid: np.ndarray
    config_text: str
    source: str
    truth: dict[str, float] | None = None


def _truth(cfg: Any) -> dict[str, float]:
    s = cfg.experiment.sensor
    return {"theta": float(s.sigma_theta), "position": float(s.sigma_position)}


def recording_from_trace(*, trace: Trace, source: str = "trace") -> Recording:
    """The frames of a simulated trace (``vfo run`` / ``vfo paper``).

    A trace records the true pose ``q``, not the measured one; the measurement is rebuilt by
    running the simulator's camera (same parameters, seed and call sequence as
    :class:`vfo_py._core.ClosedLoopSim`: one ``capture(t, q)`` per row) over the trace, which gives
    the very frames the loop received (checked against ``frame_valid``).

    Raises:
        ValueError: the trace has no ``config``/``seed`` metadata (not a simulation), or the rebuilt
            frames disagree with its ``frame_valid`` (another simulator version or config).
    """
    meta = trace.meta
    if "config" not in meta or "seed" not in meta:
        raise ValueError("the trace has no 'config' and 'seed' metadata: not a simulated run, "
                         "its measured frames cannot be rebuilt (use the LCM log of the run)")
    cfg = config_io.loads(meta["config"])
    params = cfg.experiment.sensor
    params.seed = int(meta["seed"])
    sensor = _core.VisionSensor(params)
    frames = [sensor.capture(t_k, q_k) for t_k, q_k in zip(trace.t, trace.q)]
    valid = np.array([f.valid for f in frames], dtype=bool)
    if "frame_valid" in trace and not np.array_equal(valid, trace["frame_valid"]):
        raise ValueError("the rebuilt camera frames disagree with the trace's frame_valid: the trace "
                         "was not written by this simulator with its recorded config and seed")
    keep = np.array([math.isfinite(f.t) for f in frames])  # latency warm-up: nothing delivered
    t = np.array([f.t for f in frames])[keep]
    pose = np.array([[f.theta, f.x, f.y] for f in frames])[keep]
    return Recording(t=t, pose=pose, valid=valid[keep], config_text=config_io.dumps(cfg), source=source,
                     truth=_truth(cfg))


def recording_from_log(*, log_path: str | Path, config: str | Path | None = None,
                       channel: str | None = None) -> Recording:
    """The vision frames of an ``lcm-logger`` log (channel VISION_POSE by default).

    Frames that do not decode, carry a non-finite pose while marked valid, or do not advance
    utime are left out, as the station rejects them. ``config`` is the TOML the run used (None:
    the built-in defaults); with it ``truth`` holds its camera noise (the truth when the frames
    came from vfo-robot-sim on that config).

    Raises:
        FileNotFoundError: no such log. ValueError: fewer than 2·(k+1) valid frames, or a bad config.
    """
    from vfo_py import replay

    t, pose, valid = replay.vision_frames(log_path=log_path, channel=channel)
    if int(valid.sum()) < 2 * (DIFFERENCE_ORDER + 1):
        raise ValueError(f"{log_path}: only {int(valid.sum())} valid vision frames; too few to estimate noise")
    cfg = config_io.load(config) if config is not None else config_io.defaults()
    return Recording(t=t, pose=pose, valid=valid, config_text=config_io.dumps(cfg), source=f"LCM log {log_path}",
                     truth=_truth(cfg) if config is not None else None)


def load_recording(*, path: str | Path, config: str | Path | None = None) -> Recording:
    """A ``.npz`` trace (:func:`recording_from_trace`) or an LCM log (:func:`recording_from_log`)."""
    path = Path(path)
    if path.suffix == ".npz":
        if config is not None:
            raise ValueError("a trace carries its own config; --config is for LCM logs")
        return recording_from_trace(trace=Trace.from_npz(path), source=f"trace {path}")
    return recording_from_log(log_path=path, config=config)


# ---------------------------------------------------------------------------- noise estimates


@dataclasses.dataclass(frozen=True)
class AxisNoise:
    """Noise estimates of one filter axis (``theta``, ``x``, ``y``, or ``position`` = x and y).

    Attributes:
        sigma_y: measurement noise σy [m | rad] (difference-based); ``sigma_y_ci`` its 95 % interval.
        sigma_y_by_order: σ̂y from the differences of order 3 … 6 (a check of the order).
        sigma_a: ML acceleration process noise σa [m/s² | rad/s² per step]; ``sigma_a_ci`` its 95 %
            profile-likelihood interval (an end at the searched range's edge is open).
        n: differences (σy) and innovations (σa) used.
        nis_configured / whiteness_configured: mean NIS and lag-1 autocorrelation of the
            normalised innovations of the recording's filter; ``*_estimated``: with the estimates.
    """

    axis: str
    sigma_y: float
    sigma_y_ci: tuple[float, float]
    sigma_y_by_order: dict[int, float]
    sigma_a: float
    sigma_a_ci: tuple[float, float]
    n: int
    nis_configured: float
    whiteness_configured: float
    nis_estimated: float
    whiteness_estimated: float


@dataclasses.dataclass(frozen=True)
class NoiseEstimate:
    """Per-axis estimates; ``theta`` and ``position`` are what the two filter tables take."""

    theta: AxisNoise
    x: AxisNoise
    y: AxisNoise
    position: AxisNoise
    configured: dict[str, float]  # the recording's filter.*.sigma_y / sigma_a

    def overrides(self) -> dict[str, float]:
        """The filter and camera keys set to the estimates (the simulated world is the measured one)."""
        return {
            "filter.theta.sigma_y": self.theta.sigma_y, "filter.theta.sigma_a": self.theta.sigma_a,
            "filter.position.sigma_y": self.position.sigma_y, "filter.position.sigma_a": self.position.sigma_a,
            "sensor.sigma_theta": self.theta.sigma_y, "sensor.sigma_position": self.position.sigma_y,
        }


def _series(rec: Recording, axis: int) -> np.ndarray:
    y = np.where(rec.valid, rec.pose[:, axis], np.nan)
    if axis == 0:  # θ arrives wrapped: unwrap over the valid frames
        ok = np.isfinite(y)
        y[ok] = np.unwrap(y[ok])
    return y


def _differences(t: np.ndarray, y: np.ndarray, order: int) -> np.ndarray:
    """Δᵏy over windows of order+1 consecutive valid frames on the nominal period."""
    d = np.diff(y, order)
    dt = np.diff(t)
    period = float(np.median(dt))
    regular = np.abs(dt - period) <= 1e-6 * period
    windows = np.ones(d.shape, dtype=bool)
    for j in range(order):
        windows &= regular[j : j + d.size]
    d = d[windows]
    return d[np.isfinite(d)]


def _difference_variance(t: np.ndarray, ys: Sequence[np.ndarray], order: int) -> tuple[float, int]:
    d = np.concatenate([_differences(t, y, order) for y in ys])
    return float(np.mean(d * d) / comb(2 * order, order)), int(d.size)


def _relative_se_of_variance(order: int, n: int) -> float:
    # Var(mean(d²)) for d = Δᵏε: 2σ⁴/n · Σ_l ρ_l², ρ_l = C(2k, k+l)/C(2k, k) (overlapping differences).
    c0 = comb(2 * order, order)
    rho2 = sum((comb(2 * order, order + abs(lag)) / c0) ** 2 for lag in range(-order, order + 1))
    return math.sqrt(2.0 * rho2 / max(n, 1))


def _innovations(t: np.ndarray, y: np.ndarray, params: Any) -> tuple[np.ndarray, np.ndarray]:
    """Innovations ν and their variances S of the filter (27)–(28) on one series (NaN = missing:
    predict only, as PoseFilter does)."""
    axis = _core.KalmanAxis(params)
    r = params.sigma_y ** 2
    nu, s = [], []
    previous = None
    for t_k, y_k in zip(t, y):
        finite = math.isfinite(y_k)
        if not axis.initialised:
            if finite:
                axis.initialise(float(y_k))
                previous = t_k
            continue
        axis.predict(float(t_k - previous))
        previous = t_k
        if finite:
            nu.append(y_k - axis.state[0])
            s.append(axis.covariance[0, 0] + r)
            axis.correct(float(y_k))
    return np.asarray(nu[BURN_IN:]), np.asarray(s[BURN_IN:])


def _with(params: Any, **changes: float) -> Any:
    fields = {name: getattr(params, name) for name in type(params)._fields}
    fields.update(changes)
    return _core.KalmanAxisParams(**fields)


def _log_likelihood(t: np.ndarray, ys: Sequence[np.ndarray], params: Any) -> float:
    total = 0.0
    for y in ys:
        nu, s = _innovations(t, y, params)
        total += -0.5 * float(np.sum(np.log(2.0 * math.pi * s) + nu * nu / s))
    return total


def _consistency(t: np.ndarray, ys: Sequence[np.ndarray], params: Any) -> tuple[float, float]:
    """Mean NIS and lag-1 autocorrelation of the normalised innovations."""
    e = [nu / np.sqrt(s) for nu, s in (_innovations(t, y, params) for y in ys)]
    nis = float(np.mean(np.concatenate([x * x for x in e])))
    lag1 = float(np.mean(np.concatenate([x[1:] * x[:-1] for x in e])) / nis)
    return nis, lag1


def _ml_sigma_a(t: np.ndarray, ys: Sequence[np.ndarray], params: Any) -> tuple[float, tuple[float, float]]:
    """ML σa (log grid over 10⁻³ … 10² × the configured value, golden section around the best)
    and its profile-likelihood 95 % interval."""
    start = max(params.sigma_a, 1e-6)
    cache: dict[float, float] = {}

    def ll(log10_sa: float) -> float:
        if log10_sa not in cache:
            cache[log10_sa] = _log_likelihood(t, ys, _with(params, sigma_a=10.0 ** log10_sa))
        return cache[log10_sa]

    lo_edge, hi_edge = math.log10(start) - 3.0, math.log10(start) + 2.0
    grid = np.linspace(lo_edge, hi_edge, 21)
    values = [ll(float(g)) for g in grid]
    i = int(np.argmax(values))
    a, b = float(grid[max(i - 1, 0)]), float(grid[min(i + 1, grid.size - 1)])
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    while b - a > 0.005:
        c, d = b - golden * (b - a), a + golden * (b - a)
        if ll(c) >= ll(d):
            b = d
        else:
            a = c
    best = max(cache, key=cache.get)
    floor = cache[best] - _CHI2_HALF

    def bound(edge: float) -> float:
        if ll(edge) >= floor:
            return edge  # open: the interval reaches the searched range's edge
        inside, outside = best, edge
        while abs(outside - inside) > 0.005:
            mid = 0.5 * (inside + outside)
            inside, outside = (mid, outside) if ll(mid) >= floor else (inside, mid)
        return inside

    return 10.0 ** best, (10.0 ** bound(lo_edge), 10.0 ** bound(hi_edge))


def _axis_noise(name: str, t: np.ndarray, ys: Sequence[np.ndarray], configured: Any) -> AxisNoise:
    var, n = _difference_variance(t, ys, DIFFERENCE_ORDER)
    if not var > 0.0:
        raise ValueError(f"axis {name}: the measured frames carry no noise (σy estimate {var}); nothing to estimate")
    sigma_y = math.sqrt(var)
    half = 1.96 * 0.5 * _relative_se_of_variance(DIFFERENCE_ORDER, n)  # σ = √var: half the relative error
    by_order = {k: math.sqrt(_difference_variance(t, ys, k)[0]) for k in range(3, 7)}
    fitted = _with(configured, sigma_y=sigma_y)
    sigma_a, sigma_a_ci = _ml_sigma_a(t, ys, fitted)
    estimated = _with(fitted, sigma_a=sigma_a)
    nis_c, white_c = _consistency(t, ys, configured)
    nis_e, white_e = _consistency(t, ys, estimated)
    return AxisNoise(axis=name, sigma_y=sigma_y, sigma_y_ci=(sigma_y * (1.0 - half), sigma_y * (1.0 + half)),
                     sigma_y_by_order=by_order, sigma_a=sigma_a, sigma_a_ci=sigma_a_ci, n=n,
                     nis_configured=nis_c, whiteness_configured=white_c,
                     nis_estimated=nis_e, whiteness_estimated=white_e)


def estimate_noise(*, recording: Recording) -> NoiseEstimate:
    """σy and σa per axis from the recording's frames (see the module docstring for the method).

    σq and σv stay at the recording's values. Raises ValueError when the frames carry no noise.
    """
    cfg = config_io.loads(recording.config_text)
    filt = cfg.experiment.loop.filter
    t = recording.t
    theta, x, y = (_series(recording, i) for i in range(3))
    return NoiseEstimate(
        theta=_axis_noise("theta", t, [theta], filt.theta),
        x=_axis_noise("x", t, [x], filt.position),
        y=_axis_noise("y", t, [y], filt.position),
        position=_axis_noise("position", t, [x, y], filt.position),
        configured={"filter.theta.sigma_y": filt.theta.sigma_y, "filter.theta.sigma_a": filt.theta.sigma_a,
                    "filter.position.sigma_y": filt.position.sigma_y,
                    "filter.position.sigma_a": filt.position.sigma_a},
    )


# ---------------------------------------------------------------------------- the search


def simulation_config(*, recording: Recording, noise: NoiseEstimate | None, kind: str | None = None,
                      quick: bool = False, filter_noise: bool = True) -> str:
    """The TOML of the simulator configured like the recording: its config with the camera and
    (``filter_noise``) the filter noises set to ``noise`` (None: as recorded), ``estimator.kind`` =
    ``kind`` (None: as recorded), the --quick schedule if asked, and the compensator ON
    throughout when the recording's schedule never switches it ON (a station run)."""
    cfg = config_io.loads(recording.config_text)
    changes: dict[str, Any] = dict(noise.overrides()) if noise is not None else {}
    if not filter_noise:
        changes = {k: v for k, v in changes.items() if not k.startswith("filter.")}
    if kind is not None:
        changes["estimator.kind"] = kind
    if quick:
        changes.update(_QUICK_SCHEDULE)
    config_io.apply_overrides(cfg, changes)
    if not cfg.experiment.schedule.compensation_on:
        config_io.apply_overrides(cfg, {"experiment.compensation_on": [[0.0, cfg.experiment.schedule.duration]]})
    return config_io.dumps(cfg)


def _values(toml_text: str) -> dict[str, Any]:
    """Every key of a config TOML as ``section.key`` → value (the C++ reader's view)."""
    out: dict[str, Any] = {}

    def walk(table: Mapping[str, Any], prefix: str) -> None:
        for key, value in table.items():
            if isinstance(value, Mapping):
                walk(value, f"{prefix}{key}.")
            else:
                out[f"{prefix}{key}"] = value

    walk(_core.parse_toml(toml_text), "")
    return out


@contextlib.contextmanager
def _backend(*, scheduler: str | None, dask_local: int | None) -> Iterator[str | None]:
    """The Dask scheduler address the sweeps of one search share: ``scheduler`` itself, or a
    LocalCluster of ``dask_local`` workers started once for all of them (not once per sweep);
    None for the process pool."""
    from vfo_py import sweep

    if scheduler is not None and dask_local is not None:
        raise ValueError("give either scheduler or dask_local, not both")
    if dask_local is None:
        yield scheduler
        return
    if isinstance(dask_local, bool) or not isinstance(dask_local, int) or dask_local < 1:
        raise ValueError(f"dask_local must be an integer >= 1, got {dask_local!r}")
    client = sweep._dask_client(scheduler=None, workers=dask_local)
    try:
        yield client.scheduler.address
    finally:
        client.close()


def _evaluate(*, config: str, cases: Sequence[Mapping[str, float]], seeds: Sequence[int], workers: int,
              progress: bool, scheduler: str | None = None) -> list[dict[str, Any]]:
    """One sweep of ``cases`` × ``seeds`` on ``config`` (on the Dask ``scheduler`` if given, else
    the process pool); per case its keys and the means over the seeds of ``rms_on`` (with
    ``rms_on_std``), ``rms_off`` and ``ratio``."""
    from vfo_py import sweep

    if not cases:
        return []
    values = _values(config)
    # A sweep sets ground.preset, which resets the ground: pass the recording's ground values back.
    ground = {k: v for k, v in values.items() if k.startswith("ground.") and k != "ground.preset"}
    keys = [[k for k in c if k != "scale"] for c in cases]  # "scale" labels a case, it is no config key
    spec = {"seeds": list(seeds), "grounds": [values["ground.preset"]], "base": config,
            "cases": [{**ground, **{k: c[k] for k in ks}} for c, ks in zip(cases, keys)]}
    rows = sweep.run_sweep(spec=spec, workers=workers, progress=progress, scheduler=scheduler)
    out = []
    for c, ks in zip(cases, keys):
        mine = [r for r in rows if all(r[k] == c[k] for k in ks)]
        on = [r["rms_on"] for r in mine]
        out.append({**c, "rms_on": statistics.fmean(on), "rms_on_std": statistics.pstdev(on),
                    "rms_off": statistics.fmean(r["rms_off"] for r in mine),
                    "ratio": statistics.fmean(r["ratio"] for r in mine)})
    return out


@dataclasses.dataclass(frozen=True)
class SearchResult:
    """Outcome of :func:`search`.

    Attributes:
        kind: ``paper`` or ``observer``.
        best: the chosen values (config keys → values); ``start``: the config's values.
        objective / spread: mean and standard deviation over the seeds of ``rms_on`` [m] at ``best``;
            ``start_objective`` / ``start_spread`` the same at ``start``.
        table: one row per candidate evaluated: its values, ``scale`` (observer), ``rms_on``,
            ``rms_on_std``, ``rms_off``, ``ratio`` (means over the seeds), in evaluation order.
        seeds: the vision-noise seeds of every candidate.
    """

    kind: str
    best: dict[str, float]
    start: dict[str, float]
    objective: float
    spread: float
    start_objective: float
    start_spread: float
    table: list[dict[str, Any]]
    seeds: list[int]


def search(
    *,
    config: str,
    kind: str | None = None,
    seeds: Sequence[int] = (1, 2),
    workers: int = 2,
    grid: Sequence[float] | None = None,
    rounds: int | None = None,
    quick: bool = False,
    progress: bool = True,
    scheduler: str | None = None,
    dask_local: int | None = None,
) -> SearchResult:
    """Chooses the estimator's parameters on the simulator described by ``config`` (TOML text).

    Args:
        config: the simulation's TOML (e.g. :func:`simulation_config`).
        kind: ``paper`` (coordinate search of the δ's) or ``observer`` (scale of its rates);
            None: the config's ``estimator.kind``.
        seeds: vision-noise seeds; a candidate's objective is its mean ``rms_on`` over them.
        workers: parallel runs of :func:`vfo_py.sweep.run_sweep`.
        grid: candidate values (paper: each δ; observer: the scale); None: the built-in grid.
        rounds: coordinate-search rounds (paper) or refinements by √2 around the best scale
            (observer); None: 1 with ``quick``, else 2 (paper) and 1 (observer).
        quick: the small grid.
        progress: draw each sweep's progress bar.
        scheduler, dask_local: run the sweeps on this Dask scheduler, or on a LocalCluster of this
            many workers (started once for the search); neither: the process pool. Every run is
            deterministic, so the result is the same on every backend.
    Raises:
        ValueError: an unknown kind, no seeds, a bad backend, or a bad config value (named).
    """
    values = _values(config)
    kind = kind or values["estimator.kind"]
    if kind not in ("paper", "observer"):
        raise ValueError(f"kind must be 'paper' or 'observer', got {kind!r}")
    if values["estimator.kind"] != kind:
        cfg = config_io.loads(config)
        config_io.apply_overrides(cfg, {"estimator.kind": kind})
        config = config_io.dumps(cfg)
        values = _values(config)
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("seeds must not be empty")
    with _backend(scheduler=scheduler, dask_local=dask_local) as address:
        return _search(config=config, values=values, kind=kind, seeds=seeds, workers=workers, grid=grid,
                       rounds=rounds, quick=quick, progress=progress, scheduler=address)


def _search(*, config: str, values: Mapping[str, Any], kind: str, seeds: list[int], workers: int,
            grid: Sequence[float] | None, rounds: int | None, quick: bool, progress: bool,
            scheduler: str | None) -> SearchResult:
    evaluated: dict[tuple[float, ...], dict[str, Any]] = {}
    table: list[dict[str, Any]] = []

    def evaluate(candidates: Sequence[Mapping[str, float]]) -> None:
        new = list({tuple(c.values()): dict(c) for c in candidates if tuple(c.values()) not in evaluated}.values())
        for entry in _evaluate(config=config, cases=new, seeds=seeds, workers=workers, progress=progress,
                               scheduler=scheduler):
            evaluated[tuple(entry[k] for k in new[0])] = entry
            table.append(entry)

    def objective(c: Mapping[str, float]) -> float:
        value = c["rms_on"] if "rms_on" in c else evaluated[tuple(c.values())]["rms_on"]
        return value if math.isfinite(value) else math.inf

    if kind == "paper":
        start = {k: float(values[k]) for k in PAPER_KEYS}
        points = tuple(grid) if grid is not None else (_PAPER_GRID_QUICK if quick else _PAPER_GRID)
        current = dict(start)
        evaluate([current])
        for _ in range(rounds if rounds is not None else (1 if quick else 2)):
            moved = False
            for key in PAPER_KEYS:
                candidates = [{**current, key: float(v)} for v in sorted({*points, current[key]})]
                evaluate(candidates)
                best = min(candidates, key=objective)
                if objective(best) < objective(current):
                    current, moved = best, True
            if not moved:
                break
        best_values = current
    else:
        start = {k: float(values[k]) for k in OBSERVER_RATE_KEYS}

        def scaled(s: float) -> dict[str, float]:
            return {"scale": float(s), **{k: start[k] * s for k in OBSERVER_RATE_KEYS}}

        points = tuple(grid) if grid is not None else (_OBSERVER_GRID_QUICK if quick else _OBSERVER_GRID)
        evaluate([scaled(s) for s in sorted({1.0, *points})])
        best_scale = min(evaluated.values(), key=objective)["scale"]
        for _ in range(rounds if rounds is not None else (0 if quick else 1)):
            evaluate([scaled(best_scale / math.sqrt(2.0)), scaled(best_scale * math.sqrt(2.0))])
            best_scale = min(evaluated.values(), key=objective)["scale"]
        best_values = scaled(best_scale)
        start = scaled(1.0)

    best_row, start_row = evaluated[tuple(best_values.values())], evaluated[tuple(start.values())]
    return SearchResult(kind=kind, best=best_values, start=start, objective=best_row["rms_on"],
                        spread=best_row["rms_on_std"], start_objective=start_row["rms_on"],
                        start_spread=start_row["rms_on_std"], table=table, seeds=seeds)


# ---------------------------------------------------------------------------- outputs

#: Keys the fragment may carry: the filter noises and the estimator's parameters.
_TUNED_PREFIXES = ("filter.theta.sigma_", "filter.position.sigma_", "estimator.")


def _writer_lines(toml_text: str) -> dict[str, tuple[str, str]]:
    """``section.key`` → (section, the writer's line) of a TOML written by :func:`config_io.dumps`."""
    lines: dict[str, tuple[str, str]] = {}
    section = ""
    for line in toml_text.splitlines():
        stripped = line.strip()
        if stripped.startswith("[") and not stripped.startswith("[["):
            section = stripped.strip("[]").strip()
        elif "=" in stripped and not stripped.startswith("#"):
            key = stripped.split("=", 1)[0].strip()
            lines[f"{section}.{key}" if section else key] = (section, line)
    return lines


def fragment_toml(*, recorded_config: str, tuned_config: str, notes: Mapping[str, str] | None = None,
                  header: Sequence[str] = ()) -> str:
    """The keys of :data:`_TUNED_PREFIXES` whose value differs between the two configs, as the
    C++ writer prints them in ``tuned_config``, grouped by table, each under its ``notes`` comment
    (with ``estimator.kind`` whenever an estimator key is there).
    ``header`` lines open the fragment as comments. Parses with :func:`vfo_py.config.loads`."""
    before, after = _values(recorded_config), _values(tuned_config)
    written = _writer_lines(tuned_config)
    changed = {k for k in after if k.startswith(_TUNED_PREFIXES) and before.get(k) != after[k]}
    if any(k.startswith("estimator.") for k in changed):
        changed.add("estimator.kind")  # the kind selects the estimator's keys: without it they are unknown
    changed = [k for k in written if k in changed]  # in the writer's order
    out = [f"# {h}" if h else "#" for h in header]
    section = None
    for key in changed:
        table, line = written[key]
        if table != section:
            out += ["", f"[{table}]"]
            section = table
        note = (notes or {}).get(key)
        if note:
            out.append(f"# {note}")
        out.append(line)
    return "\n".join(out) + "\n"


@dataclasses.dataclass(frozen=True)
class TuneResult:
    """Outcome of :func:`tune`: the estimates, the search, the objective of the recording's own
    filter noises on the same simulated world (``baseline``, mean ``rms_on`` over the seeds and its
    spread) and the files written."""

    noise: NoiseEstimate
    search: SearchResult
    baseline: float
    baseline_spread: float
    fragment: str
    files: dict[str, Path]


def _fmt(v: float) -> str:
    return f"{v:.4g}"


def _noise_notes(noise: NoiseEstimate, truth: Mapping[str, float] | None) -> dict[str, str]:
    notes = {}
    for table, est in (("theta", noise.theta), ("position", noise.position)):
        true = f"; camera truth {_fmt(truth[table])}" if truth else ""
        notes[f"filter.{table}.sigma_y"] = (
            f"estimated (differences of order {DIFFERENCE_ORDER}, n = {est.n}): {_fmt(est.sigma_y)}, 95 % "
            f"[{_fmt(est.sigma_y_ci[0])}, {_fmt(est.sigma_y_ci[1])}]; recorded {_fmt(noise.configured[f'filter.{table}.sigma_y'])}{true}")
        notes[f"filter.{table}.sigma_a"] = (
            f"innovation ML: {_fmt(est.sigma_a)}, 95 % profile [{_fmt(est.sigma_a_ci[0])}, {_fmt(est.sigma_a_ci[1])}]; "
            f"recorded {_fmt(noise.configured[f'filter.{table}.sigma_a'])}")
    return notes


def _search_notes(result: SearchResult) -> dict[str, str]:
    scale = f" (rate scale {_fmt(result.best['scale'])})" if "scale" in result.best else ""
    text = (f"search{scale}: mean RMS ON {_fmt(result.objective)} m ± {_fmt(result.spread)} over seeds "
            f"{result.seeds}; start {_fmt(result.start_objective)} m")
    return {"estimator.kind": text}


def report_markdown(*, result: TuneResult, recording: Recording, command: str) -> str:
    """The Markdown report: the noise estimates against the recorded config and the camera truth
    (when known), the consistency checks, the search table and the tuned values."""
    n, sr = result.noise, result.search
    truth = recording.truth
    lines = [
        "# vfo tune", "",
        f"Recording: {recording.source} ({int(recording.valid.sum())} valid frames of {len(recording.t)}). "
        f"Reproduce: `{command}`.", "",
        "## Noise estimates", "",
        f"σy: difference-based variance estimator of order {DIFFERENCE_ORDER} (Rice 1984; Hall, Kay & "
        "Titterington 1990), 95 % interval from its asymptotic variance. σa: maximum likelihood on the pose "
        "filter's innovations (prediction-error decomposition, Schweppe 1965; Harvey 1989 §3.4) with σy at "
        "its estimate and σq, σv as recorded, 95 % profile-likelihood interval. NIS (mean normalised "
        "innovation squared, 1 when consistent) and ρ1 (lag-1 autocorrelation of the normalised innovations, "
        "0 when white; Bar-Shalom et al. 2001 §5.4, Mehra 1970) for the recorded and the estimated filter.", "",
        "| axis | σy estimate | 95 % | σy by order 3/4/5/6 | camera truth | recorded σy | σa estimate | 95 % | "
        "recorded σa | NIS rec. / est. | ρ1 rec. / est. |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for est in (n.theta, n.x, n.y, n.position):
        table = "theta" if est.axis == "theta" else "position"
        true = _fmt(truth[table]) if truth else "unknown"
        orders = " / ".join(_fmt(est.sigma_y_by_order[k]) for k in sorted(est.sigma_y_by_order))
        lines.append(
            f"| {est.axis} | {_fmt(est.sigma_y)} | [{_fmt(est.sigma_y_ci[0])}, {_fmt(est.sigma_y_ci[1])}] | {orders} | "
            f"{true} | {_fmt(n.configured[f'filter.{table}.sigma_y'])} | {_fmt(est.sigma_a)} | "
            f"[{_fmt(est.sigma_a_ci[0])}, {_fmt(est.sigma_a_ci[1])}] | {_fmt(n.configured[f'filter.{table}.sigma_a'])} | "
            f"{est.nis_configured:.3g} / {est.nis_estimated:.3g} | {est.whiteness_configured:.3f} / "
            f"{est.whiteness_estimated:.3f} |")
    lines += [
        "", "Units: m and m/s² (x, y, position), rad and rad/s² (theta); σa per filter step.", "",
        "## Estimator search", "",
        f"Kind `{sr.kind}`; objective: mean over seeds {sr.seeds} of RMS ‖e*‖ over the compensator-ON frames "
        "(whole intervals) on the simulator configured like the recording, with the camera and filter noises "
        "at the estimates.", "",
    ]
    keys = [k for k in sr.table[0] if k not in ("rms_on", "rms_on_std", "rms_off", "ratio")]
    lines += ["| " + " | ".join([*keys, "RMS ON [m]", "± (seeds)", "RMS OFF [m]", "OFF/ON"]) + " |",
              "|" + "---|" * (len(keys) + 4)]
    for row in sr.table:
        mark = " **best**" if all(row[k] == sr.best[k] for k in keys) else ""
        lines.append("| " + " | ".join([*(_fmt(row[k]) for k in keys), _fmt(row["rms_on"]) + mark,
                                        _fmt(row["rms_on_std"]), _fmt(row["rms_off"]), f"{row['ratio']:.3f}"]) + " |")
    lines += [
        "", "| configuration | mean RMS ON [m] | ± (seeds) |", "|---|---|---|",
        f"| recorded filter noises, recorded estimator | {_fmt(result.baseline)} | {_fmt(result.baseline_spread)} |",
        f"| estimated filter noises, recorded estimator | {_fmt(sr.start_objective)} | {_fmt(sr.start_spread)} |",
        f"| estimated filter noises, tuned estimator | {_fmt(sr.objective)} | {_fmt(sr.spread)} |",
        "", "## Fragment (`tune.toml`)", "", "```toml", result.fragment.rstrip(), "```", "",
    ]
    return "\n".join(lines)


def tune(
    *,
    recording: Recording,
    out: str | Path,
    kind: str | None = None,
    seeds: Sequence[int] = (1, 2),
    workers: int = 2,
    quick: bool = False,
    progress: bool = True,
    command: str = "vfo tune",
    scheduler: str | None = None,
    dask_local: int | None = None,
) -> TuneResult:
    """Estimates the noises, searches the estimator's parameters and writes into ``out``:
    ``tune.toml`` (the fragment), ``tune.md`` (the report) and ``tune_sim.toml`` (the simulation
    the search ran, tuned values applied: ``vfo run out/tune_sim.toml`` reruns it).

    Args:
        recording: from :func:`load_recording`.
        out: output directory (created).
        kind: estimator kind to tune (None: the recording's).
        seeds: vision-noise seeds of the simulations.
        workers: parallel simulations.
        quick: short schedule and small grid.
        progress: progress bars on stderr.
        command: the command line, quoted in the report.
        scheduler, dask_local: the simulations' backend (see :func:`search`); one LocalCluster
            serves every sweep of the call.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    noise = estimate_noise(recording=recording)
    kind = kind or _values(recording.config_text)["estimator.kind"]
    sim = simulation_config(recording=recording, noise=noise, kind=kind, quick=quick)
    baseline_config = simulation_config(recording=recording, noise=noise, kind=kind, quick=quick, filter_noise=False)
    with _backend(scheduler=scheduler, dask_local=dask_local) as address:
        found = search(config=sim, kind=kind, seeds=seeds, workers=workers, quick=quick, progress=progress,
                       scheduler=address)
        start_case = {k: v for k, v in found.start.items() if k != "scale"}
        [base] = _evaluate(config=baseline_config, cases=[start_case], seeds=found.seeds, workers=workers,
                           progress=progress, scheduler=address)

    tuned = config_io.loads(sim)
    config_io.apply_overrides(tuned, {k: v for k, v in found.best.items() if k != "scale"})
    tuned_text = config_io.dumps(tuned)
    header = [f"vfo tune: {recording.source}", f"{command}",
              "apply: vfo run CONFIG with these keys, or vfo_py.config.apply_overrides_text(cfg, text)"]
    fragment = fragment_toml(recorded_config=recording.config_text, tuned_config=tuned_text,
                             notes={**_noise_notes(noise, recording.truth), **_search_notes(found)}, header=header)
    config_io.loads(fragment)  # the fragment must parse (C++ reader): fail here, not in the user's run
    files = {"fragment": out / "tune.toml", "report": out / "tune.md", "simulation": out / "tune_sim.toml"}
    result = TuneResult(noise=noise, search=found, baseline=base["rms_on"], baseline_spread=base["rms_on_std"],
                        fragment=fragment, files=files)
    atomic.write_text(files["fragment"], fragment)
    atomic.write_text(files["simulation"], tuned_text)
    atomic.write_text(files["report"], report_markdown(result=result, recording=recording, command=command))
    return result
