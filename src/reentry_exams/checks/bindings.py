"""What a ``:with:`` value stands for: an input, an earlier quoted number, or a literal.

Each resolves to its interval (the rounding it carries), its point (the value as
written) and what it is (kind, source, digits and unit), from which a verdict names it.
The reader has already checked that every name resolves.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Protocol

import mpmath
from mpmath import iv

from ..document.exam import Exam, Input
from ..document.model import NumberBlock
from ..quantities.evaluate import to_interval, to_point
from ..quantities.numbers import Number
from ..quantities.units import parse_unit

__all__ = ("Value", "plot_values", "value_of")

_LITERAL = re.compile(r"^(?P<n>[+-]?\d+(?:\.\d+)?)\s*(?P<u>.*)$")


@dataclass(frozen=True)
class Value:
    interval: iv.mpf
    point: mpmath.mpf
    kind: str
    """``quoted``, ``literal``, or the input's kind (``exact``, ``rounded``, ``assumed``)."""
    source: str
    """The quoted number's reference, the input's name, or the literal as written."""
    number: str
    unit: str
    """The value's digits and unit as written (``""`` for a pure number)."""


class Values(Protocol):
    """Where the values of an exam are looked up: the exam itself, or a checker that notes
    what it reads."""

    def input(self, name: str) -> Input | None: ...

    def number(self, id: str) -> NumberBlock | None: ...


def value_of(exam: Values, bound: str) -> Value:
    """The :class:`Value` of a ``:with:`` value: ``@id``, an input's name or a literal.

    The point is the value as written (a rounded input or a quoted number as the document has
    it); the interval covers its rounding.
    """
    if bound.startswith("@"):
        block = exam.number(bound[1:])
        if block is None:
            raise KeyError(bound)
        si = block.unit.factor
        return Value(
            block.number.interval() * to_interval(si),
            to_point(block.number.rational() * si),
            "quoted",
            block.ref,
            block.number.text,
            block.unit.text,
        )
    inp = exam.input(bound)
    if inp is not None:
        si = inp.unit.factor
        exact = to_point(inp.number.rational() * si)
        interval = (
            inp.number.interval() * to_interval(si)
            if inp.kind == "rounded"
            else to_interval(inp.number.rational() * si)
        )
        return Value(interval, exact, inp.kind, inp.name, inp.number.text, inp.unit.text)
    match = _LITERAL.match(bound)
    if match is None:
        raise KeyError(bound)
    unit = parse_unit(match["u"] or "1")
    value = Number(match["n"]).rational() * unit.factor
    return Value(to_interval(value), to_point(value), "literal", bound, match["n"], match["u"])


def plot_values(exam: Exam, arguments: tuple[tuple[str, str], ...]) -> dict[str, float]:
    """A figure's ``:with:`` values as SI floats, the points the checks use."""
    return {name: float(value_of(exam, bound).point) for name, bound in arguments}
