"""Authenticated LCM and robot-side safety: the Python envelope (vfo_py.lcm_auth), the
readers and publishers that use it, and — over real LCM in a private network namespace
(auth_netns.py) — the station and the simulated robot with a key: the same commands bit for bit as
without, a stranger's messages rejected and counted, the replay of the authenticated log, the
heartbeat, and SIGHUP/SIGQUIT."""

from __future__ import annotations

import hashlib
import hmac
import json
import stat
import struct
import subprocess
import sys
from pathlib import Path

import pytest

import vfo_lcm
from vfo_py import lcm_auth, replay

sys.path.insert(0, str(Path(__file__).resolve().parent))

import auth_netns  # noqa: E402
import lcm_netns  # noqa: E402

KEY = bytes(range(32))


def _key_file(path: Path, data: bytes = KEY) -> Path:
    path.write_bytes(data)
    path.chmod(0o600)  # the programs refuse a key that group or others may read
    return path


def _wheel_command(left: float, right: float) -> bytes:
    c = vfo_lcm.mtv3_wheel_cmd_t()
    c.frame_sequence, c.omega_left, c.omega_right = 3, left, right
    return c.encode()


# ------------------------------------------------------------------ the envelope


def test_envelope_layout_is_the_documented_one() -> None:
    key = lcm_auth.Key(KEY)
    assert key.id.hex() == "630dcd2966c43366"  # the C++ test's key id of the same bytes
    signer = lcm_auth.Signer(key, sender_id=0x0102030405060708)
    msg = _wheel_command(1.0, 2.0)
    sealed = signer.seal("MTV3_WHEEL_CMD", msg)
    assert len(sealed) == len(msg) + 64
    assert sealed[:8] == b"VFOAUTH\x01" and sealed[8:16] == key.id
    assert struct.unpack(">Q", sealed[16:24])[0] == 0x0102030405060708
    assert sealed[32:-32] == msg
    expected = hmac.new(KEY, b"MTV3_WHEEL_CMD\x00" + sealed[:-32], hashlib.sha256).digest()
    assert sealed[-32:] == expected
    counters = [struct.unpack(">Q", signer.seal("X", msg)[24:32])[0] for _ in range(50)]
    assert all(b > a for a, b in zip(counters, counters[1:]))


def test_a_live_verifier_refuses_a_recording_outside_the_freshness_window(monkeypatch) -> None:
    # A recorded session played to a receiver that never saw its sender: refused by the window
    # (the C++ constant, vfo::kAuthMaxAgeUs), but accepted by a replay of the log (live=False).
    key = lcm_auth.Key(KEY)
    msg = _wheel_command(1.0, 2.0)
    sealed = lcm_auth.Signer(key).seal("CH", msg)
    sent_us = struct.unpack(">Q", sealed[24:32])[0]
    assert lcm_auth.MAX_AGE_US == 30_000_000
    for offset_us, expected in ((lcm_auth.MAX_AGE_US + 1, "replayed"), (-lcm_auth.MAX_AGE_US - 1, "replayed"),
                                (lcm_auth.MAX_AGE_US, "ok"), (-lcm_auth.MAX_AGE_US, "ok")):
        monkeypatch.setattr(lcm_auth.time, "time_ns", lambda o=offset_us: (sent_us + o) * 1000)
        assert lcm_auth.Verifier(key).verify("CH", sealed)[0] == expected, offset_us
        assert lcm_auth.Verifier(key, live=False).verify("CH", sealed) == ("ok", msg)


def test_each_rejection_kind_is_counted() -> None:
    key = lcm_auth.Key(KEY)
    signer, stranger = lcm_auth.Signer(key), lcm_auth.Signer(lcm_auth.Key(b"x" * 32))
    v = lcm_auth.Verifier(key)
    msg = _wheel_command(80.0, -80.0)
    once = signer.seal("CH", msg)
    assert v.verify("CH", once) == ("ok", msg)
    assert v.verify("CH", once) == ("replayed", None)
    assert v.verify("CH", msg)[0] == "unauthenticated"
    assert v.verify("CH", stranger.seal("CH", msg))[0] == "wrong_key"
    bad = bytearray(signer.seal("CH", msg))
    bad[40] ^= 1
    assert v.verify("CH", bytes(bad))[0] == "bad_tag"
    assert v.verify("OTHER", signer.seal("CH", msg))[0] == "bad_tag"  # moved to another channel
    assert v.verify("CH", signer.seal("CH", msg)[:50])[0] == "truncated"
    assert v.verify("CH", b"VFOA")[0] == "truncated"
    assert v.verify("CH", b"")[0] == "unauthenticated"
    forged = bytearray(signer.seal("CH", msg))
    forged[24:32] = b"\xff" * 8  # a huge counter with a bad tag must not lock the sender out
    assert v.verify("CH", bytes(forged))[0] == "bad_tag"
    assert v.verify("CH", signer.seal("CH", msg))[0] == "ok"
    assert v.counts == {"ok": 2, "unauthenticated": 2, "truncated": 2, "wrong_key": 1, "bad_tag": 3, "replayed": 1}


def test_key_file_errors_name_the_key_and_path(tmp_path: Path) -> None:
    assert lcm_auth.load_key(_key_file(tmp_path / "k")).id == lcm_auth.Key(KEY).id
    with pytest.raises(ValueError, match=r"key_file '.*missing': no such file"):
        lcm_auth.load_key(tmp_path / "missing")
    with pytest.raises(ValueError, match=r"key_file '.*short': a key must have 32 to 4096 bytes, got 31"):
        lcm_auth.load_key(_key_file(tmp_path / "short", KEY[:31]))
    with pytest.raises(ValueError, match="not a regular file"):
        lcm_auth.load_key(tmp_path)


@pytest.mark.parametrize("mode", [0o644, 0o640, 0o604, 0o660, 0o444])
def test_a_key_file_readable_by_group_or_others_is_refused(tmp_path: Path, mode: int) -> None:
    key = _key_file(tmp_path / "k")
    key.chmod(mode)
    with pytest.raises(ValueError, match=rf"key_file '.*k': readable by group or others \(mode {mode:04o}\).*chmod 600"):
        lcm_auth.load_key(key)


@pytest.mark.parametrize("mode", [0o600, 0o400])
def test_a_key_file_of_its_owner_alone_is_accepted(tmp_path: Path, mode: int) -> None:
    key = _key_file(tmp_path / "k")
    key.chmod(mode)
    assert lcm_auth.load_key(key).id == lcm_auth.Key(KEY).id


def test_vfo_keygen_writes_a_new_key_of_mode_0600_whatever_the_umask(tmp_path: Path) -> None:
    path = tmp_path / "run.key"
    proc = subprocess.run(["sh", "-c", f'umask 000 && exec "$0" -m vfo_py keygen "$1"', sys.executable, str(path)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and "mode 0600" in proc.stdout, proc.stderr
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert len(path.read_bytes()) == 32 and lcm_auth.load_key(path)  # as vfo::load_key reads it: >= 32 raw bytes
    first = path.read_bytes()
    # An existing key is never overwritten: one line, exit 2, the key as it was.
    again = subprocess.run([sys.executable, "-m", "vfo_py", "keygen", str(path)], capture_output=True, text=True,
                           timeout=60)
    assert again.returncode == 2 and again.stderr.count("\n") == 1 and "exists" in again.stderr, again.stderr
    assert path.read_bytes() == first
    # Two keys differ (random), and a size outside LCM's envelope limits is refused.
    assert lcm_auth.write_key(tmp_path / "other.key", size=64).read_bytes() != first
    with pytest.raises(ValueError, match="32 to 4096 bytes, got 16"):
        lcm_auth.write_key(tmp_path / "short.key", size=16)
    assert not (tmp_path / "short.key").exists()


def test_vfo_cmd_with_a_bad_key_file_is_one_line_and_exit_2(tmp_path: Path) -> None:
    proc = subprocess.run([lcm_netns.program("vfo"), "cmd", "stop", "--key-file", str(tmp_path / "nokey")],
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2
    assert proc.stderr.strip() == f"vfo cmd: error: key_file '{tmp_path / 'nokey'}': no such file"


@pytest.mark.parametrize("program", ["vfo-station", "vfo-robot-sim"])
def test_programs_reject_a_bad_key_file_at_start(tmp_path: Path, program: str) -> None:
    short = _key_file(tmp_path / "short", KEY[:16])
    proc = subprocess.run([lcm_netns.program(program), "--key-file", str(short), "--url", "udpm://239.255.76.67:7667?ttl=0"],
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2
    assert proc.stderr.strip() == (f"{program}: key_file '{short}': a key must have 32 to 4096 bytes, got 16 "
                                   "(make one with: head -c 32 /dev/urandom > key)")


def test_live_view_with_a_key_shows_only_verified_messages(tmp_path: Path) -> None:
    from vfo_py import view

    key = lcm_auth.Key(KEY)
    signer = lcm_auth.Signer(key)
    rec = view.new_recording(save=tmp_path / "live.rrd")
    live = view.LiveLogger(rec, key=key)
    cmd = _wheel_command(1.0, 2.0)
    live.handle("MTV3_WHEEL_CMD", signer.seal("MTV3_WHEEL_CMD", cmd))
    live.handle("MTV3_WHEEL_CMD", cmd)  # a stranger's
    live.handle("MTV3_WHEEL_CMD", lcm_auth.Signer(lcm_auth.Key(b"y" * 32)).seal("MTV3_WHEEL_CMD", cmd))
    view.close_recording(rec)
    assert live.counts == {"status": 0, "command": 1, "vision": 0, "bad": 0, "rejected": 2}
    assert live.verifier.counts["unauthenticated"] == 1 and live.verifier.counts["wrong_key"] == 1


# ------------------------------------------------------------------ over LCM (network namespace)


@pytest.fixture(scope="module")
def auth_run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    out = tmp_path_factory.mktemp("auth")
    _key_file(out / "run.key")
    _key_file(out / "other.key", b"another operator's key, 32 bytes")
    result = auth_netns.run_scenario("auth", out)
    result["out"] = str(out)
    return result


def _verified(out: Path, tag: str, key: lcm_auth.Key | None) -> tuple[list[tuple[str, bytes]], dict]:
    events = [(ch, bytes.fromhex(d)) for ch, d in json.loads((out / f"{tag}_events.json").read_text())]
    if key is None:
        return events, {}
    v = lcm_auth.Verifier(key, live=False)
    kept = [(ch, data) for ch, data in ((ch, v.verify(ch, d)[1]) for ch, d in events) if data is not None]
    return kept, v.counts


def _frame_commands(events: list[tuple[str, bytes]]) -> dict[int, tuple[float, float]]:
    commands = {}
    for ch, data in events:
        if ch == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            if c.frame_sequence >= 0:
                commands[c.frame_sequence] = (c.omega_left, c.omega_right)
    return commands


def test_authenticated_run_under_attack_gives_the_plain_runs_commands_bit_for_bit(auth_run: dict) -> None:
    """Lock-step, same seed and start: with the key, and a stranger sending STOP,
    COMPENSATION_OFF and spoofed (80, −80) wheel commands throughout, every frame's command equals
    the plain run's (unattacked) exactly. Obeying any of them would change the commands."""
    out = Path(auth_run["out"])
    plain, _ = _verified(out, "plain", None)
    sealed, counts = _verified(out, "auth", lcm_auth.load_key(out / "run.key"))
    a, b = _frame_commands(plain), _frame_commands(sealed)
    assert auth_run["plain"]["sim_rc"] == 0 and auth_run["auth"]["sim_rc"] == 0
    assert len(a) == 256 and a.keys() == b.keys()
    assert all(a[k] == b[k] for k in a), [k for k in a if a[k] != b[k]][:5]
    assert any(abs(v[0]) > 1.0 for v in a.values())  # real tracking commands, not zeros
    # The Python verifier accepts every message the C++ station and robot sealed: the only rejected
    # ones are the injected ones (the stranger's, and their copies on the listener's own socket).
    assert counts["ok"] > 3 * 256


def test_stranger_messages_are_rejected_and_counted_by_station_and_robot(auth_run: dict) -> None:
    out = Path(auth_run["out"])
    sealed, _ = _verified(out, "auth", lcm_auth.load_key(out / "run.key"))
    statuses = [vfo_lcm.vfo_status_t.decode(d) for ch, d in sealed if ch == "VFO_STATUS"]
    last = statuses[-1]
    inj = auth_run["auth"]["injected"]
    assert last.authenticated == 1
    assert inj["command"]["unauthenticated"] >= 10 and inj["vision"]["replayed"] >= 3
    assert last.auth_unauthenticated == inj["command"]["unauthenticated"]
    assert last.auth_wrong_key == inj["command"]["wrong_key"]
    assert last.auth_bad_tag == inj["command"]["bad_tag"]
    assert last.auth_truncated == inj["command"]["truncated"]
    assert last.auth_replayed == inj["vision"]["replayed"]
    assert last.frames_received >= 256 and last.decode_errors == 0
    plain_status = vfo_lcm.vfo_status_t.decode([d for ch, d in _verified(out, "plain", None)[0]
                                                if ch == "VFO_STATUS"][-1])
    assert plain_status.authenticated == 0 and plain_status.auth_accepted == 0
    sim = auth_run["auth"]["sim"]
    assert sim["authenticated"] is True
    # Every spoofed (80, −80) refused; the last few, sent while the robot was exiting, unread.
    assert inj["spoofed_wheel"] > 100
    assert inj["spoofed_wheel"] - 10 <= sim["auth_rejected"] <= inj["spoofed_wheel"]
    assert sim["heartbeats"] >= 250 and sim["heartbeat_losses"] == 0 and sim["clamped_commands"] == 0
    assert "authenticated LCM: accepted" in auth_run["auth"]["station_err"]
    assert "authenticated LCM" not in auth_run["plain"]["station_err"]


def test_sealed_stop_from_vfo_cmd_is_obeyed(auth_run: dict) -> None:
    out = Path(auth_run["out"])
    sealed, _ = _verified(out, "auth", lcm_auth.load_key(out / "run.key"))
    assert auth_run["auth"]["injected"]["cmd_rc"] == 0
    stops = [c for c in (vfo_lcm.mtv3_wheel_cmd_t.decode(d) for ch, d in sealed if ch == "MTV3_WHEEL_CMD")
             if c.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_STOP]
    # One for `vfo cmd stop` (the stranger's unauthenticated STOPs were ignored), one at shutdown.
    assert len(stops) == 2 and all(c.omega_left == 0.0 == c.omega_right for c in stops)
    plain_stops = [c for c in (vfo_lcm.mtv3_wheel_cmd_t.decode(d) for ch, d in _verified(out, "plain", None)[0]
                               if ch == "MTV3_WHEEL_CMD") if c.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_STOP]
    assert len(plain_stops) == 1


def test_replay_of_the_authenticated_log_needs_its_key_and_is_exact_with_it(auth_run: dict, tmp_path: Path) -> None:
    out = Path(auth_run["out"])
    log = auth_run["auth"]["log"]
    with pytest.raises(ValueError, match="the log is authenticated .* no key was given: pass --key-file"):
        replay.replay(log_path=log)
    result = replay.replay(log_path=log, key_file=out / "run.key")
    assert result.exact and result.compared >= 250 and result.max_abs_diff == 0.0
    assert result.auth is not None and result.auth["ok"] > 3 * 256
    assert result.auth["unauthenticated"] >= auth_run["auth"]["injected"]["spoofed_wheel"]
    assert "authenticated log:" in result.summary()
    with pytest.raises(ValueError, match="none of the log's sealed VFO_STATUS messages verifies with key_file"):
        replay.replay(log_path=log, key_file=out / "other.key")
    cli = subprocess.run([lcm_netns.program("vfo"), "replay", log], capture_output=True, text=True, timeout=60)
    assert cli.returncode == 2 and "the log is authenticated" in cli.stderr and "--key-file" in cli.stderr
    # The plain run's log replays as before, without a key.
    assert replay.replay(log_path=auth_run["plain"]["log"]).exact


def test_authenticated_table1_schedule_over_lcm_gives_the_commands_of_vfo_run(tmp_path: Path) -> None:
    """[lcm] key_file in the config turns authentication on for the station, the robot and
    `vfo schedule` (Python verifies the statuses and seals START and the switches): every frame runs
    with the schedule's compensator state and its command is vfo run's bit for bit."""
    from vfo_py import experiment

    key = _key_file(tmp_path / "run.key")
    (tmp_path / "config.toml").write_text(
        "[experiment]\nseed = 5\nwarmup = 1.0\nduration = 3.0\ncompensation_on = [[1.0, 2.0]]\n"
        f"initial_offset = [0.05, -0.05, 0.05]\n[lcm]\nkey_file = \"{key}\"\n", encoding="utf-8")
    res = auth_netns.run_scenario("schedule_auth", tmp_path)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0 and res["schedule_rc"] == 0, res["schedule_out"]
    assert "frames with a state other than the schedule's 0" in res["schedule_out"]
    v = lcm_auth.Verifier(lcm_auth.load_key(key), live=False)
    events = [(ch, v.verify(ch, bytes.fromhex(d))[1]) for ch, d in res["events"]]
    assert all(data is not None for _, data in events), v.counts  # everything on the bus was sealed
    trace = experiment.run(config=tmp_path / "config.toml")
    assert len(trace.t) == 256
    commands = {}
    switches = set()
    for ch, data in events:
        if ch == "MTV3_WHEEL_CMD":
            c = vfo_lcm.mtv3_wheel_cmd_t.decode(data)
            if c.frame_sequence >= 0 and c.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_TRACKING:
                commands[c.frame_sequence] = (c.omega_left, c.omega_right)
        elif ch == "VFO_COMMAND":
            switches.add(vfo_lcm.station_command_t.decode(data).command)
    assert len(commands) >= 250
    assert all(commands[k] == (trace.omega_left[k], trace.omega_right[k]) for k in commands)
    c = vfo_lcm.station_command_t
    assert switches == {c.START, c.COMPENSATION_ON, c.COMPENSATION_OFF, c.STOP}


def test_heartbeat_loss_stops_the_robot_although_a_stranger_keeps_commanding(tmp_path: Path) -> None:
    res = auth_netns.run_scenario("heartbeat", tmp_path)
    assert res["sim_rc"] == 0 and res["station_rc"] == 0
    sim = res["sim"]
    assert sim["heartbeat_losses"] == 1 and sim["commands_without_heartbeat"] > 50
    hang, resume = res["hang"], res["resume"]
    # From 0.3 s (the timeout) + 0.15 s of slack after the hang until it ends: set-points zero.
    during = [w for w in res["wheels"] if hang + 0.45 < w["t"] < resume]
    assert len(during) > 40 and all(w["left"] == 0.0 == w["right"] for w in during)
    # Before the hang the station tracks; after it the station is obeyed again.
    assert any(w["left"] != 0.0 for w in res["wheels"] if w["t"] < hang)
    assert any(w["left"] not in (0.0, 5.0) for w in res["wheels"] if w["t"] > resume + 0.5)
    assert "no station heartbeat on VFO_STATUS for 0.300 s: wheels stopped" in res["sim_err"]


def test_sighup_and_sigquit_publish_a_zero_stop_command(tmp_path: Path) -> None:
    res = auth_netns.run_scenario("signals", tmp_path)
    for name in ("SIGHUP", "SIGQUIT"):
        r = res[name]
        assert r["station_rc"] == 0 and r["sim_rc"] == 0, name
        last = r["commands"][-1]
        assert last == {"source": vfo_lcm.mtv3_wheel_cmd_t.SOURCE_STOP, "left": 0.0, "right": 0.0}, name
