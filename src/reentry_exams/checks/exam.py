"""The checks of one exam, block by block, dispatched on the kind of block.

An exam's checks are tasks of their own, so that a worker that hangs on one block is
killed without the others: one task for all its numbers (they depend on one another in
order), and one for each block with equations, inline relations or a claim, and each
plotted figure. A block's task computes the numbers it substitutes (or draws) itself;
they are cheap.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..derive.registry import Registry
from ..derive.timelimit import DEFAULT_LIMIT
from ..document.exam import Exam
from ..document.model import (
    Block,
    ClaimBlock,
    EquationBlock,
    FigureBlock,
    NumberBlock,
    Prose,
    slug,
)
from . import wording
from .claims import check_claim
from .context import Checker, Read
from .equations import check_equation, check_relations, unfinished
from .figures import check_figure, drawn_ids
from .numbers import number_verdict
from .verdict import Check, Status

__all__ = (
    "PARTS",
    "Traced",
    "bound_lines",
    "check_block",
    "check_exam",
    "check_numbers",
    "checked",
    "stand_in",
)

Result = list[tuple[int, list[Check]]]

#: How an exam's checks split into parts, by kind of block (for callers that check whole
#: parts in one process).
PARTS: dict[str, tuple[str, ...]] = {
    "equations": ("equation", "number", "prose"),
    "claims": ("claim",),
    "figures": ("figure",),
}

_CHECKERS: dict[str, Callable[[Checker, Any], list[Check]]] = {
    "equation": check_equation,
    "number": lambda checker, block: [checker.numbers[block.id]],
    "prose": check_relations,
    "claim": lambda checker, block: [check_claim(checker, block), *check_relations(checker, block)],
    "figure": check_figure,
}


def checked(exam: Exam) -> list[int]:
    """The blocks that a task of their own checks: equations, prose with relations, claims,
    plotted figures."""
    return [
        index
        for index, block in enumerate(exam.blocks)
        if isinstance(block, EquationBlock | ClaimBlock)
        or (isinstance(block, Prose) and block.relations)
        or (isinstance(block, FigureBlock) and block.plot is not None)
    ]


def _numbers(checker: Checker, ids: set[str] | None = None) -> None:
    """Check the numbers (those ``ids``, or all), into ``checker``. A verdict depends only on
    the number and what it reads (:func:`number_verdict` computes each once), so the order
    is free: looked up by id, each read is noted."""
    if ids is None:
        ids = {b.id for b in checker.exam.blocks if isinstance(b, NumberBlock)}
    for id in sorted(ids):
        if checker.number(id) is not None:
            number_verdict(checker, id)


def check_numbers(exam: Exam, registry: Registry, root: Path, limit: float) -> Result:
    """Every quoted number of ``exam``, by block index."""
    checker = Checker(exam, registry, root, limit)
    _numbers(checker)
    return [
        (index, [checker.numbers[block.id]])
        for index, block in enumerate(exam.blocks)
        if isinstance(block, NumberBlock)
    ]


def bound_lines(block: Block) -> tuple[Any, ...]:
    """The lines of ``block`` that carry bindings: an equation's lines, or the relations of
    a paragraph or a claim's reason (none for any other block)."""
    return block.lines if isinstance(block, EquationBlock) else getattr(block, "relations", ())


def _quoted_ids(block: Block) -> set[str]:
    if isinstance(block, FigureBlock):
        return drawn_ids(block)
    return {b[1:] for line in bound_lines(block) for b in line.bindings if b.startswith("@")}


@dataclass(frozen=True)
class Traced:
    """A block's checks, and every input and quoted number they read: what the cache
    checks before it reuses them."""

    result: Result
    reads: frozenset[Read]


def check_block(exam: Exam, registry: Registry, root: Path, index: int, limit: float) -> Traced:
    """The checks of block ``index``, with the numbers it substitutes checked first."""
    checker = Checker(exam, registry, root, limit)
    block = exam.blocks[index]
    _numbers(checker, _quoted_ids(block))
    checks = _CHECKERS[block.kind](checker, block)
    return Traced([(index, checks)], frozenset(checker.reads))


def stand_in(exam: Exam, root: Path, indices: list[int], reason: str) -> Result:
    """The checks of blocks ``indices`` when their task could not finish: each failed."""
    out: Result = []
    for index in indices:
        block = exam.blocks[index]
        checks: list[Check] = []
        if isinstance(block, NumberBlock):
            checks = [_stand_in(root, block, reason, f"answer-{block.id}", "answer", block.ref)]
        elif isinstance(block, ClaimBlock):
            claim = _stand_in(
                root, block, reason, f"claim-{slug(block.part)}", "claim", block.part, block.reason
            )
            checks = [claim, *unfinished(root, block, reason)]
        elif isinstance(block, EquationBlock | Prose):
            checks = unfinished(root, block, reason)
        elif isinstance(block, FigureBlock) and block.plot is not None:
            checks = [_stand_in(root, block, reason, f"figure-{block.name}", "figure", block.name)]
        out.append((index, checks))
    return out


def _stand_in(
    root: Path,
    block: NumberBlock | ClaimBlock | FigureBlock,
    reason: str,
    id: str,
    kind: str,
    ref: str,
    latex: str | None = None,
) -> Check:
    """The failed check of a number, claim or figure whose computation could not finish."""
    return Check(
        id=id,
        kind=kind,
        ref=ref,
        where=block.location.where(root),
        block=block.anchor,
        latex=latex,
        status=Status.FAILED,
        detail=wording.unfinished(reason),
    )


def check_exam(
    exam: Exam,
    registry: Registry,
    root: Path,
    part: str | None = None,
    limit: float = DEFAULT_LIMIT,
) -> Result:
    """The checks of each block (by index) of the kinds in ``part``, or of all blocks, in one
    process (the tests' and the benchmarks' way; a build runs :func:`check_block` tasks)."""
    kinds = PARTS[part] if part is not None else tuple(_CHECKERS)
    checker = Checker(exam, registry, root, limit)
    if "number" in kinds:
        _numbers(checker)
    return [
        (index, _CHECKERS[block.kind](checker, block))
        for index, block in enumerate(exam.blocks)
        if block.kind in kinds
    ]
