"""The report of one exam: blocks with their verdicts, errata, derivations, counts."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ..checks.summary import summary
from ..checks.verdict import Check, Status
from ..document.exam import Exam
from ..document.model import Block, EquationLine
from ..latex.text import Text, dollars
from ..simulate import Simulated
from .calculators import Calculator
from .equalities import numbered
from .errata import Erratum
from .figures import Drawn
from .study import StudyPart, study_items
from .wrong import Overview

__all__ = ("DerivationView", "DynamicsView", "Entry", "LineView", "Report", "StepView")


@dataclass(frozen=True)
class LineView:
    line: EquationLine
    checks: tuple[Check, ...]
    shown: str = ""
    """The line as the page sets it: as written, its units upright."""

    @property
    def numbered(self) -> str:
        """:attr:`shown` with each ``=`` numbered, when a verdict below names one of several."""
        return numbered(self.shown, self.checks)


@dataclass(frozen=True)
class DynamicsView:
    """A simulated case in the part it tests: "How good is the approximation?"."""

    case: Simulated
    plot: Drawn | None


@dataclass(frozen=True)
class Entry:
    """One block of the document, in order, with what the checks say about it."""

    block: Block
    checks: tuple[Check, ...] = ()
    lines: tuple[LineView, ...] = ()
    plot: Drawn | None = None
    dynamics: tuple[DynamicsView, ...] = ()
    """The simulated cases of the part this block ends, shown after it."""
    calculator: Calculator | None = None
    """The calculator of the part this block ends, shown after it."""

    @property
    def kind(self) -> str:
        """``heading``, ``prose``, ``equation``, ``number``, ``claim``, ``missing``, ``figure``."""
        return self.block.kind

    @property
    def anchor(self) -> str:
        return self.block.anchor

    @property
    def own_caption(self) -> str:
        """A figure's caption as the document writes it, unless the plot's caption says the
        same already (a caption is not shown twice); empty for other blocks."""
        caption = str(getattr(self.block, "caption", "") or "")
        if self.plot is None or not caption:
            return caption
        said = " ".join(dollars(self.plot.caption).split()).lower()
        own = " ".join(caption.split()).lower().rstrip(".:;, ")
        return "" if own in said else caption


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
    script: str | None = None
    """``calculators.js``, when a part has a calculator; a page without one loads no script."""
    wrong: Overview = Overview()
    """The errata ranked: the mistakes that change an answer first, then the slips."""

    @property
    def listed(self) -> dict[str, int]:
        """The number (1-based) of the errata list's entry each check of an erratum is
        listed under, by the check's id: where its "back to the list" link leads."""
        return {c.id: n for n, e in enumerate(self.errata, 1) for c in (e.check, *e.also)}

    @property
    def summary(self) -> str:
        """One line: equations and numbers verified, errata, inputs, unchecked."""
        return summary(self.checks)

    @property
    def study(self) -> tuple[Entry | StudyPart, ...]:
        """The entries, each part's gathered for the study view (:mod:`.study`)."""
        return study_items(self.entries)

    @property
    def studied(self) -> bool:
        """Whether a part has answers to hide: the page then loads ``study.js``."""
        return any(isinstance(item, StudyPart) and item.hides for item in self.study)

    @property
    def totals(self) -> tuple[tuple[Status, int], ...]:
        """Each status with its count, in the order of :class:`Status` (statuses with none
        left out): of the checks, but errata and failures as the errata list names them, a
        mistake once however many checks find it."""
        listed = (Status.ERRATUM, Status.FAILED)
        found = [
            (s, sum(e.check.status is s for e in self.errata))
            if s in listed
            else (s, sum(c.status is s for c in self.checks))
            for s in Status
        ]
        return tuple((s, n) for s, n in found if n)

    @property
    def failed(self) -> bool:
        """Whether a check failed, or a figure could not be drawn."""
        figures = [e.plot for e in self.entries if e.plot is not None] + [
            d.plot for e in self.entries for d in e.dynamics if d.plot is not None
        ]
        cases = (d.case.outcome for e in self.entries for d in e.dynamics)
        return (
            any(c.status is Status.FAILED for c in self.checks)
            or any(f.error is not None for f in figures)
            or any(o.error is not None for o in cases)
        )
