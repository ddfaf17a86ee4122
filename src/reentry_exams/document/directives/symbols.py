"""``{symbols}``: the nomenclature, rows ``latex | name | unit | depends | meaning``."""

from __future__ import annotations

from ...errors import UnitError
from ...latex.symbols import SymbolEntry, forbidden
from ...quantities.units import parse_unit
from ..context import Context
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    vocabulary = context.registry.vocabulary
    shape = "a symbol row is: latex | name | unit | depends | meaning"
    for (latex, name, unit, depends, meaning), row in context.rows(directive.body, shape):
        if forbidden(latex):
            raise context.error(row, f"{latex!r} is a parser artefact and cannot be declared")
        if name not in vocabulary:
            raise context.error(
                row, f"unknown symbol name {name!r} (not in derivations/symbols.py)"
            )
        if not unit:
            raise context.error(row, f"symbol {latex!r} has no unit (write 1 for a pure number)")
        try:
            parsed = parse_unit(unit)
        except UnitError as error:
            raise context.error(row, str(error)) from None
        vary = () if depends in ("-", "") else tuple(d.strip() for d in depends.split(","))
        if any(e.latex == latex for e in context.symbols):
            raise context.error(row, f"symbol {latex!r} is declared twice")
        context.symbols.append(SymbolEntry(latex, vocabulary[name], meaning, parsed, vary, row))


SPEC = Spec("symbols", read)
