"""Mistakes in the document's equations: an edited line or relation, a wrong line covered up
as ``unchecked``, two labels or two bindings' targets exchanged."""

from __future__ import annotations

from collections.abc import Iterator

from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock, EquationBlock, EquationLine, Prose

from .edits import Document
from .kinds import Mutant
from .tex import ALGEBRA_UNCHECKED, checked_pairs, forms, signs, swaps

__all__ = ("cover_ups", "edited_lines", "edited_relations", "exchanged_labels")

#: The reason a cover-up gives: what a student who cannot make a line check might write.
COVER = "unchecked rearranged by hand"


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


def _binding_line(document: Document, block: EquationBlock, number: int) -> int | None:
    return document.options(block.location.line).get(str(number))


def cover_ups(exam: Exam, document: Document) -> Iterator[Mutant]:
    """Each checked line made wrong (its first sign flipped, in a line with no erratum, in
    pairs checked against a derivation or an identity) and the pairs that the flip touches
    rebound ``unchecked`` with a reason: the line passes every check of plain ``verify``. Its
    twin, the flip alone, shows that the line is wrong."""
    for block, number, line in _lines(exam):
        option = _binding_line(document, block, number)
        if option is None or line.corrections:
            continue
        at = line.location.line
        for variant in signs(line.latex):
            pairs = checked_pairs(line.latex, variant, line.bindings)
            if not pairs or any(line.bindings[p].startswith("@") for p in pairs):
                continue  # a pair bound to a number: unbound, its numbers are unaccounted
            bindings = [COVER if p in pairs else b for p, b in enumerate(line.bindings)]
            written = f":{number}: {' | '.join(bindings)}"
            wrong = document.replaced((at, line.latex, variant))
            text = document.replaced(
                (at, line.latex, variant), (option, document.line(option), written)
            )
            if wrong is None or text is None:
                continue
            twin = Mutant("sign", f"{line.latex!r} -> {variant!r}", wrong, (at,))
            description = (
                f"{block.label} line {number}: {_around(line.latex, variant)}, "
                f"and :{number}: bound {COVER!r}"
            )
            yield Mutant("cover-up", description, text, (at, option), twin=twin)
            break  # one cover-up a line


def _around(latex: str, variant: str, context: int = 12) -> str:
    """Where two spellings of a line differ, with a few characters either side."""
    at = next(i for i, (a, b) in enumerate(zip(latex, variant, strict=False)) if a != b)
    start, end = max(0, at - context), at + context
    before, after = "…" * (start > 0), "…" * (end < len(latex))
    return f"'{before}{latex[start:end]}{after}' -> '{before}{variant[start:end]}{after}'"


def _target(binding: str) -> bool:
    """Whether a binding names something the line is checked against (not unchecked, not
    an input, not the identity)."""
    return not binding.startswith(ALGEBRA_UNCHECKED) and binding != "identity"


def exchanged_labels(exam: Exam, document: Document) -> Iterator[Mutant]:
    """The labels of each two neighbouring equations exchanged; the targets of two lines of
    an equation exchanged; the targets of two relations of a paragraph exchanged."""
    equations = [b for b in exam.blocks if isinstance(b, EquationBlock)]
    for first, second in zip(equations, equations[1:], strict=False):
        lines = [
            *(line.location.line for line in first.lines),
            *(line.location.line for line in second.lines),
        ]
        a, b = first.location.line, second.location.line
        text = document.replaced(
            (a, f" {first.label}", f" {second.label}"), (b, f" {second.label}", f" {first.label}")
        )
        if text is not None and first.label != second.label:
            description = f"equations {first.label} and {second.label} exchange their labels"
            yield Mutant("label", description, text, (a, b, *lines))
    for block in equations:
        options = document.options(block.location.line)
        single = [
            (n, line)
            for n, line in enumerate(block.lines, 1)
            if len(line.bindings) == 1 and _target(line.bindings[0]) and str(n) in options
        ]
        for (n, one), (m, other) in zip(single, single[1:], strict=False):
            if one.bindings == other.bindings:
                continue
            text = document.replaced(
                (options[str(n)], f":{n}: {one.bindings[0]}", f":{n}: {other.bindings[0]}"),
                (options[str(m)], f":{m}: {other.bindings[0]}", f":{m}: {one.bindings[0]}"),
            )
            if text is not None:
                description = (
                    f"{block.label} lines {n} and {m} exchange their targets "
                    f"({one.bindings[0]}, {other.bindings[0]})"
                )
                at = (options[str(n)], options[str(m)], one.location.line, other.location.line)
                yield Mutant("label", description, text, at)
    yield from _exchanged_relation_targets(exam, document)


def _exchanged_relation_targets(exam: Exam, document: Document) -> Iterator[Mutant]:
    for block in exam.blocks:
        if not isinstance(block, Prose):
            continue
        single = [r for r in block.relations if len(r.bindings) == 1 and _target(r.bindings[0])]
        for one, other in zip(single, single[1:], strict=False):
            if one.bindings == other.bindings or one.location.line != other.location.line:
                continue
            old = (
                f"${one.latex}${{={one.bindings[0]}}}",
                f"${other.latex}${{={other.bindings[0]}}}",
            )
            new = (
                f"${one.latex}${{={other.bindings[0]}}}",
                f"${other.latex}${{={one.bindings[0]}}}",
            )
            at = one.location.line
            text = document.replaced((at, old[0], new[0]), (at, old[1], new[1]))
            if text is not None:
                description = (
                    f"${one.latex}$ and ${other.latex}$ exchange their targets "
                    f"({one.bindings[0]}, {other.bindings[0]})"
                )
                yield Mutant("label", description, text, (at,))
