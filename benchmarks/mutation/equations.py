"""Mistakes in the document's equations: an edited line or an edited inline relation."""

from __future__ import annotations

from collections.abc import Iterator

from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock, EquationBlock, EquationLine, Prose

from .edits import Document
from .kinds import Mutant
from .tex import checked_pairs, forms, signs, swaps

__all__ = ("edited_lines", "edited_relations")


def _lines(exam: Exam) -> Iterator[tuple[EquationBlock, int, EquationLine]]:
    for block in exam.blocks:
        if isinstance(block, EquationBlock):
            for number, line in enumerate(block.lines, 1):
                yield block, number, line


def _variants(kind: str, latex: str, exam: Exam) -> Iterator[str]:
    if kind == "sign":
        return signs(latex)
    if kind == "symbol":
        return swaps(latex, exam.symbols)
    return forms(latex, exam.symbols)


def edited_lines(exam: Exam, document: Document, kind: str) -> Iterator[Mutant]:
    """``kind`` (sign, symbol, form) applied to each checked equation line."""
    for _, _, line in _lines(exam):
        at = line.location.line
        for variant in _variants(kind, line.latex, exam):
            if not checked_pairs(line.latex, variant, line.bindings):
                continue
            text = document.replaced((at, line.latex, variant))
            if text is not None:
                description = f"{line.latex!r} -> {variant!r}"
                yield Mutant(kind, description, text, (at,), (line.latex, variant))


def edited_relations(exam: Exam, document: Document) -> Iterator[Mutant]:
    """A sign flipped or a symbol swapped in each checked inline relation (three each)."""
    for block in exam.blocks:
        if not isinstance(block, Prose | ClaimBlock):
            continue
        for relation in block.relations:
            at = relation.location.line
            variants = [
                v
                for v in (*signs(relation.latex), *swaps(relation.latex, exam.symbols))
                if checked_pairs(relation.latex, v, relation.bindings)
            ][:3]
            for variant in variants:
                text = document.replaced((at, f"${relation.latex}$", f"${variant}$"))
                if text is not None:
                    description = f"{relation.latex!r} -> {variant!r}"
                    yield Mutant("relation", description, text, (at,), (relation.latex, variant))
