"""The theory check ``make demo`` opens with: the VFO law on the kinematic plant (2) with a
constant skid-slip known exactly, where the paper claims convergence (Michałek et al., AMCS 2009,
section 3). :data:`CONSTANT_SKID_SLIP` is also the estimator study's constant skid."""

from __future__ import annotations

import numpy as np

from vfo_py import _core

__all__ = ["CONSTANT_SKID_SLIP", "skid_slip_text", "kinematic_check"]

#: The constant skid-slip (ω_s [rad/s], v_sx* [m/s], v_sy* [m/s]), world frame.
CONSTANT_SKID_SLIP: tuple[float, float, float] = (0.3, 0.05, -0.08)


def skid_slip_text() -> tuple[str, str]:
    """:data:`CONSTANT_SKID_SLIP` for text: ω_s and v_s* (``"0.3"``, ``"(0.05, −0.08)"``; the
    minus sign as in print)."""
    omega_s, vx, vy = (f"{v:g}".replace("-", "−") for v in CONSTANT_SKID_SLIP)
    return omega_s, f"({vx}, {vy})"


def kinematic_check(*, compensate: bool, period: float = 1e-3, duration: float = 20.0) -> float:
    """Final ‖e*‖ [m] of the VFO law on the kinematic plant with the constant skid-slip
    :data:`CONSTANT_SKID_SLIP` (exact knowledge when compensating), the paper's circle, from an
    initial error (0.8 rad, 0.1 m, −0.1 m)."""
    slip_vector = np.array(CONSTANT_SKID_SLIP)
    circle = _core.CircleTrajectory()
    controller = _core.VfoController()
    plant = _core.KinematicPlant(params=_core.KinematicPlantParams(step=period / 4), skid_slip=slip_vector)
    start = circle.sample(0.0)
    plant.reset(np.array([start.theta + 0.8, start.x + 0.1, start.y - 0.1]))
    slip = _core.SkidSlip(omega_s=slip_vector[0], v_s=slip_vector[1:]) if compensate else _core.SkidSlip()
    error = float("nan")
    for k in range(int(round(duration / period)) + 1):
        out = controller.compute(circle.sample(k * period), plant.pose, slip)
        error = float(np.hypot(out.e[1], out.e[2]))
        plant.set_input(out.u1, out.u2)
        plant.advance(period)
    return error
