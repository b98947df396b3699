"""Termination signals as exceptions, so that every ``vfo`` command cleans up the same way on
Ctrl-C, SIGTERM and SIGHUP: the signal raises :class:`Interrupted` (a KeyboardInterrupt) in the
main thread, the ``except BaseException`` blocks of :mod:`vfo_py.atomic` remove their temporaries,
and the program prints one line and exits with 128 + the signal's number (130 for Ctrl-C).

Only the first signal raises; later ones are ignored, so that a second signal cannot interrupt
the clean-up of the first. :func:`deferred` holds the signals back over a few steps that must not
be cut in two (creating a temporary and recording its name; a rename into place).
"""

from __future__ import annotations

import contextlib
import signal
from typing import Any, Iterator

__all__ = ["STOP_SIGNALS", "Interrupted", "raised_as_interrupts", "deferred"]

#: The signals that stop a ``vfo`` command.
STOP_SIGNALS: tuple[signal.Signals, ...] = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


class Interrupted(KeyboardInterrupt):
    """A stop signal arrived; ``signum`` is its number."""

    def __init__(self, signum: int):
        super().__init__(f"interrupted by {signal.Signals(signum).name}")
        self.signum = signum

    @property
    def exit_status(self) -> int:
        """The shell's status of a program killed by the signal: 128 + its number."""
        return 128 + self.signum


@contextlib.contextmanager
def raised_as_interrupts() -> Iterator[None]:
    """Within the block (main thread only), the first of :data:`STOP_SIGNALS` raises
    :class:`Interrupted`; the handlers before it are restored on leaving."""
    fired: list[int] = []

    def handler(signum: int, _frame: Any) -> None:
        if not fired:
            fired.append(signum)
            raise Interrupted(signum)

    previous = {sig: signal.signal(sig, handler) for sig in STOP_SIGNALS}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """Blocks :data:`STOP_SIGNALS` in this thread for the block; one that arrives meanwhile is
    delivered (its handler runs) just after."""
    old = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)
