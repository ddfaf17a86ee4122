"""Run every check of a build, on several processes when there are cores for it.

The derivation steps and each exam are independent tasks. Workers are forked
after the registry and the documents are loaded, so they inherit them instead
of receiving them pickled (a registry holds functions); only the verdicts,
plain dataclasses, travel back.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .cache import CheckCache
from .model import Exam
from .registry import Registry
from .verdicts import Check
from .verify import PARTS, verify_part, verify_steps

__all__ = ("Checked", "check_all", "default_jobs")


@dataclass(frozen=True)
class Checked:
    """The verdicts of one build: the derivation steps, shared by all exams, and each exam's own."""

    steps: list[Check]
    exams: dict[str, list[Check]]


@dataclass(frozen=True)
class _Work:
    exams: Sequence[Exam]
    registry: Registry
    root: Path
    limit: float


#: Set in the parent just before the workers fork; read by them.
_WORK: _Work | None = None


def _run(task: tuple[int, str]) -> list[tuple[int, list[Check]]]:
    """Task (-1, "") checks the derivation steps, task (i, part) that part of the i-th exam."""
    if _WORK is None:
        raise RuntimeError("no work was set before the workers started")
    exam, part = task
    if exam < 0:
        return [(0, verify_steps(_WORK.registry, _WORK.limit))]
    return verify_part(_WORK.exams[exam], _WORK.registry, _WORK.root, part, _WORK.limit)


def default_jobs() -> int:
    return max(
        1,
        min(
            4,
            len(os.sched_getaffinity(0))
            if hasattr(os, "sched_getaffinity")
            else os.cpu_count() or 1,
        ),
    )


def check_all(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    limit: float,
    jobs: int = 1,
    progress: Callable[[str], None] = lambda message: None,
    cache: CheckCache | None = None,
) -> Checked:
    """Every derivation step and every check of every exam; cached verdicts are reused."""
    keys = {-1: cache.key(None)} if cache else {}
    if cache:
        keys.update({i: cache.key(exam.path) for i, exam in enumerate(exams)})
    found = {i: cache.get(key) for i, key in keys.items()} if cache else {}
    done = {i: checks for i, checks in found.items() if checks is not None}
    tasks = [
        (i, part)
        for i in (-1, *range(len(exams)))
        if i not in done
        for part in (("",) if i < 0 else PARTS)
    ]
    names = [("derivations" if i < 0 else exams[i].id) for i in dict.fromkeys(t[0] for t in tasks)]
    if done:
        cached = [("derivations" if i < 0 else exams[i].id) for i in done]
        progress(f"unchanged, verdicts from the cache: {', '.join(cached)}")
    results = _run_all(tasks, names, _Work(exams, registry, root, limit), jobs, progress)
    merged: dict[int, list[tuple[int, list[Check]]]] = {}
    for (index, _), result in zip(tasks, results, strict=True):
        merged.setdefault(index, []).extend(result)
    for index, parts in merged.items():
        done[index] = [c for _, checks in sorted(parts, key=lambda p: p[0]) for c in checks]
        if cache:
            cache.put(keys[index], done[index])
    return Checked(steps=done[-1], exams={exam.id: done[i] for i, exam in enumerate(exams)})


def _run_all(
    tasks: list[tuple[int, str]],
    names: list[str],
    work: _Work,
    jobs: int,
    progress: Callable[[str], None],
) -> list[list[tuple[int, list[Check]]]]:
    global _WORK
    if not tasks:
        return []
    _WORK = work
    try:
        if jobs <= 1 or "fork" not in multiprocessing.get_all_start_methods():
            progress(f"checking {', '.join(names)} ...")
            return [_run(task) for task in tasks]
        processes = min(jobs, len(tasks))
        progress(f"checking {', '.join(names)} on {processes} processes ...")
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=processes, mp_context=context) as pool:
            return list(pool.map(_run, tasks))
    finally:
        _WORK = None
