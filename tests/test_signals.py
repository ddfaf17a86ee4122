"""The guard of :mod:`tests.signals`: a test signals only what it started."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from .signals import descends

# SIGWINCH is ignored by default: were the guard to let one through, nothing would die.
HARMLESS = signal.SIGWINCH


@pytest.mark.parametrize(
    "target",
    [
        lambda: (os.kill, os.getpid()),
        lambda: (os.kill, os.getppid()),
        lambda: (os.kill, 0),
        lambda: (os.kill, -os.getpgid(0)),
        lambda: (os.killpg, os.getpgid(0)),
    ],
    ids=["itself", "its parent", "its group", "its group by -pgid", "killpg of its group"],
)
def test_a_signal_to_the_runs_own_processes_is_refused(target) -> None:  # type: ignore[no-untyped-def]
    function, pid = target()
    with pytest.raises(AssertionError, match="a test may signal only the processes it started"):
        function(pid, HARMLESS)


def test_a_process_the_test_started_may_be_signalled_and_asked_after() -> None:
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        assert descends(child.pid, os.getpid())
        os.kill(child.pid, 0)
        os.kill(child.pid, signal.SIGTERM)
        assert child.wait(30) == -signal.SIGTERM
    finally:
        child.kill()
        child.wait()
    with pytest.raises(ProcessLookupError):  # reaped: gone, as without the guard
        os.kill(child.pid, signal.SIGTERM)
