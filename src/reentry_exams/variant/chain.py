"""The variant's numbers: each recomputed, in document order, at the digits it was quoted at.

A formula number is computed as the checker computes it: from its ``:with:`` values as the
variant writes them (inputs and earlier numbers as written, not at full precision), then
written with as many decimals as the original. Its interval then holds the recomputation,
and the arithmetic a student redoes from the written numbers agrees with it. A quotation of
an input writes the input's new value exactly; a repeat writes what it repeats; an
unchecked number stays as written (the variant notes it).
"""

from __future__ import annotations

import mpmath
import sympy as sp

from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import NumberBlock, of_kind
from ..errors import DocumentError
from ..quantities.numbers import Number
from ..quantities.units import Unit, parse_unit
from ..solve import SolveError, evaluate, literal_si, si_value
from .draw import NewInput, exact_text

__all__ = ("Redraw", "recompute")

_DIGITS = 30


class Redraw(Exception):
    """The drawn values leave a number undefined, or change its sign or make it zero."""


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

    def si(bound: str) -> mpmath.mpf:
        if bound.startswith("@"):
            return si_value(written[bound[1:]], units[bound[1:]])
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
            shown = block.unit if block.unit.text else parse_unit(formula.unit)
            rounded = block.number.round_like(result / mpmath.mpf(sp.N(shown.factor, _DIGITS)))
            written[block.id] = _same_sign(block, Number(rounded))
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
        elif block.same_as is not None:
            written[block.id] = written[block.same_as]
        else:
            written[block.id] = block.number
    return written


def _same_sign(block: NumberBlock, new: Number) -> Number:
    """A variant keeps every written sign, and a number that rounds to 0 says nothing."""
    old = block.number.value
    if new.value == 0 and old != 0:
        raise Redraw(f"{block.ref}'s {block.quoted} would round to {new.text}")
    if (new.value < 0) != (old < 0) and new.value != 0:
        raise Redraw(f"{block.ref}'s {block.quoted} would change its sign ({new.text})")
    return new
