"""What the reader infers, so that a document need not write it: a number a sentence
repeats.

A number in a sentence that no directive names, and that has the digits and the unit of
exactly one number quoted earlier in the same part (``A minimum lift-to-drag ratio of
1.922 is required`` after the ``1.922`` of equation (12)), is that number again: the
reader adds the ``{number}`` directive a document would write for it (``:same-as:
ld-needed``), with the id of its second quote, ``ld-needed-2`` (``-3`` for its third, and
so on). Its verdict is the earlier number's, as for the written directive: an erratum of
the first stays an erratum of the repeat. A number that repeats none, or two at once,
still needs its directive; a wrong digit repeats none.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from .exam import Input
from .inferred import placed_after, same_unit, unit_written_after
from .location import Location
from .model import Block, Heading, NumberBlock, Prose
from .quoted import signed_digits, unnamed

__all__ = ("with_repeated_numbers",)


def _earlier(blocks: Sequence[Block], index: int, part: str) -> list[NumberBlock]:
    """The numbers quoted under the heading ``part`` before block ``index``."""
    found, under = [], ""
    for block in blocks[:index]:
        if isinstance(block, Heading):
            under = block.id
        elif isinstance(block, NumberBlock) and under == part:
            found.append(block)
    return found


def with_repeated_numbers(blocks: Sequence[Block], inputs: Sequence[Input]) -> list[Block]:
    """``blocks`` with a ``{number} … :same-as:`` directive right after each sentence for
    each of its unnamed numbers that repeats exactly one earlier number of its part."""
    repeats: dict[int, list[NumberBlock]] = {}
    taken = {b.id for b in blocks if isinstance(b, NumberBlock)}
    for number in unnamed(blocks, frozenset(i.name for i in inputs)):
        if not isinstance(blocks[number.index], Prose):
            continue
        match = number.match
        unit, end = unit_written_after(number.text, match.end())
        signed = match.group()
        digits = signed_digits(signed)
        found = [
            b
            for b in _earlier(blocks, number.index, number.part)
            if b.number.text == digits and same_unit(b.unit, unit)
        ]
        if len(found) != 1:
            continue
        (first,) = found
        count = 2
        while f"{first.id}-{count}" in taken:
            count += 1
        id = f"{first.id}-{count}"
        taken.add(id)
        repeats.setdefault(number.index, []).append(
            replace(
                first,
                quoted=number.text[match.start() : end].strip(),
                id=id,
                ref=number.part,
                formula=None,
                arguments=(),
                input=None,
                same_as=first.id,
                unchecked=None,
                erratum=None,
                changes=None,
                ends=None,
                symbol=None,
                location=Location(blocks[number.index].location.path, number.line),
            )
        )
    return placed_after(blocks, repeats)
