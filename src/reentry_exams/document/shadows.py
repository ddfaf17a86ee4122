"""Symbols that shadow a unit, where it matters, as findings for ``lint``.

After a number, a declared symbol wins over a unit of the same name: in
``15.2\\,V \\cos\\gamma`` V is the velocity the nomenclature declares, not volt (only
a number and a unit that are the whole side, ``h_p = 35392m``, read as a unit). That is
what a solution means far more often, but a reader of the line may take it the other
way, so each quoted number (two digits or more, or a decimal) written right before such
a symbol is named, with how to write the unit if the unit is meant. A single digit
(``2mg``, ``\\frac{2V}{...}``) is a formula's coefficient, and a subscripted symbol
(``0.8V_c``, ``15.2\\,g_0``) plainly a symbol: neither is named.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from ..errors import UnitError
from ..latex.symbols import SymbolEntry
from ..latex.tokens import split_chain
from ..quantities.units import parse_unit, unit_after_number
from .citations import Finding
from .exam import Exam
from .location import Location
from .model import ClaimBlock, EquationBlock, Prose

__all__ = ("shadow_findings",)

#: A quoted number: two digits or more, or a decimal.
_QUOTED = re.compile(r"(?<![\w.\\^_{])(?:\d+\.\d+|\d{2,})(?![\d.])")


#: The name written after a number: letters with no subscript (``V_c`` after a number is
#: plainly the symbol).
_NAME = re.compile(r"\s*(?P<name>(?P<letters>[A-Za-z]+))(?![_A-Za-z])")
#: TeX's spacing commands, which the reader reads as a space.
_SPACING = re.compile(r"\\[ ,;:!]")


def _lines(exam: Exam) -> Iterator[tuple[str, Location]]:
    for block in exam.blocks:
        if isinstance(block, EquationBlock):
            for line in block.lines:
                yield line.latex, line.location
        elif isinstance(block, Prose | ClaimBlock):
            for relation in block.relations:
                yield relation.latex, relation.location


def _shadowed(side: str, start: int, end: int, exam: Exam) -> tuple[SymbolEntry, str] | None:
    """The declared symbol the reader takes after the number at ``start:end`` of
    ``side``, where the same letters also write a unit, and that unit; None when the reader
    takes a unit there, or the letters write none."""

    def declared(name: str) -> bool:
        return exam.symbols.lookup(name) is not None

    def alone(after: int) -> bool:  # the number and its unit are the whole side
        return side[:start].strip() in ("", "-", "+") and not side[after:].strip()

    try:
        if unit_after_number(side, end, declared, alone) is not None:
            return None  # read as a unit
    except UnitError:
        return None
    match = _NAME.match(side, end)
    if match is None:
        return None
    name, letters = match["name"], match["letters"]
    entry = exam.symbols.lookup(name)
    if entry is None and all(declared(letter) for letter in letters):
        entry = exam.symbols.lookup(letters[0])  # 15 mg: m times g
    try:
        parse_unit(letters)
    except UnitError:
        return None
    return None if entry is None else (entry, letters)


def shadow_findings(exam: Exam) -> Iterator[Finding]:
    """Each quoted number right before a declared symbol whose letters also write a unit."""
    for latex, location in _lines(exam):
        for written in split_chain(latex):
            side = _SPACING.sub("  ", written)  # as the reader sees it, at the same offsets
            for match in _QUOTED.finditer(side):
                found = _shadowed(side, match.start(), match.end(), exam)
                if found is None:
                    continue
                entry, unit = found
                number = match.group()
                meaning = f" ({entry.meaning})" if entry.meaning else ""
                yield Finding(
                    location,
                    f"${latex.strip()}$ reads {number} times the symbol {entry.latex}{meaning} "
                    f"where {number} {unit} might be meant: write {number}\\,\\mathrm{{{unit}}} "
                    "for the unit",
                )
