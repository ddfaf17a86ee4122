"""Every sentence a verdict says, in one place, so that wording is reviewed in one diff.

Each function returns a :data:`~..latex.text.Text`: plain strings with the math as
:class:`~..latex.text.Math` segments, in the document's own notation. Clauses start in
lower case and have no full stop; :func:`~..latex.text.sentence` makes them sentences.
No code identifier (a step's or formula's name, an input's name, a check's id) is said
here: those go to the check's own fields. The checkers decide; this module only words.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import sympy as sp

from ..derive.library import Formula
from ..document.exam import Input
from ..document.model import NumberBlock
from ..latex.normalise import Quantity
from ..latex.notation import Notation
from ..latex.symbols import SymbolEntry
from ..latex.text import Math, Text, authored, joined, sentence, sentences, text
from ..quantities.named import dimension_name
from ..quantities.numbers import Number
from ..quantities.units import Unit, parse_unit
from .bindings import Value

__all__ = ("Text", "quantity_tex")

# -- values and quantities --------------------------------------------------------------------

_ORIGIN = {"exact": "exam data", "assumed": "assumed", "rounded": "the solution's rounding"}


def quantity_tex(number: str, unit: str) -> str:
    """``6000\\ \\mathrm{km}``, ``-15^{\\circ}``, ``0.8``: a value with its unit set upright."""
    if unit in ("", "1"):
        return number
    if unit == "deg":
        return f"{number}^{{\\circ}}"
    return f"{number}\\ \\mathrm{{{unit}}}"


def quoted(block: NumberBlock) -> str:
    """A quoted number as TeX, its unit upright: ``4737\\ \\mathrm{m/s}``."""
    return quantity_tex(block.number.text, block.unit.text)


def used(name: str, value: Value) -> Text:
    """``$k = -1.881$ (as quoted in (11))``, ``$V_E = 8000\\ \\mathrm{m/s}$ (exam data)``."""
    origin = {"quoted": f"as quoted in {value.source}", "literal": "exact"}.get(
        value.kind, _ORIGIN.get(value.kind, value.kind)
    )
    return text(Math(f"{name} = {quantity_tex(value.number, value.unit)}"), f" ({origin})")


def _listed(items: Sequence[Text]) -> Text:
    if len(items) <= 1:
        return text(*items)
    return text(*(text(item, ", ") for item in items[:-2]), items[-2], " and ", items[-1])


def _value(value: mpmath.mpf | float, unit: str) -> str:
    return quantity_tex(mpmath.nstr(mpmath.mpf(value), 6), unit)


def _formula(notation: Notation, formula: Formula) -> Math:
    """``L/D = \\frac{k}{\\ln(1 - x)}``; a formula that only renames (``R/R_e``) shown once."""
    left, right = notation(formula.result), notation(formula.expression)
    return Math(left if left == right else f"{left} = {right}")


# -- numbers ----------------------------------------------------------------------------------


def input_differs(inp: Input, block: NumberBlock) -> Text:
    value = quantity_tex(inp.number.text, inp.unit.text)
    origin = _ORIGIN.get(inp.kind, inp.kind)
    return sentence(
        "the inputs table gives ", Math(value), f" ({origin}), but the document writes ",
        Math(quoted(block)),
    )  # fmt: skip


def input_provenance(inp: Input) -> Text:
    return sentence(authored(inp.provenance))


def repeats(earlier: NumberBlock, status: str | None, corrected: str | None) -> Text:
    head = text("repeats ", Math(quoted(earlier)), f" of {earlier.ref}")
    tail = {
        "verified": ", which verifies",
        "erratum": f", which is an erratum: it should be {corrected}",
        "failed": ", which fails its check",
        "unchecked": ", which is not checked",
        "input": ", an input",
    }.get(status or "", "")
    return sentence(head, tail)


def repeat_differs(earlier: NumberBlock) -> Text:
    return sentence(
        "it claims to repeat ",
        Math(quoted(earlier)),
        f" of {earlier.ref}, but writes another number",
    )


def formula_gives(formula: Formula, quoted: Unit) -> Text:
    gives = dimension_name(parse_unit(formula.unit).dimension)
    return sentence(f"the formula gives {gives}, but the document quotes {quoted.text}")


def recomputed(
    notation: Notation, formula: Formula, values: Sequence[Text], result: mpmath.mpf, unit: str
) -> Text:
    """``Recomputed from $L/D = ...$ with $k = -1.881$ (as quoted in (11)): 1.84114.``"""
    return sentence(
        "recomputed from ", _formula(notation, formula), " with ", _listed(values), ": ",
        Math(_value(result, unit)),
    )  # fmt: skip


def erratum_but_verifies(detail: Text) -> Text:
    return sentences(("an erratum is recorded, but the number verifies",), detail)


def how_far(claimed: float, computed: float) -> str:
    """``4.4 % high``, ``0.0096 % high``, ``12 % low``."""
    if computed == 0:
        return "the recomputation is 0"
    relative = (claimed - computed) / abs(computed)
    size = mpmath.nstr(mpmath.mpf(abs(relative) * 100), 2)
    return f"{size} % {'high' if relative > 0 else 'low'}"


def disagrees(
    why: str | None, block: NumberBlock, corrected: str, off: str, detail: Text, agrees: Text
) -> Text:
    wrong = text(Math(quoted(block)), f" should be {corrected} ({off})")
    if why is None:
        wrong = text(wrong, ", and no erratum is recorded")
    return sentences(authored(why or ""), wrong, agrees, detail)


def agrees_with(notation: Notation, symbol: sp.Symbol, found: str, assumed: str) -> Text:
    """The value of an assumed constant the document's number agrees with."""
    name = notation.name(symbol)
    return text(
        "the document's number agrees with ", Math(f"{name} = {found}"),
        ": the difference lies in the assumed ", Math(f"{name} = {assumed}"),
        ", not in the solution's working",
    )  # fmt: skip


def number_stale(declared: str | None, found: str) -> Text:
    if declared is None:
        return sentence(f"the erratum names no changes: add :changes: {found} to its directive")
    return sentence(
        f"the erratum is stale: it names the changes {declared}, but the number and its "
        f"recomputation are now {found}"
    )


def rounding(exact: tuple[Number, Unit], shown: mpmath.mpf, unit: Unit) -> Text:
    number, exact_unit = exact
    exact_tex = quantity_tex(number.text, exact_unit.text)
    shown_tex = quantity_tex(mpmath.nstr(shown, 8), unit.text)
    return sentence("the solution's rounding of ", Math(exact_tex), ", which is ", Math(shown_tex))


# -- equations --------------------------------------------------------------------------------


def unfinished(reason: str) -> Text:
    return sentence(f"the check could not finish: it {reason}")


def count_mismatch(pairs: int, bindings: int) -> Text:
    return sentence(f"the line has {pairs} equations, but its directive binds {bindings}")


def unchecked(reason: str) -> Text:
    return sentence(authored(reason or "not checked"))


def unreadable(error: object | None = None) -> str:
    return "cannot be read" if error is None else f"cannot be read: {error}"


def _entry(entry: SymbolEntry) -> Text:
    return text(Math(entry.latex), f", the {entry.meaning}" if entry.meaning else "")


def undeclared(symbols: Sequence[tuple[str, Sequence[SymbolEntry]]]) -> Text:
    """``writes $V_e$, which the nomenclature does not declare; did you mean $V_c$, the
    circular velocity, or $V_E$, the entry velocity?``"""
    parts = []
    for written, near in symbols:
        head = text("writes ", Math(written), ", which the nomenclature does not declare")
        if near:
            head = text(head, "; did you mean ", *joined([_entry(e) for e in near], ", or "), "?")
        parts.append(head)
    return text(*joined(parts, "; it "))


def inconsistent(error: str) -> Text:
    return (f"is dimensionally inconsistent: {error}",)


def equivalence_timed_out(timeout: object) -> Text:
    return (f"could not be checked: the equivalence check {timeout}",)


def identity(holds: bool, residual: str | None = None) -> Text:
    if holds:
        return ("holds as an identity",)
    return text("is not an identity: the two sides differ by ", Math(residual or "?"))


def follows(notation: Notation, target: sp.Eq, holds: bool) -> Text:
    if holds:
        return text("follows from the derivation: ", Math(notation(target)))
    return text("does not follow from the derivation, which gives ", Math(notation(target)))


def substitution(
    notation: Notation,
    formula: Formula,
    difference: sp.Expr | None,
    correction: bool = False,
    results: Sequence[Quantity] = (),
    span: object = None,
    unit: Unit | None = None,
) -> Text:
    shown = _formula(notation, formula)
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


def line(kind: str, clause: Text) -> Text:
    """``The line follows from the derivation: ...``: a line's verdict as a sentence."""
    return sentence(f"the {'line' if kind == 'equation' else kind} ", clause)


def equation_erratum_but_verifies(detail: Text) -> Text:
    return sentences(
        ("an erratum is recorded, but the line verifies as written",), line("line", detail)
    )


def correction_not_one_equation() -> str:
    return "is not one equation, as a correction must be (lhs = rhs)"


def correction_fails(detail: Text, fixed: Text) -> Text:
    written = text("as written, the line ", detail)
    return sentences(written, text("the recorded correction does not hold either: it ", fixed))


def stale(declared: str, found: str) -> Text:
    return sentence(
        f"the erratum is stale: it names the changes {declared}, but the line now differs "
        f"from its correction in {found}"
    )


def equation_erratum(why: str, detail: Text, fixed: Text) -> Text:
    """The document's reason, what the line says as written, and that the correction holds;
    math the written verdict already shows is not repeated."""
    shown = {s for s in detail if isinstance(s, Math)}
    repeated = any(isinstance(s, Math) and s in shown for s in fixed)
    correction = ("the correction holds",) if repeated else text("the correction ", fixed)
    return sentences(authored(why), text("as written, the line ", detail), correction)
