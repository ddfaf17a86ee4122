"""What the reader infers, so that a document need not write it: a number that is question
data.

A number of two or more digits that no directive names, written with a unit (or none)
that is exactly an input of the table, the same digits in the same unit (``Minimum range
to cover: 6000 km.`` with ``R_min | 6000 km``), is that input: the reader adds the
``{number}`` directive a document would write for it (``:input: R_min``), with the id
``data-R_min`` (``data-R_min-2`` for its second quote, and so on), which a directive
after it may name (``:with: R=@data-R_min``). Its verdict is the input's, as for the
written directive. A number that is no input's, or is several inputs' at once, still
needs its directive.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from ..errors import UnitError
from ..quantities.numbers import Number
from ..quantities.units import DIMENSIONLESS, Unit, parse_unit
from .exam import Input
from .location import Location
from .model import Block, EquationBlock, NumberBlock
from .quoted import quoted_number, signed_digits, unnamed

__all__ = ("placed_after", "same_unit", "unit_written_after", "with_inferred_numbers")

#: The unit a sentence writes after a number: TeX's spellings, a degree, or a plain unit
#: up to the space or punctuation that ends it (``6000 km.``, ``8 m/s gives``).
_UNIT = re.compile(
    r"(?:\s|\\[ ,;])*(?P<unit>\\(?:text|mathrm)\{(?:[^{}]|\{[^{}]*\})*\}"
    r"|\^\s*\\circ|\^\s*\{\s*\\circ\s*\}|\^o(?![A-Za-z])|°"
    r"|[A-Za-zµ][A-Za-z0-9µ^/*()-]*(?<![.,;:)-]))"
)


#: The first word of a ``\\text{}`` that goes on in words (``\\text{ m/s gives }``).
_FIRST_WORD = re.compile(r"\\(?:text|mathrm)\{\s*(?P<word>[^\s{}]+)")


def unit_written_after(text: str, end: int) -> tuple[Unit, int]:
    """The unit written at ``end`` of ``text`` and where it ends: a pure number's when
    there is none that the vocabulary knows. A ``\\text{}`` that is a unit and then words,
    as a sentence set in math writes it (``8 \\text{ m/s gives } R_p``), is the unit its
    first word is, ending there."""
    match = _UNIT.match(text, end)
    if match is not None:
        written = "deg" if match["unit"] == "°" else match["unit"]
        try:
            return parse_unit(written), match.end()
        except UnitError:
            pass
        first = _FIRST_WORD.match(text, match.start("unit"))
        if first is not None:
            try:
                return parse_unit(first["word"]), first.end()
            except UnitError:
                pass
    return DIMENSIONLESS, end


def _same(inp: Input, digits: str, unit: Unit) -> bool:
    return (
        quoted_number(inp.number.text) == quoted_number(digits)
        and inp.number.text.startswith("-") == digits.startswith("-")
        and same_unit(inp.unit, unit)
    )


def same_unit(one: Unit, other: Unit) -> bool:
    """Whether two units are the same, as a number is written in them: ``km`` is not
    ``m``, and a pure number is not an angle in radians, though both are dimensionless."""
    return (
        one.factor == other.factor
        and one.dimension == other.dimension
        and (not one.dimension.dimensionless or _pure(one) == _pure(other))
    )


def _ref(block: Block, part: str) -> str:
    """What a number belongs to: the equation it stands in (``(18)``), or its part."""
    return block.label if isinstance(block, EquationBlock) else part


def _pure(unit: Unit) -> str:
    return "" if unit.text in ("", "1") else unit.text


def with_inferred_numbers(blocks: Sequence[Block], inputs: Sequence[Input]) -> list[Block]:
    """``blocks`` with a ``{number} … :input:`` directive right after each block (before the
    directives written after it) for each of its unnamed numbers that is exactly one input."""
    inferred: dict[int, list[NumberBlock]] = {}
    quotes: dict[str, int] = {}
    for number in unnamed(blocks, frozenset(i.name for i in inputs)):
        match = number.match
        unit, end = unit_written_after(number.text, match.end())
        signed = match.group()
        digits = signed_digits(signed)
        found = [i for i in inputs if _same(i, digits, unit)]
        if len(found) != 1:
            continue
        (inp,) = found
        quotes[inp.name] = quotes.get(inp.name, 0) + 1
        count = quotes[inp.name]
        quoted = number.text[match.start() : end].strip()
        if quoted.count("{") != quoted.count("}"):  # a unit cut out of its \text{...}
            quoted = f"{signed} {unit.text}"
        inferred.setdefault(number.index, []).append(
            NumberBlock(
                quoted=quoted,
                number=Number(digits),
                unit=unit,
                id=f"data-{inp.name}" + (f"-{count}" if count > 1 else ""),
                ref=_ref(blocks[number.index], number.part),
                formula=None,
                arguments=(),
                input=inp.name,
                same_as=None,
                unchecked=None,
                erratum=None,
                location=Location(blocks[number.index].location.path, number.line),
            )
        )
    # Right after the block, before the directives written after it: one of those may
    # take an inferred number as an argument (``:with: rho_p=@data-rho_p``).
    return placed_after(blocks, inferred)


def placed_after(blocks: Sequence[Block], added: dict[int, list[NumberBlock]]) -> list[Block]:
    """``blocks`` with the numbers ``added`` for a block right after it, by its index."""
    out: list[Block] = []
    for index, block in enumerate(blocks):
        out.append(block)
        out += added.get(index, [])
    return out
