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

__all__ = ("descends", "guard", "own_groups")


def _stat(pid: int) -> list[str] | None:
    """The fields of ``/proc/<pid>/stat`` after the command: state, parent, group, ..."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text(encoding="utf-8")
    except OSError:
        return None
    return stat.rpartition(")")[2].split()


def _parent(pid: int) -> int | None:
    fields = _stat(pid)
    return None if fields is None else int(fields[1])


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


def own_groups() -> set[int]:
    """The process groups of this process and of every process above it: a group that
    holds the run itself, whether or not its leader is still alive."""
    groups, pid = {os.getpgrp()}, os.getpid()
    for _ in range(64):
        fields = _stat(pid)
        if fields is None or int(fields[1]) <= 1:
            break
        pid = int(fields[1])
        parent = _stat(pid)
        if parent is not None:
            groups.add(int(parent[2]))
    return groups


def _refused(what: str, pid: int, number: int) -> AssertionError:
    return AssertionError(
        f"{what}({pid}, {number}): a test may signal only the processes it started, "
        "by pid, never its own process, its parents or a process group it is in"
    )


def _guarded_kill(real: Callable[[int, int], None]) -> Callable[[int, int], None]:
    def kill(pid: int, number: int) -> None:
        if number != 0:
            if pid in (0, -1) or (pid < 0 and -pid in own_groups()):
                raise _refused("os.kill", pid, number)
            gone = pid > 0 and not Path(f"/proc/{pid}").exists()
            if pid > 0 and not gone and not descends(pid, os.getpid()):
                raise _refused("os.kill", pid, number)
        real(pid, number)  # a process that is gone raises ProcessLookupError, as before

    return kill


def _guarded_killpg(real: Callable[[int, int], None]) -> Callable[[int, int], None]:
    # A group is judged as a group: its leader may be gone while the run is still in it
    # (a shell that started pytest and exited), so "the leader is gone" proves nothing.
    def killpg(group: int, number: int) -> None:
        if number != 0:
            alive = group > 0 and Path(f"/proc/{group}").exists()
            if group <= 0 or group in own_groups() or (alive and not descends(group, os.getpid())):
                raise _refused("os.killpg", group, number)
        real(group, number)

    return killpg


def guard() -> None:
    """Refuse, for the rest of the process, every signal to what the process did not start."""
    if not Path("/proc/self/stat").exists():  # no /proc: nothing to check against
        return
    os.kill = _guarded_kill(os.kill)
    if hasattr(os, "killpg"):
        os.killpg = _guarded_killpg(os.killpg)
