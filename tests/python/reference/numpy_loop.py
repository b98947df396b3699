"""The tracking loop of Michałek et al., AMCS 2009, in pure NumPy/Python, from the paper's equations.

A second, independent implementation of ``vfo::TrackingLoop`` (cpp/src/loop): its algorithm shares
no code with the C++ core. Its parameter values, and only those, are read from the C++ structs
(``vfo_py._core.TrackingLoopParams()``, ``CircleParams()``), so that no default number is written
twice; no C++ loop, filter, estimator or controller code is called. tests/python/test_numpy_reference.py
requires both to give the same commands to 1e-9, and bench/python/bench_loop.py times it against
the C++ loop on the same frames. Where the C++ core adds something to the paper, the addition is implemented as its
header documents it (named below), so that both can agree.

Blocks (paper, Fig. 3) and equations:

* Pose filter: one Kalman filter per coordinate θ, x, y, model (27)–(28):
  z = [q, v, a], z(n+1) = F(T) z(n) + w, y = cᵀz + ε, F = [[1, T, 0], [0, 1, T], [0, 0, 1]],
  T from the frame timestamps; correction in Joseph form. The vision θ is wrapped; it is unwrapped
  against the predicted θ before each correction (pose_filter.hpp), so θ̂ is continuous.
* Skid-slip estimator (29)–(33) with the cautious coefficients δω, δx, δy; u⁻ is the (rescaled)
  input applied over the last period; u̇2ᶠ a first-order low-pass (backward Euler) of the finite
  difference of u2. Addition (skid_slip_estimator.hpp): (30)–(31) project u2⁻ on the heading
  θ̂ + ½ T θ̂̇, the instant the forward-difference velocity estimate refers to.
* VFO controller (10)–(20) with H* = kp e* + q̇_t* − v̂_s* (22): u2 = g2ᵀ(θ) H* (20),
  θ_a = Atan2c(σ H3, σ H2) with σ = sgn(u2t) (13), θ̇_a = (Ḣ3 H2 − H3 Ḣ2)/‖H*‖² (17),
  u1 = k1 (θ_a − θ) + θ̇_a − ω̂_s (19); inside the vicinity ‖H*‖ ≤ ε θ_a is held and θ̇_a = 0.
* Wheel mapping ω_R,L = (u2 ± u1 b/2)/r, both divided by one factor when the larger exceeds
  ω_max (curvature kept); the estimator's u⁻ is the pair these rescaled speeds realise.
* Reference: the paper's circle q_t(τ), τ = t − t0 (t0 = first frame or set explicitly).

Frames with a non-finite pose run the loop on the filter prediction; frames with a non-finite or
non-increasing time are ignored and the previous command is held (tracking_loop.hpp).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from vfo_py import _core  # parameter structs only (default values); no C++ algorithm is called

TWO_PI = 2.0 * math.pi


def wrap(angle: float) -> float:
    """Angle wrapped to (−π, π]."""
    w = angle - TWO_PI * round(angle / TWO_PI)
    return w + TWO_PI if w <= -math.pi else w


def atan2c(y: float, x: float, previous: float) -> float:
    """Atan2c of (13): the branch of atan2(y, x) nearest ``previous`` (``previous`` if x = y = 0)."""
    if x == 0.0 and y == 0.0:
        return previous
    return previous + wrap(math.atan2(y, x) - previous)


# ---------------------------------------------------------------------------------- parameters


def _fields_of(core_struct: Any) -> dict[str, Any]:
    """A bound C++ parameter struct's fields by name (its ``_fields``), values copied out."""
    return {name: getattr(core_struct, name) for name in core_struct._fields}


@dataclass
class AxisNoise:
    """σ's of one Kalman axis: process (per step) and measurement, and the initial spread
    (the fields of ``vfo_py._core.KalmanAxisParams``)."""

    sigma_q: float
    sigma_v: float
    sigma_a: float
    sigma_y: float
    initial_sigma_v: float
    initial_sigma_a: float

    @classmethod
    def from_core(cls, a: Any) -> "AxisNoise":
        """From a ``vfo_py._core.KalmanAxisParams`` (attribute access only)."""
        return cls(**_fields_of(a))


@dataclass
class LoopParams:
    """Every parameter of the loop. No defaults here: :meth:`defaults` reads the C++ ones."""

    k1: float
    kp: float
    epsilon: float
    theta_noise: AxisNoise
    position_noise: AxisNoise
    delta_omega: float
    delta_x: float
    delta_y: float
    u2_rate_time_constant: float
    align_to_filter_time: bool
    wheel_radius: float
    track_width: float
    omega_max: float
    use_filtered_pose: bool
    compensation: bool

    @classmethod
    def defaults(cls) -> "LoopParams":
        """The C++ defaults, ``vfo_py._core.TrackingLoopParams()`` (the paper's values)."""
        return cls.from_core(_core.TrackingLoopParams())

    @classmethod
    def from_core(cls, p: Any) -> "LoopParams":
        """From any object shaped like ``vfo_py._core.TrackingLoopParams`` (attribute access only)."""
        return cls(
            k1=p.vfo.k1, kp=p.vfo.kp, epsilon=p.vfo.epsilon,
            theta_noise=AxisNoise.from_core(p.filter.theta), position_noise=AxisNoise.from_core(p.filter.position),
            delta_omega=p.paper.delta_omega, delta_x=p.paper.delta_x, delta_y=p.paper.delta_y,
            u2_rate_time_constant=p.paper.u2_rate_time_constant,
            align_to_filter_time=bool(p.paper.align_to_filter_time),
            wheel_radius=p.wheels.wheel_radius, track_width=p.wheels.track_width, omega_max=p.wheels.omega_max,
            use_filtered_pose=bool(p.use_filtered_pose), compensation=bool(p.compensation),
        )


@dataclass
class Circle:
    """A reference circle (the fields of ``vfo_py._core.CircleParams``). No defaults here:
    :meth:`defaults` reads the C++ ones (the paper's r = 0.3 m, |u2t| = 0.93 m/s)."""

    radius: float
    speed: float
    center_x: float
    center_y: float
    start_phase: float
    counterclockwise: bool
    backward: bool

    @classmethod
    def defaults(cls) -> "Circle":
        """The C++ defaults, ``vfo_py._core.CircleParams()``."""
        return cls.from_core(_core.CircleParams())

    @classmethod
    def from_core(cls, c: Any) -> "Circle":
        """From a ``vfo_py._core.CircleParams`` (attribute access only)."""
        return cls(**_fields_of(c))

    def sample(self, tau: float) -> tuple[float, np.ndarray, np.ndarray, np.ndarray, float]:
        """(θ_t, q_t*, q̇_t*, q̈_t*, u2t) at τ: φ = φ0 ± (v/r) τ, q_t* = c + r [cos φ, sin φ]."""
        w = (1.0 if self.counterclockwise else -1.0) * self.speed / self.radius
        phi = self.start_phase + w * tau
        radial = np.array([math.cos(phi), math.sin(phi)])
        tangent = np.array([-radial[1], radial[0]])
        position = np.array([self.center_x, self.center_y]) + self.radius * radial
        velocity = self.radius * w * tangent
        acceleration = -self.radius * w * w * radial
        theta = phi + math.copysign(math.pi / 2.0, w) + (math.pi if self.backward else 0.0)
        u2 = -self.speed if self.backward else self.speed
        return theta, position, velocity, acceleration, u2


# ---------------------------------------------------------------------------------- blocks


class KalmanAxis:
    """Model (27)–(28) of one coordinate."""

    C = np.array([1.0, 0.0, 0.0])

    def __init__(self, noise: AxisNoise):
        self.noise = noise
        self.W = np.diag([noise.sigma_q**2, noise.sigma_v**2, noise.sigma_a**2])
        self.R = noise.sigma_y**2
        self.z = np.zeros(3)
        self.P = np.eye(3)

    def initialise(self, y: float) -> None:
        self.z = np.array([y, 0.0, 0.0])
        self.P = np.diag([self.R, self.noise.initial_sigma_v**2, self.noise.initial_sigma_a**2])

    def predict(self, T: float) -> None:
        F = np.array([[1.0, T, 0.0], [0.0, 1.0, T], [0.0, 0.0, 1.0]])
        self.z = F @ self.z
        self.P = F @ self.P @ F.T + self.W

    def correct(self, y: float) -> None:
        S = self.C @ self.P @ self.C + self.R
        K = self.P @ self.C / S
        self.z = self.z + K * (y - self.C @ self.z)
        J = np.eye(3) - np.outer(K, self.C)
        self.P = J @ self.P @ J.T + self.R * np.outer(K, K)


class NumpyTrackingLoop:
    """Filter → estimator → VFO controller → wheel mapping, one vision frame per :meth:`step`."""

    class Output(NamedTuple):
        omega_left: float  # [rad/s]
        omega_right: float  # [rad/s]
        u1: float  # controller output (19) before rescaling [rad/s]
        u2: float  # (20) [m/s]
        omega_s: float  # ω̂_s (29), with δω [rad/s]
        v_s: tuple[float, float]  # v̂_s* (30)–(31), with δ [m/s]
        status: str  # initialised | accepted | predicted_only | rejected_timestamp

    def __init__(self, circle: Circle | None = None, params: LoopParams | None = None):
        self.circle = circle or Circle.defaults()
        self.p = params or LoopParams.defaults()
        self.compensation = self.p.compensation
        self.axes = [KalmanAxis(self.p.theta_noise), KalmanAxis(self.p.position_noise), KalmanAxis(self.p.position_noise)]
        self.initialised = False
        self.t_last = 0.0
        self.interval = 0.0  # T between the last two processed frames (0 before the second)
        self.theta_measured = 0.0
        self.t0: float | None = None
        # Estimator memory: u⁻ and the low-passed u̇2.
        self.u_prev: tuple[float, float] | None = None
        self.t_u = 0.0
        self.du2_f = 0.0
        # Controller memory: continuous θ and the held θ_a.
        self.theta_prev: float | None = None
        self.theta_a: float | None = None
        self.last = self.Output(0.0, 0.0, 0.0, 0.0, 0.0, (0.0, 0.0), "rejected_timestamp")

    def set_reference_start(self, t0: float) -> None:
        self.t0 = t0

    # -------------------------------------------------------------- one frame

    def step(self, t: float, theta: float, x: float, y: float) -> "NumpyTrackingLoop.Output":
        valid_time = math.isfinite(t) and (not self.initialised or t > self.t_last)
        if not valid_time:
            self.last = self.last._replace(status="rejected_timestamp")
            return self.last  # command held
        if not (math.isfinite(theta) and math.isfinite(x) and math.isfinite(y)):
            if not self.initialised:
                self.last = self.last._replace(status="predicted_only")
                return self.last
            self._predict(t)
            return self._control(t, self._estimate_pose(), "predicted_only")
        if not self.initialised:
            for axis, value in zip(self.axes, (theta, x, y)):
                axis.initialise(value)
            self.initialised, self.t_last, self.theta_measured = True, t, theta
            status = "initialised"
        else:
            self._predict(t)
            predicted = self.axes[0].z[0]
            self.theta_measured = predicted + wrap(theta - predicted)
            for axis, value in zip(self.axes, (self.theta_measured, x, y)):
                axis.correct(value)
            status = "accepted"
        pose = self._estimate_pose() if self.p.use_filtered_pose else np.array([self.theta_measured, x, y])
        return self._control(t, pose, status)

    def step_missing(self, t: float) -> "NumpyTrackingLoop.Output":
        return self.step(t, math.nan, math.nan, math.nan)

    def _predict(self, t: float) -> None:
        self.interval = t - self.t_last
        for axis in self.axes:
            axis.predict(self.interval)
        self.t_last = t

    def _estimate_pose(self) -> np.ndarray:
        return np.array([axis.z[0] for axis in self.axes])

    # -------------------------------------------------------------- (29)–(33), (19)–(20), wheels

    def _skid_slip(self) -> tuple[float, np.ndarray, np.ndarray]:
        zq, zv, za = (np.array([axis.z[i] for axis in self.axes]) for i in range(3))
        u1, u2 = self.u_prev if self.u_prev is not None else (0.0, 0.0)
        du2 = self.du2_f
        half_step = 0.5 * self.interval if self.p.align_to_filter_time else 0.0
        heading_v = zq[0] + half_step * zv[0]
        g_v = np.array([math.cos(heading_v), math.sin(heading_v)])
        g = np.array([math.cos(zq[0]), math.sin(zq[0])])
        g_perp = np.array([-g[1], g[0]])
        delta = np.array([self.p.delta_x, self.p.delta_y])
        omega_s = self.p.delta_omega * (zv[0] - u1)                         # (29)
        v_s = delta * (zv[1:] - u2 * g_v)                                    # (30)–(31)
        # (32)–(33) with this sample's u2, known after (20): v̇_s* = dv_s + u2 · dv_s_du2.
        dv_s = delta * (za[1:] - du2 * g)
        dv_s_du2 = -delta * zv[0] * g_perp
        return omega_s, v_s, (dv_s, dv_s_du2)

    def _control(self, t: float, pose: np.ndarray, status: str) -> "NumpyTrackingLoop.Output":
        p = self.p
        if self.t0 is None:
            self.t0 = t
        theta_t, q_t, dq_t, ddq_t, u2_t = self.circle.sample(t - self.t0)
        omega_s, v_s, dv_s = self._skid_slip()
        if not self.compensation:
            omega_s_used, v_s_used, dv_s_used = 0.0, np.zeros(2), (np.zeros(2), np.zeros(2))
        else:
            omega_s_used, v_s_used, dv_s_used = omega_s, v_s, dv_s

        # The controller's θ is made continuous (its input may be wrapped).
        theta = pose[0] if self.theta_prev is None else self.theta_prev + wrap(pose[0] - self.theta_prev)
        self.theta_prev = theta
        g2 = np.array([math.cos(theta), math.sin(theta)])
        e = q_t - pose[1:]                                                   # (3)
        H = p.kp * e + dq_t - v_s_used                                       # (22)
        u2 = float(H @ g2)                                                   # (20)
        dH = p.kp * (dq_t - (u2 * g2 + v_s_used)) + ddq_t - (dv_s_used[0] + u2 * dv_s_used[1])
        h_sq = float(H @ H)
        if math.sqrt(h_sq) > p.epsilon:
            sigma = -1.0 if u2_t < 0.0 else 1.0
            self.theta_a = atan2c(sigma * H[1], sigma * H[0], theta if self.theta_a is None else self.theta_a)  # (13)
            dtheta_a = (dH[1] * H[0] - H[1] * dH[0]) / h_sq                  # (17)
        else:
            if self.theta_a is None:
                self.theta_a = theta
            dtheta_a = 0.0
        u1 = p.k1 * (self.theta_a - theta) + dtheta_a - omega_s_used         # (19), (14)

        left, right, u_applied = self._wheels(u1, u2)
        # u⁻ for the next estimate and the low-passed rate of u2 (T_f ẏ + y = x, backward Euler).
        if self.u_prev is not None and t > self.t_u:
            T = t - self.t_u
            rate = (u_applied[1] - self.u_prev[1]) / T
            self.du2_f += T / (p.u2_rate_time_constant + T) * (rate - self.du2_f)
        self.u_prev, self.t_u = u_applied, t
        self.last = self.Output(left, right, u1, u2, omega_s, (float(v_s[0]), float(v_s[1])), status)
        return self.last

    def _wheels(self, u1: float, u2: float) -> tuple[float, float, tuple[float, float]]:
        p = self.p
        if not (math.isfinite(u1) and math.isfinite(u2)):
            return 0.0, 0.0, (0.0, 0.0)
        wheels = np.array([u2 - u1 * p.track_width / 2.0, u2 + u1 * p.track_width / 2.0]) / p.wheel_radius
        largest = float(np.max(np.abs(wheels)))
        if largest > p.omega_max:
            wheels *= p.omega_max / largest
        left, right = float(wheels[0]), float(wheels[1])
        u_applied = (p.wheel_radius * (right - left) / p.track_width, p.wheel_radius * (right + left) / 2.0)
        return left, right, u_applied
