"""A number that ends a line, with nothing but the line to say how it is checked: it is
recomputed from the side before it, as :mod:`..document.recipes` says (what each symbol
of the side stands for), and judged as every quoted number is: the side's range over
the values must meet the interval of the number's last digit (:func:`.judgement.judged`).
A symbol with no value leaves nothing to compute with: the number fails, and the verdict
says what would give the symbol one.
"""

from __future__ import annotations

from typing import Any

from ..derive.timelimit import within
from ..document.model import NumberBlock
from ..document.recipes import recipe
from ..errors import CheckTimeout, NumberError, ReadingError
from ..latex.text import Math, Text, sentence, text
from ..quantities.evaluate import evaluate_interval, evaluate_point, to_interval, to_point
from . import number_wording, wording
from .bindings import value_of
from .context import Checker
from .judgement import described, judged
from .verdict import Check, Status

__all__ = ("check_ending",)


def check_ending(checker: Checker, block: NumberBlock, common: dict[str, Any]) -> Check:
    """The verdict of ``block``, the number that ends the line ``block.ends``."""
    try:
        exam, registry = checker.exam, checker.registry
        found = within(checker.limit, lambda: recipe(exam, registry, block))
    except (ReadingError, CheckTimeout) as error:
        return _failed(common, wording.unreadable(error))
    if found is None:
        return _failed(common, "the line it ends cannot be read as written: see its check")
    shown = Math(found.shown)
    if found.missing:
        names = number_wording.listed([(Math(checker.notation.name(s)),) for s in found.missing])
        them = "them" if len(found.missing) > 1 else "it"
        return _failed(
            common,
            sentence(
                "it is to be recomputed from ", shown, ", but nothing gives ", names,
                f" a value before it: no input of the same name, no number quoted for {them} above",
            ),
        )  # fmt: skip
    try:  # noted as read: a cached verdict is reused while these are unchanged
        arguments = [(s, value_of(checker, b)) for s, b in found.bound]
    except (ValueError, NumberError) as error:
        return _failed(common, str(error))
    ranges = {s: v.interval for s, v in arguments}
    points = {s: v.point for s, v in arguments}
    for symbol, quantity in found.written:
        ranges[symbol] = quantity.number.interval() * to_interval(quantity.unit.factor)
        points[symbol] = to_point(quantity.si)
    try:
        computed_range = within(checker.limit, lambda: evaluate_interval(found.expression, ranges))
        computed = within(checker.limit, lambda: evaluate_point(found.expression, points))
    except (ValueError, ZeroDivisionError, TypeError, NumberError, CheckTimeout) as error:
        return _failed(common, f"it cannot be recomputed from the side before it: {error}")
    used, records = described(checker, arguments, found.repeats)
    common.update(inputs=records)
    in_quoted_unit = computed / to_point(block.unit.factor)
    said = text("recomputed from the side before it, ", shown)
    if used:
        said = text(said, " with ", number_wording.listed(used))
    result = Math(number_wording.value_tex(in_quoted_unit, block.unit.text))
    return judged(block, computed, computed_range, sentence(said, ": ", result), common)


def _failed(common: dict[str, Any], said: str | Text) -> Check:
    return Check(status=Status.FAILED, detail=sentence(said), **common)
