"""Every check of a build as independent tasks, with verdicts reused from the cache.

The steps of each derivation an exam uses, and each exam's equations and claims, are tasks
that :mod:`.pool` runs side by side. :func:`plan` says what must be computed;
:meth:`CheckPlan.collect` merges the results back in document order and stores
them in the cache.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..derive.derivation import Derivation
from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import Block, EquationBlock, NumberBlock
from . import pool
from .cache import CheckCache
from .exam import check_block, check_numbers, checked, stand_in
from .steps import check_derivation, unfinished_steps
from .verdict import Check

__all__ = ("CheckPlan", "Checked", "plan")

Result = list[tuple[int, list[Check]]]


@dataclass(frozen=True)
class Checked:
    """The verdicts of one build: the derivation steps, shared by all exams, and each exam's own."""

    steps: list[Check]
    exams: dict[str, list[Check]]

    def of(self, exam: Exam) -> list[Check]:
        """The exam's checks in document order, then the steps of the derivations it uses."""
        used = set(exam.derivations)
        return self.exams[exam.id] + [c for c in self.steps if c.ref.split("/")[0] in used]


def _steps(derivation: Derivation, limit: float) -> Result:
    return [(0, list(check_derivation(derivation, limit)))]


def _operations(block: Block) -> int:
    """How many SymPy proofs a block's check makes, about: one per ``=``, and one more."""
    lines = block.lines if isinstance(block, EquationBlock) else getattr(block, "relations", ())
    return 1 + sum(len(line.bindings) for line in lines)


#: Whose checks a task computes: ("steps", derivation name) or ("exam", exam index).
Owner = tuple[str, str | int]


@dataclass
class CheckPlan:
    """What is left to compute (``tasks``) and what the cache already knew."""

    exams: Sequence[Exam]
    derivations: list[str]
    """The derivations some exam uses, in the registry's order: only their steps are checked."""
    keys: dict[Owner, str]
    done: dict[Owner, list[Check]]
    owners: list[Owner] = field(default_factory=list)
    """For each task, whose checks it computes."""
    tasks: list[pool.Task] = field(default_factory=list)
    cache: CheckCache | None = None

    @property
    def names(self) -> list[str]:
        """What the tasks check: ``derivations`` and exam ids."""
        return list(dict.fromkeys(self._name(owner) for owner in self.owners))

    @property
    def cached(self) -> list[str]:
        computed = set(self.names)
        return [n for n in dict.fromkeys(self._name(o) for o in self.done) if n not in computed]

    def _name(self, owner: Owner) -> str:
        kind, which = owner
        return "derivations" if kind == "steps" else self.exams[int(which)].id

    def collect(self, results: Sequence[Result]) -> Checked:
        """Merge the tasks' results (in task order) with the cached verdicts."""
        merged: dict[Owner, Result] = {}
        for owner, result in zip(self.owners, results, strict=True):
            merged.setdefault(owner, []).extend(result)
        done = dict(self.done)
        for owner, parts in merged.items():
            done[owner] = [c for _, checks in sorted(parts, key=lambda p: p[0]) for c in checks]
            if self.cache is not None:
                self.cache.put(self.keys[owner], done[owner])
        steps = [c for name in self.derivations for c in done[("steps", name)]]
        exams = {e.id: done[("exam", i)] for i, e in enumerate(self.exams)}
        return Checked(steps=steps, exams=exams)


def plan(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    limit: float,
    cache: CheckCache | None = None,
) -> CheckPlan:
    """The tasks of every check not in the cache: the steps of each derivation an exam uses,
    and each exam's equations and claims."""
    used = {name for exam in exams for name in exam.derivations}
    derivations = [name for name in registry.derivations if name in used]
    owners: list[Owner] = [("steps", name) for name in derivations]
    owners += [("exam", index) for index in range(len(exams))]
    keys: dict[Owner, str] = {}
    done: dict[Owner, list[Check]] = {}
    if cache is not None:
        keys = {o: cache.key(None if o[0] == "steps" else exams[int(o[1])].path, o) for o in owners}
        done = {o: c for o, key in keys.items() if (c := cache.get(key)) is not None}
    result = CheckPlan(exams, derivations, keys, done, cache=cache)
    grace = max(2.0, limit / 4)
    for owner in owners:
        if owner in done:
            continue
        kind, which = owner
        if kind == "steps":
            derivation = registry.derivations[str(which)]
            result.owners.append(owner)
            result.tasks.append(
                pool.Task(
                    functools.partial(_steps, derivation, limit),
                    limit * len(derivation.steps) + grace,
                    functools.partial(_unfinished_steps, derivation),
                )
            )
            continue
        exam = exams[int(which)]
        numbers = [i for i, b in enumerate(exam.blocks) if isinstance(b, NumberBlock)]
        result.owners.append(owner)
        result.tasks.append(
            pool.Task(
                functools.partial(check_numbers, exam, registry, root, limit),
                limit * (1 + len(numbers)) + grace,
                functools.partial(stand_in, exam, root, numbers),
            )
        )
        for index in checked(exam):
            result.owners.append(owner)
            result.tasks.append(
                pool.Task(
                    functools.partial(check_block, exam, registry, root, index, limit),
                    limit * _operations(exam.blocks[index]) + grace,
                    functools.partial(stand_in, exam, root, [index]),
                )
            )
    return result


def _unfinished_steps(derivation: Derivation, reason: str) -> Result:
    return [(0, unfinished_steps(derivation, reason))]
