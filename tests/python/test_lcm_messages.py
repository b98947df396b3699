"""vfo_lcm message types and the StationCore binding, without network (memq://)."""

from __future__ import annotations

import math

import lcm
import pytest

import vfo_lcm
from station_logs import PERIOD_US, vision_frame
from vfo_py import _core



def _frame(k: int, *, x: float = 0.28, valid: int = 1) -> vfo_lcm.vision_pose_t:
    return vision_frame(k, theta=math.pi / 2, x=x, y=0.0, valid=valid)


def test_every_type_round_trips_through_memq() -> None:
    lc = lcm.LCM("memq://")
    got: list[bytes] = []
    lc.subscribe("X", lambda _ch, data: got.append(data))
    cmd = vfo_lcm.mtv3_wheel_cmd_t()
    cmd.utime, cmd.sequence, cmd.frame_sequence, cmd.omega_left, cmd.omega_right = 5, 6, 7, -1.25, 3.5
    cmd.source = vfo_lcm.mtv3_wheel_cmd_t.SOURCE_WATCHDOG
    st = vfo_lcm.vfo_status_t()
    st.error = [0.1, -0.2, 0.3]
    st.state = vfo_lcm.vfo_status_t.STATE_FAULT
    ws = vfo_lcm.mtv3_wheel_state_t()
    ws.omega_left = 12.0
    sc = vfo_lcm.station_command_t()
    sc.command = vfo_lcm.station_command_t.COMPENSATION_OFF
    for msg in (_frame(3), cmd, st, ws, sc):
        lc.publish("X", msg.encode())
        lc.handle()
        back = type(msg).decode(got[-1])
        for name in msg.__slots__:
            assert getattr(back, name) == pytest.approx(getattr(msg, name)), name


def test_fixed_size_only() -> None:
    # No variable-length arrays: every message of a type has the same encoded size.
    for t in (vfo_lcm.vision_pose_t, vfo_lcm.mtv3_wheel_cmd_t, vfo_lcm.mtv3_wheel_state_t,
              vfo_lcm.vfo_status_t, vfo_lcm.station_command_t):
        a, b = t(), t()
        for name in b.__slots__:
            v = getattr(b, name)
            if isinstance(v, float):
                setattr(b, name, 123.5)
        assert len(a.encode()) == len(b.encode()), t.__name__


def test_station_core_answers_frames_like_the_tracking_loop() -> None:
    core = _core.StationCore(_core.CircleTrajectory(), _core.TrackingLoopParams())
    loop = _core.TrackingLoop(_core.CircleTrajectory(), _core.TrackingLoopParams())
    for k in range(20):
        assert core.handle_vision(_frame(k).encode())
        wl, wr, seq, source = core.command
        (ref_l, ref_r), _ = loop.step(k * PERIOD_US * 1e-6, math.pi / 2, 0.28, 0.0)
        assert (wl, wr) == (ref_l, ref_r)
        assert seq == k and source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_TRACKING
    status = vfo_lcm.vfo_status_t.decode(core.status_bytes())
    assert status.frames_accepted == 20 and status.state == vfo_lcm.vfo_status_t.STATE_RUNNING


def test_station_core_counts_and_ignores_bad_messages() -> None:
    core = _core.StationCore.from_config()
    assert core.handle_vision(_frame(0).encode())
    nan = _frame(1)
    nan.y = math.nan
    for data in (b"", b"junk", vfo_lcm.heartbeat_t().encode(), _frame(2).encode()[:-1], nan.encode()):
        assert not core.handle_vision(data)
    s = vfo_lcm.vfo_status_t.decode(core.status_bytes())
    assert (s.decode_errors, s.frames_rejected, s.commands_sent) == (4, 1, 1)


def test_station_core_bad_watchdog_raises() -> None:
    with pytest.raises(ValueError, match="watchdog_timeout"):
        _core.StationCore(_core.CircleTrajectory(), _core.TrackingLoopParams(), watchdog_timeout=0.0)
