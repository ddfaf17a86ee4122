"""The variant's numbers: each recomputed, in document order, at the digits it was quoted at.

A formula number is computed as the checker computes it: from its ``:with:`` values as the
variant writes them (inputs and earlier numbers as written, not at full precision), then
written with as many decimals as the original, but never finer than the variant's own
rounded values decide (:mod:`..checks.precision`): then to the digit they decide, in the
unit a thousand times larger where that digit is ten or more of the quoted unit
(:mod:`.rescaled`). Its interval then holds the recomputation, and the arithmetic a
student redoes from the written numbers agrees with it. A quotation of an input writes the
input's new value exactly; a repeat writes what it repeats; a number that ends its line is
the side before it at the variant's values (:mod:`..checks.ending`); an unchecked number
stays as written (the variant notes it).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace

import mpmath
import sympy as sp
from mpmath import iv

from ..checks.admissible import contradictions
from ..checks.bindings import value_of
from ..checks.precision import undecided
from ..derive.library import Formula
from ..derive.registry import Registry
from ..document.exam import Exam, Input
from ..document.model import NumberBlock, of_kind
from ..document.recipes import recipe
from ..errors import DocumentError, NumberError
from ..quantities.evaluate import evaluate_interval, to_interval, to_point
from ..quantities.numbers import Number
from ..quantities.units import Unit, parse_unit
from ..solve import SolveError, evaluate, literal_si, si_value
from .draw import NewInput, exact_text
from .rescaled import Rescaled

__all__ = ("Redraw", "recompute")

_DIGITS = 30


class Redraw(Exception):
    """The drawn values leave a number undefined, or change its sign or make it zero."""


class _Written:
    """The variant's values as the checker reads them: inputs drawn anew, numbers written."""

    def __init__(self, exam: Exam, inputs: dict[str, NewInput], written: dict[str, Number]):
        self.exam, self.inputs, self.written = exam, inputs, written
        self.units: dict[str, Unit] = {}

    def input(self, name: str) -> Input | None:
        inp = self.exam.input(name)
        if inp is None or name not in self.inputs:
            return inp
        return replace(inp, number=self.inputs[name].number)

    def number(self, id: str) -> NumberBlock | None:
        block = self.exam.number(id)
        if block is None or id not in self.written:
            return block
        return replace(block, number=self.written[id], unit=self.units.get(id, block.unit))


def _decided(
    values: _Written,
    block: NumberBlock,
    expression: sp.Expr,
    bound: Sequence[tuple[sp.Symbol, str]],
    new: Number,
    unit: Unit,
    fixed: Mapping[sp.Symbol, iv.mpf] | None = None,
) -> Number:
    """``new`` written no finer than the variant's rounded values decide: ``expression``
    over the values ``bound`` (``:with:`` values) and the ``fixed`` ranges."""
    try:
        ranges = {symbol: value_of(values, b).interval for symbol, b in bound}
        ranges.update(fixed or {})
        span = evaluate_interval(expression, ranges) / to_interval(unit.factor)
    except (ValueError, ZeroDivisionError, NumberError, KeyError):
        return new
    finer = undecided(replace(block, number=new, unit=unit), float(span.a), float(span.b))
    if finer is None:
        return new
    if finer.unit is None:
        return Number(finer.number)
    values.units[block.id] = parse_unit(finer.unit)
    return Rescaled(finer.number, finer.unit)


def _ending(
    values: _Written,
    exam: Exam,
    registry: Registry,
    block: NumberBlock,
    si: Callable[[str], mpmath.mpf],
) -> Number:
    """The variant's value of a number that ends its line: the side before it, at the
    variant's values; as written when nothing gives the side a value (it fails as in the
    original)."""
    found = recipe(exam, registry, block)
    if found is None or found.missing:
        return block.number
    points = {s: sp.Float(si(b), _DIGITS) for s, b in found.bound}
    points.update({s: sp.Float(to_point(q.si), _DIGITS) for s, q in found.written})
    result = sp.N(found.expression.xreplace(points), _DIGITS)
    if not result.is_real or not result.is_finite:
        raise Redraw(f"{block.ref}'s {block.quoted} is undefined for the drawn values")
    rounded = block.number.round_like(
        mpmath.mpf(result) / mpmath.mpf(sp.N(block.unit.factor, _DIGITS))
    )
    new = _same_sign(block, Number(rounded))
    fixed = {s: q.number.interval() * to_interval(q.unit.factor) for s, q in found.written}
    return _decided(values, block, found.expression, found.bound, new, block.unit, fixed)


def recompute(exam: Exam, registry: Registry, inputs: dict[str, NewInput]) -> dict[str, Number]:
    """The variant's value of every quoted number, by id; :class:`Redraw` when the drawn
    inputs do not fit."""
    with mpmath.workdps(_DIGITS):
        return _recompute(exam, registry, inputs)


def _recompute(exam: Exam, registry: Registry, inputs: dict[str, NewInput]) -> dict[str, Number]:
    value = {i.name: (inputs[i.name].number if i.name in inputs else i.number) for i in exam.inputs}
    unit = {i.name: i.unit for i in exam.inputs}
    written: dict[str, Number] = {}
    units: dict[str, Unit] = {}
    values = _Written(exam, inputs, written)

    def si(bound: str) -> mpmath.mpf:
        if bound.startswith("@"):
            id = bound[1:]
            return si_value(written[id], values.units.get(id, units[id]))
        if bound in value:
            return si_value(value[bound], unit[bound])
        return literal_si(bound)

    for block in of_kind(exam.blocks, NumberBlock):
        units[block.id] = block.unit
        if block.formula is not None:
            formula = registry.formulas[block.formula]
            by_name = {str(s): s for s in formula.arguments}
            points = {by_name[n]: si(b) for n, b in block.arguments}
            try:
                result = evaluate(block, formula, points, "the drawn inputs")
            except SolveError as error:
                raise Redraw(str(error)) from None
            _admitted(values, registry, block, formula)
            shown = block.unit if block.unit.text else parse_unit(formula.unit)
            rounded = block.number.round_like(result / mpmath.mpf(sp.N(shown.factor, _DIGITS)))
            new = _same_sign(block, Number(rounded))
            bound = [(by_name[n], b) for n, b in block.arguments]
            written[block.id] = _decided(values, block, formula.expression, bound, new, shown)
        elif block.input is not None:
            exact = value[block.input].rational() * unit[block.input].factor / block.unit.factor
            text = exact_text(exact, block.number.decimals) if exact.is_Rational else None
            if text is None:
                raise DocumentError(
                    exam.path,
                    block.location.line,
                    f"{block.quoted} quotes {block.input} in {block.unit.text}, where its new "
                    "value is no decimal number: quote it in the input's unit",
                )
            written[block.id] = Number(text)
        elif block.ends is not None:
            written[block.id] = _ending(values, exam, registry, block, si)
        elif block.same_as is not None:
            written[block.id] = written[block.same_as]
            if block.same_as in values.units:  # a rescaled number's repeat: its unit too
                values.units[block.id] = values.units[block.same_as]
        else:
            written[block.id] = block.number
    return written


def _admitted(values: _Written, registry: Registry, block: NumberBlock, formula: Formula) -> None:
    """Redraw when the variant's values, as it writes them, contradict what the formula's
    derivation assumes of them: the checker would refuse the number
    (:mod:`..checks.admissible`)."""
    by_name = {str(s): s for s in formula.arguments}
    bound = [(by_name[n], value_of(values, b)) for n, b in block.arguments]
    positive = registry.derivations[formula.derivation].positive
    found = contradictions(bound, positive)
    if found:
        said = "; ".join(c.plain for c in found)
        raise Redraw(
            f"{block.ref}'s {block.quoted} would rest on values its derivation does not "
            f"admit ({said})"
        )


def _same_sign(block: NumberBlock, new: Number) -> Number:
    """A variant keeps every written sign, and a number that rounds to 0 says nothing."""
    old = block.number.value
    if new.value == 0 and old != 0:
        raise Redraw(f"{block.ref}'s {block.quoted} would round to {new.text}")
    if (new.value < 0) != (old < 0) and new.value != 0:
        raise Redraw(f"{block.ref}'s {block.quoted} would change its sign ({new.text})")
    return new
