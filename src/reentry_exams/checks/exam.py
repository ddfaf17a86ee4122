"""The checks of one exam, block by block, dispatched on the kind of block.

An exam's checks split into parts that run side by side: the equations with the
numbers they substitute, and the claims, which use no number.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..derive.registry import Registry
from ..derive.timelimit import DEFAULT_LIMIT
from ..document.exam import Exam
from ..document.model import NumberBlock
from .claims import check_claim
from .context import Checker
from .equations import check_equation, check_relations
from .numbers import check_number
from .verdict import Check

__all__ = ("PARTS", "check_exam")

#: How an exam's checks split into parts that can run in parallel, by kind of block.
PARTS: dict[str, tuple[str, ...]] = {
    "equations": ("equation", "number", "prose"),
    "claims": ("claim",),
}

_CHECKERS: dict[str, Callable[[Checker, Any], list[Check]]] = {
    "equation": check_equation,
    "number": lambda checker, block: [checker.numbers[block.id]],
    "prose": check_relations,
    "claim": lambda checker, block: [check_claim(checker, block), *check_relations(checker, block)],
}


def check_exam(
    exam: Exam,
    registry: Registry,
    root: Path,
    part: str | None = None,
    limit: float = DEFAULT_LIMIT,
) -> list[tuple[int, list[Check]]]:
    """The checks of each block (by index) of the kinds in ``part``, or of all blocks."""
    kinds = PARTS[part] if part is not None else tuple(_CHECKERS)
    checker = Checker(exam, registry, root, limit)
    # Numbers first: a line that substitutes a number reports the number's verdict too.
    if "number" in kinds:
        for block in exam.blocks:
            if isinstance(block, NumberBlock):
                checker.numbers[block.id] = check_number(checker, block)
    return [
        (index, _CHECKERS[block.kind](checker, block))
        for index, block in enumerate(exam.blocks)
        if block.kind in kinds
    ]
