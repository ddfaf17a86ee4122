"""The sentences of equation verdicts, and the rules every verdict's wording follows.

Every sentence a verdict says lives in this module, :mod:`.number_wording` (quoted numbers)
or :mod:`.claim_wording` (claims and derivation steps), so that wording is reviewed in their
diffs. Each function returns a :data:`~..latex.text.Text`: plain strings with the math as
:class:`~..latex.text.Math` segments, in the document's own notation. Clauses start in
lower case and have no full stop; :func:`~..latex.text.sentence` makes them sentences.
No code identifier (a step's or formula's name, an input's name, a check's id) is said
here: those go to the check's own fields. The checkers decide; these modules only word.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import sympy as sp

from ..derive.library import Formula
from ..derive.reasons import Assumption, assumed
from ..document.exam import Input
from ..document.model import NumberBlock
from ..latex.misreading import Rewrite
from ..latex.normalise import Quantity
from ..latex.notation import Notation
from ..latex.symbols import SymbolEntry
from ..latex.text import Math, Text, authored, joined, sentence, sentences, text
from ..quantities.units import Unit

__all__ = ("Text", "formula_shown", "quantity_tex")

# -- values and quantities --------------------------------------------------------------------


def quantity_tex(number: str, unit: str) -> str:
    """``6000\\ \\mathrm{km}``, ``-15^{\\circ}``, ``0.8``: a value with its unit set upright."""
    if unit in ("", "1"):
        return number
    if unit == "deg":
        return f"{number}^{{\\circ}}"
    return f"{number}\\ \\mathrm{{{unit}}}"


def formula_shown(notation: Notation, formula: Formula) -> Math:
    """``L/D = \\frac{k}{\\ln(1 - x)}``; a formula that only renames (``R/R_e``) shown once."""
    shown = notation(sp.Eq(formula.result, formula.expression, evaluate=False))
    left, right = shown.split(" = ", 1)
    return Math(left if left == right else shown)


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


_FUNCTION_NAMES = {
    r"\sin": "sine",
    r"\cos": "cosine",
    r"\tan": "tangent",
    r"\ln": "logarithm",
    r"\log": "logarithm",
    r"\exp": "exponential",
}


def misread(rewrite: Rewrite, meant: Text) -> Text:
    r"""``is read as $\cos(\gamma(1 - x))$, the cosine of the whole product; if
    $\cos(\gamma)(1 - x)$ is meant, give the cosine's argument its parentheses: the line
    then follows from the derivation: ...``"""
    name = _FUNCTION_NAMES[rewrite.function]
    head = text("is read as ", Math(rewrite.read))
    if rewrite.swallowed:
        head = text(head, f", the {name} of the whole product")
    return text(
        head,
        "; if ",
        Math(rewrite.meant),
        f" is meant, give the {name}'s argument its parentheses: the line then ",
        meant,
    )


def inconsistent(error: str) -> Text:
    """The reader's dimension error, its math (between ``$``) in the document's notation."""
    return text("is dimensionally inconsistent: ", authored(error))


def equivalence_timed_out(timeout: object) -> Text:
    return (f"could not be checked: the equivalence check {timeout}",)


def identity(holds: bool, residual: str | None = None) -> Text:
    if holds:
        return ("holds as an identity",)
    return text("is not an identity: the two sides differ by ", Math(residual or "?"))


def follows(
    notation: Notation,
    target: sp.Eq,
    holds: bool,
    factor: sp.Expr | None = None,
    resting: Sequence[Assumption] = (),
) -> Text:
    """``follows from the derivation: ..., given the assumptions ...`` (those the step rests
    on); or it does not, perhaps only for a ``factor`` that might be zero (``it differs
    from it only by the factor $\\cos\\gamma$, which the derivation does not assume
    nonzero``)."""
    if holds:
        given: Text = ()
        if resting:
            named = [assumed(a, notation) for a in resting]
            kind = "the assumption " if len(named) == 1 else "the assumptions: "
            given = text(", given ", kind, *joined(named, "; "))
        return text("follows from the derivation: ", Math(notation(target)), given)
    said = text("does not follow from the derivation, which gives ", Math(notation(target)))
    if factor is None:
        return said
    return text(
        said,
        "; it differs from it only by the factor ",
        Math(notation(factor)),
        ", and the derivation does not assume ",
        Math(f"{notation(factor)} \\neq 0"),
        ", so the line follows only where that holds",
    )


def derivation_broken(checked: str, fails: str) -> Text:
    """``; but the derivation does not hold there itself ...``: the line may be right, and
    the derivation wrong. ``checked``: where the step the line is checked against is
    written; ``fails``: where the step that does not hold is (the same, or one resting
    on it)."""
    if fails == checked or not checked:
        where = f"its step at {fails or 'an unknown line'} does not hold"
    else:
        where = f"the step at {fails}, which rests on the one at {checked}, does not hold"
    return text(f"; but the derivation does not hold there itself: {where}, so fix it first")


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
    block: NumberBlock, result: Quantity, other: str, erratum: bool
) -> Text:
    """A correction that writes the result otherwise than the number's own verdict: the page
    would show two corrections of one number."""
    said = f"corrected to {other} by its erratum" if erratum else f"{other}, which verifies"
    return text(
        f"writes the result {result.number.text}, but the number of {block.ref} is {said}: "
        "a number is corrected one way, wherever it is written"
    )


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
