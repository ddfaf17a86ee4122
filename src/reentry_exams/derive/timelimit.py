"""Run a computation under a wall-clock limit, so that no check can hang the build.

The limit is a signal, ``SIGALRM``, which interrupts Python loops such as SymPy's. What
it raises is a ``BaseException`` of this module's own, so that SymPy's many
``except Exception`` cannot swallow it, and the timer fires again every half second
until the computation has stopped. A C loop (an integer power tower) does not see the
signal at all: for that, the worker process running the check is killed by its parent
(:mod:`..checks.pool`).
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
    """Return ``compute()``, or raise :class:`CheckTimeout` after ``seconds``.

    Only in the main thread (where signals are delivered); elsewhere the computation
    runs unguarded. Inside another ``within`` the outer limit already guards it.
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(
        signal, "setitimer"
    ):
        return compute()
    if signal.getitimer(signal.ITIMER_REAL)[0] > 0:
        return compute()

    def expire(signum: int, frame: object) -> None:
        raise _Expired

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds, _AGAIN)
    try:
        return compute()
    except _Expired:
        raise CheckTimeout(seconds) from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
