"""Quoted numbers: the interval of the last written digit against the range of the recomputation.

A quoted number is verified when the interval of its last digit meets the range
of the recomputation over the intervals of the rounded values it was computed
from. There is no tolerance of any other kind.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..derive.library import Formula
from ..derive.timelimit import within
from ..document.model import NumberBlock
from ..errors import CheckTimeout, NumberError
from ..quantities.evaluate import evaluate_interval, evaluate_point, to_interval, to_point
from ..quantities.numbers import Number, meets
from ..quantities.units import Unit, parse_unit, same_dimension
from . import admissible, number_wording, wording
from .bindings import Value, value_of
from .context import Checker
from .diagnosis import assumed_value, unit_slip
from .ending import check_ending
from .judgement import as_float, described, judged, span
from .verdict import Check, Status

__all__ = ("check_number", "number_verdict")


def _environment(
    checker: Checker, block: NumberBlock, formula: Formula
) -> list[tuple[sp.Symbol, Value]]:
    """Each argument of the formula with the value the document binds it to."""
    by_name = {str(s): s for s in formula.arguments}
    return [(by_name[name], value_of(checker, bound)) for name, bound in block.arguments]


def number_verdict(checker: Checker, id: str) -> Check:
    """The verdict of quoted number ``id``, computed the first time it is asked for."""
    if id not in checker.numbers:
        block = checker.number(id)
        if block is None:
            raise KeyError(id)
        checker.numbers[id] = check_number(checker, block)
    return checker.numbers[id]


def check_number(checker: Checker, block: NumberBlock) -> Check:
    common: dict[str, Any] = dict(
        id=f"answer-{block.id}",
        kind="answer",
        ref=block.ref,
        where=block.location.where(checker.root),
        block=block.anchor,
        claimed=as_float(block.number.rational()),
        claimed_text=block.number.text,
        claimed_interval=span(block.number.interval()),
        unit=block.unit.text or "1",
    )
    if block.unchecked is not None:
        return Check(status=Status.UNCHECKED, detail=wording.unchecked(block.unchecked), **common)
    if block.input is not None:
        return _check_input(checker, block, common)
    if block.same_as is not None:
        return _check_repeat(checker, block, common)
    if block.ends is not None:
        return check_ending(checker, block, common)
    return _check_formula(checker, block, common)


def _check_input(checker: Checker, block: NumberBlock, common: dict[str, Any]) -> Check:
    inp = checker.input(block.input or "")
    if inp is None:
        raise KeyError(block.input)
    if not same_dimension(inp.unit.dimension, block.unit.dimension):
        return Check(
            status=Status.FAILED, detail=number_wording.input_differs(inp, block), **common
        )
    if inp.kind == "rounded" and inp.rounds is not None:
        return _check_rounding(block, inp.rounds, inp.unit, common)
    same = inp.number.rational() * inp.unit.factor == block.number.rational() * block.unit.factor
    if not same:
        return Check(
            status=Status.FAILED, detail=number_wording.input_differs(inp, block), **common
        )
    return Check(status=Status.INPUT, detail=number_wording.input_provenance(inp), **common)


def _check_repeat(checker: Checker, block: NumberBlock, common: dict[str, Any]) -> Check:
    earlier = checker.number(block.same_as or "")
    if earlier is None:
        raise KeyError(block.same_as)
    same = (
        earlier.number.text.lstrip("+") == block.number.text.lstrip("+")
        and same_dimension(earlier.unit.dimension, block.unit.dimension)
        and earlier.unit.factor == block.unit.factor
    )
    if not same:
        return Check(status=Status.FAILED, detail=number_wording.repeat_differs(earlier), **common)
    # A repeat is as right or as wrong as what it repeats: it takes that verdict whole.
    repeated = number_verdict(checker, earlier.id)
    return Check(
        status=repeated.status,
        corrected=repeated.corrected,
        corrected_unit=repeated.corrected_unit,
        computed=repeated.computed,
        computed_range=repeated.computed_range,
        detail=number_wording.repeats(earlier, repeated.status, repeated.corrected_text),
        **common,
    )


def _check_formula(checker: Checker, block: NumberBlock, common: dict[str, Any]) -> Check:
    formula = checker.registry.formulas[block.formula or ""]
    try:
        arguments = _environment(checker, block, formula)
    except (ValueError, NumberError) as error:
        return Check(status=Status.FAILED, detail=(str(error),), **common)
    used, records = described(checker, arguments)
    common.update(
        formula=block.formula, step=formula.source, derivation=formula.derivation, inputs=records
    )
    refused = admissible.refused(checker, block.formula or "", arguments)
    if refused:  # a recomputation outside the derivation's domain proves nothing
        return Check(status=Status.FAILED, detail=number_wording.not_admitted(refused), **common)
    try:
        ranges = {symbol: value.interval for symbol, value in arguments}
        points = {symbol: value.point for symbol, value in arguments}
        computed_range = within(
            checker.limit, lambda: evaluate_interval(formula.expression, ranges)
        )
        computed = within(checker.limit, lambda: evaluate_point(formula.expression, points))
    except (ValueError, ZeroDivisionError, NumberError, CheckTimeout) as error:
        return Check(status=Status.FAILED, detail=(str(error),), **common)
    unit = parse_unit(formula.unit)
    if not same_dimension(unit.dimension, block.unit.dimension):
        return Check(
            status=Status.FAILED, detail=number_wording.formula_gives(formula, block.unit), **common
        )
    in_quoted_unit = computed / to_point(block.unit.factor)
    detail = number_wording.recomputed(
        checker.notation, formula, used, in_quoted_unit, block.unit.text
    )
    return judged(
        block,
        computed,
        computed_range,
        detail,
        common,
        lambda: unit_slip(block, formula, computed_range),
        lambda: assumed_value(checker, block, formula, arguments),
    )


def _check_rounding(
    block: NumberBlock, rounds: tuple[Number, Unit], own: Unit, common: dict[str, Any]
) -> Check:
    """A quotation of a rounded input (``own``: its unit): it must round the exact value."""
    exact_number, exact_unit = rounds
    exact = exact_number.rational() * exact_unit.factor
    quoted = block.number.interval() * to_interval(block.unit.factor)
    status = Status.VERIFIED if meets(quoted, to_interval(exact)) else Status.FAILED
    shown = to_point(exact / block.unit.factor)
    in_own = block.number.interval() * to_interval(own.factor)
    slip = own if status is Status.FAILED and meets(in_own, to_interval(exact)) else None
    return Check(
        status=status,
        computed=as_float(shown),
        computed_range=(as_float(shown), as_float(shown)),
        detail=number_wording.rounding(rounds, shown, block, status is Status.VERIFIED, slip),
        corrected=None if status is Status.VERIFIED else block.number.round_like(shown),
        **common,
    )
