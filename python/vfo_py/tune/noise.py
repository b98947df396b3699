"""The noise statistics of ``vfo tune`` (see :mod:`vfo_py.tune` for the method): σy by the
difference-based variance estimator, σa by maximum likelihood on the filter's innovations, and
the consistency checks (NIS, whiteness)."""

from __future__ import annotations

import dataclasses
import math
from math import comb
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from vfo_py import _core
from vfo_py import config as config_io

if TYPE_CHECKING:
    from vfo_py.tune.recording import Recording

__all__ = ["AxisNoise", "NoiseEstimate", "estimate_noise", "DIFFERENCE_ORDER", "BURN_IN"]

#: Order k of the difference-based σy estimator.
DIFFERENCE_ORDER = 4
#: Innovations left out at the start while the filter forgets its diffuse P0 [frames].
BURN_IN = 32
#: χ²₁(0.95) / 2: the profile-likelihood drop that bounds a 95 % interval.
_CHI2_HALF = 1.920729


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
