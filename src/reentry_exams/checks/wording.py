"""Every sentence a verdict says, in one place, so that wording is reviewed in one diff.

Each function returns a :data:`~..latex.text.Text`: plain strings with the math as
:class:`~..latex.text.Math` segments. The checkers decide; this module only words.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath
import sympy as sp

from ..derive.library import Claim, ClaimResult, Formula
from ..derive.operations import Equations, Operation
from ..document.exam import Input
from ..document.model import NumberBlock
from ..latex.normalise import Quantity
from ..latex.text import Math, Text, authored, text

__all__ = ("Text",)
from ..quantities.numbers import Number
from ..quantities.units import Unit

# -- the values a formula is evaluated at ----------------------------------------------------


def _quantity(number: str, unit: str) -> str:
    return number if unit in ("", "1") else f"{number} {unit}"


def quoted_value(quoted: str, bound: str) -> str:
    return f"{quoted} (quoted at {bound})"


def input_value(inp: Input) -> str:
    return f"{inp.name} = {_quantity(inp.number.text, inp.unit.text)} ({inp.kind})"


def literal_value(bound: str) -> str:
    return f"{bound} (exact)"


def argument(name: str, description: str) -> str:
    """``V_E = 8000 m/s (exact)`` names itself; ``gamma_E = gamma_E_rad = ...`` says more."""
    return description if description.startswith(f"{name} = ") else f"{name} = {description}"


# -- numbers ----------------------------------------------------------------------------------


def input_differs(inp: Input, block: NumberBlock) -> Text:
    return (
        f"the input {inp.name} is {inp.number.text} {inp.unit.text}, "
        f"the document writes {block.quoted}",
    )


def input_provenance(inp: Input) -> Text:
    return (f"{inp.name}: {inp.provenance} ({inp.kind})",)


def repeats(earlier: NumberBlock, status: str | None) -> Text:
    note = f" (that number is {status})" if status else ""
    return (f"repeats {earlier.quoted} of {earlier.ref}{note}",)


def repeat_differs(earlier: NumberBlock) -> Text:
    return (f"claims to repeat {earlier.quoted} of {earlier.ref}, but writes another number",)


def formula_gives(formula: Formula, quoted: Unit) -> Text:
    return (f"{formula.name} gives {formula.unit}, the document quotes {quoted.text}",)


def recomputed(formula: Formula, used: list[str]) -> Text:
    latex = f"{sp.latex(formula.result)} = {sp.latex(formula.expression)}"
    return text(Math(latex), f" ({formula.source}) with " + "; ".join(used))


def erratum_but_verifies(detail: Text) -> Text:
    return text("an erratum is recorded, but the number verifies: ", detail)


def disagrees(why: str | None, corrected: str, relative: float, detail: Text) -> Text:
    reason = why or "the document and the recomputation disagree, and no erratum is recorded"
    return text(f"{reason}. Recomputed {corrected} (relative difference {relative:.2%}): ", detail)


def number_stale(declared: str | None, found: str) -> Text:
    if declared is None:
        return (f"the erratum names no changes: add :changes: {found} to its directive",)
    return (
        f"the erratum is stale: it names the changes {declared}, but the number and its "
        f"recomputation are now {found}",
    )


def rounding(exact: tuple[Number, Unit], shown: mpmath.mpf, unit: Unit) -> Text:
    number, exact_unit = exact
    return (f"rounding of {number.text} {exact_unit.text} = {mpmath.nstr(shown, 8)} {unit.text}",)


# -- equations --------------------------------------------------------------------------------


def unfinished(reason: str) -> Text:
    return (f"the check could not finish: it {reason}",)


def count_mismatch(pairs: int, bindings: int) -> Text:
    return (f"the line has {pairs} equations but {bindings} bindings",)


def unchecked(reason: str) -> Text:
    return (reason or "unchecked",)


def unreadable(error: object | None = None) -> str:
    return "cannot read the LaTeX" if error is None else f"cannot read the LaTeX: {error}"


def undeclared(symbols: tuple[str, ...]) -> Text:
    return (f"undeclared symbols {', '.join(symbols)} (a misreading or a typo)",)


def inconsistent(error: str) -> Text:
    return (f"dimensionally inconsistent: {error}",)


def equivalence_timed_out(timeout: object) -> Text:
    return (f"the equivalence check {timeout}",)


def identity(holds: bool, residual: sp.Expr | None = None) -> Text:
    if holds:
        return ("an identity",)
    return text("not an identity: the difference is ", Math(sp.latex(residual)))


def equivalent_to(binding: str, target: sp.Eq, holds: bool) -> Text:
    head = "equivalent to" if holds else "not equivalent to"
    return text(f"{head} {binding}: ", Math(sp.latex(target)))


def substitution(
    block: NumberBlock,
    difference: sp.Expr | None,
    correction: bool = False,
    results: Sequence[Quantity] = (),
    span: object = None,
) -> Text:
    if correction:
        head = f"the corrected substitution of {block.formula}"
        if difference is not None:
            return text(head + " differs by ", Math(sp.latex(sp.N(difference, 6))))
        shown = ", ".join(r.number.text for r in results)
        meets = (
            f", and {shown} meets its recomputation {_interval(span, block.unit)}" if shown else ""
        )
        return (head + " holds" + meets,)
    head = f"the substitution of {block.formula} at the values of {block.quoted}"
    if difference is None:
        return (head + " as written",)
    return text(head + " differs by ", Math(sp.latex(sp.N(difference, 6))))


def number_is_erratum(detail: Text, claimed: str | None, check_id: str) -> Text:
    return text(detail, f"; but the number {claimed} is an erratum: see {check_id}")


def number_unchecked(detail: Text, claimed: str | None, check_id: str) -> Text:
    return text(detail, f"; but the number {claimed} it quotes is not checked: see {check_id}")


def number_fails(detail: Text, claimed: str | None, check_id: str) -> Text:
    return text(detail, f"; but the number {claimed} it quotes fails: see {check_id}")


def _interval(si: object, unit: Unit) -> str:
    """An SI interval, in ``unit``."""
    scale = float(unit.factor)
    ends = (float(si.a) / scale, float(si.b) / scale)  # type: ignore[attr-defined]
    low, high = (mpmath.nstr(mpmath.mpf(end), 8) for end in ends)
    return f"[{low}, {high}]" + (f" {unit.text}" if unit.text not in ("", "1") else "")


def result_both_sides(block: NumberBlock) -> Text:
    return (f"both sides name the result of {block.formula}: the equation says nothing",)


def no_number_written(block: NumberBlock) -> Text:
    return (
        f"the equation writes no number to substitute into {block.formula}: bind it to a "
        "derivation step or to identity",
    )


def result_misses(block: NumberBlock, result: Quantity, written: object, span: object) -> Text:
    return (
        f"the corrected result {result.number.text} stands for {_interval(written, block.unit)}, "
        f"which misses the recomputation of {block.formula}, {_interval(span, block.unit)}",
    )


def equation_erratum_but_verifies(detail: Text) -> Text:
    return text("an erratum is recorded, but the document's equation verifies: ", detail)


def correction_not_one_equation() -> str:
    return "a correction is one equation, lhs = rhs"


def correction_fails(detail: Text, fixed: Text) -> Text:
    return text(detail, "; and the recorded correction does not verify either: ", fixed)


def stale(declared: str, found: str) -> Text:
    return (
        f"the erratum is stale: it names the changes {declared}, but the line now differs "
        f"from its correction in {found}",
    )


def equation_erratum(why: str, detail: Text, fixed: Text) -> Text:
    return text(f"{why} As written: ", detail, ". Corrected: ", fixed)


# -- claims -----------------------------------------------------------------------------------


def claim_timed_out(claim: Claim, timeout: object) -> Text:
    return (f"{claim.name} {timeout}",)


def claim_fails(claim: Claim, error: object) -> Text:
    return (f"the computation of {claim.name} fails: {error}",)


def claim_outcome(claim: Claim, result: ClaimResult, answer: str | None) -> Text:
    assumptions = "; ".join(f"{a.name}: {a.statement}" for a in claim.assumptions)
    verdict = "holds" if result.holds else "does not hold"
    said = ""
    if answer is not None:
        right = result.holds == (answer == "True")
        said = f" The document answers {answer}, which is {'right' if right else 'wrong'}."
    return text(
        f"{claim.statement}: {verdict}.{said} ",
        authored(result.detail),
        f" Assumptions: {assumptions}.",
    )


def claim_erratum_but_holds(detail: Text) -> Text:
    return text("an erratum is recorded, but ", detail)


def claim_erratum(why: str, detail: Text) -> Text:
    return text(f"{why} ", detail)


# -- derivation steps -------------------------------------------------------------------------


def given_identity(line: int, stated: sp.Eq) -> Text:
    return text(
        f"line {line} of the given step is an identity, which says nothing: ",
        Math(sp.latex(stated)),
    )


def step_given(source: str) -> Text:
    return (f"given: {source}",)


def step_holds(operation: Operation) -> Text:
    return operation.describe()


def step_count(produced: Equations, stated: Equations) -> Text:
    return (f"the operation gives {len(produced)} equations, the step states {len(stated)}",)


def step_differs(line: int, got: sp.Eq, stated: sp.Eq) -> Text:
    return text(
        f"line {line}: the operation gives ",
        Math(sp.latex(got)),
        ", the step states ",
        Math(sp.latex(stated)),
    )


def step_timed_out(timeout: object) -> Text:
    return (f"the step {timeout}",)


def step_fails(error: object) -> Text:
    return (f"the operation fails: {error}",)
