"""Termination signals as exceptions, so that every ``vfo`` command cleans up the same way on
Ctrl-C, SIGTERM and SIGHUP: the signal raises :class:`Interrupted` (a KeyboardInterrupt) in the
main thread, the ``except BaseException`` blocks of :mod:`vfo_py.atomic` remove their temporaries,
and the program prints one line and exits with 128 + the signal's number (130 for Ctrl-C).

Only the first signal raises; later ones are ignored, so that a second signal cannot interrupt
the clean-up of the first (one whose exception Python had to drop, raised in a weakref callback
or a ``__del__``, is raised again a moment later). :func:`deferred` holds the signals back over
a few steps that must not be cut in two (creating a temporary and recording its name; a rename
into place; removing a temporary).
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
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
def raised_as_interrupts(*, then_ignore: bool = False) -> Iterator[None]:
    """Within the block (main thread only), the first of :data:`STOP_SIGNALS` raises
    :class:`Interrupted`. On leaving, the handlers before it are restored, or with
    ``then_ignore`` the signals are ignored: a program whose work is done then exits with its
    own status, not killed by the default action of a signal that came too late."""
    fired: list[int] = []
    dropped: list[int] = []

    def handler(signum: int, _frame: Any) -> None:
        if _held.depth:
            _held.signum = _held.signum or signum  # raised when the deferred() block ends
            return
        if not fired:
            fired.append(signum)
            raise Interrupted(signum)

    def again(_signum: int, _frame: Any) -> None:
        if dropped and not fired:
            handler(dropped.pop(), None)

    previous_hook = sys.unraisablehook

    def swallowed(unraisable: Any) -> None:
        # Python runs a handler wherever the main thread is, a weakref callback or a __del__
        # included, where the exception cannot propagate and is dropped: it is raised again
        # 10 ms later (SIGALRM), at a point that can, most likely.
        if isinstance(unraisable.exc_value, Interrupted) and fired:
            dropped.append(fired.pop())
            signal.setitimer(signal.ITIMER_REAL, 0.01)
            return
        previous_hook(unraisable)

    previous = {sig: signal.signal(sig, handler) for sig in STOP_SIGNALS}
    previous_raise, _held.raise_ = _held.raise_, handler
    previous[signal.SIGALRM] = signal.signal(signal.SIGALRM, again)
    sys.unraisablehook = swallowed
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        _held.raise_ = previous_raise
        sys.unraisablehook = previous_hook
        for sig, old in previous.items():
            signal.signal(sig, signal.SIG_IGN if then_ignore and sig in STOP_SIGNALS else old)


class _Held:
    """The state of :func:`deferred`: how deep, the first signal held back, and the handler
    that raises it (None outside :func:`raised_as_interrupts`)."""

    def __init__(self) -> None:
        self.depth = 0
        self.signum = 0
        self.raise_: Any = None


_held = _Held()


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """Holds :data:`STOP_SIGNALS` back for the block (under :func:`raised_as_interrupts`): one
    that arrives meanwhile raises just after it. Python runs signal handlers in the main thread
    whichever thread received the signal, so a flag does what a signal mask of one thread
    cannot in a process with other threads (a BLAS pool). In another thread: no effect (the
    handler interrupts the main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _held.depth += 1
    try:
        yield
    finally:
        _held.depth -= 1
        if not _held.depth and _held.signum:
            signum, _held.signum = _held.signum, 0
            if _held.raise_ is not None:
                _held.raise_(signum, None)
