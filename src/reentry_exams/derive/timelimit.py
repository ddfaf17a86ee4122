"""Run a computation under a wall-clock limit, so that no check can hang the build."""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable
from typing import TypeVar

from ..errors import CheckTimeout

__all__ = ("DEFAULT_LIMIT", "within")

T = TypeVar("T")

#: Safety net for one SymPy operation; a real check takes well under a second.
DEFAULT_LIMIT = 20.0


def within(seconds: float, compute: Callable[[], T]) -> T:
    """Return ``compute()``, or raise :class:`CheckTimeout` after ``seconds``.

    Uses ``SIGALRM``, which interrupts pure-Python loops such as SymPy's; it is
    only available in the main thread, elsewhere the computation runs unguarded.
    Inside another ``within`` the outer limit already guards the computation,
    and a second timer would cancel it.
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(
        signal, "setitimer"
    ):
        return compute()
    if signal.getitimer(signal.ITIMER_REAL)[0] > 0:
        return compute()

    def expire(signum: int, frame: object) -> None:
        raise CheckTimeout(seconds)

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return compute()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
