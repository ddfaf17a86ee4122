"""The report of one exam, before any format: every block with its verdicts attached.

:func:`make_report` resolves everything a renderer needs (the checks of each
line and number, the errata list, the derivations the exam relies on, the
bibliography, the figures) so the HTML and LaTeX renderers only lay it out.
"""

from __future__ import annotations

import functools
import inspect
import re
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from .derivation import Derivation
from .errors import DocumentError
from .figures import Drawn, draw
from .model import (
    Block,
    ClaimBlock,
    EquationBlock,
    EquationLine,
    Exam,
    FigureBlock,
    Heading,
    MissingBlock,
    NumberBlock,
    Prose,
)
from .registry import Registry
from .verdicts import Check, Status
from .verify import plot_values

__all__ = ("Entry", "Report", "StepView", "figure_tasks", "make_report", "slug")


def slug(text: str) -> str:
    """An anchor-safe form of a label: ``(10.32[1])`` -> ``10-32-1``."""
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower() or "x"


@dataclass(frozen=True)
class LineView:
    line: EquationLine
    checks: tuple[Check, ...]


@dataclass(frozen=True)
class Entry:
    """One block of the document, in order, with what the checks say about it."""

    kind: str
    """``heading``, ``prose``, ``equation``, ``number``, ``claim``, ``missing`` or ``figure``."""
    block: Block
    anchor: str
    checks: tuple[Check, ...] = ()
    lines: tuple[LineView, ...] = ()
    plot: Drawn | None = None


@dataclass(frozen=True)
class StepView:
    name: str
    operation: str
    assumption: str | None
    note: str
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
    errata: tuple[Check, ...]
    """Every disagreement with the document: errata and failures, in document order."""
    derivations: tuple[DerivationView, ...]
    counts: Mapping[str, Mapping[str, int]]
    """Per kind (``equation``, ``answer``, ``claim``, ``step``), the count of each status."""
    bibliography: Path | None
    citations: tuple[str, ...]
    checks: tuple[Check, ...] = field(default=())

    @property
    def summary(self) -> str:
        """One line: equations and numbers verified, errata, inputs, unchecked."""
        names = {
            "equation": "equations",
            "answer": "numbers",
            "claim": "claims (true/false answers and the limits argued)",
            "step": "derivation steps",
        }
        parts = []
        for kind, name in names.items():
            counts = self.counts.get(kind, {})
            shown = ", ".join(s.counted(counts[s]) for s in Status if counts.get(s))
            if shown:
                parts.append(f"{name}: {shown}")
        return "; ".join(parts)

    @property
    def failed(self) -> bool:
        return any(c.status is Status.FAILED for c in self.checks)


def _where_line(check: Check) -> int | None:
    _, _, line = check.where.rpartition(":")
    return int(line) if line.isdigit() else None


def _derivations_used(exam: Exam, registry: Registry) -> list[Derivation]:
    names: list[str] = []
    for block in exam.blocks:
        bindings: list[str] = []
        if isinstance(block, EquationBlock):
            bindings = [b for line in block.lines for b in line.bindings]
        elif isinstance(block, NumberBlock) and block.formula in registry.formulas:
            bindings = [registry.formulas[block.formula].source]
        for binding in bindings:
            name = binding.split("/")[0]
            if name in registry.derivations and name not in names:
                names.append(name)
    return [registry.derivations[n] for n in names]


def _derivation_view(derivation: Derivation, steps: Mapping[str, Check]) -> DerivationView:
    views = []
    for step in derivation.steps:
        assumption = getattr(step.operation, "assumption", None)
        views.append(
            StepView(
                name=step.name,
                operation=step.operation.describe(),
                assumption=f"{assumption.name}: {assumption.statement}" if assumption else None,
                note=step.note or "",
                check=steps.get(f"{derivation.name}/{step.name}"),
            )
        )
    return DerivationView(
        derivation.name,
        derivation.title,
        tuple((a.name, a.statement) for a in derivation.assumptions),
        tuple(views),
    )


def figure_tasks(exam: Exam, registry: Registry) -> dict[str, Callable[[], Drawn]]:
    """By figure name, a task that draws it; an unknown plot is a :class:`DocumentError`."""
    tasks: dict[str, Callable[[], Drawn]] = {}
    for block in exam.blocks:
        if not isinstance(block, FigureBlock) or block.plot is None:
            continue
        function = registry.plots.get(block.plot)
        if function is None:
            known = ", ".join(sorted(registry.plots)) or "none"
            raise DocumentError(
                exam.path,
                block.location.line,
                f"no plot {block.plot!r} in derivations/ (known: {known})",
            )
        parameters = inspect.signature(function).parameters
        names = [name for name, _ in block.arguments]
        unknown = [n for n in names if n not in parameters]
        missing = [n for n, p in parameters.items() if p.default is p.empty and n not in names]
        if unknown or missing:
            raise DocumentError(
                exam.path,
                block.location.line,
                f"plot {block.plot} takes "
                f"{', '.join(parameters)}; :with: gives {', '.join(names) or 'none'}",
            )
        tasks[block.name] = functools.partial(
            draw, block.name, function, plot_values(exam, block.arguments)
        )
    return tasks


def make_report(
    exam: Exam, checks: list[Check], registry: Registry, drawn: Mapping[str, Drawn]
) -> Report:
    """Attach ``checks`` and the ``drawn`` figures to the blocks of ``exam``."""
    by_line: dict[int, list[Check]] = {}
    for check in checks:
        line = _where_line(check)
        if check.kind != "step" and line is not None:
            by_line.setdefault(line, []).append(check)
    entries: list[Entry] = []
    for block in exam.blocks:
        entries.append(_entry(block, by_line, drawn))
    steps = {c.ref: c for c in checks if c.kind == "step"}
    derivations = tuple(_derivation_view(d, steps) for d in _derivations_used(exam, registry))
    counts: dict[str, Counter[str]] = {}
    for check in checks:
        counts.setdefault(check.kind, Counter())[str(check.status)] += 1
    bib = exam.path.with_suffix(".bib")
    citations = tuple(
        dict.fromkeys(b.cite for b in exam.blocks if isinstance(b, EquationBlock) and b.cite)
    )
    errata = tuple(
        c for c in checks if c.status in (Status.ERRATUM, Status.FAILED) and c.kind != "step"
    ) + tuple(c for c in checks if c.status is Status.FAILED and c.kind == "step")
    # Every exam's document may be called "Exam Solution": the title names the exam, the
    # document's own title stays beside it (metadata "title").
    title = f"{exam.metadata.get('course', exam.id)}: exam of {exam.metadata.get('date', '?')}"
    return Report(
        exam=exam,
        title=title,
        entries=tuple(entries),
        errata=errata,
        derivations=derivations,
        counts={k: dict(v) for k, v in counts.items()},
        bibliography=bib if bib.is_file() else None,
        citations=citations,
        checks=tuple(checks),
    )


def _entry(block: Block, by_line: dict[int, list[Check]], drawn: Mapping[str, Drawn]) -> Entry:
    at = block.location.line
    if isinstance(block, Heading):
        return Entry("heading", block, f"part-{slug(block.anchor)}")
    if isinstance(block, Prose):
        return Entry("prose", block, f"line-{at}")
    if isinstance(block, EquationBlock):
        lines = tuple(
            LineView(line, tuple(by_line.get(line.location.line, ()))) for line in block.lines
        )
        return Entry(
            "equation",
            block,
            f"eq-{slug(block.label)}",
            checks=tuple(c for view in lines for c in view.checks),
            lines=lines,
        )
    if isinstance(block, NumberBlock):
        own = tuple(c for c in by_line.get(at, ()) if c.id == f"answer-{block.id}")
        return Entry("number", block, f"check-answer-{block.id}", checks=own)
    if isinstance(block, ClaimBlock):
        return Entry("claim", block, f"claim-{slug(block.part)}", checks=tuple(by_line.get(at, ())))
    if isinstance(block, MissingBlock):
        return Entry("missing", block, f"missing-{at}")
    if isinstance(block, FigureBlock):
        return Entry("figure", block, f"figure-{block.name}", plot=drawn.get(block.name))
    raise TypeError(f"unknown block {type(block).__name__}")
