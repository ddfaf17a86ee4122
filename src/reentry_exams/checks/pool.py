"""Run independent tasks (checks, figures) on worker processes that can be killed.

A task is a function of no arguments, with a deadline and what to say instead when it
runs past it. The tasks are put where the workers find them before the workers fork, so
a task may close over anything already loaded (a registry holds functions, a document
is large); only indices and results, plain data, travel through the pipes.

A time limit inside a worker (a signal) cannot stop SymPy in a C loop (an integer power
tower, say), so the parent watches each task's CPU time and kills the worker that runs
past its deadline, then forks a fresh one for the tasks that remain. Deadlines are
seconds of the worker's CPU time, as the limit inside it is: on a busy machine a task
gets less of a core, not less of a chance. A worker that stops using CPU altogether (it
can only be stuck) is killed at :data:`STUCK` times its deadline of wall time. A worker
also dies with its parent (``PR_SET_PDEATHSIG``), so a killed build leaves no process
behind. The run's :class:`.Budget` bounds the CPU time of all the tasks together, and
shares its memory out among the workers.
"""

from __future__ import annotations

import ctypes
import gc
import multiprocessing
import os
import resource
import signal
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

from ..defaults import default_jobs
from .budget import WORKER_MEMORY, Budget

__all__ = ("STUCK", "Budget", "Task", "cpu_seconds", "default_jobs", "die_with_parent", "run")

#: The tasks of the current run; set in the parent before the workers fork.
_TASKS: Sequence[Task] = ()
_PR_SET_PDEATHSIG = 1
#: The most memory one worker may take (the run's budget may give it less).
MEMORY_BYTES = WORKER_MEMORY
#: A task's wall time, in deadlines, after which its worker is taken for stuck.
STUCK = 10
_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


@dataclass(frozen=True)
class Task:
    """One unit of work: its function, its wall-time deadline, and its stand-in result."""

    run: Callable[[], Any]
    deadline: float
    """Seconds of CPU time the task may take before its worker is killed."""
    instead: Callable[[str], Any]
    """The result when the task could not finish, given why (computed in the parent)."""


def die_with_parent() -> None:
    """Ask the kernel to kill this process when its parent dies (Linux; elsewhere nothing)."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        pass


def _work(connection: Connection, parent: int, memory: int) -> None:
    """A worker: run the tasks the parent sends, send back each result or error; it may
    take ``memory`` bytes."""
    # Ctrl-C reaches the whole process group: the parent stops the run, kills the workers
    # and says so in one line; a worker only ignores it (blocked since the fork, see
    # :func:`_start`), so it prints no traceback of its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    die_with_parent()
    if os.getppid() != parent:  # the parent died before the kernel was asked to tell
        os._exit(0)
    _, hard = resource.getrlimit(resource.RLIMIT_DATA)
    if hard == resource.RLIM_INFINITY or hard > memory:
        resource.setrlimit(resource.RLIMIT_DATA, (memory, hard))
    while True:
        try:
            index = connection.recv()
        except EOFError:
            os._exit(0)
        try:
            reply = ("ok", index, _TASKS[index].run())
        except MemoryError:
            reply = ("instead", index, f"ran out of its {memory / 1024**3:.3g} GB of memory")
        except RecursionError:  # an expression nested too deep for SymPy to walk
            reply = ("instead", index, "met an expression nested too deeply to compute")
        except Exception as error:  # noqa: BLE001 - sent to the parent, raised there
            reply = ("error", index, error)
        try:
            connection.send(reply)
        except (BrokenPipeError, EOFError):
            os._exit(0)


def cpu_seconds(pid: int) -> float | None:
    """The CPU time (user and system) process ``pid`` has used; None where the system does
    not say (no ``/proc``), or the process is gone."""
    try:
        with open(f"/proc/{pid}/stat", encoding="utf-8") as stat:
            fields = stat.read().rpartition(")")[2].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / _TICK


@dataclass
class _Worker:
    process: Any
    connection: Connection
    task: int | None = None
    started: float = 0.0
    """When the task started, on the clock."""
    spent: float = 0.0
    """The worker's CPU time when the task started."""

    def used(self) -> float:
        """The task's CPU time so far (its wall time where the system does not say)."""
        now = cpu_seconds(self.process.pid)
        elapsed = time.monotonic() - self.started
        return elapsed if now is None else max(0.0, now - self.spent)

    def remaining(self, deadline: float) -> float:
        """How long, on the clock, before the task can have reached its deadline: CPU time
        runs no faster than the clock, and the stuck worker's wall limit comes after."""
        elapsed = time.monotonic() - self.started
        return max(0.0, min(deadline - self.used(), STUCK * deadline - elapsed))

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self.connection.close()


def _start(context: Any, memory: int) -> _Worker:
    parent, child = context.Pipe()
    process = context.Process(target=_work, args=(child, os.getpid(), memory), daemon=True)
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:  # a Ctrl-C during the fork waits for the parent; the worker never sees it
        process.start()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
    child.close()
    return _Worker(process, parent)


def run(
    tasks: Sequence[Task],
    jobs: int,
    finished: Callable[[int], None] | None = None,
    budget: Budget | None = None,
) -> list[Any]:
    """The results of ``tasks``, in order, computed on up to ``jobs`` worker processes;
    ``finished`` is told the index of each task as its result comes in. The tasks spend
    ``budget`` (the run's, shared with its other pools; by default one of their own)."""
    global _TASKS
    if not tasks:
        return []
    told = finished or (lambda index: None)
    budget = budget or Budget()
    if "fork" not in multiprocessing.get_all_start_methods():
        return _in_turn(tasks, told, budget)
    _TASKS = tasks
    # What the parent holds (SymPy, the registry, the documents) is moved out of the
    # collector's sight before the workers fork: a full collection in a worker would walk
    # all of it, and touching its pages copies them (Python's documented use of freeze).
    gc.freeze()
    context = multiprocessing.get_context("fork")
    results: list[Any] = [None] * len(tasks)
    pending = list(range(len(tasks)))[::-1]
    workers: list[_Worker] = []
    memory = budget.share(max(1, jobs))
    try:
        if budget.left() > 0:
            workers = [_start(context, memory) for _ in range(min(max(1, jobs), len(tasks)))]
            _assign(workers, pending)
        while any(w.task is not None for w in workers):
            busy = [w for w in workers if w.task is not None]
            soonest = min(w.remaining(tasks[w.task].deadline) for w in busy if w.task is not None)
            # The tasks together spend the budget no faster than one CPU second a second each.
            soonest = min(soonest, max(0.01, budget.left(_running(busy)) / len(busy)))
            ready = wait([w.connection for w in busy], timeout=soonest)
            for slot, worker in enumerate(workers):
                if worker.task is None:
                    continue
                index = worker.task
                used = worker.used()
                if worker.connection in ready:
                    alive = _receive(worker, tasks, results)
                else:
                    alive = _expire(worker, tasks, results)
                if worker.task is None:
                    budget.spend(used)
                    told(index)
                if not alive:  # dead or killed: a fresh worker takes its place
                    workers[slot] = _start(context, memory)
            if budget.left(_running(workers)) <= 0:
                _stop(workers, tasks, results, budget, told)
                break
            _assign(workers, pending)
        for index in pending[::-1]:  # left when the budget was spent
            results[index] = tasks[index].instead(budget.not_started)
            told(index)
        return results
    finally:
        for worker in workers:
            worker.kill()
        _TASKS = ()
        gc.unfreeze()  # a long serve would otherwise never collect what it held here


def _in_turn(tasks: Sequence[Task], told: Callable[[int], None], budget: Budget) -> list[Any]:
    """The tasks run here, one after the other: no worker to kill, the signal limit only."""
    done = []
    for index, task in enumerate(tasks):
        if budget.left() > 0:
            started = time.process_time()
            done.append(task.run())
            budget.spend(time.process_time() - started)
        else:
            done.append(task.instead(budget.not_started))
        told(index)
    return done


def _running(workers: Sequence[_Worker]) -> float:
    """The CPU time the unfinished tasks of ``workers`` have used so far."""
    return sum(w.used() for w in workers if w.task is not None)


def _stop(
    workers: list[_Worker],
    tasks: Sequence[Task],
    results: list[Any],
    budget: Budget,
    told: Callable[[int], None],
) -> None:
    """The budget is spent: every running task is stopped, its worker killed."""
    for worker in workers:
        index = worker.task
        if index is None:
            continue
        budget.spend(worker.used())
        results[index] = tasks[index].instead(budget.stopped)
        worker.task = None
        worker.kill()
        told(index)


def _assign(workers: list[_Worker], pending: list[int]) -> None:
    for worker in workers:
        if worker.task is None and pending:
            worker.task = pending.pop()
            worker.started = time.monotonic()
            worker.spent = cpu_seconds(worker.process.pid) or 0.0
            worker.connection.send(worker.task)


def _expire(worker: _Worker, tasks: Sequence[Task], results: list[Any]) -> bool:
    """Kill ``worker`` if its task is past its deadline; whether the worker lives on."""
    index = worker.task
    if index is None or worker.remaining(tasks[index].deadline) > 0:
        return True
    results[index] = tasks[index].instead(f"ran past {tasks[index].deadline:g} s")
    worker.task = None
    worker.kill()
    return False


def _receive(worker: _Worker, tasks: Sequence[Task], results: list[Any]) -> bool:
    """Take ``worker``'s result; whether the worker lives on (False when it died)."""
    index = worker.task
    worker.task = None
    if index is None:
        return True
    try:
        kind, got, value = worker.connection.recv()
    except (EOFError, OSError):
        worker.kill()
        code = worker.process.exitcode
        results[index] = tasks[index].instead(f"its process ended (exit status {code})")
        return False
    if kind == "error":
        raise value
    if kind == "instead":
        results[got] = tasks[got].instead(value)
        return True
    results[got] = value
    return True
