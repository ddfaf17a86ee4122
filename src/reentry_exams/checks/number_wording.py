"""The sentences of quoted-number verdicts (see :mod:`.wording` for the shared rules)."""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import sympy as sp

from ..derive.library import Formula
from ..document.exam import Input
from ..document.model import NumberBlock
from ..latex.notation import Notation
from ..latex.text import Math, Text, authored, sentence, sentences, text
from ..quantities.named import dimension_name
from ..quantities.numbers import Number
from ..quantities.units import Unit, parse_unit
from .bindings import Value
from .precision import SPAN, Undecided
from .wording import formula_shown, quantity_tex

__all__ = ("Text",)

# -- values ----------------------------------------------------------------------------------

ORIGIN = {"exact": "exam data", "assumed": "assumed", "rounded": "the solution's rounding"}


def quoted(block: NumberBlock) -> str:
    """A quoted number as TeX, its unit upright: ``4737\\ \\mathrm{m/s}``."""
    return quantity_tex(block.number.text, block.unit.text)


def origin(value: Value) -> str:
    """Where a value comes from: ``as quoted in (11)``, ``exam data``, ``exact``."""
    return {"quoted": f"as quoted in {value.source}", "literal": "exact"}.get(
        value.kind, ORIGIN.get(value.kind, value.kind)
    )


def used(name: str, value: Value) -> Text:
    """``$k = -1.881$ (as quoted in (11))``, ``$V_E = 8000\\ \\mathrm{m/s}$ (exam data)``;
    with no name, the value alone: ``$4737\\ \\mathrm{m/s}$ (as quoted in (31))``."""
    written = quantity_tex(value.number, value.unit)
    return text(Math(f"{name} = {written}" if name else written), f" ({origin(value)})")


def listed(items: Sequence[Text]) -> Text:
    if len(items) <= 1:
        return text(*items)
    return text(*(text(item, ", ") for item in items[:-2]), items[-2], " and ", items[-1])


def value_tex(value: mpmath.mpf | float, unit: str) -> str:
    return quantity_tex(mpmath.nstr(mpmath.mpf(value), 6), unit)


# -- values the derivations do not admit (see .admissible) -----------------------------------


def declared(name: str, sign: str, where: str, value: Value) -> Text:
    """``$\\gamma_E$ is declared positive (derivations/symbols.py), but the value bound to it
    is $-0.262\\ \\mathrm{rad}$ (the solution's rounding)``."""
    return text(
        Math(name), f" is declared {sign} ({where}), but the value bound to it is ",
        Math(quantity_tex(value.number, value.unit)), f" ({origin(value)})",
    )  # fmt: skip


def assumed(
    notation: Notation,
    lesser: sp.Expr,
    greater: sp.Expr,
    title: str,
    where: str,
    values: Sequence[tuple[str, Value]],
) -> Text:
    """``the derivation “Range of an equilibrium glide” (derivations/gliding.py) assumes
    $x < 1$, but with the exam's values it does not hold: $x = 1.21$ (as quoted in 1)``."""
    if lesser.free_symbols:
        relation = f"{notation(lesser)} < {notation(greater)}"
    else:  # x > 1, not 1 < x: the symbols first, as assuming(...) is written
        relation = f"{notation(greater)} > {notation(lesser)}"
    return text(
        "the derivation “", authored(title), f"” ({where}) assumes ", Math(relation),
        ", but with the exam's values it does not hold: ",
        listed([used(name, value) for name, value in values]),
    )  # fmt: skip


def not_admitted(clauses: Sequence[Text]) -> Text:
    """The number's verdict: each value the derivations do not admit, a sentence each."""
    return sentences(*clauses)


# -- numbers ----------------------------------------------------------------------------------


def input_differs(inp: Input, block: NumberBlock) -> Text:
    value = quantity_tex(inp.number.text, inp.unit.text)
    origin = ORIGIN.get(inp.kind, inp.kind)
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
        "erratum": f", which is an erratum: it should be {corrected}"
        if corrected
        else ", an erratum",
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
        "recomputed from ", formula_shown(notation, formula), " with ", listed(values), ": ",
        Math(value_tex(result, unit)),
    )  # fmt: skip


def unquotable(error: object, detail: Text) -> Text:
    """A recomputation no document could quote (``10^(10^35)``): what it is, then how."""
    return sentences((f"the recomputation cannot be compared with the document: {error}",), detail)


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
    """Why the number is wrong and by how much; or, when only an assumed constant's last digit
    lies between it and the recomputation (``agrees``), which value the document agrees with
    and what the assumed one gives: that is not a mistake in the working."""
    if agrees:
        wrong = text(Math(quoted(block)), " ", agrees, f" it is {corrected}")
    else:
        wrong = text(Math(quoted(block)), f" should be {corrected} ({off})")
    if why is None:
        wrong = text(wrong, ", and no erratum is recorded")
    return sentences(authored(why or ""), wrong, detail)


def undecided(why: str | None, block: NumberBlock, finer: Undecided, detail: Text) -> Text:
    """``$6157.0$ m/s claims a digit its inputs cannot decide: the recomputation from the
    rounded inputs spans 62 units of its last digit; they decide it to 1 m/s: 6157``."""
    wrong = text(
        Math(quoted(block)),
        " claims a digit its inputs cannot decide: the recomputation from the rounded inputs "
        f"spans {finer.span:.2g} units of its last digit (more than {SPAN}); they "
        f"decide it to {format(finer.decided, 'f')}",
        f" {block.unit.text}" if block.unit.text not in ("", "1") else "",
        f": {finer.suggestion}",
    )
    if why is None:
        wrong = text(wrong, ", and no erratum is recorded")
    return sentences(authored(why or ""), wrong, detail)


def unit_slip(why: str | None, block: NumberBlock, right: Unit, detail: Text) -> Text:
    """``$6157$ km/s is 1000 times the recomputation: its digits are right in m/s``."""
    ratio = block.unit.factor / right.factor
    times = f"{ratio} times" if ratio > 1 else f"1/{1 / ratio} of"
    wrong = text(
        Math(quoted(block)), f" is {times} the recomputation: its digits are right in ",
        Math(quantity_tex(block.number.text, right.text)), ", so the unit is the slip",
    )  # fmt: skip
    if why is None:
        wrong = text(wrong, ", and no erratum is recorded")
    return sentences(authored(why or ""), wrong, detail)


def agrees_with(notation: Notation, symbol: sp.Symbol, found: str, assumed: str) -> Text:
    """``agrees with $R_e = 6377.6$ km; with the assumed $R_e = 6378.137$ km``: the value of an
    assumed constant the document's number agrees with (the sentence goes on with what the
    assumed value gives)."""
    name = notation.name(symbol)
    return text(
        "agrees with ", Math(f"{name} = {found}"), "; with the assumed ",
        Math(f"{name} = {assumed}"),
    )  # fmt: skip


def number_stale(declared: str | None, found: str) -> Text:
    if declared is None:
        return sentence(f"the erratum names no changes: add :changes: {found} to its directive")
    return sentence(
        f"the erratum is stale: it names the changes {declared}, but the number and its "
        f"recomputation are now {found}"
    )


def rounding(
    exact: tuple[Number, Unit],
    shown: mpmath.mpf,
    block: NumberBlock,
    holds: bool = True,
    slip: Unit | None = None,
) -> Text:
    """``The solution's rounding of $-15^\\circ$, which is $-0.26179939$ rad``; when the
    quoted number misses it, what the document wrote first, and the unit its digits
    round it in when that is the slip (``slip``)."""
    number, exact_unit = exact
    exact_tex = quantity_tex(number.text, exact_unit.text)
    shown_tex = quantity_tex(mpmath.nstr(shown, 8), block.unit.text)
    said = text("the solution's rounding of ", Math(exact_tex), ", which is ", Math(shown_tex))
    if holds:
        return sentence(said)
    wrote = text("the document writes ", Math(quoted(block)), ", which does not round it")
    if slip is not None:
        digits = Math(quantity_tex(block.number.text, slip.text))
        wrote = text(wrote, ": its digits round it in ", digits, ", so the unit is the slip")
    return sentences(wrote, said)
