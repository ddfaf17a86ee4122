"""The guard around pdflatex takes the whole process group down with it."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    return state != "Z"


def _grandchildren(tmp_path: Path) -> list[int]:
    pids = tmp_path / "pids"
    for _ in range(200):
        if pids.exists() and len(pids.read_text().split()) == 2:
            return [int(pid) for pid in pids.read_text().split()]
        time.sleep(0.05)
    raise AssertionError("the command did not start")


def _guard(tmp_path: Path) -> subprocess.Popen[bytes]:
    # A command that leaves a process of its own behind, as pdflatex may leave a font maker.
    script = f"sleep 300 & echo $! >{tmp_path}/pids.new; echo $$ >>{tmp_path}/pids.new; "
    script += f"mv {tmp_path}/pids.new {tmp_path}/pids; wait"
    return subprocess.Popen(
        [sys.executable, "-m", "reentry_exams.render.texguard", "sh", "-c", script]
    )


def _gone(pids: list[int]) -> bool:
    for _ in range(100):
        if not any(_alive(pid) for pid in pids):
            return True
        time.sleep(0.05)
    return False


def test_a_terminated_guard_kills_the_group(tmp_path: Path) -> None:
    guard = _guard(tmp_path)
    pids = _grandchildren(tmp_path)
    guard.send_signal(signal.SIGTERM)
    assert guard.wait(10) == 128 + signal.SIGTERM
    assert _gone(pids), "a process of the command outlived its guard"


def test_the_group_is_killed_when_the_command_ends(tmp_path: Path) -> None:
    script = f"sleep 300 & echo $! >{tmp_path}/left; exit 3"
    guard = subprocess.run(
        [sys.executable, "-m", "reentry_exams.render.texguard", "sh", "-c", script], timeout=30
    )
    assert guard.returncode == 3
    assert _gone([int((tmp_path / "left").read_text())])


def test_the_group_dies_with_the_build(tmp_path: Path) -> None:
    # The build (here a Python process that starts the guard) is killed outright.
    script = f"sleep 300 & echo $! >{tmp_path}/pids.new; echo $$ >>{tmp_path}/pids.new; "
    script += f"mv {tmp_path}/pids.new {tmp_path}/pids; wait"
    build = (
        "import subprocess, sys, time\n"
        "subprocess.Popen([sys.executable, '-m', 'reentry_exams.render.texguard', "
        f"'sh', '-c', {script!r}])\n"
        "time.sleep(300)\n"
    )
    parent = subprocess.Popen([sys.executable, "-c", build])
    pids = _grandchildren(tmp_path)
    parent.kill()
    parent.wait(10)
    assert _gone(pids), "pdflatex's stand-in outlived the build"
