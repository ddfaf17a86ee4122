"""The guard of :mod:`tests.signals`: a test signals only what it started."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from .conftest import ROOT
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


# A process whose group's leader has exited, as a worker's is when the shell that started
# pytest is gone: the guard must still see that the group is the process's own.
LEADERLESS = """
import os, signal, sys, time
sys.path.insert(0, sys.argv[1])
from tests.signals import guard
read, write = os.pipe()
leader = os.fork()
if leader == 0:
    os.setpgid(0, 0)
    if os.fork() == 0:
        while os.getppid() == os.getpgrp():
            time.sleep(0.01)
        while os.path.exists(f"/proc/{os.getpgrp()}"):
            time.sleep(0.01)
        guard()
        try:
            os.killpg(os.getpgrp(), signal.SIGWINCH)
            answer = b"sent"
        except AssertionError:
            answer = b"refused"
        os.write(write, answer)
        os._exit(0)
    os._exit(0)
os.waitpid(leader, 0)
os.close(write)
print(os.read(read, 16).decode())
"""


def test_a_signal_to_its_group_is_refused_when_the_groups_leader_is_gone() -> None:
    done = subprocess.run(
        [sys.executable, "-c", LEADERLESS, str(ROOT)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.stdout.strip() == "refused", done.stdout + done.stderr
