"""Authenticated LCM in Python: the envelope of ``vfo/lcm/auth.hpp`` (the one C++ implementation;
this is the one Python one), used by ``vfo cmd``, ``vfo schedule``, ``vfo view`` and ``vfo replay``.

Envelope of an n-byte LCM message (integers big-endian)::

    [0, 8)           magic b"VFOAUTH" and the version 1
    [8, 16)          key id: the first 8 bytes of SHA-256(key)
    [16, 24)         sender id: random, fixed for the sender's lifetime
    [24, 32)         counter: strictly increasing per sender, max(last + 1, wall clock [us])
    [32, 32 + n)     the LCM message as it is
    [32 + n, 64 + n) tag: HMAC-SHA256(key, channel ‖ 0x00 ‖ bytes [0, 32 + n))

The key file holds the key as raw bytes, all of the file, 32 to 4096 bytes, readable by its owner
only (mode 0600 or 0400; :func:`write_key`, ``vfo keygen FILE``, makes one).
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import stat
import struct
import time
from pathlib import Path

from vfo_py import _core

__all__ = ["MAGIC", "HEADER_SIZE", "TAG_SIZE", "OVERHEAD", "REJECTIONS", "Key", "Signer", "Verifier", "load_key",
           "key_from", "is_sealed", "write_key", "MAX_AGE_US"]

MAGIC: bytes = b"VFOAUTH\x01"
HEADER_SIZE: int = 32
TAG_SIZE: int = 32
OVERHEAD: int = HEADER_SIZE + TAG_SIZE
MIN_KEY_SIZE: int = 32
MAX_KEY_SIZE: int = 4096
#: Freshness window [us] of a live receiver (``vfo::kAuthMaxAgeUs``): a message whose counter (the
#: sender's wall clock) is further than this from the receiver's clock is refused as replayed.
MAX_AGE_US: int = int(_core.AUTH_MAX_AGE_US)
#: Verifier results other than "ok", as the station's status names them (``auth_<name>``).
REJECTIONS: tuple[str, ...] = ("unauthenticated", "truncated", "wrong_key", "bad_tag", "replayed")


class Key:
    """A key and its id (the first 8 bytes of its SHA-256).

    Raises:
        ValueError: fewer than 32 or more than 4096 bytes (``what`` names the origin).
    """

    def __init__(self, data: bytes, *, what: str = "key"):
        if not MIN_KEY_SIZE <= len(data) <= MAX_KEY_SIZE:
            raise ValueError(f"{what}: a key must have {MIN_KEY_SIZE} to {MAX_KEY_SIZE} bytes, got {len(data)} "
                             "(make one with: vfo keygen FILE)")
        self._key = bytes(data)
        self.id: bytes = hashlib.sha256(self._key).digest()[:8]

    def tag(self, channel: str, data: bytes) -> bytes:
        """HMAC-SHA256(key, channel ‖ 0x00 ‖ data)."""
        return hmac.new(self._key, channel.encode() + b"\x00" + data, hashlib.sha256).digest()


def load_key(path: str | Path) -> Key:
    """The key in file ``path`` (``[lcm] key_file`` / ``--key-file``).

    Raises:
        ValueError: ``key_file '<path>': ...`` when the file is missing, not a regular file,
            readable by group or others (a shared secret anyone on the host could read),
            unreadable, or of the wrong size.
    """
    what = f"key_file '{path}'"
    p = Path(path)
    if not str(path):
        raise ValueError("key_file: empty path")
    if not p.exists():
        raise ValueError(f"{what}: no such file")
    if not p.is_file():
        raise ValueError(f"{what}: not a regular file")
    mode = stat.S_IMODE(p.stat().st_mode)
    if mode & 0o044:
        raise ValueError(f"{what}: readable by group or others (mode {mode:04o}); a key must be its owner's "
                         f"alone: chmod 600 {path}")
    if p.stat().st_size > MAX_KEY_SIZE:
        raise ValueError(f"{what}: a key must have {MIN_KEY_SIZE} to {MAX_KEY_SIZE} bytes, got {p.stat().st_size}")
    try:
        data = p.read_bytes()
    except OSError as err:
        raise ValueError(f"{what}: cannot read it ({err.strerror})") from None
    return Key(data, what=what)


def write_key(path: str | Path, *, size: int = MIN_KEY_SIZE) -> Path:
    """Writes a new random key of ``size`` bytes to a new file ``path``, mode 0600 from its
    creation (never readable by others, whatever the umask).

    Raises:
        ValueError: ``path`` exists (a key is never overwritten), a bad ``size``, or the file
            cannot be created.
    """
    if not MIN_KEY_SIZE <= size <= MAX_KEY_SIZE:
        raise ValueError(f"a key must have {MIN_KEY_SIZE} to {MAX_KEY_SIZE} bytes, got {size}")
    path = Path(path)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        raise ValueError(f"key_file '{path}': exists; a key is never overwritten (remove it first)") from None
    except OSError as err:
        raise ValueError(f"key_file '{path}': cannot create it ({err.strerror})") from None
    try:
        os.fchmod(fd, 0o600)
        os.write(fd, secrets.token_bytes(size))
    except BaseException:
        os.close(fd)
        os.unlink(path)
        raise
    os.close(fd)
    return path


def is_sealed(data: bytes) -> bool:
    """Whether ``data`` starts like an envelope (a plain vfo message never does)."""
    return data[:len(MAGIC)] == MAGIC[:len(data)] and len(data) > 0


class Signer:
    """Wraps encoded messages in the envelope; one per sender (its counter and sender id)."""

    def __init__(self, key: Key, *, sender_id: int | None = None):
        self.key = key
        self.sender_id = sender_id if sender_id else (secrets.randbits(64) or 1)
        self.counter = 0

    def seal(self, channel: str, payload: bytes) -> bytes:
        self.counter = max(self.counter + 1, time.time_ns() // 1000)
        signed = MAGIC + self.key.id + struct.pack(">QQ", self.sender_id, self.counter) + payload
        return signed + self.key.tag(channel, signed)


class Verifier:
    """Checks envelopes, as ``vfo::LcmVerifier``: the same results in the same order, and the same
    replay rule (per channel and sender the counter must increase; only messages with a valid tag
    update it; the C++ table forgets the least recently seen of more than 64 senders, this one
    none). ``counts`` holds how many of each result it has seen."""

    def __init__(self, key: Key, *, live: bool = True):
        """`live`: messages are checked as they arrive, against this host's wall clock (the
        freshness window :data:`MAX_AGE_US`); False for a log read later (``vfo replay``)."""
        self.key = key
        self.live = live
        self._last: dict[tuple[str, int], int] = {}
        self.counts: dict[str, int] = {"ok": 0, **{name: 0 for name in REJECTIONS}}

    def verify(self, channel: str, data: bytes) -> tuple[str, bytes | None]:
        """``("ok", message)`` or ``(reason, None)`` with a reason of :data:`REJECTIONS`."""
        reason = self._check(channel, data)
        self.counts[reason if isinstance(reason, str) else "ok"] += 1
        return (reason, None) if isinstance(reason, str) else ("ok", reason)

    def _check(self, channel: str, data: bytes) -> str | bytes:
        if not is_sealed(data):
            return "unauthenticated"
        if len(data) < OVERHEAD:
            return "truncated"
        if data[8:16] != self.key.id:
            return "wrong_key"
        if not hmac.compare_digest(self.key.tag(channel, data[:-TAG_SIZE]), data[-TAG_SIZE:]):
            return "bad_tag"
        sender, counter = struct.unpack(">QQ", data[16:32])
        if self.live and abs(counter - time.time_ns() // 1000) > MAX_AGE_US:
            return "replayed"
        last = self._last.get((channel, sender))
        if last is not None and counter <= last:
            return "replayed"
        self._last[(channel, sender)] = counter
        return data[HEADER_SIZE:-TAG_SIZE]


def key_from(key_file: str | Path | None) -> Key | None:
    """The key of an optional ``key_file`` (None or empty: authenticated LCM off)."""
    return load_key(key_file) if key_file else None
