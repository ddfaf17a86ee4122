"""Converters of directive options: text in, a value out, or ValueError saying what was expected."""

from __future__ import annotations

import datetime
import re

from ..errors import MathMLError
from ..latex.mathml import to_mathml
from ..quantities.numbers import Number, scientific
from ..quantities.units import Unit, parse_unit

__all__ = (
    "answer",
    "bindings",
    "date",
    "dotted",
    "excerpt",
    "name",
    "note",
    "quantity",
    "text",
    "unit",
)

#: Ids and citation keys end up in anchors, file names and TeX labels: a safe alphabet only.
_NAME = re.compile(r"[A-Za-z0-9][\w.-]*")
_DOTTED = re.compile(r"[A-Za-z_]\w*\.[A-Za-z_]\w*")
_QUANTITY = re.compile(r"^(?P<number>[+-]?\d+(?:\.\d+)?(?:[eE][+-]?\d{1,4})?)(?P<unit>.*)$")


def text(value: str) -> str:
    """Any text, stripped."""
    return value.strip()


def note(value: str) -> str:
    """An author's note shown in a verdict (an erratum's reason, why a line is unchecked):
    text with its math between ``$``, each piece of which must pass the MathML gate."""
    value = value.strip()
    pieces = value.split("$")
    if len(pieces) % 2 == 0:
        raise ValueError(f"{excerpt(value)}: an odd number of $: close the math")
    for latex in pieces[1::2]:
        try:
            to_mathml(latex)
        except MathMLError as error:
            raise ValueError(f"${excerpt(latex)}$: {error}") from None
    return value


def excerpt(value: str) -> str:
    """``value`` as an error message shows it: whole up to 80 characters, else its start."""
    return value if len(value) <= 80 else f"{value[:60]} ..."


def name(value: str) -> str:
    """An id or key: letters, digits, ``-``, ``_`` and ``.``, starting with a letter or digit."""
    if not _NAME.fullmatch(value):
        raise ValueError(f"{value!r}: use letters, digits, - _ .")
    return value


def dotted(value: str) -> str:
    """``module.name`` of something a ``derivations/`` module defines."""
    if not _DOTTED.fullmatch(value):
        hint = ""
        if "-" in value:
            hint = ": a name in FORMULAS or CLAIMS is a Python identifier, so - is _ there"
        raise ValueError(f"{value!r}: expected module.name{hint}")
    return value


def unit(value: str) -> Unit:
    """A unit in the one vocabulary of :mod:`..quantities.units`."""
    return parse_unit(value)


def quantity(value: str) -> tuple[Number, Unit]:
    """A number with its unit: ``6378.137 km``, ``-15 deg``, ``0.8``, ``1.988e6 W/m^2``,
    ``1.988 \\times 10^{6} W/m^2``."""
    match = _QUANTITY.match(value.strip())
    if match is None:
        raise ValueError(f"expected a number with its unit, got {value!r}")
    number, unit = match["number"], match["unit"]
    if "e" not in number.lower() and (powered := scientific(number, unit)) is not None:
        number, unit = powered[0], unit[powered[1] :]
    return Number(number), parse_unit(unit.strip() or "1")


def date(value: str) -> str:
    """A date of the calendar, ``2013-04-18``."""
    try:
        return datetime.date.fromisoformat(value.strip()).isoformat()
    except ValueError:
        raise ValueError(f"{value!r}: a date is written YYYY-MM-DD") from None


def answer(value: str) -> str:
    """A true/false answer: ``True`` or ``False``."""
    for written in ("True", "False"):
        if value.strip().lower() == written.lower():
            return written
    raise ValueError(f"{value!r}: a true/false answer is True or False")


def bindings(value: str) -> tuple[tuple[str, str], ...]:
    """The ``name=value`` pairs of ``:with:``."""
    pairs: list[tuple[str, str]] = []
    for item in filter(None, (p.strip() for p in value.split(","))):
        key, equals, bound = item.partition("=")
        if not equals:
            raise ValueError(f"expected name=value, got {item!r}")
        pairs.append((key.strip(), bound.strip()))
    return tuple(pairs)
