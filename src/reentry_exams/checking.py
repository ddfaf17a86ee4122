"""Every check of a build as independent tasks, with verdicts reused from the cache.

The derivation steps, and each exam's equations and claims, are separate tasks
(:mod:`.parallel` runs them side by side). :func:`plan` says what must be
computed; its :meth:`CheckPlan.collect` merges the results back in document
order and stores them in the cache.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import parallel
from .cache import CheckCache
from .model import Exam
from .registry import Registry
from .verdicts import Check
from .verify import PARTS, verify_part, verify_steps

__all__ = ("CheckPlan", "Checked", "check_all", "on_processes", "plan")


@dataclass(frozen=True)
class Checked:
    """The verdicts of one build: the derivation steps, shared by all exams, and each exam's own."""

    steps: list[Check]
    exams: dict[str, list[Check]]


def _steps(registry: Registry, limit: float) -> list[tuple[int, list[Check]]]:
    return [(0, verify_steps(registry, limit))]


@dataclass
class CheckPlan:
    """What is left to compute (``tasks``) and what the cache already knew."""

    exams: Sequence[Exam]
    keys: dict[int, str]
    done: dict[int, list[Check]]
    owners: list[int]
    """For each task, the exam it belongs to (-1: the derivation steps)."""
    tasks: list[Callable[[], list[tuple[int, list[Check]]]]] = field(default_factory=list)
    cache: CheckCache | None = None

    @property
    def names(self) -> list[str]:
        return [self._name(i) for i in dict.fromkeys(self.owners)]

    @property
    def cached(self) -> list[str]:
        return [self._name(i) for i in self.done]

    def _name(self, index: int) -> str:
        return "derivations" if index < 0 else self.exams[index].id

    def collect(self, results: Sequence[Any]) -> Checked:
        """Merge the tasks' results (in task order) with the cached verdicts."""
        merged: dict[int, list[tuple[int, list[Check]]]] = {}
        for owner, result in zip(self.owners, results, strict=True):
            merged.setdefault(owner, []).extend(result)
        done = dict(self.done)
        for owner, parts in merged.items():
            done[owner] = [c for _, checks in sorted(parts, key=lambda p: p[0]) for c in checks]
            if self.cache is not None:
                self.cache.put(self.keys[owner], done[owner])
        return Checked(steps=done[-1], exams={e.id: done[i] for i, e in enumerate(self.exams)})


def plan(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    limit: float,
    cache: CheckCache | None = None,
) -> CheckPlan:
    """The tasks of every check not in the cache."""
    keys: dict[int, str] = {}
    done: dict[int, list[Check]] = {}
    if cache is not None:
        keys = {-1: cache.key(None), **{i: cache.key(e.path) for i, e in enumerate(exams)}}
        done = {i: c for i, key in keys.items() if (c := cache.get(key)) is not None}
    result = CheckPlan(exams, keys, done, [], cache=cache)
    if -1 not in done:
        result.owners.append(-1)
        result.tasks.append(functools.partial(_steps, registry, limit))
    for index, exam in enumerate(exams):
        if index in done:
            continue
        for part in PARTS:
            result.owners.append(index)
            result.tasks.append(functools.partial(verify_part, exam, registry, root, part, limit))
    return result


def on_processes(jobs: int, tasks: int) -> str:
    processes = min(jobs, tasks)
    return f" on {processes} processes" if processes > 1 else ""


def check_all(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    limit: float,
    jobs: int = 1,
    progress: Callable[[str], None] = lambda message: None,
    cache: CheckCache | None = None,
    also: Sequence[Callable[[], Any]] = (),
    also_doing: str = "",
) -> tuple[Checked, list[Any]]:
    """Every derivation step and every check of every exam; cached verdicts are reused.

    ``also`` are tasks that need no verdict (drawing the figures, said by
    ``also_doing``): they run on the same processes, and their results come second.
    """
    work = plan(exams, registry, root, limit, cache)
    if work.cached:
        progress(f"unchanged, verdicts from the cache: {', '.join(work.cached)}")
    doing = [f"checking {', '.join(work.names)}"] if work.names else []
    doing += [also_doing] if also and also_doing else []
    tasks = [*work.tasks, *also]
    if doing:
        progress(f"{' and '.join(doing)}{on_processes(jobs, len(tasks))} ...")
    results = parallel.run(tasks, jobs)
    return work.collect(results[: len(work.tasks)]), results[len(work.tasks) :]
