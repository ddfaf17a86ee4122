"""A test may signal only the processes it started, by pid.

A test run's own processes (the pytest worker, its parent, its process group) are never a
test's to signal: a signal sent there by mistake kills the run and reads as a crashed
worker. :func:`guard` wraps ``os.kill`` and ``os.killpg`` for the whole session, so that
such a signal is refused with a failure naming it. Signal 0 (is it alive?) is free.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

__all__ = ("descends", "guard")


def _parent(pid: int) -> int | None:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text(encoding="utf-8")
    except OSError:
        return None
    return int(stat.rpartition(")")[2].split()[1])


def descends(pid: int, ancestor: int) -> bool:
    """Whether process ``pid`` was started by ``ancestor``, or by a process it started."""
    for _ in range(64):
        parent = _parent(pid)
        if parent is None or parent <= 1:
            return False
        if parent == ancestor:
            return True
        pid = parent
    return False


def _guarded(real: Callable[[int, int], None], what: str) -> Callable[[int, int], None]:
    def signal(pid: int, number: int) -> None:
        gone = pid > 0 and not Path(f"/proc/{pid}").exists()
        if number != 0 and not gone and (pid <= 0 or not descends(pid, os.getpid())):
            raise AssertionError(
                f"{what}({pid}, {number}): a test may signal only the processes it started, "
                "by pid, never its own process, its parents or a process group it is in"
            )
        real(pid, number)  # a process that is gone raises ProcessLookupError, as before

    return signal


def guard() -> None:
    """Refuse, for the rest of the process, every signal to what the process did not start."""
    if not Path("/proc/self/stat").exists():  # no /proc: nothing to check against
        return
    os.kill = _guarded(os.kill, "os.kill")
    if hasattr(os, "killpg"):
        os.killpg = _guarded(os.killpg, "os.killpg")
