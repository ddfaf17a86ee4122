"""The worker pool: a task past its deadline is killed whatever it is doing, a worker dies
with its parent, an error in a task reaches the parent."""

from __future__ import annotations

import gc
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from reentry_exams.checks import pool
from reentry_exams.errors import ReadingError

from ..conftest import ROOT


def _tower() -> int:
    return pow(9, 9**9)  # a C loop of minutes: no signal stops it


def test_a_task_past_its_deadline_is_killed_and_stood_in_for() -> None:
    tasks = [
        pool.Task(_tower, 1.0, lambda why: f"instead: {why}"),
        pool.Task(lambda: 42, 30.0, lambda why: None),
        pool.Task(lambda: 43, 30.0, lambda why: None),
    ]
    started = time.monotonic()
    assert pool.run(tasks, 2) == ["instead: ran past 1 s", 42, 43]
    # The tower alone takes minutes; its deadline is a second of CPU time, however busy the
    # machine is (a share of a core stretches it on the clock, so the bound is loose).
    assert time.monotonic() - started < 60


def test_workers_see_the_parents_objects_frozen_and_the_parent_gets_them_back() -> None:
    # A worker's full collection does not walk what it inherited; once the run is over,
    # the parent collects its own objects again (a long serve would otherwise keep every
    # cycle it held during a build).
    assert gc.get_freeze_count() == 0
    (frozen,) = pool.run([pool.Task(gc.get_freeze_count, 30.0, lambda why: None)], 1)
    assert frozen > 1000
    assert gc.get_freeze_count() == 0


def test_an_error_in_a_task_reaches_the_parent() -> None:
    def broken() -> None:
        raise ReadingError("the parser dropped part of 'x'")

    with pytest.raises(ReadingError, match="dropped part"):
        pool.run([pool.Task(broken, 30.0, lambda why: None)], 1)


def test_workers_die_with_their_parent(tmp_path: Path) -> None:
    script = textwrap.dedent(
        f"""
        import sys, time
        sys.path.insert(0, {str(ROOT / "src")!r})
        from reentry_exams.checks import pool
        print("ready", flush=True)
        pool.run([pool.Task(lambda: time.sleep(600), 600, str)] * 2, 2)
        """
    )
    parent = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        assert parent.stdout is not None and parent.stdout.readline().strip() == "ready"
        children: list[int] = []
        for _ in range(100):
            children = _children(parent.pid)
            if len(children) == 2:
                break
            time.sleep(0.05)
        assert len(children) == 2
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait()
        for _ in range(100):
            if not any(_alive(pid) for pid in children):
                break
            time.sleep(0.05)
        assert not any(_alive(pid) for pid in children), "a worker outlived its parent"
    finally:
        if parent.poll() is None:
            parent.kill()


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _hoard() -> bytes:
    return b"x" * (2 * pool.MEMORY_BYTES)


def test_a_task_that_runs_out_of_memory_is_stood_in_for() -> None:
    tasks = [pool.Task(_hoard, 30.0, lambda why: f"instead: {why}"), pool.Task(lambda: 1, 30, str)]
    assert pool.run(tasks, 1) == ["instead: ran out of its 4 GB of memory", 1]


def test_a_worker_that_dies_is_replaced() -> None:
    tasks = [pool.Task(lambda: os._exit(7), 30.0, lambda why: why), pool.Task(lambda: 2, 30, str)]
    assert pool.run(tasks, 1) == ["its process ended (exit status 7)", 2]


def test_a_deadline_is_cpu_time_not_time_on_the_clock() -> None:
    """A task that waits uses no CPU time: it is not past a deadline of CPU time, however
    long it takes on the clock (up to STUCK deadlines), as a task on a busy machine is not."""
    tasks = [pool.Task(lambda: time.sleep(1.5) or 7, 1.0, lambda why: f"instead: {why}")]
    assert pool.run(tasks, 1) == [7]


def test_a_worker_stuck_without_using_cpu_is_killed_in_the_end() -> None:
    tasks = [pool.Task(lambda: time.sleep(600), 0.2, lambda why: f"instead: {why}")]
    started = time.monotonic()
    assert pool.run(tasks, 1) == ["instead: ran past 0.2 s"]
    assert time.monotonic() - started < 60  # STUCK x 0.2 s, not the sleep's 600 s
