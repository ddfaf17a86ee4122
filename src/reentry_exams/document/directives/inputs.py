"""``{inputs}``: the values checks start from, rows ``name | value unit | kind | provenance``;
``:range-NAME:`` options say where a variant draws them (:mod:`..ranges`)."""

from __future__ import annotations

import re

from ...quantities.units import same_dimension
from ..context import Context
from ..converters import note, quantity, text
from ..exam import Input
from ..options import Directive, Spec
from ..ranges import read_ranges

_ROUNDED = re.compile(r"rounded\((?P<of>.+)\)")


def read(directive: Directive, context: Context) -> None:
    shape = "an input row is: name | value unit | kind | provenance"
    for (name, value, kind, provenance), row in context.rows(directive.body, shape):
        try:
            number, unit = quantity(value)
            rounds = None
            if match := _ROUNDED.fullmatch(kind):
                rounds, kind = quantity(match["of"]), "rounded"
        except ValueError as error:
            raise context.error(row, str(error)) from None
        if kind not in ("exact", "rounded", "assumed"):
            raise context.error(
                row, f"input kind {kind!r}: expected exact, rounded(<value unit>) or assumed"
            )
        if not provenance:
            raise context.error(row, f"input {name!r} needs its provenance")
        try:
            provenance = note(provenance)
        except ValueError as error:
            raise context.error(row, f"the provenance of input {name!r}: {error}") from None
        if any(earlier.name == name for earlier in context.inputs):
            raise context.error(row, f"input {name!r} is declared twice")
        if rounds is not None and not same_dimension(rounds[1].dimension, unit.dimension):
            raise context.error(
                row, f"input {name!r} is in {unit.text} but rounds {rounds[1].text}: another kind"
            )
        context.inputs.append(Input(name, number, unit, kind, rounds, provenance, context.at(row)))
    ranges = [
        (match[1], option.text, option.line) for match, option in directive.matching(r"range-(.+)")
    ]
    if ranges:
        context.inputs[:] = read_ranges(ranges, context.inputs, context.error)


SPEC = Spec("inputs", read, patterns={r"range-[\w.-]+": text})
