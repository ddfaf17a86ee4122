"""The report of one exam: blocks with their verdicts, errata, derivations, counts."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ..checks.summary import summary
from ..checks.verdict import Check, Status
from ..document.exam import Exam
from ..document.model import Block, EquationLine
from ..latex.text import Text
from .errata import Erratum
from .figures import Drawn

__all__ = ("DerivationView", "Entry", "LineView", "Report", "StepView")


@dataclass(frozen=True)
class LineView:
    line: EquationLine
    checks: tuple[Check, ...]


@dataclass(frozen=True)
class Entry:
    """One block of the document, in order, with what the checks say about it."""

    block: Block
    checks: tuple[Check, ...] = ()
    lines: tuple[LineView, ...] = ()
    plot: Drawn | None = None

    @property
    def kind(self) -> str:
        """``heading``, ``prose``, ``equation``, ``number``, ``claim``, ``missing``, ``figure``."""
        return self.block.kind

    @property
    def anchor(self) -> str:
        return self.block.anchor


@dataclass(frozen=True)
class StepView:
    name: str
    operation: Text
    assumption: str | None
    note: str
    equations: tuple[str, ...]
    """The step's result, one LaTeX equation each."""
    check: Check | None


@dataclass(frozen=True)
class DerivationView:
    name: str
    title: str
    assumptions: tuple[tuple[str, str], ...]
    steps: tuple[StepView, ...]


@dataclass(frozen=True)
class Report:
    exam: Exam
    title: str
    entries: tuple[Entry, ...]
    errata: tuple[Erratum, ...]
    """Every mistake of the document and every failure, once each, in document order."""
    derivations: tuple[DerivationView, ...]
    counts: Mapping[str, Mapping[str, int]]
    """Per kind (``equation``, ``answer``, ``claim``, ``step``), the count of each status."""
    checks: tuple[Check, ...] = ()

    @property
    def summary(self) -> str:
        """One line: equations and numbers verified, errata, inputs, unchecked."""
        return summary(self.checks)

    @property
    def failed(self) -> bool:
        """Whether a check failed, or a figure could not be drawn."""
        figures = (e.plot for e in self.entries if e.plot is not None)
        return any(c.status is Status.FAILED for c in self.checks) or any(
            f.error is not None for f in figures
        )
