"""What a ``{number}`` directive says must agree with itself, before any check runs.

The unit a number is quoted in, the symbol it names and the values it is computed from
must be of the kinds the formula and the nomenclature declare: ``:symbol: V_{F,1}`` (a
velocity) cannot name the result of a formula in metres, ``gamma=0 m`` cannot stand for
an angle. An erratum belongs to a number that is computed, and its ``:changes:`` to an
erratum. Each is a malformed document, not a verdict: the document does not say what it
means.
"""

from __future__ import annotations

from ..errors import UnitError
from ..latex.tokens import canonical
from ..quantities.units import Unit, parse_unit, same_dimension
from .context import Context
from .converters import quantity
from .drawn_values import check_drawn_values
from .model import NumberBlock, of_kind

__all__ = ("check_dimensions",)


def _value_unit(context: Context, bound: str, line: int) -> Unit | None:
    """The unit of a ``:with:`` value: an earlier number's, an input's, or the literal's."""
    if bound.startswith("@"):
        earlier = next((b for b in of_kind(context.blocks, NumberBlock) if b.id == bound[1:]), None)
        return earlier.unit if earlier is not None else None
    found = next((i for i in context.inputs if i.name == bound), None)
    if found is not None:
        return found.unit
    try:
        return quantity(bound)[1]
    except (ValueError, UnitError) as error:
        raise context.error(
            line,
            f"{bound!r} is no input, no @number and no value: a value is a decimal number and "
            f"its unit, like 45.16 m^2/s ({error})",
        ) from None


def _check_arguments(context: Context, block: NumberBlock, line: int) -> None:
    names = [name for name, _ in block.arguments]
    twice = next((n for i, n in enumerate(names) if n in names[:i]), None)
    if twice is not None:
        raise context.error(line, f":with: gives {twice} twice")
    for name, bound in block.arguments:
        unit = _value_unit(context, bound, line)
        declared = next((e for e in context.symbols if str(e.symbol) == name), None)
        if unit is None or declared is None:
            continue
        if not same_dimension(unit.dimension, declared.unit.dimension):
            raise context.error(
                line,
                f"{name}={bound} is in {unit.text or '1'}, but {name} is declared in "
                f"{declared.unit.text or '1'}: another kind of quantity",
            )


def _check_result(context: Context, block: NumberBlock, line: int) -> None:
    formula = context.registry.formulas[block.formula or ""]
    named = block.symbol and next(
        (e for e in context.symbols if canonical(e.latex) == canonical(block.symbol or "")), None
    )
    if named and not same_dimension(named.unit.dimension, parse_unit(formula.unit).dimension):
        raise context.error(
            line,
            f":symbol: {block.symbol} is in {named.unit.text}, but {block.formula} gives "
            f"{formula.unit}: it cannot be its result",
        )


def _check_erratum(context: Context, block: NumberBlock, line: int) -> None:
    if block.changes is not None and block.erratum is None:
        raise context.error(line, ":changes: belongs to an :erratum:, and there is none")
    if block.erratum is not None and block.formula is None:
        raise context.error(
            line,
            ":erratum: on a number that is not computed: an erratum is found by a :formula:'s "
            "recomputation (an input or a repeat is right or wrong as its source is)",
        )


def check_dimensions(context: Context) -> None:
    """Each ``{number}``'s symbol, values and erratum, and each figure's values
    (:mod:`.drawn_values`), agree with what they stand for."""
    check_drawn_values(context)
    for block in of_kind(context.blocks, NumberBlock):
        line = block.location.line
        _check_erratum(context, block, line)
        _check_arguments(context, block, line)
        if block.formula is not None:
            _check_result(context, block, line)
