"""Why a quoted number disagrees with its recomputation, when the disagreement has a simple
cause worth naming: the value of an assumed constant another table gives, or a unit slip
(the digits are right in another unit of the same dimension: ``6157 km/s`` where the
recomputation gives 6157 m/s). A number that agrees needs no diagnosis.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

from ..derive.library import Formula
from ..derive.timelimit import within
from ..document.model import NumberBlock
from ..errors import CheckTimeout, NumberError
from ..quantities.evaluate import evaluate_point, to_interval, to_point
from ..quantities.numbers import meets
from ..quantities.units import Unit, parse_unit
from . import number_wording, wording
from .bindings import Value
from .context import Checker

__all__ = ("assumed_value", "unit_slip")

#: The prefixes a unit slip may be off by: a thousand, a million, a billion, either way.
_SLIPS = (10**3, 10**6, 10**9)


def assumed_value(
    checker: Checker,
    block: NumberBlock,
    formula: Formula,
    arguments: list[tuple[sp.Symbol, Value]],
) -> wording.Text:
    """When the number is off only through an assumed constant: the value of that constant it
    agrees with (within 1 %), for example the Earth's radius another table gives."""
    points = {symbol: value.point for symbol, value in arguments}
    target = to_point(block.number.rational() * block.unit.factor)
    for symbol, value in arguments:
        if value.kind != "assumed" or not value.point:
            continue

        def residual(x: mpmath.mpf, symbol: Any = symbol) -> mpmath.mpf:
            return evaluate_point(formula.expression, {**points, symbol: x}) - target

        try:
            found = within(checker.limit, partial(mpmath.findroot, residual, value.point))
        except (ValueError, ZeroDivisionError, NumberError, CheckTimeout, TypeError):
            continue
        if abs(found - value.point) > abs(value.point) / 100:
            continue
        factor = to_point(parse_unit(value.unit or "1").factor)
        digits = len(value.number.replace("-", "").replace(".", "").lstrip("0")) or 1
        shown_found = wording.quantity_tex(
            mpmath.nstr(found / factor, max(digits - 2, 3)), value.unit
        )
        shown_assumed = wording.quantity_tex(value.number, value.unit)
        return number_wording.agrees_with(checker.notation, symbol, shown_found, shown_assumed)
    return ()


def unit_slip(block: NumberBlock, formula: Formula, computed: iv.mpf) -> Unit | None:
    """The unit the quoted digits are right in, when it is not the quoted one: the
    formula's own unit, or the quoted one scaled by a power of a thousand; None when the
    digits are wrong in all of them."""
    if block.number.value == 0:  # a zero meets every unit's zero: no slip to name
        return None
    written = block.number.interval()
    candidates = [parse_unit(formula.unit)] if formula.unit else []
    for factor in _SLIPS:
        for scale in (sp.Integer(factor), sp.Rational(1, factor)):
            candidates.append(Unit("", block.unit.factor * scale, block.unit.dimension))
    for unit in candidates:
        if unit.factor != block.unit.factor and meets(written * to_interval(unit.factor), computed):
            named = unit if unit.text else _named(unit, formula)
            if named is not None:
                return named
    return None


def _named(unit: Unit, formula: Formula) -> Unit | None:
    """A scaled unit with a name, when the formula's unit, prefixed, is one (``km/s``);
    None when it has none (a slip to a unit nobody writes is no diagnosis)."""
    base = parse_unit(formula.unit) if formula.unit else None
    for prefix in ("k", "M", "G", "m", "µ", "n", ""):
        try:
            found = parse_unit(f"{prefix}{base.text}") if base is not None else None
        except ValueError:
            continue
        if found is not None and found.factor == unit.factor:
            return found
    return None
