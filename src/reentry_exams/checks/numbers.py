"""Quoted numbers: the interval of the last written digit against the range of the recomputation.

A quoted number is verified when the interval of its last digit meets the range
of the recomputation over the intervals of the rounded values it was computed
from. There is no tolerance of any other kind.
"""

from __future__ import annotations

from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

from ..derive.library import Formula
from ..derive.timelimit import within
from ..document.model import NumberBlock
from ..errors import CheckTimeout, NumberError
from ..latex.difference import Change, same_changes
from ..quantities.evaluate import evaluate_interval, evaluate_point, to_interval, to_point
from ..quantities.numbers import Number, meets
from ..quantities.units import Unit, parse_unit, same_dimension
from . import admissible, number_wording, wording
from .bindings import Value, value_of
from .context import Checker
from .diagnosis import assumed_value, unit_slip
from .precision import Undecided, undecided
from .verdict import Check, Status

__all__ = ("check_number", "number_verdict")


def _float(value: object) -> float:
    return float(mpmath.mpf(value))


def _range(value: iv.mpf) -> tuple[float, float]:
    return (_float(value.a), _float(value.b))


def _environment(
    checker: Checker, block: NumberBlock, formula: Formula
) -> list[tuple[sp.Symbol, Value]]:
    """Each argument of the formula with the value the document binds it to."""
    by_name = {str(s): s for s in formula.arguments}
    return [(by_name[name], value_of(checker, bound)) for name, bound in block.arguments]


def _used(
    checker: Checker, arguments: list[tuple[sp.Symbol, Value]]
) -> tuple[list[wording.Text], tuple[dict[str, str], ...]]:
    """How the verdict names each value, and the machine-readable record of each."""
    shown: list[wording.Text] = []
    records: list[dict[str, str]] = []
    for symbol, value in arguments:
        name = checker.notation.name(symbol)
        shown.append(number_wording.used(name, value))
        records.append(
            {"symbol": name, "value": value.number, "unit": value.unit or "1",
             "kind": value.kind, "source_ref": value.source}
        )  # fmt: skip
    return shown, tuple(records)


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
        claimed=_float(block.number.rational()),
        claimed_text=block.number.text,
        claimed_interval=_range(block.number.interval()),
        unit=block.unit.text or "1",
    )
    if block.unchecked is not None:
        return Check(status=Status.UNCHECKED, detail=wording.unchecked(block.unchecked), **common)
    if block.input is not None:
        return _check_input(checker, block, common)
    if block.same_as is not None:
        return _check_repeat(checker, block, common)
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
    used, records = _used(checker, arguments)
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
    scale = to_interval(block.unit.factor)
    agrees = meets(block.number.interval() * scale, computed_range)
    in_quoted_unit = computed / to_point(block.unit.factor)
    corrected = block.number.round_like(in_quoted_unit)
    shown = _float(in_quoted_unit)
    detail = number_wording.recomputed(
        checker.notation, formula, used, in_quoted_unit, block.unit.text
    )
    extra: dict[str, Any] = dict(computed=shown, computed_range=_range(computed_range / scale))
    finer = undecided(block, *extra["computed_range"]) if agrees else None
    if finer is not None:
        return _undecided(block, finer, detail, common, extra)
    if agrees and block.erratum is None:
        return Check(status=Status.VERIFIED, detail=detail, **common, **extra)
    if agrees:
        return Check(
            status=Status.FAILED,
            detail=number_wording.erratum_but_verifies(detail),
            **common,
            **extra,
        )
    slip = unit_slip(block, formula, computed_range)
    if slip is not None:
        return _unit_slip(block, slip, detail, common, extra)
    extra["corrected"] = corrected
    said = number_wording.disagrees(
        block.erratum,
        block,
        corrected,
        number_wording.how_far(_float(block.number.rational()), shown),
        detail,
        assumed_value(checker, block, formula, arguments),
    )
    return _finding(block, f"{block.number.text} → {corrected}", said, common, extra)


def _finding(
    block: NumberBlock,
    found: str,
    said: wording.Text,
    common: dict[str, Any],
    extra: dict[str, Any],
) -> Check:
    """A number wrong in the way ``said`` names, whose fix is the changes ``found``: an
    erratum when the document records one naming them, stale when it names others, failed
    when it records none."""
    extra["changes"] = found
    if block.erratum and not _names(block.changes, found):
        detail = number_wording.number_stale(block.changes, found)
        return Check(status=Status.FAILED, detail=detail, **common, **extra)
    status = Status.ERRATUM if block.erratum else Status.FAILED
    return Check(status=status, detail=said, **common, **extra)


def _unit_slip(
    block: NumberBlock,
    right: Unit,
    detail: wording.Text,
    common: dict[str, Any],
    extra: dict[str, Any],
) -> Check:
    """A number whose digits the recomputation gives in another unit: the unit is wrong."""
    found = f"{block.number.text} {block.unit.text} → {block.number.text} {right.text}"
    extra.update(corrected=block.number.text, corrected_unit=right.text)
    said = number_wording.unit_slip(block.erratum, block, right, detail)
    return _finding(block, found, said, common, extra)


def _undecided(
    block: NumberBlock,
    finer: Undecided,
    detail: wording.Text,
    common: dict[str, Any],
    extra: dict[str, Any],
) -> Check:
    """A number that meets its recomputation but claims digits the inputs cannot decide: a
    finding, an erratum when the document records one naming the shorter form."""
    extra.update(corrected=finer.number, corrected_unit=finer.unit)
    said = number_wording.undecided(block.erratum, block, finer, detail)
    return _finding(block, f"{block.number.text} → {finer.suggestion}", said, common, extra)


def _names(declared: str | None, found: str) -> bool:
    """Whether a number erratum's ``:changes:`` are the ones found (spaces and ``->`` aside)."""
    if declared is None:
        return False
    old, _, new = found.partition(" → ")
    return same_changes(declared, (Change(old, new),))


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
        computed=_float(shown),
        computed_range=(_float(shown), _float(shown)),
        detail=number_wording.rounding(rounds, shown, block, status is Status.VERIFIED, slip),
        corrected=None if status is Status.VERIFIED else block.number.round_like(shown),
        **common,
    )
