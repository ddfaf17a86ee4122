"""Run independent tasks (checks, figures) on several processes, forked so tasks need no pickling.

A task is a function of no arguments. The functions are put where the
workers will find them just before the workers fork, so a task may close over
anything already loaded (a registry holds functions, a document is large);
only the results, plain data, travel back.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

__all__ = ("default_jobs", "run")

#: The tasks of the current run; set in the parent before the workers fork.
_TASKS: Sequence[Callable[[], Any]] = ()


def _call(index: int) -> Any:
    return _TASKS[index]()


def default_jobs() -> int:
    """The cores this process may use, at most 4."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(4, cores or 1))


def run(tasks: Sequence[Callable[[], Any]], jobs: int) -> list[Any]:
    """The results of ``tasks``, in order; on ``jobs`` processes when fork is available."""
    global _TASKS
    if not tasks:
        return []
    if jobs <= 1 or len(tasks) == 1 or "fork" not in multiprocessing.get_all_start_methods():
        return [task() for task in tasks]
    _TASKS = tasks
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)), mp_context=context) as pool:
            return list(pool.map(_call, range(len(tasks))))
    finally:
        _TASKS = ()
