"""Replay of a recorded vfo-station run (an ``lcm-logger`` log) through the station's own code.

The log's vision frames and station commands are fed, in the order the logger received them, to
:class:`vfo_py._core.StationCore` — the very C++ object vfo-station runs, built from the same
TOML — and every recomputed wheel command that answers a frame is compared, bit for bit, with
the command the live station published for that frame (matched by frame sequence and utime).
For a log written by the same version and configuration the largest difference is exactly zero.

Commands the station sent because frames stopped arriving (its wall-clock watchdog: zero
set-points, source WATCHDOG, answering no frame) depend on when the station looked at its clock,
which the log's frames do not say: they cannot be recomputed, and the replay counts them apart
(``watchdog_commands``; ``watchdog_trips``: FAULTs in the recorded status) instead of comparing them. The frame-driven
consequences of such a trip (the first frame back is stale in frame time, the loop re-initialises)
are recomputed and compared as every other frame's command.

The station publishes its whole configuration (the TOML ``vfo config dump`` writes) on
``VFO_CONFIG`` at start, on START and about once a second: the replay rebuilds the station from
the log's own config. A ``--config`` FILE is replayed instead, and every key where it differs from
the log's is named (``key: log value vs file value``); a difference in anything but the transport
(``lcm.url``, ``lcm.key_file``, the channels) and the skid map's paths (compared by content, see
below) makes the replay not exact. A log without a config
message (a logger started more than a second late, an older station) says so and needs
``--config``. The station's answers to operator commands (``VFO_COMMAND_ACK``) are compared with
the replayed station's too. The watchdog timeout and start mode are read from the log's first
status message.

The recorded statuses become a :class:`vfo_py.trace.Trace` on the time axis of ``vfo run`` (t = τ
− warm-up, the Table 1 intervals over t ≥ 0, each frame with the compensator state it ran with), so
``vfo replay LOG --out DIR`` writes, through the same :meth:`Trace.write_products`, the figures
and table ``vfo run`` writes for the same run (signals only a simulation knows, such as the true
skid-slip, are NaN).

A log of an authenticated run (``[lcm] key_file``; :mod:`vfo_py.lcm_auth`) needs its key: every
vfo message is verified as the live programs did, and only those that verify are replayed.

With the skid memory on (``[learning] enabled``) the replayed station starts from the config's
``map_file`` as it is now; the status' ``map_hash`` says which map the live station started from,
and a different one (the file was replaced since, e.g. by the station's own ``save_file``) makes
the replay not exact and is named. The replay never writes the config's ``save_file`` (the
robot's file): ``--out`` gets the replayed map as ``skid_map.txt``, byte for byte the map the
station saved at the run's end (of the longest run, as the other products).
"""

from __future__ import annotations

import bisect
import dataclasses
import functools
import math
import struct
import sys
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from vfo_py import _core, lcm_messages, outputs
from vfo_py.lcm_options import DEFAULT_CHANNELS, add_lcm_arguments, resolve
from vfo_py.trace import PRODUCT_PATTERNS, REQUIRED_SIGNALS, Trace

__all__ = ["ReplayResult", "replay", "to_trace", "vision_frames", "config_diff", "is_transport_key", "log_config",
           "DEFAULT_CHANNELS", "main"]


@dataclasses.dataclass
class ReplayResult:
    """Outcome of :func:`replay`.

    Attributes:
        frames: vision messages replayed (of each run, from the first frame it answered).
        compared: frame-answering commands present both in the log and in the replay.
        max_abs_diff: largest |recorded − recomputed| over both wheels of the compared
            commands [rad/s]; 0.0 means bit-for-bit identical.
        mismatches: compared commands that are not bit-identical.
        missing_in_log: commands the replay produced that the log lacks (logger lost them).
        missing_in_replay: recorded frame commands the replay did not produce.
        config_hash_recorded / config_hash_replay: FNV-1a of the station's TOML (0 = defaults).
        watchdog_timeout: the station's vision timeout read from the log [s].
        latency: statistics of the station's receive → publish latency recorded in the status
            messages [s]: count, median, p99, max.
        status: recorded status signals (name → array, one row per frame-answering status);
            of the longest run when the log holds several.
        first_frame: sequence of the first frame the (first) run answered (-1: none).
        latency_samples: the latencies behind ``latency`` [s].
        runs: one result per station run in the log (empty for a single run's own result).
        truncated: the log's last event was cut off (left out).
        watchdog_commands: recorded zero commands of the station's wall-clock watchdog (source
            WATCHDOG, no frame): not recomputable from the log, so not compared.
        watchdog_trips: the times the recorded status entered FAULT (a trip of the watchdog).
    """

    frames: int
    compared: int
    max_abs_diff: float
    mismatches: int
    missing_in_log: int
    missing_in_replay: int
    config_hash_recorded: int
    config_hash_replay: int
    watchdog_timeout: float
    latency: dict[str, float]
    status: dict[str, np.ndarray] = dataclasses.field(repr=False)
    first_frame: int = -1
    latency_samples: list[float] = dataclasses.field(default_factory=list, repr=False)
    runs: list["ReplayResult"] = dataclasses.field(default_factory=list, repr=False)
    truncated: bool = False
    #: Authenticated log: the verifier's counts (``ok`` and each rejection); None: a plain log.
    auth: dict[str, int] | None = None
    watchdog_commands: int = 0
    watchdog_trips: int = 0
    #: The station's recorded answers to operator commands (VFO_COMMAND_ACK) that the replay's
    #: station gave too, and how many of them differ (accepted or reason).
    answers_compared: int = 0
    answer_mismatches: int = 0
    #: The TOML the replay ran (the log's, or the --config file's).
    config_text: str = dataclasses.field(default="", repr=False)
    #: Where it came from: "log" or the --config path.
    config_source: str = "log"
    #: The run's log carried its config (a VFO_CONFIG message).
    log_config: bool = False
    #: (key, log value, file value) where a --config differs from the log's config.
    config_diff: list[tuple[str, Any, Any]] = dataclasses.field(default_factory=list)
    #: The skid memory ([learning] on): the map the live station started from (its status'
    #: map_hash) and the one the replay loaded (0: empty; equal when both are off).
    map_hash_recorded: int = 0
    map_hash_replay: int = 0
    #: The replayed station's skid memory after the run (a _core.SkidMemory; None: learning off).
    skid_map: Any = dataclasses.field(default=None, repr=False)

    @property
    def map_matches(self) -> bool:
        """The replay started from the map the live station started from (in every run)."""
        if self.runs:
            return all(r.map_matches for r in self.runs)
        return self.map_hash_recorded == self.map_hash_replay

    @property
    def config_matches(self) -> bool:
        """The replay ran the station's configuration: no key but the transport's differs from
        the log's config (without one in the log: the hash of the status)."""
        if self.runs:
            return all(r.config_matches for r in self.runs)
        if self.log_config:
            return not any(not (is_transport_key(k) or k in _MAP_PATH_KEYS) for k, _, _ in self.config_diff)
        return self.config_hash_recorded == self.config_hash_replay

    @property
    def exact(self) -> bool:
        """Every compared command bit-identical, none missing on the replay side, same config
        (in every run)."""
        if self.runs:
            return all(r.exact for r in self.runs)
        return (self.compared > 0 and self.mismatches == 0 and self.missing_in_replay == 0
                and self.answer_mismatches == 0 and self.config_matches and self.map_matches)

    def summary(self) -> str:
        lines = [self._summary()]
        if self.auth is not None:
            rejected = ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in self.auth.items() if k != "ok")
            lines.append(f"authenticated log: {self.auth['ok']} messages verified; rejected: {rejected}")
        if len(self.runs) > 1 or self.truncated:
            lines.append(f"{len(self.runs)} station run(s) in the log"
                         + (", its last event truncated (left out)" if self.truncated else ""))
        if len(self.runs) > 1:
            for k, r in enumerate(self.runs, 1):
                lines.append(f"run {k} (from frame {r.first_frame}, {'exact' if r.exact else 'NOT exact'}):")
                lines.append("  " + r._summary().replace("\n", "\n  "))
        return "\n".join(lines)

    def _config_line(self) -> str:
        hashes = (f"hash recorded {self.config_hash_recorded & _U64:#018x} "
                  f"replay {self.config_hash_replay & _U64:#018x}")
        if not self.log_config:
            return (f"config: the log has no config message; replayed with {self.config_source}, {hashes} "
                    f"({'same' if self.config_matches else 'DIFFERENT'})")
        if self.config_source == "log":
            return f"config: the log's ({hashes})"
        if not self.config_diff:
            return f"config: {self.config_source}, the same as the log's"
        keys = "; ".join(f"{k}: log {_toml_value(a)} vs file {_toml_value(b)}"
                         + (" (transport only)" if is_transport_key(k) else
                            f" ({_MAP_PATH_KEYS[k]})" if k in _MAP_PATH_KEYS else "") for k, a, b in self.config_diff)
        return (f"config: {self.config_source}, {'DIFFERENT from' if not self.config_matches else 'as'} the log's "
                f"in {len(self.config_diff)} key(s): {keys}")

    def _map_line(self) -> str:
        from vfo_py import config as config_io

        map_file = config_io.flat_values(self.config_text).get("learning.map_file", "") if self.config_text else ""
        start = f"map_file '{map_file}'" if map_file else "an empty memory"
        hashes = f"map hash recorded {self.map_hash_recorded & _U64:#018x} replay {self.map_hash_replay & _U64:#018x}"
        if self.map_matches:
            return f"skid memory: started from {start}, as the station did ({hashes})"
        return (f"skid memory: started from {start}, NOT the map the station started from ({hashes}): the file "
                "changed since the run (a save_file equal to map_file is rewritten at each run's end); replay "
                "with --config naming a copy of the run's starting map")

    def _summary(self) -> str:
        lat = self.latency
        return "\n".join([
            f"frames {self.frames}, commands compared {self.compared}, "
            f"max |recorded - recomputed| {self.max_abs_diff:.3g} rad/s, mismatches {self.mismatches}, "
            f"missing in log {self.missing_in_log}, missing in replay {self.missing_in_replay}",
            f"operator commands' answers compared {self.answers_compared}, differing {self.answer_mismatches}",
            f"watchdog (wall-clock) commands, not recomputable: {self.watchdog_commands}"
            f" (not compared; FAULT {self.watchdog_trips} time(s) in the recorded status)",
            self._config_line() + f", watchdog {self.watchdog_timeout:g} s",
            *([self._map_line()] if self.skid_map is not None or not self.map_matches else []),
            f"station latency over {int(lat['count'])} frames: median {1e3 * lat['median']:.3f} ms, "
            f"p99 {1e3 * lat['p99']:.3f} ms, max {1e3 * lat['max']:.3f} ms",
        ])


def _percentiles(samples: list[float]) -> dict[str, float]:
    """Nearest-rank median and 99th percentile (as vfo::latency_stats)."""
    if not samples:
        return {"count": 0, "median": math.nan, "p99": math.nan, "max": math.nan}
    s = sorted(samples)

    def rank(p: float) -> float:
        k = math.ceil(p * len(s))
        return s[min(len(s) - 1, max(k, 1) - 1)]

    return {"count": len(s), "median": rank(0.5), "p99": rank(0.99), "max": s[-1]}


#: Hashes are int64 on the wire; shown as the unsigned FNV-1a value.
_U64 = (1 << 64) - 1


#: The skid map's paths: where the station's map came from is checked by its content (the status'
#: map_hash, :attr:`ReplayResult.map_matches`), where it went changes nothing the station computes.
_MAP_PATH_KEYS = {"learning.map_file": "its content compared", "learning.save_file": "not written by a replay"}


def is_transport_key(key: str) -> bool:
    """Keys that only say how the messages travel (``lcm.url``, ``lcm.key_file``, the channels):
    a difference there does not change what the station computes."""
    return key in ("lcm.url", "lcm.key_file") or (key.startswith("lcm.") and key.endswith("_channel"))


def _toml_value(value: Any) -> str:
    if value is None:
        return "(absent)"
    if isinstance(value, bool):
        return "true" if value else "false"
    return f'"{value}"' if isinstance(value, str) else str(value)


def config_diff(log_text: str, file_text: str) -> list[tuple[str, Any, Any]]:
    """The keys whose values differ between two configs' TOML, in the log's key order:
    ``(key, log value, file value)`` (None where a key is absent, e.g. another trajectory type's)."""
    from vfo_py import config as config_io

    a, b = config_io.flat_values(log_text), config_io.flat_values(file_text)
    keys = [*a, *(k for k in b if k not in a)]
    return [(k, a.get(k), b.get(k)) for k in keys if a.get(k) != b.get(k)]


_STATUS_FIELDS = ("t", "tau", "utime", "frame_sequence", "state", "compensation", "reference",
                  "pose_used", "error", "error_norm", "u1", "u2", "omega_left", "omega_right",
                  "theta_a", "e_a", "H", "omega_s_est", "v_s_est", "v_s_local_est", "last_latency")


#: LCM log event header: sync word, event number, timestamp [us], channel length, data length
#: (big-endian; lcm/eventlog.c).
_EVENT_HEADER = struct.Struct(">IqqII")
_EVENT_SYNC = 0xEDA1DA01
_MAX_CHANNEL = 255  # LCM allows 63 characters; anything far beyond is not a channel


def _read_events(path: Path) -> tuple[list[tuple[str, bytes]], bool]:
    """The log's events in order, and whether its end was cut off (a logger killed mid-write
    leaves a truncated last event: what precedes it is kept). The one reader of LCM logs here:
    every header is checked against the file's size before anything is read (lcm.EventLog
    trusts the lengths: a crafted 0x7fffffff data length crashed it).

    An event that claims more bytes than the file holds is a truncated last event only if no
    event follows it: when the next event (its number one more) starts inside the claimed
    bytes, the length field is corrupt.

    Raises:
        ValueError: a corrupt log (no sync word where an event must start, a channel length
            beyond LCM's, a channel name that is not text, a bad length in the middle of the
            log), naming the byte offset.
    """
    data = path.read_bytes()
    events: list[tuple[str, bytes]] = []
    pos, size, head = 0, len(data), _EVENT_HEADER.size
    previous = None  # (offset, channel length, data length) of the event before pos
    while pos < size:
        if size - pos < head:
            return events, True
        sync, number, _, channel_len, data_len = _EVENT_HEADER.unpack_from(data, pos)
        if sync != _EVENT_SYNC:
            after = ("" if previous is None else
                     f" (the event at byte {previous[0]} claims {previous[1]} channel and {previous[2]} data bytes)")
            raise ValueError(f"{path}: not an LCM log, or corrupt at byte {pos}: no event sync word there{after}")
        if channel_len > _MAX_CHANNEL:
            raise ValueError(f"{path}: corrupt LCM log at byte {pos}: channel length {channel_len}")
        end = pos + head + channel_len + data_len
        if end > size:  # the header claims more than the file holds: cut off, or a bad length
            following = _next_event(data, pos + head, number + 1)
            if following is not None:
                raise ValueError(f"{path}: corrupt LCM log at byte {pos}: the event there claims {data_len} data "
                                 f"bytes, past the end of the file, yet event {number + 1} starts at byte {following}")
            return events, True
        try:
            channel = data[pos + head:pos + head + channel_len].decode("ascii")
        except UnicodeDecodeError:
            raise ValueError(f"{path}: corrupt LCM log at byte {pos}: the channel name is not text") from None
        events.append((channel, data[pos + head + channel_len:end]))
        previous = (pos, channel_len, data_len)
        pos = end
    return events, False


_SYNC_BYTES = _EVENT_SYNC.to_bytes(4, "big")


def _next_event(data: bytes, start: int, number: int) -> int | None:
    """Offset of the first whole event numbered ``number`` at or after ``start`` (None: none)."""
    head = _EVENT_HEADER.size
    pos = data.find(_SYNC_BYTES, start)
    while pos >= 0 and len(data) - pos >= head:
        _, n, _, channel_len, data_len = _EVENT_HEADER.unpack_from(data, pos)
        if n == number and channel_len <= _MAX_CHANNEL and pos + head + channel_len + data_len <= len(data):
            return pos
        pos = data.find(_SYNC_BYTES, pos + 1)
    return None


_decode = lcm_messages.decode


def _authenticate(events: list[tuple[str, bytes]], ch: dict[str, str], key_file: str | Path | None,
                  path: Path) -> tuple[list[tuple[str, bytes]], dict[str, int] | None]:
    """The events as the live programs saw them: for a log of an authenticated run, the vfo
    messages that verify with ``key_file``, unwrapped (the others left out, counted); a plain log
    as it is.

    Raises:
        ValueError: the log is authenticated and no key was given, or none of its messages
            verifies with the key given, or a bad key file.
    """
    from vfo_py import lcm_auth

    vfo_channels = set(ch.values())
    sealed = sum(1 for c, d in events if c in vfo_channels and lcm_auth.is_sealed(d))
    if not sealed:
        return events, None
    if not key_file:
        raise ValueError(f"{path}: the log is authenticated ({sealed} sealed vfo messages) and no key was given: "
                         "pass --key-file (or a --config whose [lcm] key_file is set)")
    verifier = lcm_auth.Verifier(lcm_auth.load_key(key_file), live=False)  # recorded: no freshness check
    kept = []
    for channel, data in events:
        if channel in vfo_channels:
            _, data = verifier.verify(channel, data)
            if data is None:
                continue
        kept.append((channel, data))
    # The station's own messages (its status; for a vision-only read, the frames) must verify: a
    # stranger's messages sealed with another key would verify with that key.
    primary = ch.get("status", next(iter(ch.values())))
    if not any(c == primary for c, _ in kept):
        raise ValueError(f"{path}: none of the log's sealed {primary} messages verifies with key_file "
                         f"'{key_file}' (of all {sealed} sealed messages: {verifier.counts}); is it the run's key?")
    return kept, dict(verifier.counts)


def _decode_station_messages(events: list[tuple[str, bytes]], ch: dict[str, str]) -> list[Any]:
    """Each event's message decoded once: a vision frame, wheel command or status (None: another
    channel, or bytes that do not decode)."""
    import vfo_lcm

    kinds = {ch["vision"]: vfo_lcm.vision_pose_t, ch["command"]: vfo_lcm.mtv3_wheel_cmd_t,
             ch["status"]: vfo_lcm.vfo_status_t, ch["config"]: vfo_lcm.station_config_t}
    return [_decode(kinds[c], d) if c in kinds else None for c, d in events]


def _segment_runs(events: list[tuple[str, bytes]], messages: list[Any], ch: dict[str, str]) -> list[int]:
    """Event indices where each station run begins: the first station message (command or status),
    and every message whose counters went backwards (a restarted station counts from zero)."""
    starts: list[int] = []
    last_cmd = last_sent = last_received = -math.inf
    for i, ((channel, _), msg) in enumerate(zip(events, messages)):
        if msg is None:
            continue
        if channel == ch["command"]:
            restart = msg.sequence <= last_cmd
            last_cmd = msg.sequence
        elif channel == ch["status"]:
            restart = msg.commands_sent < last_sent or msg.frames_received < last_received
            last_sent, last_received = msg.commands_sent, msg.frames_received
        else:
            continue
        if not starts or restart:
            starts.append(i)
            # The other stream of the new run starts from zero too.
            if channel == ch["command"]:
                last_sent = last_received = -math.inf
            else:
                last_cmd = -math.inf
    return starts


def replay(*, log_path: str | Path, config: str | Path | None = None,
           channels: dict[str, str] | None = None, key_file: str | Path | None = None) -> ReplayResult:
    """Re-runs the station on the log at ``log_path`` and compares its wheel commands.

    The log may hold several station runs (a station restarted, or started after the logger and
    the robot): each is found from its status counters and command sequence numbers, which a new
    station starts from zero, and replayed on a fresh core from the frame it first answered. The
    result sums the runs; ``result.runs`` has each one.

    Args:
        log_path: an ``lcm-logger`` log of a vfo-station run.
        config: a TOML file to replay instead of the log's own config (None: the log's; a log
            without a config message then raises). Its differences from the log's are in
            ``config_diff`` of each run.
        channels: channel names overriding :data:`DEFAULT_CHANNELS` (keys as there).
        key_file: the key of an authenticated run (default: ``config``'s ``[lcm] key_file``).

    Raises:
        ValueError: the log has no vfo status message (not a station log), a run without a
            config message and no ``config``, a bad config, or an authenticated log without its key.
        FileNotFoundError: no such log.
    """
    import vfo_lcm

    ch = {**DEFAULT_CHANNELS, **(channels or {})}
    path = Path(log_path)
    if not path.is_file():
        raise FileNotFoundError(f"no LCM log at {path}")
    events, truncated = _read_events(path)
    if not key_file and config is not None:
        from vfo_py import config as config_io

        key_file = config_io.load(config).lcm.key_file
    events, auth = _authenticate(events, ch, key_file, path)
    if not any(c == ch["status"] and _decode(vfo_lcm.vfo_status_t, d) is not None for c, d in events):
        raise ValueError(f"{path}: no {ch['status']} message decodes as vfo_status_t; not a vfo-station log")
    messages = _decode_station_messages(events, ch)
    starts = _segment_runs(events, messages, ch)
    file_text = None
    if config is not None:
        from vfo_py import config as config_io

        file_text = config_io.dumps(config_io.load(config))
    configs = [(i, m) for i, m in enumerate(messages) if m is not None and events[i][0] == ch["config"]]
    config_at = [i for i, _ in configs]
    runs = []
    for k, begin in enumerate(starts):
        end = starts[k + 1] if k + 1 < len(starts) else len(events)
        # A run's first frame is logged after the previous run began: every event is then read
        # by at most two runs, and the replay stays linear in the log's size.
        earliest = starts[k - 1] if k else 0
        # The run's config: the last one published before its first message (a station publishes
        # it before its first status), else its first one.
        j = bisect.bisect_left(config_at, begin)
        log_message = (configs[j - 1][1] if j else
                       configs[j][1] if j < len(configs) and configs[j][0] < end else None)
        if log_message is None and file_text is None:
            raise ValueError(f"{path}: no {ch['config']} message in the log (a station older than the config channel, "
                             f"or a logger started late){'' if len(starts) == 1 else f' for station run {k + 1}'}: "
                             "pass --config FILE, the TOML the station ran with")
        choice = _RunConfig(text=file_text if file_text is not None else log_message.text,
                            source=str(config) if file_text is not None else "log",
                            log_config=log_message is not None,
                            diff=config_diff(log_message.text, file_text) if log_message and file_text else [])
        run = _replay_run(events, messages, (earliest, begin, end), ch, choice)
        if run is not None:
            runs.append(run)
    if not runs:
        raise ValueError(f"{path}: no {ch['status']} message decodes as vfo_status_t; not a vfo-station log")
    result = _combine(runs, truncated=truncated)
    result.auth = auth
    return result


#: The status signals of a run that answered no frame while running (shared, read-only).
_NO_ROWS = np.zeros(0)
_NO_ROWS.flags.writeable = False


@functools.lru_cache(maxsize=8)
def _parsed_config(text: str) -> tuple[Any, int]:
    """A config's text parsed and hashed once (a log of many runs has one or a few configs)."""
    from vfo_py import config as config_io

    parsed = config_io.loads(text)
    return parsed, int(_core.config_hash(parsed))


@dataclasses.dataclass(frozen=True)
class _RunConfig:
    text: str
    source: str
    log_config: bool
    diff: list[tuple[str, Any, Any]]


def _replay_run(events: list[tuple[str, bytes]], messages: list[Any], span: tuple[int, int, int],
                ch: dict[str, str], config: _RunConfig) -> ReplayResult | None:
    """Replays the run whose station messages are events[begin:end], ``span`` = (earliest,
    begin, end): its first frame is looked for back to ``earliest``. None: no status in the run."""
    import vfo_lcm

    earliest, begin, end = span
    decoded_status = [(i, messages[i]) for i in range(begin, end)
                      if events[i][0] == ch["status"] and messages[i] is not None]
    if not decoded_status:
        return None
    first_status = decoded_status[0][1]
    # The frame the run first answered: its first command for a frame, and that frame in the log
    # (logged before the answer, possibly before the run's first message).
    feed_from = begin
    first_vision = None
    for i in range(begin, end):
        cmd = messages[i]
        if events[i][0] != ch["command"] or cmd is None or cmd.frame_sequence < 0:
            continue
        for j in range(i - 1, earliest - 1, -1):
            f = messages[j]
            if events[j][0] == ch["vision"] and f is not None and (f.sequence, f.utime) == (cmd.frame_sequence, cmd.utime):
                first_vision = j
                break
        break
    if first_vision is not None:
        feed_from = min(begin, first_vision)
    # The run ends with its last message: frames after it found no station.
    last = max(i for i in range(begin, end) if events[i][0] in (ch["command"], ch["status"]))

    parsed, hash_ = _parsed_config(config.text)
    core = _core.StationCore.from_experiment_config(parsed, watchdog_timeout=first_status.watchdog_timeout,
                                                    autostart=bool(first_status.autostart), config_hash=hash_)
    start_map_hash = int(_core.memory_hash(core.memory()))
    recorded: dict[tuple[int, int], tuple[float, float]] = {}
    recomputed: dict[tuple[int, int], tuple[float, float]] = {}
    frames = 0
    watchdog_commands = 0
    # Answers to operator commands by command sequence: (accepted, reason). (Not the state after
    # it: the live station's wall-clock watchdog, which a replay does not rerun, may have changed it.)
    answers: dict[int, tuple[int, int]] = {}
    recorded_answers: dict[int, tuple[int, int]] = {}
    for i in range(feed_from, last + 1):
        channel, data = events[i]
        if channel == ch["vision"]:
            if first_vision is None or i < first_vision:
                continue  # before the station's first frame: it never saw these
            frames += 1
            # now = 0 (a constant clock): the station's frame-age check, its one use of the receive
            # time, never trips, as in a live run without stalls (station_core.hpp).
            if core.handle_vision(data):
                cmd = vfo_lcm.mtv3_wheel_cmd_t.decode(core.command_bytes())
                if cmd.frame_sequence >= 0:
                    recomputed[(cmd.frame_sequence, cmd.utime)] = (cmd.omega_left, cmd.omega_right)
        elif channel == ch["station_command"]:
            core.handle_station_command(data)
            ack = vfo_lcm.station_command_ack_t.decode(core.ack_bytes())
            if ack.command_sequence >= 0:
                answers[ack.command_sequence] = (ack.accepted, ack.reason)
        elif channel == ch["command_ack"] and i >= begin:
            ack = _decode(vfo_lcm.station_command_ack_t, data)
            if ack is not None and ack.command_sequence >= 0:
                recorded_answers[ack.command_sequence] = (ack.accepted, ack.reason)
        elif channel == ch["command"] and i >= begin:
            cmd = messages[i]
            if cmd is None:
                continue
            if cmd.frame_sequence < 0 and cmd.source == vfo_lcm.mtv3_wheel_cmd_t.SOURCE_WATCHDOG:
                watchdog_commands += 1
            if cmd.frame_sequence >= 0:
                recorded[(cmd.frame_sequence, cmd.utime)] = (cmd.omega_left, cmd.omega_right)

    common = recorded.keys() & recomputed.keys()
    max_diff = 0.0
    mismatches = 0
    for key in common:
        a, b = recorded[key], recomputed[key]
        if a != b:
            mismatches += 1
            max_diff = max(max_diff, abs(a[0] - b[0]), abs(a[1] - b[1]))

    # One status per frame: the first one with that frame's sequence, the one that answered it
    # (the status after an operator command or a rejected frame repeats the sequence, with the
    # compensator state of the next frame).
    by_frame: dict[int, Any] = {}
    for _, s in decoded_status:
        if s.frame_sequence >= 0 and s.state == vfo_lcm.vfo_status_t.STATE_RUNNING:
            by_frame.setdefault(s.frame_sequence, s)
    rows = [by_frame[k] for k in sorted(by_frame)]
    fault = vfo_lcm.vfo_status_t.STATE_FAULT
    watchdog_trips = sum(1 for (_, a), (_, b) in zip([(0, None)] + decoded_status, decoded_status)
                         if b.state == fault and (a is None or a.state != fault))
    signals = ({name: np.array([getattr(s, name) for s in rows], dtype=float) for name in _STATUS_FIELDS} if rows
               else dict.fromkeys(_STATUS_FIELDS, _NO_ROWS))
    latencies = [s.last_latency for s in rows if s.last_latency > 0.0]
    learning = bool(parsed.experiment.loop.learning.enabled)
    return ReplayResult(
        frames=frames,
        compared=len(common),
        max_abs_diff=max_diff,
        mismatches=mismatches,
        missing_in_log=len(recomputed.keys() - recorded.keys()),
        missing_in_replay=len(recorded.keys() - recomputed.keys()),
        config_hash_recorded=int(first_status.config_hash),
        config_hash_replay=int(core.config_hash),
        watchdog_timeout=float(first_status.watchdog_timeout),
        latency=_percentiles(latencies),
        status=signals,
        first_frame=min(recorded)[0] if recorded else -1,
        latency_samples=latencies,
        watchdog_commands=watchdog_commands,
        watchdog_trips=watchdog_trips,
        answers_compared=len(answers.keys() & recorded_answers.keys()),
        answer_mismatches=sum(answers[k] != recorded_answers[k] for k in answers.keys() & recorded_answers.keys()),
        config_text=config.text,
        config_source=config.source,
        log_config=config.log_config,
        config_diff=list(config.diff),
        map_hash_recorded=int(first_status.map_hash),
        map_hash_replay=start_map_hash,
        skid_map=core.memory() if learning else None,
    )


def _combine(runs: list[ReplayResult], *, truncated: bool) -> ReplayResult:
    """The runs summed; status and config of the longest run (the one the figures show)."""
    main_run = max(runs, key=lambda r: len(r.status["t"]))
    samples = [x for r in runs for x in r.latency_samples]
    return ReplayResult(
        frames=sum(r.frames for r in runs),
        compared=sum(r.compared for r in runs),
        max_abs_diff=max(r.max_abs_diff for r in runs),
        mismatches=sum(r.mismatches for r in runs),
        missing_in_log=sum(r.missing_in_log for r in runs),
        missing_in_replay=sum(r.missing_in_replay for r in runs),
        config_hash_recorded=main_run.config_hash_recorded,
        config_hash_replay=main_run.config_hash_replay,
        watchdog_timeout=main_run.watchdog_timeout,
        latency=_percentiles(samples),
        status=main_run.status,
        first_frame=runs[0].first_frame,
        latency_samples=samples,
        runs=runs,
        truncated=truncated,
        watchdog_commands=sum(r.watchdog_commands for r in runs),
        watchdog_trips=sum(r.watchdog_trips for r in runs),
        answers_compared=sum(r.answers_compared for r in runs),
        answer_mismatches=sum(r.answer_mismatches for r in runs),
        config_text=main_run.config_text,
        config_source=main_run.config_source,
        log_config=main_run.log_config,
        config_diff=main_run.config_diff,
        map_hash_recorded=main_run.map_hash_recorded,
        map_hash_replay=main_run.map_hash_replay,
        skid_map=main_run.skid_map,
    )


def vision_frames(*, log_path: str | Path, channel: str | None = None,
                  key_file: str | Path | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The vision frames of a log as the station accepts them: times [s] (utime, from the first
    frame's, so that the period stays exact), poses
    (N, 3) [θ, x, y] (NaN where invalid) and the valid flags. Messages that do not decode, a valid
    frame with a non-finite pose, and frames that do not advance utime are left out.

    An authenticated log's frames are verified with ``key_file`` (those that fail are left out).

    Raises:
        FileNotFoundError: no such log.
        ValueError: an authenticated log and no ``key_file``; a corrupt log.
    """
    import vfo_lcm

    path = Path(log_path)
    if not path.is_file():
        raise FileNotFoundError(f"no LCM log at {path}")
    channel = channel or DEFAULT_CHANNELS["vision"]
    rows: list[tuple[float, float, float, float, bool]] = []
    first_utime = last_utime = None
    events = [(ch, data) for ch, data in _read_events(path)[0] if ch == channel]
    events, _ = _authenticate(events, {"vision": channel}, key_file, path)
    for _, data in events:
        f = _decode(vfo_lcm.vision_pose_t, data)
        if f is None:
            continue
        pose = (f.theta, f.x, f.y)
        valid = bool(f.valid)
        if (valid and not all(map(math.isfinite, pose))) or (last_utime is not None and f.utime <= last_utime):
            continue
        last_utime = f.utime
        first_utime = f.utime if first_utime is None else first_utime
        rows.append((1e-6 * (f.utime - first_utime), *(pose if valid else (math.nan,) * 3), valid))
    table = np.array(rows, dtype=float).reshape(-1, 5)
    return table[:, 0], table[:, 1:4], table[:, 4].astype(bool)


def log_config(*, log_path: str | Path, channel: str | None = None, key_file: str | Path | None = None) -> str | None:
    """The config text the station published in a log (its first ``station_config_t``, verified
    with ``key_file`` for an authenticated log); None when the log has none.

    Raises:
        FileNotFoundError: no such log. ValueError: a corrupt log; an authenticated log and no key.
    """
    import vfo_lcm

    path = Path(log_path)
    if not path.is_file():
        raise FileNotFoundError(f"no LCM log at {path}")
    channel = channel or DEFAULT_CHANNELS["config"]
    events = [(c, data) for c, data in _read_events(path)[0] if c == channel]
    if not events:
        return None
    events, _ = _authenticate(events, {"config": channel}, key_file, path)
    for _, data in events:
        message = _decode(vfo_lcm.station_config_t, data)
        if message is not None:
            return message.text
    return None


def to_trace(result: ReplayResult, *, ground: str | None = None) -> Trace:
    """The recorded status signals as a :class:`vfo_py.trace.Trace` on the time axis of ``vfo run``:
    t = τ − ``[experiment] warmup`` of the replayed config (so the Table 1 intervals are over t ≥ 0
    and the warm-up is t < 0, as in a simulated trace). Every signal of
    :data:`vfo_py.trace.REQUIRED_SIGNALS` that a station does not publish (those only a simulation
    knows, such as the true skid-slip) is NaN. ``ground``: the figures' label (default: the
    config's ground)."""
    from vfo_py import config as config_io

    cfg = config_io.loads(result.config_text) if result.config_text else config_io.defaults()
    warmup = float(cfg.experiment.schedule.warmup)
    s = result.status
    n = len(s["t"])
    H = s["H"].reshape(n, 2)
    recorded = {
        "t": s["tau"] - warmup if n else np.zeros(0),
        "q": s["pose_used"],
        "q_ref": s["reference"],
        "e": s["error"],
        "e_norm": s["error_norm"],
        "u1": s["u1"],
        "u2": s["u2"],
        "omega_left": s["omega_left"],
        "omega_right": s["omega_right"],
        "H_norm": np.hypot(H[:, 0], H[:, 1]),
        "omega_s_est": s["omega_s_est"],
        "v_s_est": s["v_s_est"],
        "v_s_local_est": s["v_s_local_est"],
        "compensation": s["compensation"].astype(bool),
        "theta_a": s["theta_a"],
        "e_a": s["e_a"],
    }
    # Row shapes from trace.py's signal table, the one list of recorded signals on the Python side.
    signals = {name: np.full((n, *shape), np.nan) for name, shape in REQUIRED_SIGNALS.items()
               if name not in recorded and name != "e_theta"}  # e_theta: Trace takes it from e
    signals.update({name: np.reshape(value, (n, *REQUIRED_SIGNALS.get(name, ())))
                    for name, value in recorded.items()})
    label = cfg.experiment.ground.name if ground is None else ground
    return Trace(signals, meta={"ground": label, "source": "lcm log replay", "config": result.config_text})


def main(argv: Sequence[str] | None = None) -> int:
    """``vfo replay LOG [--config TOML] [--out DIR]``: exit status 0 when the replay is exact (every
    compared command bit-identical and the config the station's), 1 when not, 2 on bad input."""
    from vfo_py.cli_parser import ArgumentParser

    parser = ArgumentParser(prog="vfo replay", description=__doc__.split("\n\n")[0])
    parser.add_argument("log", help="lcm-logger log of a vfo-station run")
    parser.add_argument("--config", default=None,
                        help="replay this TOML instead of the config the log carries (its differing keys are named; "
                             "a difference is a mismatch, exit 1); needed for a log without a config message")
    parser.add_argument("--out", default=None, help="write the experiment figures and table (with learning on, "
                        "the replayed skid map skid_map.txt too; never the config's save_file) into this new folder "
                        "(default: none written); an existing non-empty one is refused without --force")
    parser.add_argument("--force", action="store_true", help="replace an --out that holds a previous run's products")
    parser.add_argument("--ground", default=None, help="label of the figures (default: the config's ground)")
    parser.add_argument("--rerun", default=None, metavar="FILE.rrd", help="write the recorded run as a Rerun recording")
    add_lcm_arguments(parser, channels=tuple(DEFAULT_CHANNELS), url=False,
                      key_file="key of an authenticated run (default: the --config's [lcm] key_file)")
    args = parser.parse_args(argv)
    try:
        if args.out is not None:
            outputs.check_output(args.out, force=args.force, replaces=PRODUCT_PATTERNS)
        channels = resolve(args, tuple(DEFAULT_CHANNELS)).channels
        result = replay(log_path=args.log, config=args.config, key_file=args.key_file, channels=channels)
    except (ValueError, FileNotFoundError) as err:
        print(f"vfo replay: error: {err}", file=sys.stderr)
        return 2
    print(result.summary())
    if args.rerun is not None:
        from vfo_py import view

        print(f"rerun recording: {view.write_trace(to_trace(result, ground=args.ground), args.rerun)}")
    if args.out is not None and len(result.status["t"]) > 1:
        written = to_trace(result, ground=args.ground).write_products(args.out, summary_extra=result.summary(),
                                                                      skid_map=result.skid_map)
        print(f"figures: {', '.join(str(p) for p in written['figures'].values())}; table: {written['summary']}; "
              f"trace: {written['trace']}, {written['csv']}"
              + (f"; skid map: {written['skid_map']}" if "skid_map" in written else ""))
    return 0 if result.exact else 1


if __name__ == "__main__":
    sys.exit(main())
