"""What every checker of one exam shares: the exam, the derivations, the limit, the numbers.

A check reads the exam's inputs and quoted numbers only through :meth:`Checker.input` and
:meth:`Checker.number`, which note what was read: a block's cached verdicts are reused
while what they read is unchanged (:mod:`.cache`), so an edited input reruns only the
blocks that use it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..derive.registry import Registry
from ..document.exam import Exam, Input
from ..document.model import NumberBlock
from ..latex.notation import Notation
from .verdict import Check

__all__ = ("Checker", "Read")

Read = tuple[str, str]
"""What a check read of the exam: ``("input", name)`` or ``("number", id)``."""


@dataclass
class Checker:
    exam: Exam
    registry: Registry
    root: Path
    limit: float
    numbers: dict[str, Check] = field(default_factory=dict)
    """The verdict of each quoted number by its id, computed before the equations that
    substitute them."""
    notation: Notation = field(init=False)
    """How the document writes each symbol: every formula a verdict shows goes through it."""

    reads: set[Read] = field(default_factory=set)
    """Every input and quoted number the checks read, found or not."""

    def __post_init__(self) -> None:
        self.notation = Notation.of(self.exam.symbols, self.registry.notation)

    def input(self, name: str) -> Input | None:
        """The input ``name`` of the exam, noted as read."""
        self.reads.add(("input", name))
        return self.exam.input(name)

    def number(self, id: str) -> NumberBlock | None:
        """The quoted number ``id`` of the exam, noted as read."""
        self.reads.add(("number", id))
        return self.exam.number(id)
