"""The sentences of lines that put numbers in: a substitution (``@id``), the result it
writes, an input it quotes (``input NAME``). The rules of :mod:`.wording` hold here too."""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import sympy as sp

from ..derive.library import Formula
from ..document.exam import Input
from ..document.model import NumberBlock
from ..latex.normalise import Quantity
from ..latex.notation import Notation
from ..latex.text import Math, Text, authored, joined, sentence, text
from ..quantities.units import Unit
from .wording import formula_shown, quantity_tex


def substitution(
    notation: Notation,
    formula: Formula,
    difference: sp.Expr | None,
    correction: bool = False,
    results: Sequence[Quantity] = (),
    span: object = None,
    unit: Unit | None = None,
) -> Text:
    shown = formula_shown(notation, formula)
    if difference is not None:
        off = Math(notation(sp.N(difference, 4)))
        return text(
            "does not hold with the numbers put into ", shown, ": the sides differ by ", off
        )
    head = text("holds with the numbers put into ", shown)
    if correction and results and unit is not None:
        written = ", ".join(r.number.text for r in results)
        return text(
            head, f", and {written} lies in the recomputation's range ", _interval(span, unit)
        )
    return head


def not_admitted(clauses: Sequence[Text]) -> Text:
    """``substitutes values the derivations do not admit: $V$ is declared positive
    (derivations/symbols.py), but the value bound to it is $-8\\ \\mathrm{m/s}$ (exact)``."""
    return text("substitutes values the derivations do not admit: ", *joined(list(clauses), "; "))


def number_is(
    detail: Text, number: str | None, ref: str, status: str, corrected: str | None
) -> Text:
    """The line holds, but the number it quotes does not: it rests on that number's verdict."""
    said = {
        "erratum": f"is an erratum: it should be {corrected}",
        "unchecked": "is not checked",
        "failed": "fails its check",
    }[status]
    return text(detail, f"; but the number it quotes, {number}, {said} (see the number of {ref})")


def _interval(si: object, unit: Unit) -> Math:
    """An SI interval, in ``unit``."""
    scale = float(unit.factor)
    ends = (float(si.a) / scale, float(si.b) / scale)  # type: ignore[attr-defined]
    low, high = (mpmath.nstr(mpmath.mpf(end), 6) for end in ends)
    return Math(
        f"[{low}, {high}]" + ("" if unit.text in ("", "1") else f"\\ \\mathrm{{{unit.text}}}")
    )


def result_both_sides(block: NumberBlock) -> Text:
    return (f"names the result of the formula of {block.ref} on both sides, which says nothing",)


def no_number_written(block: NumberBlock) -> Text:
    return (
        f"writes no number to substitute into the formula of {block.ref}: bind it to a "
        "derivation step or to identity",
    )


def result_misses(block: NumberBlock, result: Quantity, written: object, span: object) -> Text:
    head = f"writes the result {result.number.text}, which stands for "
    tail = " and misses the recomputation's range "
    return text(head, _interval(written, block.unit), tail, _interval(span, block.unit))


def result_corrected_otherwise(
    block: NumberBlock, result: Quantity, other: str, erratum: bool, correction: bool = True
) -> Text:
    """A line that writes the result otherwise than the number's own verdict: the page
    would show two values of one number (two corrections of it, in a correction)."""
    said = f"corrected to {other} by its erratum" if erratum else f"{other}, which verifies"
    rule = "corrected one way" if correction else "written one way"
    return text(
        f"writes the result {result.number.text}, but the number of {block.ref} is {said}: "
        f"a number is {rule}, wherever it is written"
    )


def quotes_input(inp: Input, number: str, unit: str, same: bool) -> Text:
    """``quotes 0.8 from the inputs table (...)``, or how the number written differs."""
    given = Math(quantity_tex(inp.number.text, inp.unit.text))
    if not same:
        return sentence(
            "the inputs table gives ", given, f" for {inp.name}, but the line writes ",
            Math(quantity_tex(number, unit)),
        )  # fmt: skip
    return sentence(
        "quotes ", given, " from the inputs table (", authored(inp.provenance), "); what the "
        "equation says beyond that number is not checked",
    )  # fmt: skip


def quotes_count(inp: Input, count: int) -> Text:
    return sentence(
        f"an equation bound to input {inp.name} writes one number, its value; this one writes "
        f"{count}"
    )


def quotes_factor(inp: Input) -> Text:
    return sentence(
        f"an equation bound to input {inp.name} writes its number alone on a side, or as a "
        "factor of one; this one has it inside a sum or a function"
    )


def ends_line() -> Text:
    """A line whose last number is recomputed from the side before it: it holds as that
    number does, and a number that fails is named after it (:func:`number_is`)."""
    return text("ends in a number recomputed from the side before it")
