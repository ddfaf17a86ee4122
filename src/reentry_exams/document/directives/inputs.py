"""``{inputs}``: the values checks start from, rows ``name | value unit | kind | provenance``."""

from __future__ import annotations

import re

from ..context import Context
from ..converters import quantity
from ..exam import Input
from ..options import Directive, Spec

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
        context.inputs.append(Input(name, number, unit, kind, rounds, provenance, context.at(row)))


SPEC = Spec("inputs", read)
