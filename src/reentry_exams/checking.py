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
) -> Checked:
    """Every derivation step and every check of every exam."""
    global _WORK
    _WORK = _Work(exams, registry, root, limit)
    tasks = [(-1, ""), *((i, part) for i in range(len(exams)) for part in PARTS)]
    names = ["derivations", *(exam.id for exam in exams)]
    try:
        if jobs <= 1 or "fork" not in multiprocessing.get_all_start_methods():
            progress(f"checking {', '.join(names)} ...")
            results = [_run(task) for task in tasks]
        else:
            progress(f"checking {', '.join(names)} on {min(jobs, len(tasks))} processes ...")
            context = multiprocessing.get_context("fork")
            with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)), mp_context=context) as pool:
                results = list(pool.map(_run, tasks))
    finally:
        _WORK = None
    merged: dict[int, list[tuple[int, list[Check]]]] = {i: [] for i in range(len(exams))}
    for (exam, _), result in zip(tasks[1:], results[1:], strict=True):
        merged[exam].extend(result)
    return Checked(
        steps=results[0][0][1],
        exams={
            exams[i].id: [c for _, checks in sorted(parts, key=lambda p: p[0]) for c in checks]
            for i, parts in merged.items()
        },
    )
