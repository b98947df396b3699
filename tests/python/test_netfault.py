"""Cross-host network faults: vfo-station and a real-time vfo-robot-sim in two network
namespaces joined through a third (vfo_py.netns.two_hosts), the link impaired by the userspace
relay vfo_py.netrelay (this kernel has no sch_netem; where `tc qdisc … netem` works, netem on a
direct veth pair is used instead). Tracking stays within a stated bound at 5 % loss and
10 ms ± 5 ms delay each way, and when the link is cut the robot's board watchdog stops its wheels
and the station trips into FAULT, both within the 100 ms timeout (plus the polling periods).
Needs root (or user namespaces) for ``unshare -n``: without it these tests fail, never skip."""

from __future__ import annotations

import json
import math
import random
import sys
from pathlib import Path

import pytest

from vfo_py import netns
from vfo_py.netrelay import Impairment

sys.path.insert(0, str(Path(__file__).parent))
import lcm_netns  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
PAPER = str(REPO / "configs" / "paper.toml")
MODE = "netem" if netns.netem_available() else "relay"
RUNNING, FAULT = 1, 2
TIMEOUT = 0.1  # the station's vision watchdog and the robot's command watchdog [s]
FRAME = 1.0 / 64.0  # [s]
SETTLE = 4.0  # RMS over τ ≥ SETTLE: after the paper's initial-offset transient [s]


def _binomial_ok(k: int, n: int, p: float, sigmas: float = 4.0) -> bool:
    return abs(k - n * p) <= sigmas * math.sqrt(n * p * (1 - p)) + 1


# ---------------------------------------------------------------- the relay's decisions


def test_impairment_draws_the_stated_loss_delay_and_reordering_from_its_seed():
    def decisions(seed: int, **kw) -> tuple[list, Impairment]:
        imp = Impairment(rng=random.Random(seed), **kw)
        return [imp.admit(k * 1e-3) for k in range(20000)], imp

    out, imp = decisions(7, delay=0.010, jitter=0.005, loss=0.05)
    assert out == decisions(7, delay=0.010, jitter=0.005, loss=0.05)[0]  # replays from the seed
    assert out != decisions(8, delay=0.010, jitter=0.005, loss=0.05)[0]
    dropped = sum(d is None for d in out)
    assert dropped == imp.counts["dropped_loss"] and _binomial_ok(dropped, 20000, 0.05), dropped
    delays = [due - k * 1e-3 for k, d in enumerate(out) if d is not None for due in (d[0],)]
    assert min(delays) >= 0.005 - 1e-12 and max(delays) <= 0.015 + 1e-12
    assert abs(sum(delays) / len(delays) - 0.010) < 2e-4  # uniform: mean 10 ms
    assert max(delays) - min(delays) > 0.0099  # the whole ±5 ms is used

    out, imp = decisions(3, delay=0.010, reorder=0.25)
    immediate = sum(d is not None and d[0] == k * 1e-3 for k, d in enumerate(out))
    assert _binomial_ok(immediate, 20000, 0.25), immediate
    # Forwarding in due order: an immediate datagram overtakes the ~10 delayed ones before it,
    # which then leave late (below the highest sequence already sent): those count as reordered.
    order = [seq for _, seq in sorted(d for d in out if d is not None)]
    for seq in order:
        imp.sent(seq)
    late = sum(s < m for s, m in zip(order[1:], _running_max(order)))
    assert imp.counts["forwarded"] == 20000 and imp.counts["reordered"] == late
    # A delayed datagram (p = 0.75) leaves late if any of the 9 arrivals within its 10 ms skips
    # the delay: 20000 · 0.75 · (1 − 0.75⁹) = 13873 expected.
    assert abs(late - 20000 * 0.75 * (1 - 0.75**9)) < 0.03 * late, late

    imp = Impairment(delay=0.001)
    imp.cut = True
    assert imp.admit(0.0) is None and imp.counts["dropped_cut"] == 1
    for bad in ({"loss": 1.5}, {"reorder": -0.1}, {"delay": math.nan}, {"jitter": 11.0}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            Impairment(**bad)


def test_relay_forwards_each_way_and_its_counts_match_what_arrives(tmp_path):
    """2000 datagrams station → robot and 500 back through the relay at 10 % loss, 2 ms ± 1 ms
    and 20 % reordering: each side receives exactly what the relay says it forwarded, in the
    order it forwarded them, and the local datagrams of each namespace are untouched."""
    out = tmp_path / "path"
    out.mkdir()
    (out / "params.json").write_text(json.dumps({"delay": 0.002, "jitter": 0.001, "loss": 0.1,
                                                 "reorder": 0.2, "seed": 5}))
    r = lcm_netns.run_scenario("netfault_path", out, timeout=90)
    a, b = r["relay"]["a_to_b"], r["relay"]["b_to_a"]
    assert (a["received"], b["received"]) == (2000, 500), r["relay"]
    assert r["robot_side"]["B"] == list(range(500)) and r["station_side"]["A"] == list(range(2000))
    arrived_a, arrived_b = r["robot_side"]["A"], r["station_side"]["B"]
    assert (len(arrived_a), len(arrived_b)) == (a["forwarded"], b["forwarded"])
    assert a["forwarded"] + a["dropped_loss"] == 2000 and _binomial_ok(a["dropped_loss"], 2000, 0.1)
    assert _binomial_ok(b["dropped_loss"], 500, 0.1)
    # Every arrival that is below the highest sequence seen so far was reordered by the relay.
    late = sum(s < m for s, m in zip(arrived_a[1:], _running_max(arrived_a)))
    assert late == a["reordered"] > 0, (late, a)


def _running_max(xs: list[int]) -> list[int]:
    out, m = [], -1
    for x in xs:
        m = max(m, x)
        out.append(m)
    return out


# ---------------------------------------------------------------- station and robot


def _netfault(tmp_path: Path, name: str, **params) -> dict:
    out = tmp_path / name
    out.mkdir()
    base = {"mode": MODE, "delay": 0.0, "jitter": 0.0, "loss": 0.0, "seed": 1, "config": PAPER, "cut": None}
    (out / "params.json").write_text(json.dumps({**base, **params}))
    return lcm_netns.run_scenario("netfault", out, timeout=params["duration"] + 60)


def _rms_after_settle(result: dict) -> tuple[float, int]:
    e = [s["error_norm"] for s in result["station"]["VFO_STATUS"]
         if s["state"] == RUNNING and s["tau"] >= SETTLE and s["frame_sequence"] >= 0]
    return math.sqrt(sum(x * x for x in e) / len(e)), len(e)


@pytest.fixture(scope="module")
def tracking_runs(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The unimpaired and the impaired run at the same time (each in its own three namespaces),
    so that both see the same machine load: the bound compares them."""
    from concurrent.futures import ThreadPoolExecutor

    tmp = tmp_path_factory.mktemp("netfault")
    with ThreadPoolExecutor(max_workers=2) as pool:
        clean = pool.submit(_netfault, tmp, "clean", duration=16.0)
        impaired = pool.submit(_netfault, tmp, "impaired", duration=16.0, delay=0.010, jitter=0.005, loss=0.05,
                               seed=3)
        return {"clean": clean.result(), "impaired": impaired.result()}


# Measured with the relay on an idle machine, 16 s of the paper's circle in real time, RMS of ‖e*‖
# over τ ≥ 4 s: 7.65 mm unimpaired, 7.66 and 8.39 mm at 5 % loss and 10 ± 5 ms each way (two
# seeds); under heavy load (4 other builds) the unimpaired run alone reached 20.8 mm. The bound is
# therefore relative to the simultaneous unimpaired run.
RMS_RATIO = 1.5  # impaired ≤ RMS_RATIO · unimpaired + RMS_MARGIN
RMS_MARGIN = 0.002  # [m]
RMS_SANE = 0.030  # [m] the unimpaired run must track at all (an open loop drifts by metres)


def test_tracking_stays_within_the_bound_at_5_percent_loss_and_10_ms_delay(tracking_runs):
    clean, impaired = tracking_runs["clean"], tracking_runs["impaired"]
    for r in (clean, impaired):
        assert r["sim_rc"] == 0 and r["station_rc"] == 0, (r["sim_err"], r["station_err"])
    rms_clean, n_clean = _rms_after_settle(clean)
    rms, n = _rms_after_settle(impaired)
    # The impairment really happened: ~5 % of each direction lost, frames missing at the station.
    if MODE == "relay":
        total = impaired["relay"]["total"]
        assert _binomial_ok(total["dropped_loss"], total["received"], 0.05), total
        assert clean["relay"]["total"]["dropped_loss"] == 0
    last = impaired["station"]["VFO_STATUS"][-1]
    assert last["sequence_gaps"] > 0.02 * last["frame_sequence"], last
    # 12 s after the settle time at 64 Hz: 768 frames, ~5 % of them lost on the way.
    assert n > 600 and n_clean > 700, (n, n_clean)
    assert rms_clean < RMS_SANE, rms_clean
    message = f"RMS ‖e*‖ {rms * 1e3:.2f} mm impaired vs {rms_clean * 1e3:.2f} mm clean ({MODE})"
    assert rms <= RMS_RATIO * rms_clean + RMS_MARGIN, message
    # No trip: 5 % loss never loses 7 frames in a row (100 ms) here.
    assert max(s["watchdog_trips"] for s in impaired["station"]["VFO_STATUS"] if s["tau"] < 15.5) == 0


def test_cutting_the_link_stops_the_robot_and_trips_the_station(tmp_path):
    r = _netfault(tmp_path, "cut", duration=4.0, cut=2.5)
    assert r["sim_rc"] == 0 and r["station_rc"] == 0, (r["sim_err"], r["station_err"])
    cut = r["cut_time"]
    assert cut is not None and r["t_start"] + 2.4 < cut < r["t_start"] + 3.0, (cut, r["t_start"])
    if MODE == "relay":
        assert r["relay"]["total"]["dropped_cut"] > 0 and r["relay"]["total"]["forwarded"] > 0
    # Robot side: moving and commanded until the cut, then the board watchdog zeroes the set-points.
    wheels = r["robot"]["MTV3_WHEEL_STATE"]
    before = [w for w in wheels if cut - 0.5 < w["t"] < cut]
    assert before and all(not w["watchdog_stopped"] and max(map(abs, w["omega"])) > 1.0 for w in before)
    last_command = max(c["t"] for c in r["robot"]["MTV3_WHEEL_CMD"] if c["t"] < cut)
    assert not [c for c in r["robot"]["MTV3_WHEEL_CMD"] if c["t"] > cut + 0.01]  # nothing crosses
    stopped = next(w for w in wheels if w["t"] > cut and w["watchdog_stopped"])
    assert stopped["omega_cmd"] == [0.0, 0.0]
    # The watchdog counts from the last command received (just before the cut): ≤ 100 ms after it,
    # plus one wheel-state period (the state is published per frame).
    assert stopped["t"] - last_command <= TIMEOUT + FRAME + 0.01, (stopped["t"] - last_command)
    assert stopped["t"] - cut <= TIMEOUT + FRAME + 0.01, (stopped["t"] - cut)
    assert all(w["watchdog_stopped"] for w in wheels if w["t"] > stopped["t"])
    slow = next(w for w in wheels if w["t"] > stopped["t"] and max(map(abs, w["omega"])) < 0.1)
    assert slow["t"] - cut < 0.8, slow["t"] - cut  # the wheels spin down (measured 0.44 s after the cut)
    # Station side: RUNNING until the cut, FAULT with a watchdog trip within the timeout.
    statuses = r["station"]["VFO_STATUS"]
    assert any(s["state"] == RUNNING and cut - 0.2 < s["t"] < cut for s in statuses)
    fault = next(s for s in statuses if s["t"] > cut and s["state"] == FAULT)
    assert fault["watchdog_trips"] >= 1 and fault["t"] - cut <= TIMEOUT + 0.03, fault["t"] - cut
