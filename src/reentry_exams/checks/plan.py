"""Every check of a build as independent tasks, with verdicts reused from the cache.

The steps of each derivation an exam uses, and each exam's equations and claims, are tasks
that :mod:`.pool` runs side by side. :func:`plan` says what must be computed;
:meth:`CheckPlan.collect` merges the results back in document order and stores
them in the cache. A part whose cache key an earlier part of the same run computes (a
copy of an exam, a variant's unchanged block) waits for that part's entry, and is
computed only when what it reads of its own exam differs.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..derive.derivation import Derivation
from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import Block, NumberBlock
from . import pool
from .cache import CheckCache
from .exam import Traced, bound_lines, check_block, check_numbers, checked, stand_in
from .search import SEARCHED
from .steps import check_derivation, unfinished_steps
from .verdict import Check

__all__ = ("CheckPlan", "Checked", "plan", "resting")

Result = list[tuple[int, list[Check]]]
#: Runs tasks, each with whose checks it computes, on the pool; gives their results in order.
Run = Callable[[list[tuple[str, pool.Task]]], Sequence["Result | Traced"]]


@dataclass(frozen=True)
class Checked:
    """The verdicts of one build: the derivation steps, shared by all exams, and each exam's own."""

    steps: list[Check]
    exams: dict[str, list[Check]]

    def of(self, exam: Exam) -> list[Check]:
        """The exam's checks in document order, then the steps of the derivations it uses:
        those it names, and those its checks were found to rest on (a searched line's)."""
        own = self.exams[exam.id]
        used = set(exam.derivations) | {c.derivation for c in own if c.derivation}
        return own + [c for c in self.steps if c.ref.split("/")[0] in used]


def _steps(derivation: Derivation, limit: float) -> Result:
    return [(0, list(check_derivation(derivation, limit)))]


def _operations(block: Block) -> int:
    """How many SymPy proofs a block's check may make, about: one more, and two per ``=``
    (a wrong one is tried again for a misreading and a factor that might be zero)."""
    return 1 + 2 * sum(len(line.bindings) for line in bound_lines(block))


#: Whose checks a task computes: ("steps", derivation name) or ("exam", exam index).
Owner = tuple[str, str | int]


@dataclass(frozen=True)
class Part:
    """One piece of the verdicts: whose, its cache key, and the verdicts the cache knew."""

    owner: Owner
    key: str | None
    cached: Result | None
    exam: Exam | None = None
    """The exam whose document the verdicts stand in (None for a derivation's steps)."""
    blocks: tuple[int, ...] = ()
    """The indices of the blocks of ``exam`` the verdicts are of, in order: where cached
    verdicts are placed (:meth:`.CheckCache.get`)."""
    task: pool.Task | None = None
    """For a part whose key an earlier part of this run computes (a copy of a block, a
    variant's block): computed only if the earlier part's entry does not serve it."""


@dataclass
class CheckPlan:
    """What is left to compute (``tasks``, one per part not cached) and what the cache knew."""

    exams: Sequence[Exam]
    derivations: list[str]
    """The derivations some exam uses, in the registry's order: only their steps are checked."""
    parts: list[Part] = field(default_factory=list)
    tasks: list[pool.Task] = field(default_factory=list)
    cache: CheckCache | None = None
    _computing: set[str] = field(default_factory=set)

    @property
    def names(self) -> list[str]:
        """What the tasks check: ``derivations`` and exam ids."""
        return list(dict.fromkeys(self._name(p.owner) for p in self.parts if p.cached is None))

    @property
    def whose(self) -> list[str]:
        """Whose checks each task computes (``derivations`` or an exam id), in task order."""
        return [self._name(p.owner) for p in self.parts if p.cached is None and p.task is None]

    @property
    def cached(self) -> list[str]:
        """Whose verdicts all came from the cache."""
        computed = set(self.names)
        every = dict.fromkeys(self._name(p.owner) for p in self.parts)
        return [n for n in every if n not in computed]

    def _name(self, owner: Owner) -> str:
        kind, which = owner
        return "derivations" if kind == "steps" else self.exams[int(which)].id

    def collect(self, results: Sequence[Result | Traced], again: Run = lambda tasks: []) -> Checked:
        """Merge the tasks' results (in task order) with the cached verdicts, and store the
        computed ones. A part whose key an earlier part computed takes that part's entry
        when what it read is the same in its exam too; the others are computed by ``again``
        (a run of the pool), together."""
        computed = iter(results)
        merged: dict[int, Result] = {}
        waiting: list[int] = []
        for at, part in enumerate(self.parts):
            if part.cached is not None:
                merged[at] = part.cached
            elif part.task is not None:
                waiting.append(at)
            else:
                merged[at] = self._store(part, next(computed))
        left = []
        for at in waiting:
            part = self.parts[at]
            known = (
                self.cache.get(part.key, part.exam, part.blocks)
                if self.cache and part.key
                else None
            )
            if known is None:
                left.append(at)
            else:
                merged[at] = known
        tasks = [(self._name(self.parts[at].owner), self.parts[at].task) for at in left]
        more = [(name, task) for name, task in tasks if task is not None]
        for at, value in zip(left, again(more), strict=True):
            merged[at] = self._store(self.parts[at], value)
        by_owner: dict[Owner, Result] = {}
        for at, part in enumerate(self.parts):
            by_owner.setdefault(part.owner, []).extend(merged[at])
        done = {
            owner: [c for _, checks in sorted(parts, key=lambda p: p[0]) for c in checks]
            for owner, parts in by_owner.items()
        }
        steps = [c for name in self.derivations for c in done.get(("steps", name), [])]
        exams = {e.id: done.get(("exam", i), []) for i, e in enumerate(self.exams)}
        return Checked(steps=steps, exams=exams)

    def _store(self, part: Part, value: Result | Traced) -> Result:
        result, reads = (value.result, value.reads) if isinstance(value, Traced) else (value, ())
        if self.cache is not None and part.key is not None:
            self.cache.put(part.key, result, part.exam, reads)
        return result

    def add(
        self,
        owner: Owner,
        key: str | None,
        task: pool.Task,
        exam: Exam | None = None,
        blocks: tuple[int, ...] = (),
    ) -> None:
        """A part: the verdicts of ``exam``'s ``blocks``, from the cache under ``key`` when it
        is there (and what it read of ``exam`` is unchanged), else computed by ``task``, or
        after the part of this run that computes the same key."""
        cached = self.cache.get(key, exam, blocks) if self.cache is not None and key else None
        if cached is None and key is not None and key in self._computing:
            self.parts.append(Part(owner, key, None, exam, blocks, task))
            return
        self.parts.append(Part(owner, key, cached, exam, blocks))
        if cached is None:
            self.tasks.append(task)
            if key is not None:
                self._computing.add(key)


def plan(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    limit: float,
    cache: CheckCache | None = None,
) -> CheckPlan:
    """The tasks of every check not in the cache: the steps of the derivations the exams'
    checks may rest on (:func:`resting`), each exam's numbers, and each of its blocks with
    equations, relations or a claim."""
    derivations = resting(exams, registry)
    result = CheckPlan(exams, derivations, cache=cache)
    grace = max(2.0, limit / 4)
    for name in derivations:
        derivation = registry.derivations[name]
        result.add(
            ("steps", name),
            cache.steps_key(name) if cache is not None else None,
            pool.Task(
                functools.partial(_steps, derivation, limit),
                limit * len(derivation.steps) + grace,
                functools.partial(_unfinished_steps, derivation),
            ),
        )
    for which, exam in enumerate(exams):
        owner: Owner = ("exam", which)
        numbers = [i for i, b in enumerate(exam.blocks) if isinstance(b, NumberBlock)]
        result.add(
            owner,
            cache.numbers_key(exam) if cache is not None else None,
            pool.Task(
                functools.partial(check_numbers, exam, registry, root, limit),
                limit * (1 + len(numbers)) + grace,
                functools.partial(stand_in, exam, root, numbers),
            ),
            exam,
            tuple(numbers),
        )
        for index in checked(exam):
            block = exam.blocks[index]
            result.add(
                owner,
                cache.block_key(exam, block) if cache is not None else None,
                pool.Task(
                    functools.partial(check_block, exam, registry, root, index, limit),
                    limit * _operations(block) + grace,
                    functools.partial(stand_in, exam, root, [index]),
                ),
                exam,
                (index,),
            )
    return result


def resting(exams: Sequence[Exam], registry: Registry) -> list[str]:
    """The derivations whose steps the checks of ``exams`` may rest on, in the registry's
    order: every one when a line is bound to no step in particular (its search may find it
    in any); else those the exams name, and those whose steps theirs substitute from."""
    if any(_searches(exam) for exam in exams):
        return list(registry.derivations)
    wanted = {name for exam in exams for name in exam.derivations}
    waiting = list(wanted)
    while waiting:
        derivation = registry.derivations.get(waiting.pop())
        for step in derivation.steps if derivation is not None else ():
            for used in getattr(step.operation, "uses", ()):
                if used.owner is not None and used.owner.name not in wanted:
                    wanted.add(used.owner.name)
                    waiting.append(used.owner.name)
    return [name for name in registry.derivations if name in wanted]


def _searches(exam: Exam) -> bool:
    """Whether a line of ``exam`` is bound to no step in particular."""
    return any(SEARCHED in line.bindings for b in exam.blocks for line in bound_lines(b))


def _unfinished_steps(derivation: Derivation, reason: str) -> Result:
    return [(0, unfinished_steps(derivation, reason))]
