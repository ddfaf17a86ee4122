"""``{symbols}``: the nomenclature, rows ``latex | name | unit | depends | meaning``.

A meaning is the row's own (no other symbol has it), and names no quantity its unit
cannot measure (:mod:`..meanings`)."""

from __future__ import annotations

from ...errors import UnitError
from ...latex.symbols import SymbolEntry, forbidden
from ...latex.tokens import canonical
from ...quantities.units import parse_unit
from ..context import Context
from ..meanings import named_dimension, same_meaning
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    vocabulary = context.registry.vocabulary
    shape = "a symbol row is: latex | name | unit | depends | meaning"
    for (latex, name, unit, depends, meaning), row in context.rows(directive.body, shape):
        if forbidden(latex):
            raise context.error(row, f"'{latex}' is a parser artefact and cannot be declared")
        if name not in vocabulary:
            raise context.error(
                row, f"unknown symbol name {name!r} (not in derivations/symbols.py)"
            )
        if not unit:
            raise context.error(row, f"symbol '{latex}' has no unit (write 1 for a pure number)")
        try:
            parsed = parse_unit(unit)
        except UnitError as error:
            raise context.error(row, str(error)) from None
        vary = () if depends in ("-", "") else tuple(d.strip() for d in depends.split(","))
        twice = next((e for e in context.symbols if canonical(e.latex) == canonical(latex)), None)
        if twice is not None:
            raise context.error(
                row, f"symbol '{latex}' is declared twice (as '{twice.latex}' at line {twice.line})"
            )
        _check_meaning(context, latex, meaning, parsed.text or "1", parsed.dimension, row)
        context.symbols.append(SymbolEntry(latex, vocabulary[name], meaning, parsed, vary, row))
    names = {str(e.symbol) for e in context.symbols}
    for entry in context.symbols:
        unknown = [d for d in entry.depends if d != "var" and d not in names]
        if unknown:
            raise context.error(
                entry.line,
                f"symbol '{entry.latex}' varies with {unknown[0]!r}, which is not declared "
                "(write - for a constant, var for an independent variable)",
            )


def _check_meaning(
    context: Context, latex: str, meaning: str, unit: str, dimension: object, row: int
) -> None:
    """Refuse a meaning that another symbol has, or that names a quantity of another
    dimension than the row's unit."""
    if not meaning.strip():
        return
    other = next(
        (e for e in context.symbols if same_meaning(e.meaning) == same_meaning(meaning)), None
    )
    if other is not None:
        raise context.error(
            row,
            f"symbol '{latex}' means '{meaning}', as '{other.latex}' does (line {other.line}): "
            "two symbols, one meaning",
        )
    named = named_dimension(meaning)
    if named is not None and named[1] != dimension:
        raise context.error(
            row,
            f"symbol '{latex}' has the unit {unit}, but its meaning, '{meaning}', names "
            f"{'an' if named[0][0] in 'aeiou' else 'a'} {named[0]}, which {unit} does not measure",
        )


SPEC = Spec("symbols", read)
