"""The sentences of equation verdicts, and the rules every verdict's wording follows.

Every sentence a verdict says lives in this module, :mod:`.number_wording` (quoted numbers),
:mod:`.substitution_wording` (lines that put numbers in), :mod:`.claim_wording` (claims
and derivation steps) or :mod:`.figure_wording` (figures), so that wording is reviewed in
their diffs. Each function returns a :data:`~..latex.text.Text`: plain strings with the
math as :class:`~..latex.text.Math` segments, in the document's own notation. Clauses start
in lower case and have no full stop; :func:`~..latex.text.sentence` makes them sentences.
No code identifier (a step's or formula's name, an input's name, a check's id) is said
here: those go to the check's own fields. The checkers decide; these modules only word.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..derive.library import Formula
from ..derive.reasons import Assumption, assumed
from ..latex.misreading import Rewrite
from ..latex.notation import Notation
from ..latex.symbols import SymbolEntry
from ..latex.text import Math, Text, authored, joined, sentence, sentences, text
from ..quantities.units import unit_tex

__all__ = ("Text", "formula_shown", "quantity_tex")

# -- values and quantities --------------------------------------------------------------------


def quantity_tex(number: str, unit: str) -> str:
    """``6000\\ \\mathrm{km}``, ``-15^{\\circ}``, ``0.8``, ``1.988 \\times 10^{6}\\
    \\mathrm{W/m^{2}}``: a value with its unit set upright."""
    mantissa, _, power = number.lower().partition("e")
    if power:
        number = f"{mantissa} \\times 10^{{{int(power)}}}"
    if unit in ("", "1"):
        return number
    if unit == "deg":
        return f"{number}^{{\\circ}}"
    return f"{number}\\ \\mathrm{{{unit_tex(unit)}}}"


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


def misread_dimension(error: str, rewrite: Rewrite, meant: Text | None) -> Text:
    r"""``is dimensionally inconsistent: sin of $\gamma_E \frac{dV}{dh}$, which has a
    dimension; it is read as $\sin(\gamma_E\frac{dV}{dh})$: the parser took
    $\frac{dV}{dh}$ into the sine's argument; if $\sin(\gamma_E)\frac{dV}{dh}$ is meant,
    give the sine's argument its parentheses`` (``: the line then follows ...`` when it
    does)."""
    name = _FUNCTION_NAMES[rewrite.function]
    head = text(inconsistent(error), "; it is read as ", Math(rewrite.read))
    if rewrite.taken:
        head = text(head, ": the parser took ", Math(rewrite.taken), f" into the {name}'s argument")
    advice = text(
        head, "; if ", Math(rewrite.meant), f" is meant, give the {name}'s argument its parentheses"
    )
    return advice if meant is None else text(advice, ": the line then ", meant)


def inconsistent(error: str) -> Text:
    """The reader's dimension error, its math (between ``$``) in the document's notation."""
    return text("is dimensionally inconsistent: ", authored(error))


def equivalence_timed_out(timeout: object) -> Text:
    return (f"could not be checked: the equivalence check {timeout}",)


def identity(holds: bool, residual: str | None = None) -> Text:
    if holds:
        return ("holds as an identity",)
    return text("is not an identity: the two sides differ by ", Math(residual or "?"))


def no_step_states(nearest: str | None) -> Text:
    """No step of the derivations states a line bound to none in particular."""
    said = "no step of the derivations states this line"
    hint = (
        "if it is meant to state none, write what it is checked against: identity, "
        "@number-id or unchecked <reason>"
    )
    if nearest is None:
        return sentences(sentence(said), sentence(hint))
    return sentences(sentence(said, "; the nearest is ", Math(nearest)), sentence(hint))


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
