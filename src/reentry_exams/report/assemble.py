"""Assemble the report of one exam: each block with its checks, the errata, the derivations.

:func:`make_report` resolves everything a renderer needs, so that the HTML and
LaTeX renderers only lay it out. A check names the block it checks; nothing is
found again by parsing strings.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence

from ..checks.summary import counts
from ..checks.verdict import Check
from ..derive.derivation import Derivation
from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import Block, ClaimBlock, EquationBlock, FigureBlock, QuestionBlock
from ..latex.notation import Notation
from ..latex.symbols import SymbolTable
from ..latex.upright import upright_units
from ..simulate import Simulated
from .calculators import Calculator, calculators
from .errata import errata
from .figures import Drawn, dynamics_figure
from .graph import upstream_of
from .model import DerivationView, DynamicsView, Entry, LineView, Report, StepView
from .wrong import overview

__all__ = ("make_report",)


def _derivation_view(
    derivation: Derivation, steps: Mapping[str, Check], notation: Notation
) -> DerivationView:
    views = []
    for step in derivation.steps:
        assumption = getattr(step.operation, "assumption", None)
        views.append(
            StepView(
                name=step.name,
                operation=step.operation.describe(notation),
                assumption=assumption.statement if assumption else None,
                note=step.note
                or ("the result computed from the step before" if step.computed else ""),
                equations=tuple(notation(eq) for eq in step.result),
                check=steps.get(f"{derivation.name}/{step.name}"),
            )
        )
    return DerivationView(
        derivation.name,
        derivation.title,
        tuple((a.name, a.statement) for a in derivation.assumptions),
        tuple(views),
    )


def _entry(
    block: Block, checks: tuple[Check, ...], drawn: Mapping[str, Drawn], symbols: SymbolTable
) -> Entry:
    if isinstance(block, EquationBlock):

        def declared(name: str) -> bool:
            return symbols.lookup(name) is not None

        lines = tuple(
            LineView(
                line,
                tuple(c for c in checks if c.line == number),
                upright_units(line.latex, declared),
            )
            for number, line in enumerate(block.lines, 1)
        )
        return Entry(block, checks, lines)
    if isinstance(block, FigureBlock):
        return Entry(block, checks, plot=drawn.get(block.name))
    return Entry(block, checks)


def _with_dynamics(
    entries: tuple[Entry, ...],
    last: Mapping[str, int],
    simulated: Sequence[Simulated],
    drawn: Mapping[str, Drawn],
) -> tuple[Entry, ...]:
    """``entries`` with each simulated case on the last entry of the part it tests."""
    out = list(entries)
    for case in simulated:
        at = last.get(case.ref, len(out) - 1)  # no such part: shown at the end
        view = DynamicsView(case, drawn.get(dynamics_figure(case.id)))
        out[at] = dataclasses.replace(out[at], dynamics=(*out[at].dynamics, view))
    return tuple(out)


def _with_calculators(
    entries: tuple[Entry, ...], last: Mapping[str, int], found: Sequence[Calculator]
) -> tuple[Entry, ...]:
    """``entries`` with each calculator on the last entry of its part."""
    out = list(entries)
    for calculator in found:
        at = last.get(calculator.part, len(out) - 1)
        out[at] = dataclasses.replace(out[at], calculator=calculator)
    return tuple(out)


def _last_of_parts(exam: Exam) -> dict[str, int]:
    """The index of the last block of each part: a heading's id, or a claim's part (``1j``)."""
    parts = exam.parts()
    last: dict[str, int] = {}
    for index, block in enumerate(exam.blocks):
        if isinstance(block, QuestionBlock):
            continue  # shown first in its part: its answers' boxes go after the answers
        last[parts[block.anchor]] = index
        if isinstance(block, ClaimBlock):
            last[block.part] = index
    return last


def make_report(
    exam: Exam,
    checks: list[Check],
    registry: Registry,
    drawn: Mapping[str, Drawn],
    simulated: Sequence[Simulated] = (),
) -> Report:
    """Attach ``checks``, the ``drawn`` figures and the ``simulated`` cases to the blocks of
    ``exam``."""
    by_block: dict[str, list[Check]] = {}
    for check in checks:
        if check.block is not None:
            by_block.setdefault(check.block, []).append(check)
    entries = tuple(
        _entry(b, tuple(by_block.get(b.anchor, ())), drawn, exam.symbols) for b in exam.blocks
    )
    last = _last_of_parts(exam)
    entries = _with_dynamics(entries, last, simulated, drawn)
    found, script = calculators(exam, registry)
    entries = _with_calculators(entries, last, found)
    steps = {c.ref: c for c in checks if c.kind == "step"}
    notation = Notation.of(exam.symbols, registry.notation)
    # The derivations the exam names, then those its searched lines were found in.
    named = [*exam.derivations, *(ref.split("/")[0] for ref in steps)]
    derivations = tuple(
        _derivation_view(registry.derivations[name], steps, notation)
        for name in dict.fromkeys(named)
        if name in registry.derivations
    )
    blocks = {b.anchor: b for b in exam.blocks}
    # Every exam's document may be called "Exam Solution": the title names the exam, the
    # document's own title stays beside it (metadata "title").
    title = f"{exam.metadata.get('course', exam.id)}: exam of {exam.metadata.get('date', '?')}"
    listed = errata(checks, blocks)
    return Report(
        exam=exam,
        title=title,
        entries=entries,
        errata=listed,
        derivations=derivations,
        counts=counts(checks),
        checks=tuple(checks),
        script=script,
        wrong=overview(listed, checks, exam.blocks, upstream_of(registry)),
    )
