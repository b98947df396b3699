"""A userspace network impairment relay for LCM multicast (what ``tc netem`` does, for kernels
without ``sch_netem``).

The relay runs in the middle (wire) namespace of :func:`vfo_py.netns.two_hosts`, joins the LCM
group on its two interfaces and forwards every datagram received on one out of the other, each
after a delay of ``delay ± jitter`` (uniform, like netem's), dropping it with probability
``loss``; with probability ``reorder`` a datagram skips the delay (netem's ``reorder``), and
datagrams overtaking an earlier one are counted as reordered. While the link is *cut*
(SIGUSR1 toggles it, or ``cuts``), everything is dropped. All randomness comes from one seeded
generator, so a run's decisions depend only on the seed and the arrival order.

    python -m vfo_py.netrelay --a vs1 --b vr1 --delay 0.010 --jitter 0.005 --loss 0.05 --seed 1

runs until SIGINT/SIGTERM, then prints its counts as one JSON line (:meth:`Relay.run` returns
them). :class:`Impairment` is the pure decision part, unit-tested without sockets.
"""

from __future__ import annotations

import argparse
import heapq
import json
import math
import random
import selectors
import signal
import socket
import struct
import sys
import time
from dataclasses import dataclass, field
from typing import Any

from vfo_py.netns import GROUP, PORT

# Largest UDP payload (LCM fragments bigger messages itself).
_MAX_DATAGRAM = 65535


@dataclass
class Impairment:
    """Per-datagram decisions of one direction: drop, or the time at which to forward.

    ``delay`` and ``jitter`` in seconds (the delay is uniform in [delay − jitter, delay + jitter],
    never below 0), ``loss`` and ``reorder`` probabilities in [0, 1]."""

    delay: float = 0.0
    jitter: float = 0.0
    loss: float = 0.0
    reorder: float = 0.0
    rng: random.Random = field(default_factory=lambda: random.Random(0))
    cut: bool = False
    counts: dict[str, int] = field(default_factory=lambda: dict.fromkeys(
        ("received", "forwarded", "dropped_loss", "dropped_cut", "reordered", "send_errors"), 0))
    _last_sent_seq: int = -1
    _next_seq: int = 0

    def __post_init__(self) -> None:
        for name in ("delay", "jitter"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0.0 <= value <= 10.0):
                raise ValueError(f"Impairment.{name} must be in [0, 10] s, got {value}")
        for name in ("loss", "reorder"):
            value = getattr(self, name)
            if not (0.0 <= value <= 1.0):
                raise ValueError(f"Impairment.{name} must be in [0, 1], got {value}")

    def admit(self, now: float) -> tuple[float, int] | None:
        """A datagram arrived at `now`: None (dropped) or (forward time, sequence number). The
        generator draws in a fixed order (loss, reorder, delay) so runs replay from the seed."""
        self.counts["received"] += 1
        if self.cut:
            self.counts["dropped_cut"] += 1
            return None
        lost = self.rng.random() < self.loss
        immediate = self.rng.random() < self.reorder
        offset = self.rng.uniform(-self.jitter, self.jitter)
        if lost:
            self.counts["dropped_loss"] += 1
            return None
        seq = self._next_seq
        self._next_seq += 1
        return (now if immediate else now + max(0.0, self.delay + offset)), seq

    def sent(self, seq: int, ok: bool = True) -> None:
        """Datagram `seq` left (in forwarding order): counts it, and as reordered if a later
        arrival already left."""
        if not ok:
            self.counts["send_errors"] += 1
            return
        self.counts["forwarded"] += 1
        if seq < self._last_sent_seq:
            self.counts["reordered"] += 1
        self._last_sent_seq = max(self._last_sent_seq, seq)


def _ifindex(name: str) -> int:
    return socket.if_nametoindex(name)


def _receiver(iface: str) -> socket.socket:
    """A socket receiving the group's datagrams that arrive on `iface` only."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_BINDTODEVICE, iface.encode())
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
    s.bind((GROUP, PORT))
    mreqn = struct.pack("4s4si", socket.inet_aton(GROUP), socket.inet_aton("0.0.0.0"), _ifindex(iface))
    s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, mreqn)
    s.setblocking(False)
    return s


def _sender(iface: str) -> socket.socket:
    """A socket sending to the group out of `iface` (TTL 1: one link; no local loop-back, so the
    relay never hears its own datagrams)."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    mreqn = struct.pack("4s4si", socket.inet_aton(GROUP), socket.inet_aton("0.0.0.0"), _ifindex(iface))
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, mreqn)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 0)
    s.setblocking(False)
    return s


class Relay:
    """Forwards the LCM group between interfaces `a` and `b` with one :class:`Impairment` per
    direction (``a_to_b``, ``b_to_a``) drawn from one seeded generator."""

    def __init__(self, a: str, b: str, *, delay: float = 0.0, jitter: float = 0.0, loss: float = 0.0,
                 reorder: float = 0.0, seed: int = 0, cuts: list[tuple[float, float]] | None = None):
        rng = random.Random(seed)
        self.directions = {
            "a_to_b": Impairment(delay, jitter, loss, reorder, rng),
            "b_to_a": Impairment(delay, jitter, loss, reorder, rng),
        }
        self.cuts = sorted(cuts or [])  # [(start, duration)] in seconds after run() starts
        self.cut_times: list[float] = []  # monotonic times of every cut and restore
        self._rx = {"a_to_b": _receiver(a), "b_to_a": _receiver(b)}
        self._tx = {"a_to_b": _sender(b), "b_to_a": _sender(a)}
        self._queue: list[tuple[float, int, str, bytes]] = []
        self._stop = False
        self._toggle = False

    def set_cut(self, cut: bool) -> None:
        if cut != self.directions["a_to_b"].cut:
            self.cut_times.append(time.monotonic())
        for d in self.directions.values():
            d.cut = cut
        if cut:
            self._queue.clear()  # datagrams in flight are lost with the link

    def stop(self) -> None:
        self._stop = True

    def toggle_cut(self) -> None:
        """Async-signal-safe request to cut / restore the link (applied by the loop)."""
        self._toggle = True

    def run(self, duration: float = math.inf) -> dict[str, Any]:
        """Forwards until stop() (or `duration` seconds); returns the counts per direction, the
        cut times and the total."""
        sel = selectors.DefaultSelector()
        for name, s in self._rx.items():
            sel.register(s, selectors.EVENT_READ, name)
        t0 = time.monotonic()
        events = [(t0 + start, True) for start, _ in self.cuts] + [(t0 + s + d, False) for s, d in self.cuts]
        events.sort()
        while not self._stop:
            now = time.monotonic()
            if now - t0 >= duration:
                break
            if self._toggle:
                self._toggle = False
                self.set_cut(not self.directions["a_to_b"].cut)
            while events and events[0][0] <= now:
                self.set_cut(events.pop(0)[1])
            while self._queue and self._queue[0][0] <= now:
                _, seq, name, data = heapq.heappop(self._queue)
                try:
                    self._tx[name].sendto(data, (GROUP, PORT))
                    ok = True
                except OSError:
                    ok = False
                self.directions[name].sent(seq, ok)
            deadlines = [t0 + duration, now + 0.05]
            if self._queue:
                deadlines.append(self._queue[0][0])
            if events:
                deadlines.append(events[0][0])
            for key, _ in sel.select(max(0.0, min(deadlines) - time.monotonic())):
                name = key.data
                while True:
                    try:
                        data = key.fileobj.recv(_MAX_DATAGRAM)
                    except (BlockingIOError, InterruptedError):
                        break
                    admitted = self.directions[name].admit(time.monotonic())
                    if admitted is not None:
                        heapq.heappush(self._queue, (admitted[0], admitted[1], name, data))
        sel.close()
        for s in (*self._rx.values(), *self._tx.values()):
            s.close()
        counts = {name: dict(d.counts) for name, d in self.directions.items()}
        total = {k: sum(c[k] for c in counts.values()) for k in counts["a_to_b"]}
        return {**counts, "total": total, "cut_times": self.cut_times}


def _cut(text: str) -> tuple[float, float]:
    try:
        start, length = (float(v) for v in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--cut expects START:DURATION in seconds, got '{text}'") from None
    if not (math.isfinite(start) and math.isfinite(length) and start >= 0 and length > 0):
        raise argparse.ArgumentTypeError(f"--cut expects START >= 0 and DURATION > 0, got '{text}'")
    return start, length


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vfo_py.netrelay", description=__doc__.splitlines()[0])
    parser.add_argument("--a", required=True, help="interface of one side (e.g. vs1)")
    parser.add_argument("--b", required=True, help="interface of the other side (e.g. vr1)")
    parser.add_argument("--delay", type=float, default=0.0, help="one-way delay [s]")
    parser.add_argument("--jitter", type=float, default=0.0, help="uniform ± jitter on the delay [s]")
    parser.add_argument("--loss", type=float, default=0.0, help="drop probability per datagram")
    parser.add_argument("--reorder", type=float, default=0.0, help="probability that a datagram skips the delay")
    parser.add_argument("--seed", type=int, default=0, help="seed of the generator")
    parser.add_argument("--cut", type=_cut, action="append", default=[], help="START:DURATION [s]: link cut")
    parser.add_argument("--duration", type=float, default=math.inf, help="stop after this long [s]")
    args = parser.parse_args(argv)
    try:
        relay = Relay(args.a, args.b, delay=args.delay, jitter=args.jitter, loss=args.loss,
                      reorder=args.reorder, seed=args.seed, cuts=args.cut)
    except (ValueError, OSError) as e:
        print(f"netrelay: {e}", file=sys.stderr)
        return 2
    signal.signal(signal.SIGINT, lambda *_: relay.stop())
    signal.signal(signal.SIGTERM, lambda *_: relay.stop())
    signal.signal(signal.SIGUSR1, lambda *_: relay.toggle_cut())
    print("relay ready", file=sys.stderr, flush=True)
    print(json.dumps(relay.run(args.duration)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
