"""The station's frame clock on real LCM (private network namespace, lcm_netns_clock.py): a
stray frame or a flood of random payloads leaves the tracking as it was, and a paused robot is
tracked again at once. Needs root for ``unshare -n``: without it these tests fail, they do not
skip."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import lcm_netns_clock  # noqa: E402

SOURCE_TRACKING = 0  # mtv3_wheel_cmd_t.SOURCE_TRACKING
TOLERANCE = 0.002  # [m] ‖e*‖ of a disturbed run against the clean one


@pytest.fixture(scope="module")
def stray_runs(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return lcm_netns_clock.run_scenario("stray", tmp_path_factory.mktemp("stray"), timeout=120.0)


@pytest.fixture(scope="module")
def random_runs(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return lcm_netns_clock.run_scenario("random", tmp_path_factory.mktemp("random"), timeout=120.0)


def _assert_tracks_like(clean: dict, run: dict) -> float:
    """Every frame of the robot answered and used by the loop in `run` as in the clean run, and
    ‖e*‖ (of the frames whose status this process received in both) within TOLERANCE; returns
    the largest difference [m]."""
    for r in (clean, run):
        assert r["sim_rc"] == 0 and r["station_rc"] == 0
        assert r["sim"]["frames"] == 512 and r["sim"]["command_timeouts"] == 0, r["sim"]
    assert run["watchdog_trips"] == clean["watchdog_trips"]  # (1: the robot's end)
    assert run["frames_accepted"] == clean["frames_accepted"] == 512
    a, b = clean["errors"], run["errors"]
    common = set(a) & set(b)
    assert len(common) >= 256  # a status lost by this busy listener (the flood) is not compared
    diff = max(abs(a[k] - b[k]) for k in common)
    print(f"\nmax ‖e*‖ clean {max(a.values()):.4f} m, disturbed {max(b.values()):.4f} m, "
          f"largest per-frame difference {diff:.2e} m")
    assert diff <= TOLERANCE
    return diff


@pytest.mark.parametrize("case", ["early_200000", "early_500000", "early_900000", "invalid_500000"])
def test_one_stray_frame_leaves_the_error_of_a_clean_run(stray_runs: dict, case: str) -> None:
    run = stray_runs[case]
    assert run["injected"] == 1
    _assert_tracks_like(stray_runs["clean"], run)
    assert run["utime_rejected"] == 1 and run["clock_reanchors"] == 0


def test_twenty_thousand_random_payloads_leave_the_error_of_a_clean_run(random_runs: dict) -> None:
    run = random_runs["random"]
    assert run["injected"] >= 20000
    _assert_tracks_like(random_runs["clean"], run)
    assert run["clock_reanchors"] == 0


def test_a_robot_paused_one_second_is_tracked_within_half_a_second_of_its_fresh_frames(
        tmp_path: Path) -> None:
    r = lcm_netns_clock.run_scenario("pause", tmp_path, timeout=60.0)
    assert r["sim_rc"] == 0 and r["station_rc"] == 0
    frames, commands = r["frames"], r["commands"]
    before = [f for f in frames if f["t"] < r["stopped"]]
    after = [f for f in frames if f["t"] > r["resumed"]]
    assert len(before) > 64 and len(after) > 64
    first_fresh = after[0]["t"]
    tracking = [c for c in commands if c["t"] > first_fresh and c["source"] == SOURCE_TRACKING]
    assert tracking, r["station_err"]
    delay = tracking[0]["t"] - first_fresh
    # Tracked from then on: the frames after the pause are answered by the loop, not zeros.
    tracked_after = {c["frame_sequence"] for c in tracking}
    print(f"\ntracking {delay * 1e3:.1f} ms after the first fresh frame; "
          f"{len(tracked_after)} of {len(after)} later frames tracked")
    assert delay < 0.5
    assert len(tracked_after) >= len(after) - 32
