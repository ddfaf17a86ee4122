"""What every checker of one exam shares: the exam, the derivations, the limit, the numbers."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..derive.registry import Registry
from ..document.exam import Exam
from ..latex.notation import Notation
from .verdict import Check

__all__ = ("Checker",)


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

    def __post_init__(self) -> None:
        self.notation = Notation.of(self.exam.symbols, self.registry.notation)
