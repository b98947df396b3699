"""The pure NumPy tracking loop of tests/python/reference/numpy_loop.py (written from the paper's
equations) against vfo_py.TrackingLoop (the C++ core) on the frames of a simulated closed-loop run:
same commands to 1e-9. The two share no algorithm code (the reference reads only parameter values
from the C++ structs), so each checks the other."""

from __future__ import annotations

import math

import numpy as np
import pytest
from reference import numpy_loop as nl

from vfo_py import _core, config


def _closed_loop_frames(*, ground: str, seed: int, duration: float, use_filtered_pose: bool):
    """Frames of a run of the MTv3 plant + 64 Hz camera (with drop bursts) under the C++ loop, with
    extra faults injected: a NaN pose, a non-finite time, a repeated and a backwards time. Returns
    the frames (t, θ, x, y, compensation) and the C++ outputs per frame."""
    cfg = config.paper()
    config.set_value(cfg, "ground.preset", ground)
    config.set_value(cfg, "sensor.drop_probability", 0.03)
    config.set_value(cfg, "sensor.drop_burst_length", 2)
    config.set_value(cfg, "loop.use_filtered_pose", use_filtered_pose)
    sensor_params = cfg.experiment.sensor
    sensor_params.seed = seed
    sensor = _core.VisionSensor(sensor_params)
    plant = _core.Mtv3Plant(cfg.experiment.robot, cfg.experiment.ground)
    trajectory = _core.make_trajectory(cfg.trajectory)
    loop = _core.TrackingLoop(trajectory, cfg.experiment.loop)
    start = trajectory.sample(0.0)
    plant.reset(np.array([start.theta, start.x + 0.02, start.y - 0.03]), start.u2, start.u1)
    T = sensor.period
    frames, outputs = [], []
    for k in range(int(round(duration / T))):
        t = k * T
        comp = not (1.5 <= t < 3.0)  # compensator OFF for a while, then back ON
        f = sensor.capture(t, plant.pose)
        theta, x, y, t_frame = (f.theta, f.x, f.y, f.t) if f.valid else (math.nan, math.nan, math.nan, t)
        if k == 40:
            theta = math.nan  # one non-finite coordinate: a predicted-only step
        injected = []
        if k in (60, 200):
            injected.append((math.inf, 0.0, 0.0, 0.0))  # non-finite time: rejected
        if k in (80, 250):
            injected.append((t - 2 * T, theta, x, y))  # backwards time: rejected
        for frame in [(t_frame, theta, x, y), *injected]:
            loop.set_compensation(comp)
            _, s = loop.step(*frame)
            frames.append((*frame, comp))
            outputs.append((s.command.omega_left, s.command.omega_right, s.control.u1, s.control.u2,
                            s.skid_slip.slip.omega_s, *s.skid_slip.slip.v_s))
        if k == 120:  # the same frame twice: the repeat is rejected
            loop.set_compensation(comp)
            _, s = loop.step(t_frame, theta, x, y)
            frames.append((t_frame, theta, x, y, comp))
            outputs.append(outputs[-1])
        plant.set_wheel_command(s.command.omega_left, s.command.omega_right)
        plant.advance(T)
    return cfg, trajectory, frames, np.array(outputs), loop.counters


@pytest.mark.parametrize(("ground", "use_filtered_pose"), [("A", False), ("C", True)])
def test_numpy_loop_agrees_with_cpp_loop_to_1e9(ground, use_filtered_pose):
    cfg, trajectory, frames, cpp, counters = _closed_loop_frames(
        ground=ground, seed=5, duration=5.0, use_filtered_pose=use_filtered_pose
    )
    # Every kind of frame occurred.
    assert counters.predicted_only >= 3 and counters.rejected_timestamp >= 5 and counters.accepted > 250

    loop = nl.NumpyTrackingLoop(nl.Circle.from_core(cfg.trajectory.circle), nl.LoopParams.from_core(cfg.experiment.loop))
    ours = []
    for t, theta, x, y, comp in frames:
        loop.compensation = comp
        out = loop.step(t, theta, x, y)
        ours.append((out.omega_left, out.omega_right, out.u1, out.u2, out.omega_s, *out.v_s))
    ours = np.array(ours)
    assert ours.shape == cpp.shape
    # The loop really worked: wheel speeds of the paper circle, tens of rad/s.
    assert np.median(np.abs(cpp[:, :2])) > 20.0
    np.testing.assert_allclose(ours, cpp, rtol=0.0, atol=1e-9)


def test_numpy_loop_holds_command_on_rejected_frames():
    loop = nl.NumpyTrackingLoop()
    assert loop.step(0.0, math.nan, 0.0, 0.0).status == "predicted_only"  # nothing known yet
    first = loop.step(0.0, math.pi / 2, 0.3, 0.0)
    assert first.status == "initialised" and first.omega_left != 0.0
    held = loop.step(0.0, math.pi / 2, 0.3, 0.0)
    assert held.status == "rejected_timestamp" and held.omega_left == first.omega_left


def test_reference_defaults_are_the_cpp_structs():
    # The reference writes no default number of its own: its defaults are the bound C++ structs'.
    p, c = _core.TrackingLoopParams(), _core.CircleParams()
    assert nl.LoopParams.defaults() == nl.LoopParams.from_core(p)
    assert nl.LoopParams.defaults().theta_noise == nl.AxisNoise(**{k: getattr(p.filter.theta, k) for k in p.filter.theta._fields})
    assert (nl.LoopParams.defaults().k1, nl.LoopParams.defaults().omega_max) == (p.vfo.k1, p.wheels.omega_max)
    assert nl.Circle.defaults() == nl.Circle(**{k: getattr(c, k) for k in c._fields})
    loop = nl.NumpyTrackingLoop()
    assert (loop.p, loop.circle) == (nl.LoopParams.defaults(), nl.Circle.defaults())
