"""Whether one equation of a line holds: against a derivation step, as an identity, or as a
substitution of a quoted number's values into its formula."""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from ..derive.derivation import Derivation, Step
from ..derive.equivalence import doubtful_factor, equivalent, vanishes
from ..derive.timelimit import within
from ..document.model import NumberBlock
from ..errors import CheckTimeout
from ..latex.normalise import Quantity
from ..latex.reading import Reading
from ..latex.text import Text, text
from ..quantities.evaluate import evaluate_interval, to_interval
from ..quantities.numbers import meets
from ..quantities.units import parse_unit, same_dimension
from . import admissible, substitution_wording, wording
from .bindings import value_of
from .context import Checker
from .numbers import number_verdict
from .verdict import Status

__all__ = ("Outcome", "bound_to", "expected_symbols", "pair_holds", "quotes_input")

_STEP = re.compile(r"^(?P<derivation>[\w-]+)/(?P<step>[\w-]+)(?:\[(?P<line>\d+)\])?$")


@dataclass(frozen=True)
class Outcome:
    """Whether one equation holds, why, and which quoted number's verdict it also rests on."""

    holds: bool
    detail: Text
    quotes: str | None = None
    """The id of the number whose quoted result the equation writes (an ``@id`` binding):
    the equation holds only while that number verifies."""


def pair_holds(
    checker: Checker, reading: Reading, index: int, binding: str, correction: bool = False
) -> Outcome:
    """Whether equation ``index`` of the line holds, as ``binding`` says to check it.

    In a ``correction`` no written number is taken for recomputed: a result it writes
    must meet the recomputation by the interval rule, like any quoted number.
    """
    if binding.startswith("@"):
        return _substitution_holds(checker, reading, index, binding[1:], correction)
    pair = reading.pairs()[index]
    if binding == "identity":
        return _identity_holds(checker, pair)
    derivation, step, target = _bound_step(checker, binding)
    definitions = checker.registry.definitions.get(derivation.name, {})
    mine = (pair[0].subs(definitions), pair[1].subs(definitions))
    goal = (target.lhs.subs(definitions), target.rhs.subs(definitions))
    holds = equivalent(mine, goal, checker.limit, derivation.positive)
    factor = None if holds else _doubtful(checker, mine, goal, derivation)
    resting = derivation.rests_on(step)
    said = wording.follows(checker.notation, target, holds, factor, resting)
    broken = None if holds else derivation.broken_near(step, checker.limit)
    if broken is not None:
        said = text(said, wording.derivation_broken(step.defined, broken.defined))
    return Outcome(holds, said)


def quotes_input(checker: Checker, reading: Reading, index: int, name: str) -> tuple[bool, Text]:
    """Whether equation ``index`` of the line, bound to ``input name``, writes that input:
    its one number is the value the inputs table gives, in any unit of the same dimension
    (a side that is the number alone counts with its sign: ``-15^o``; a number without a
    unit is taken in the input's). The rest of the equation is not checked."""
    inp = checker.input(name)
    if inp is None:
        raise KeyError(name)
    pair = reading.held_pairs()[index]
    written = [s for s in reading.numbers if any(s in side.free_symbols for side in pair)]
    if len(written) != 1:
        return False, substitution_wording.quotes_count(inp, len(written))
    (symbol,) = written
    quantity = reading.numbers[symbol]
    alone = next((side for side in pair if side.free_symbols == {symbol}), None)
    if alone is None:  # a factor of its side: 0.8V_c, or -0.8V_c with its sign
        side = next(side for side in pair if symbol in side.free_symbols)
        if not side.is_Mul or symbol not in side.args:
            return False, substitution_wording.quotes_factor(inp)
        alone = -symbol if side.could_extract_minus_sign() else symbol
    if quantity.unit.text:
        value = alone.xreplace({symbol: quantity.si})
        same = same_dimension(quantity.unit.dimension, inp.unit.dimension) and (
            value == inp.number.rational() * inp.unit.factor
        )
    else:
        same = alone.xreplace({symbol: quantity.number.rational()}) == inp.number.rational()
    sign = "-" if alone.could_extract_minus_sign() else ""
    return same, substitution_wording.quotes_input(
        inp, sign + quantity.number.text, quantity.unit.text, same
    )


def _doubtful(
    checker: Checker,
    mine: tuple[sp.Expr, sp.Expr],
    goal: tuple[sp.Expr, sp.Expr],
    derivation: Derivation,
) -> sp.Expr | None:
    """The factor that might be zero between a line and its step, if that is all that
    stands between them; a search that runs out of time finds none."""
    try:
        return doubtful_factor(mine, goal, checker.limit, derivation.positive)
    except CheckTimeout:
        return None


def _other_correction(
    checker: Checker, block: NumberBlock, result: Quantity
) -> tuple[str, bool] | None:
    """What the number's own verdict says its value is, when a correction writes another:
    a number is corrected one way, everywhere (its erratum's correction, or as quoted when
    the number itself verifies), and whether that is an erratum's; None when the correction
    writes that value."""
    number = number_verdict(checker, block.id)
    if number.status is Status.ERRATUM and number.corrected:
        text, unit = number.corrected, parse_unit(number.corrected_unit or block.unit.text)
    else:
        text, unit = block.number.text, block.unit
    if result.number.text.lstrip("+") == text.lstrip("+") and result.unit.factor == unit.factor:
        return None
    if number.status is Status.ERRATUM:
        return number.corrected_text or text, True
    return block.number.text, False


def _bound_step(checker: Checker, binding: str) -> tuple[Derivation, Step, sp.Eq]:
    """The derivation, its step and the equation of it that ``derivation/step[line]``
    names; KeyError when ``binding`` names none."""
    match = _STEP.match(binding)
    if match is None:
        raise KeyError(binding)
    derivation = checker.registry.derivations[match["derivation"]]
    step = derivation.step(match["step"])
    return derivation, step, step.result[int(match["line"] or 1) - 1]


def expected_symbols(checker: Checker, binding: str) -> frozenset[sp.Symbol]:
    """The symbols of the derivation step a line is bound to (none for other bindings)."""
    try:
        return frozenset(_bound_step(checker, binding)[2].free_symbols)
    except (KeyError, IndexError):
        return frozenset()


def bound_to(checker: Checker, binding: str) -> dict[str, str]:
    """What a line is checked against, by name, for verification.json (never for a student):
    the step, or the formula of the number it substitutes."""
    if binding.startswith("@"):
        block = checker.number(binding[1:])
        if block is None or block.formula not in checker.registry.formulas:
            return {}
        formula = checker.registry.formulas[block.formula]
        return dict(formula=block.formula, step=formula.source, derivation=formula.derivation)
    match = _STEP.match(binding)
    return {} if match is None else dict(step=binding, derivation=match["derivation"])


def _identity_holds(checker: Checker, pair: tuple[sp.Expr, sp.Expr]) -> Outcome:
    registry = checker.registry
    difference = (pair[0] - pair[1]).subs(registry.all_definitions).doit()
    if vanishes(difference, checker.limit, registry.all_positive):
        return Outcome(True, wording.identity(True))
    residual = within(checker.limit, lambda: sp.simplify(difference))
    return Outcome(False, wording.identity(False, checker.notation(residual)))


def _is_result(quantity: Quantity, block: NumberBlock) -> bool:
    """Whether a number written in a line is the one the ``{number}`` directive quotes: the
    same digits, and either no unit or the directive's own (``6157 m/s``, not ``6157 km/s``)."""
    if quantity.number.text.lstrip("+") != block.number.text.lstrip("+"):
        return False
    if quantity.unit.text in ("", "1"):  # no unit written
        return True
    return (
        same_dimension(quantity.unit.dimension, block.unit.dimension)
        and quantity.unit.factor == block.unit.factor
    )


def _substitution_holds(
    checker: Checker, reading: Reading, index: int, id: str, correction: bool
) -> Outcome:
    """A line that substitutes numbers: with the formula's inputs in place, it holds.

    The formula's arguments take their values as written, a side that is the formula's
    result symbol, or the number's ``:symbol:`` (``V_{F,1} = ...``), names the result, and
    every other number stays as written.
    The number the directive quotes stands for the recomputed value, and the equation
    then rests on that number's own verdict. In a correction, a side that is one
    written number is the corrected result: it stands for the recomputed value only if
    its interval meets the recomputation's range.
    """
    block = checker.number(id)
    if block is not None and block.ends is not None:  # the line is the number's formula
        return Outcome(True, substitution_wording.ends_line(), id)
    if block is None or block.formula is None:
        raise KeyError(f"@{id}")
    formula = checker.registry.formulas[block.formula]
    by_name = {str(s): s for s in formula.arguments}
    values = {by_name[n]: value_of(checker, bound) for n, bound in block.arguments}
    refused = admissible.refused(checker, block.formula, list(values.items()))
    if refused:
        return Outcome(False, substitution_wording.not_admitted(refused))
    points = {s: sp.Float(v.point, 40) for s, v in values.items()}
    value = formula.expression.subs(points)
    mapping: dict[sp.Expr, sp.Expr] = {**points, formula.result: value}
    pair = reading.held_pairs()[index]
    quoted = {s for s, q in reading.numbers.items() if not correction and _is_result(q, block)}
    held = {s: value if s in quoted else q.si for s, q in reading.numbers.items()}
    definitions = checker.registry.all_definitions
    named = checker.exam.symbols.lookup(block.symbol) if block.symbol else None
    result_names = {formula.result} | ({named.symbol} if named else set())
    if all(side in result_names for side in pair):
        return Outcome(False, substitution_wording.result_both_sides(block))
    if not set(reading.numbers) & set().union(*(side.free_symbols for side in pair)):
        return Outcome(False, substitution_wording.no_number_written(block))
    sides: list[sp.Expr] = []
    results: list[Quantity] = []
    # A lone number opposite the result's name (V_{F,1} = 4737 m/s) writes the result
    # again: like a correction's result, it is judged by its interval, as the number it
    # repeats is, not by its point.
    named_result = any(side in result_names for side in pair)
    for side in pair:
        if side in result_names:  # names the result: V = 8000 exp(...), V_{F,1} = ...
            sides.append(value)
        elif (
            (correction or (named_result and side not in quoted))
            and side in reading.numbers
            and not results
        ):
            # the (corrected) result, by its interval; a second lone number stays as written
            results.append(reading.numbers[side])
            sides.append(value)
        else:
            sides.append(side.xreplace(held).subs(definitions).subs(mapping))
    quotes = id if quoted & set().union(*(side.free_symbols for side in pair)) else None
    span = None
    if results:
        ranges = {s: v.interval for s, v in values.items()}
        span = within(checker.limit, lambda: evaluate_interval(formula.expression, ranges))
        for result in results:
            written = result.number.interval() * to_interval(result.unit.factor)
            if not meets(written, span):
                return Outcome(
                    False, substitution_wording.result_misses(block, result, written, span)
                )
            other = _other_correction(checker, block, result)
            if other is not None:
                said = substitution_wording.result_corrected_otherwise(
                    block, result, *other, correction
                )
                return Outcome(False, said)
    difference = (sides[0] - sides[1]).doit()
    size = abs(complex(difference.evalf(30))) if not difference.free_symbols else None
    holds = (
        size is not None and size < 1e-20 * max(1.0, abs(complex(value.evalf(30))))
    ) or vanishes(difference, checker.limit, checker.registry.all_positive)
    notation = checker.notation
    if holds:
        said = substitution_wording.substitution(
            notation, formula, None, correction, results, span, block.unit
        )
        return Outcome(True, said, quotes)
    difference = within(checker.limit, lambda: sp.simplify(difference))
    return Outcome(
        False, substitution_wording.substitution(notation, formula, difference, correction), quotes
    )
