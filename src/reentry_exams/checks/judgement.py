"""A quoted number against its recomputation: the interval of its last written digit
against the range of the recomputation over the intervals of what it was computed from.

There is no tolerance of any other kind. Shared by every way a number is recomputed: a
formula of the derivations (:mod:`.numbers`) or the side before it in its line
(:mod:`.ending`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

from ..document.model import NumberBlock
from ..errors import NumberError
from ..latex.difference import Change, same_changes
from ..quantities.evaluate import to_interval, to_point
from ..quantities.numbers import meets
from ..quantities.units import Unit
from . import number_wording, wording
from .bindings import Value
from .context import Checker
from .precision import Undecided, undecided
from .verdict import Check, Status

__all__ = ("as_float", "described", "judged", "span")


def as_float(value: object) -> float:
    return float(mpmath.mpf(value))


def span(value: iv.mpf) -> tuple[float, float]:
    return (as_float(value.a), as_float(value.b))


def described(
    checker: Checker,
    arguments: list[tuple[sp.Symbol, Value]],
    unnamed: frozenset[sp.Symbol] = frozenset(),
) -> tuple[list[wording.Text], tuple[dict[str, str], ...]]:
    """How the verdict names each value, and the machine-readable record of each; a value
    ``unnamed`` is a number the line writes, named by its digits alone."""
    shown: list[wording.Text] = []
    records: list[dict[str, str]] = []
    for symbol, value in arguments:
        name = "" if symbol in unnamed else checker.notation.name(symbol)
        shown.append(number_wording.used(name, value))
        records.append(
            {"symbol": name, "value": value.number, "unit": value.unit or "1",
             "kind": value.kind, "source_ref": value.source}
        )  # fmt: skip
    return shown, tuple(records)


def judged(
    block: NumberBlock,
    computed: mpmath.mpf,
    computed_range: iv.mpf,
    detail: wording.Text,
    common: dict[str, Any],
    slip: Callable[[], Unit | None] = lambda: None,
    assumed: Callable[[], wording.Text] = lambda: (),
) -> Check:
    """The verdict of ``block`` against its recomputation (SI, ``computed`` at the written
    values, ``computed_range`` over their intervals), said with ``detail``: what the
    recomputation is. ``slip`` is the unit its digits are right in, if any; ``assumed`` the
    assumed constant's value the document agrees with, if that is all that stands between."""
    scale = to_interval(block.unit.factor)
    agrees = meets(block.number.interval() * scale, computed_range)
    in_quoted_unit = computed / to_point(block.unit.factor)
    try:
        corrected = block.number.round_like(in_quoted_unit)
    except NumberError as error:  # no quotable value: 10^(10^35), say, from a tiny input
        said = number_wording.unquotable(error, detail)
        return Check(status=Status.FAILED, detail=said, **common)
    shown = as_float(in_quoted_unit)
    extra: dict[str, Any] = dict(computed=shown, computed_range=span(computed_range / scale))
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
    right = slip()
    if right is not None:
        return _unit_slip(block, right, detail, common, extra)
    extra["corrected"] = corrected
    said = number_wording.disagrees(
        block.erratum,
        block,
        corrected,
        number_wording.how_far(as_float(block.number.rational()), shown),
        detail,
        assumed(),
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
