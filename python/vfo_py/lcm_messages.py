"""Decoding LCM messages that may be malformed: the one place that knows what lcm-gen's Python
``decode`` raises for bytes that are not a whole message of the type (``ValueError`` for a wrong
fingerprint, ``struct.error`` for a message cut short, and others for garbage that passes the
fingerprint). Every Python reader of vfo channels (``vfo replay``, ``vfo view``, ``vfo schedule``,
``vfo tune``'s log input) decodes through :func:`decode`, so one bad packet is counted or skipped,
never a traceback."""

from __future__ import annotations

import struct
from typing import Any, TypeVar

__all__ = ["decode"]

T = TypeVar("T")

_DECODE_ERRORS = (ValueError, struct.error, IndexError, KeyError, TypeError, UnicodeDecodeError, OverflowError)


def decode(kind: type[T] | Any, data: bytes) -> T | None:
    """``kind.decode(data)``, or None when `data` is not a whole message of `kind`."""
    try:
        return kind.decode(data)
    except _DECODE_ERRORS:
        return None
