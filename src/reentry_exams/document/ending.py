"""What the reader infers, so that a document need not write it: the number that ends a line.

In ``\\rho_{a,max} = \\frac{\\beta\\sin|\\gamma_E|}{H} = 0.005973\\ \\mathrm{kg/m^3}`` the
number is recomputed from the side before it: the reader adds the ``{number}`` directive
a document would write for it, with the line itself as its formula (``NumberBlock.ends``),
and binds the line's last ``=`` to it (``@id``). Its id is the line's: ``value-28-2`` for
line 2 of equation (28), ``value-4b-3f9a2c-1`` for an inline relation (its name, see
:func:`.prose.relation_name`). A first side that is one declared symbol names the value
(``:symbol:``), so that a later line may use it.

Only where the document says nothing of its own: the last ``=`` searched for its step
(no ``:N:`` option, or ``step``), and no ``{number}`` directive after the block naming
the same digits. A number block stays the way to give such a number an id, a rounding
or an erratum.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from ..latex.symbols import SymbolTable
from ..latex.tokens import split_chain
from ..quantities.numbers import POWER_OF_TEN, Number
from ..quantities.units import Unit
from .inferred import unit_written_after
from .location import Location
from .model import Block, ClaimBlock, EquationBlock, NumberBlock, Prose, slug
from .quoted import named_after, quoted_number, signed_digits

__all__ = ("ending_number", "with_ending_numbers")

#: The binding that asks for the step a line states; its last '=' may then end in a number.
_SEARCHED = "step"

_NUMBER = re.compile(rf"\s*(?P<n>[+-]?\d+(?:\.\d+)?(?:{POWER_OF_TEN}|[eE][+-]?\d{{1,4}})?)")


def ending_number(side: str, table: SymbolTable) -> tuple[Number, Unit, str] | None:
    """The number and unit that ``side`` is, and nothing else, and how it is written
    (``4576 m/s``, ``1.988 \\times 10^{6}\\,\\mathrm{W/m^2}``); None when it is more
    than a number, or a single digit (``dq/d\\rho = 0`` is a condition, and a single digit
    no quoted number: :mod:`.quoted`). A declared symbol is no unit: ``12 V`` is twelve
    times V when the nomenclature has V."""
    match = _NUMBER.match(side)
    if match is None:
        return None
    unit, end = unit_written_after(side, match.end())
    if side[end:].strip() or table.lookup(side[match.end() : end].strip()) is not None:
        return None
    written = match["n"]
    if re.fullmatch(r"[+-]?\d", written):  # 0 or 1: a condition or a factor, not a quote
        return None
    digits = signed_digits(written)
    return Number(digits), unit, side[match.start("n") : end].strip()


def _ending(
    latex: str,
    bindings: tuple[str, ...],
    id: str,
    ref: str,
    location: Location,
    table: SymbolTable,
    named: set[str],
    corrected: bool = False,
) -> NumberBlock | None:
    sides = split_chain(latex)
    if len(sides) < 2 or len(bindings) != len(sides) - 1 or bindings[-1] != _SEARCHED:
        return None
    if corrected:  # an erratum of the last '=': the document says how it is checked
        return None
    found = ending_number(sides[-1], table)
    if found is None or ending_number(sides[-2], table) is not None:
        return None
    number, unit, quoted = found
    if quoted_number(number.text) in named:
        return None
    first = sides[0].strip()
    symbol = first if table.lookup(first) is not None else None
    return NumberBlock(
        quoted=quoted,
        number=number,
        unit=unit,
        id=id,
        ref=ref,
        formula=None,
        arguments=(),
        input=None,
        same_as=None,
        unchecked=None,
        erratum=None,
        location=location,
        symbol=symbol,
        ends=latex,
    )


def _bound(bindings: tuple[str, ...], id: str) -> tuple[str, ...]:
    return (*bindings[:-1], f"@{id}")


def with_ending_numbers(blocks: Sequence[Block], table: SymbolTable) -> list[Block]:
    """``blocks`` with a ``{number}`` directive after each block (and after the directives
    it has) for each line of it that ends in a number nothing else checks, and that line's
    last ``=`` bound to it."""
    out: list[Block] = []
    index = 0
    while index < len(blocks):
        block, inferred = _with_endings(blocks[index], table, named_after(blocks, index))
        out.append(block)
        index += 1
        while index < len(blocks) and isinstance(blocks[index], NumberBlock):
            out.append(blocks[index])
            index += 1
        out += inferred
    return out


def _with_endings(
    block: Block, table: SymbolTable, named: set[str]
) -> tuple[Block, list[NumberBlock]]:
    """``block`` with the last ``=`` of each line that ends in a number bound to it, and
    the numbers."""
    inferred: list[NumberBlock] = []
    if isinstance(block, EquationBlock):
        lines = []
        for number, line in enumerate(block.lines, 1):
            id = f"value-{slug(block.label)}-{number}"
            corrected = len(line.bindings) - 1 in line.corrections
            found = _ending(
                line.latex, line.bindings, id, block.label, line.location, table, named, corrected
            )
            if found is not None:
                inferred.append(found)
                line = replace(line, bindings=_bound(line.bindings, id))
            lines.append(line)
        return replace(block, lines=tuple(lines)), inferred
    if isinstance(block, Prose | ClaimBlock):
        relations = []
        for relation in block.relations:
            id = f"value-{relation.name}"
            found = _ending(
                relation.latex, relation.bindings, id, relation.ref, relation.location, table, named
            )
            if found is not None:
                inferred.append(found)
                relation = replace(relation, bindings=_bound(relation.bindings, id))
            relations.append(relation)
        return replace(block, relations=tuple(relations)), inferred
    return block, inferred
