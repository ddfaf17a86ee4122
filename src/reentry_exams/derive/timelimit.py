"""Run a computation under a limit of CPU time, so that no check can hang the build.

The limit is counted in seconds of the process's CPU time (``ITIMER_PROF``), not of the
clock: a check gets the same verdict on an idle machine and on a busy one, where it gets a
smaller share of a core. The limit is a signal, ``SIGPROF``, which interrupts Python loops
such as SymPy's. What it raises is a ``BaseException`` of this module's own, so that
SymPy's many ``except Exception`` cannot swallow it, and the timer fires again every half
second until the computation has stopped. A C loop (an integer power tower) does not see
the signal at all: for that, the worker process running the check is killed by its parent
(:mod:`..checks.pool`), which counts its CPU time the same way.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable
from typing import TypeVar

from ..defaults import DEFAULT_LIMIT
from ..errors import CheckTimeout

__all__ = ("DEFAULT_LIMIT", "within")

T = TypeVar("T")

#: After the limit, the alarm repeats this often until the computation gives up.
_AGAIN = 0.5


class _Expired(BaseException):
    """The alarm: not an ``Exception``, so that no ``except Exception`` stops it."""


def within(seconds: float, compute: Callable[[], T]) -> T:
    """Return ``compute()``, or raise :class:`CheckTimeout` after ``seconds`` of CPU time.

    Only in the main thread (where signals are delivered); elsewhere the computation
    runs unguarded. Inside another ``within`` the outer limit already guards it.
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(
        signal, "setitimer"
    ):
        return compute()
    if signal.getitimer(signal.ITIMER_PROF)[0] > 0:
        return compute()

    def expire(signum: int, frame: object) -> None:
        raise _Expired

    previous = signal.signal(signal.SIGPROF, expire)
    signal.setitimer(signal.ITIMER_PROF, seconds, _AGAIN)
    try:
        return compute()
    except _Expired:
        raise CheckTimeout(seconds) from None
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)
