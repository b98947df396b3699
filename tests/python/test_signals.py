"""vfo_py.signals: SIGTERM, SIGHUP and SIGINT raise Interrupted once (128 + the signal as the exit
status), also when Python first raised it where it had to drop it (a weakref callback), and
deferred() holds them back until the end of its block."""

from __future__ import annotations

import os
import signal
import weakref

import pytest

from vfo_py import signals


class _Object:
    pass


@pytest.mark.parametrize("sig", signals.STOP_SIGNALS)
def test_a_stop_signal_raises_interrupted_with_the_shells_exit_status(sig: signal.Signals) -> None:
    before = signal.getsignal(sig)
    with pytest.raises(signals.Interrupted) as caught:
        with signals.raised_as_interrupts():
            os.kill(os.getpid(), sig)
            for _ in range(10**6):  # the handler runs between bytecodes
                pass
    assert caught.value.signum == sig and caught.value.exit_status == 128 + sig
    assert isinstance(caught.value, KeyboardInterrupt) and str(caught.value) == f"interrupted by {sig.name}"
    assert signal.getsignal(sig) == before  # restored


def test_a_signal_whose_exception_python_dropped_is_raised_again() -> None:
    # The signal arrives while a weakref callback runs: Python prints "Exception ignored" and
    # drops the exception raised there; vfo's run went on to its end, the signal lost.
    def callback(_ref: object) -> None:
        os.kill(os.getpid(), signal.SIGTERM)
        for _ in range(1000):
            pass

    finished = False
    with pytest.raises(signals.Interrupted, match="SIGTERM"):
        with signals.raised_as_interrupts():
            obj = _Object()
            ref = weakref.ref(obj, callback)
            del obj
            for _ in range(10**8):  # about 1 s: the raise comes 10 ms after the dropped one
                pass
            finished = True
    assert not finished and ref() is None


def test_only_the_first_signal_raises_and_deferred_holds_one_back() -> None:
    order = []
    with pytest.raises(signals.Interrupted, match="SIGHUP"):
        with signals.raised_as_interrupts():
            try:
                with signals.deferred():
                    os.kill(os.getpid(), signal.SIGHUP)
                    for _ in range(10**5):
                        pass
                    order.append("block done")  # not cut short
            finally:
                os.kill(os.getpid(), signal.SIGTERM)  # a second signal during the clean-up: ignored
                for _ in range(10**5):
                    pass
                order.append("clean-up done")
    assert order == ["block done", "clean-up done"]


def test_then_ignore_leaves_the_stop_signals_ignored_for_a_program_that_is_done() -> None:
    before = {sig: signal.getsignal(sig) for sig in signals.STOP_SIGNALS}
    try:
        with signals.raised_as_interrupts(then_ignore=True):
            pass
        assert all(signal.getsignal(sig) == signal.SIG_IGN for sig in signals.STOP_SIGNALS)
        os.kill(os.getpid(), signal.SIGTERM)  # ignored: the program exits with its own status
    finally:
        for sig, handler in before.items():
            signal.signal(sig, handler)
