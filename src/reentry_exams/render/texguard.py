"""Run one command in a process group of its own, and take the whole group down with it.

``python -m reentry_exams.render.texguard COMMAND...``: pdflatex would outlive a killed
build, and may start programs of its own (kpathsea's font makers) that would outlive a
killed pdflatex. This guard starts the command in a new process group, dies when its
parent dies (``PR_SET_PDEATHSIG``, as SIGTERM), and on SIGTERM (its parent gone, or the
build's time limit) kills the group before it exits.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import signal
import subprocess
import sys
from types import FrameType

_PR_SET_PDEATHSIG = 1


def main(command: list[str]) -> int:
    parent = os.getppid()
    started: list[subprocess.Popen[bytes]] = []

    def stop(signum: int, frame: FrameType | None) -> None:
        for child in started:
            _kill_group(child.pid)
        os._exit(128 + signum)

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the signal was set up
        return 128 + signal.SIGTERM
    started.append(subprocess.Popen(command, start_new_session=True))
    code = started[0].wait()
    _kill_group(started[0].pid)  # anything the command left behind
    return code


def _kill_group(group: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(group, signal.SIGKILL)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
