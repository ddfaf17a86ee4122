"""The check graph: what each answer of an exam rests on.

An answer is a quoted number the document computes (not an input) or a claim. It rests on

- the derivation step its formula comes from (``Check.step``),
- the numbers its ``:with:`` quotes (``@id``), and all they rest on,
- for a claim, the steps its reason's relations are checked against (``{=skipping/exit}``),

and, through the derivations, on every step before those: a step's input and the steps
its substitutions use, as :func:`~..derive.grounds.rests_on` walks them. A line of the
document is checked against a step (its binding): an answer later in the document that
rests on that step rests on the line.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from ..checks.verdict import Check, Status
from ..derive.derivation import Derivation, Step
from ..derive.operations import Given, Substitute
from ..derive.registry import Registry
from ..document.model import Block, ClaimBlock, NumberBlock

__all__ = ("Answer", "Upstream", "answers", "resting", "step_of", "upstream_of")

Upstream = Callable[[str], frozenset[str]]
"""The steps (``derivation/step``) a step rests on, itself included."""

_INDEX = re.compile(r"\[\d+\]$")


def step_of(ref: str | None) -> str | None:
    """``gliding/glide[2]`` as the step it names, ``gliding/glide``."""
    return _INDEX.sub("", ref) if ref else None


def upstream_of(registry: Registry) -> Upstream:
    """The steps each step of ``registry``'s derivations rests on, itself included."""
    found: dict[str, frozenset[str]] = {}

    def named(owner: Derivation, step: Step) -> str:
        return f"{owner.name}/{step.name}"

    def walk(ref: str) -> frozenset[str]:
        if ref in found:
            return found[ref]
        name, _, step_name = ref.partition("/")
        derivation = registry.derivations.get(name)
        if derivation is None or not any(s.name == step_name for s in derivation.steps):
            return frozenset({ref})
        seen: set[str] = set()
        todo = [(derivation, derivation.step(step_name))]
        while todo:
            owner, current = todo.pop()
            if named(owner, current) in seen:
                continue
            seen.add(named(owner, current))
            operation = current.operation
            if isinstance(operation, Substitute):
                todo.extend((u.owner, u) for u in operation.uses if u.owner is not None)
            index = owner.steps.index(current)
            if not isinstance(operation, Given) and index > 0:
                todo.append((owner, current.source or owner.steps[index - 1]))
        found[ref] = frozenset(seen)
        return found[ref]

    return walk


@dataclass(frozen=True)
class Answer:
    """An answer of the exam and the steps it rests on."""

    check: Check
    position: int
    """Its block's place in the document."""
    steps: frozenset[str]
    numbers: frozenset[str]
    """The anchors of the quoted numbers it rests on (its own not included)."""

    @property
    def label(self) -> str:
        """``4b`` for a claim, ``1.922 of (12)`` for a number."""
        if self.check.kind == "claim" or not self.check.claimed_text:
            return self.check.ref
        return f"{self.check.claimed_text} of {self.check.ref}"


def answers(checks: Iterable[Check], blocks: Sequence[Block], upstream: Upstream) -> list[Answer]:
    """Every answer of the document, in document order, with what it rests on."""
    checks = list(checks)
    position = {b.anchor: i for i, b in enumerate(blocks)}
    numbers = {b.id: b for b in blocks if isinstance(b, NumberBlock)}
    number_checks = {b.id: c for c in checks for b in numbers.values() if c.block == b.anchor}

    def quoted(id: str, seen: frozenset[str] = frozenset()) -> tuple[set[str], set[str]]:
        steps: set[str] = set()
        ids: set[str] = set()
        check, block = number_checks.get(id), numbers.get(id)
        if check is None or block is None or id in seen:
            return steps, ids
        if (step := step_of(check.step)) is not None:
            steps |= upstream(step)
        for _, bound in block.arguments:
            if bound.startswith("@"):
                more_steps, more_ids = quoted(bound[1:], seen | {id})
                steps |= more_steps
                ids |= more_ids
                if bound[1:] in numbers:
                    ids.add(numbers[bound[1:]].anchor)
        return steps, ids

    out = []
    for check in checks:
        block = next((b for b in blocks if b.anchor == check.block), None)
        if isinstance(block, NumberBlock) and check.kind == "answer":
            if check.status is Status.INPUT or block.same_as is not None:
                continue
            steps, ids = quoted(block.id)
        elif isinstance(block, ClaimBlock) and check.kind == "claim":
            ids = set()
            steps = set()
            for other in checks:
                step = step_of(other.step)
                if other.block == block.anchor and step is not None:
                    steps |= upstream(step)
        else:
            continue
        out.append(Answer(check, position[block.anchor], frozenset(steps), frozenset(ids)))
    return out


def resting(
    mistake: Sequence[Check], found: Sequence[Answer], position: Mapping[str, int]
) -> tuple[Answer, ...]:
    """The answers at or after the place of ``mistake`` (the checks of one erratum) that rest
    on a step one of its checks is checked against, or on a number it is of."""
    steps = {s for c in mistake if (s := step_of(c.ref if c.kind == "step" else c.step))}
    ids = {c.id for c in mistake}
    at = min((position.get(c.block or "", -1) for c in mistake), default=-1)
    numbers = {c.block for c in mistake if c.kind == "answer" and c.block}
    return tuple(
        a
        for a in found
        if a.check.id not in ids and a.position >= at and (a.steps & steps or a.numbers & numbers)
    )
