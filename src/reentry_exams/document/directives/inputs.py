"""``{inputs}``: the values checks start from, rows ``name | value unit | kind | provenance``;
``:range-NAME:`` options say where a variant draws them (:mod:`..ranges`).

A number that a provenance quotes (``$V_E = 0.8 V_c$``) is the row's own value, or the
value it rounds, sign aside (a range it was drawn from is no value): nothing else checks
it.

An input's name is an identifier (``V_E``, ``gamma_E_rad``): it is a field's name on the page,
a key of the calculators' data and a name on the command line (``solve --set``)."""

from __future__ import annotations

import re
from decimal import Decimal

from ...quantities.units import same_dimension
from ..context import Context
from ..converters import excerpt, note, quantity, text
from ..exam import Input
from ..options import Directive, Spec
from ..quoted import LABEL
from ..ranges import read_ranges

#: An input's name: letters, digits and ``_``, not starting with a digit.
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_ROUNDED = re.compile(r"rounded\((?P<of>.+)\)")
#: A range a variant drew the value from (``drawn from 4000..8000 km``): not one value.
_RANGE = re.compile(r"[+-]?\d+(?:\.\d+)?\.\.[+-]?\d+(?:\.\d+)?")
#: A number a provenance quotes: not a digit of a name (``AE4870B``, ``WGS-84``).
_QUOTED = re.compile(r"(?<![\w.\\])(?<![A-Za-z]-)\d+(?:\.\d+)?")


def _foreign_number(provenance: str, values: tuple[Decimal, ...]) -> str | None:
    """The first number of two or more digits in ``provenance`` that is none of
    ``values`` (sign aside), or None."""
    for found in _QUOTED.finditer(_RANGE.sub(" ", LABEL.sub(" ", provenance))):
        if len(found[0]) > 1 and Decimal(found[0]) not in values:
            return found[0]
    return None


def read(directive: Directive, context: Context) -> None:
    shape = "an input row is: name | value unit | kind | provenance"
    for (name, value, kind, provenance), row in context.rows(directive.body, shape):
        if not _NAME.fullmatch(name):
            raise context.error(
                row,
                f"input name {excerpt(name)!r}: use letters, digits and _, starting with a "
                "letter or _ (V_E, gamma_E_rad)",
            )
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
        own = tuple(abs(n.value) for n in (number, *(rounds[:1] if rounds else ())))
        if (foreign := _foreign_number(provenance, own)) is not None:
            raise context.error(
                row,
                f"the provenance of input {name!r} quotes {foreign}, but the row's value is "
                f"{number.text}: a provenance quotes the row's own value",
            )
        context.inputs.append(Input(name, number, unit, kind, rounds, provenance, context.at(row)))
    ranges = [
        (match[1], option.text, option.line) for match, option in directive.matching(r"range-(.+)")
    ]
    if ranges:
        context.inputs[:] = read_ranges(ranges, context.inputs, context.error)


SPEC = Spec("inputs", read, patterns={r"range-[\w.-]+": text})
