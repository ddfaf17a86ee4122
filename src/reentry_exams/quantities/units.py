"""Units: one vocabulary for number directives, inputs and equations alike.

A unit is written as factors ``name[^power]`` joined by ``*``, a space or ``/`` (left to
right; one level of parentheses groups a denominator, ``J/(kg K)``), ``1`` for a pure
number, in plain text or in TeX's spellings (``\\text{m/s}``, ``\\mathrm{km}``,
``^\\circ``, ``^o``, ``^{2}``, ``\\mu m``). A power is an integer, a fraction (``kg^(1/2)``,
``kg^{1/2}``) or a decimal (``kg^0.5``), negative too. The names are every SI unit with
every SI prefix and the units accepted beside them (:mod:`.vocabulary`). The numeric core
works in SI: a unit is only its SI factor and its dimension.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from functools import cache, lru_cache

import sympy as sp

from ..errors import UnitError
from .dimension import Dimension
from .vocabulary import MICRO, names, unit_named

__all__ = (
    "DIMENSIONLESS",
    "MAX_POWER",
    "Unit",
    "parse_unit",
    "same_dimension",
    "unit_after_number",
    "unit_tex",
)

_FACTOR = re.compile(r"^(?P<name>[A-Za-z\u00b5]+)(?:\^(?P<power>-?\d+(?:\.\d+)?|\(-?\d+/\d+\)))?$")
#: A power after a unit in an equation: ``^2``, ``^{-3}``, ``^{1/2}``.
_POWER = r"(?:\^(?:\{-?\d+(?:/\d+)?\}|-?\d))?"


@cache
def _after_number() -> re.Pattern[str]:
    """A unit written after a number in an equation: TeX's spellings, or factors of the
    vocabulary joined by ``/`` that no letter, backslash or subscript follows (``6157m/s``,
    ``0.262rad``, ``5000 N``; not ``15.2 g_0``, a symbol). Deci- and deca- stand only in
    ``\\mathrm{}`` there: ``2 dV`` is a differential."""
    written = names()
    shown = sorted(
        (n for n in written if not (n.startswith("d") and len(n) > 1 and n[1:] in written)),
        key=len,
        reverse=True,
    )
    alternatives = "|".join(re.escape(n) for n in shown)
    return re.compile(
        r"\s*(?:\\(?:text|mathrm)\{\s*(?P<text>(?:[^{}]|\{[^{}]*\})+?)\s*\}"
        r"|(?P<deg>\^\s*o(?![A-Za-z])|\^\s*\{\s*\\circ\s*\}|\^\s*\\circ(?![A-Za-z]))"
        rf"|(?P<plain>(?:{alternatives}){_POWER}(?:/(?:{alternatives}){_POWER})*)(?![A-Za-z\\_]))"
    )


#: TeX's spellings of a whole unit, as a number directive or an input may write them, after
#: the spacing an equation may put between number and unit (``\\ ``, ``\\,``, ``\\;``, ``~``).
_SPACING = re.compile(r"^(?:\s|\\[ ,;:!]|~)*")
_SPELLED = re.compile(r"^\s*\\(?:text|mathrm)\{\s*(?P<unit>(?:[^{}]|\{[^{}]*\})*?)\s*\}\s*$")
_POWER_OUTSIDE = re.compile(r"^\s*\\(?:text|mathrm)\{(?:[^{}]|\{[^{}]*\})*\}\s*\^")
_DEGREE = re.compile(r"^\s*\^\s*(?:o|\\circ|\{\s*\\circ\s*\})\s*$")
#: The micro prefix as TeX and Greek write it (``\\mu m``, ``μm``): the sign ``µ``.
_MU = re.compile(r"\\mu(?:\{\}|\s+|(?=[A-Za-z]))|\u03bc")


@dataclass(frozen=True, slots=True)
class Unit:
    """A unit of measurement, as the document wrote it."""

    text: str
    """The unit in the plain grammar, e.g. ``"m/s"``; ``""`` for a pure number."""
    factor: sp.Rational | sp.Expr
    """Multiply a value in this unit by ``factor`` to get SI (exact, e.g. pi/180 for deg)."""
    dimension: Dimension
    """Its physical dimension (angles are dimensionless)."""


def _plain(text: str) -> str:
    """A unit's TeX spellings in the plain grammar: ``^\\circ`` -> ``deg``, ``^{2}`` -> ``^2``,
    ``^{1/2}`` -> ``^(1/2)``, ``\\mu`` -> ``µ``."""
    text = _SPACING.sub("", text)
    if _DEGREE.match(text):
        return "deg"
    if _POWER_OUTSIDE.match(text):
        raise UnitError(_OUTSIDE.format(text.strip()))
    spelled = _SPELLED.match(text)
    inner = _MU.sub(MICRO, spelled["unit"] if spelled else text)
    inner = re.sub(r"\\(?:,|;|:|!|\s)", " ", inner).replace("\\cdot", "*")
    inner = re.sub(r"\^\{(-?\d+/\d+)\}", r"^(\1)", inner)
    return re.sub(r"\^\{(-?\d+(?:\.\d+)?)\}", r"^\1", inner)


_OUTSIDE = (
    "the power after {!r} would apply to the whole unit, or to the number: write it inside "
    "the unit, as \\text{{m/s^2}}"
)
_KNOWN = (
    "every SI unit with every SI prefix (m, kg, s, K, N, Pa, J, W, MJ, kW, MPa, µm, ...), "
    "and min, h, d, deg, L, t, bar, eV"
)

MAX_POWER = 12
"""The largest power a unit may carry (``m^12``); physics needs a few, a hostile one more."""


def _power(written: str | None, text: str) -> Fraction:
    if written is None:
        return Fraction(1)
    written = written.strip("()")
    if len(written) > 12:
        raise UnitError(f"unit {_short(text)!r}: a unit's power is at most {MAX_POWER}")
    try:
        power = Fraction(written)
    except ZeroDivisionError:
        raise UnitError(f"unit {_short(text)!r}: a power of zero denominator") from None
    if abs(power) > MAX_POWER:
        raise UnitError(f"unit {_short(text)!r}: a unit's power is at most {MAX_POWER}")
    return power


def _short(text: str) -> str:
    return text if len(text) <= 40 else text[:40] + "..."


#: A factor (a name with its power, ``kg^(1/2)``, or ``1``), an operator or a parenthesis.
_TOKEN = re.compile(
    r"\s*(?:(?P<factor>[^\s*/()^]+(?:\^(?:\(-?\d+/\d+\)|-?\d+(?:\.\d+)?))?)|(?P<sign>[*/()]))"
)


def _tokens(cleaned: str, text: str) -> list[str]:
    """``J/(kg K)`` -> ``["J", "/", "(", "kg", "*", "K", ")"]``: factors, operators and
    parentheses, a space between two factors a product."""
    tokens: list[str] = []
    position = 0
    while position < len(cleaned):
        match = _TOKEN.match(cleaned, position)
        if match is None or match.end() == position:
            raise UnitError(f"unknown unit {cleaned[position:].strip()!r} in {_short(text)!r}")
        token = match["factor"] or match["sign"]
        if tokens and token not in "*/)" and tokens[-1] not in "*/(":
            tokens.append("*")
        tokens.append(token)
        position = match.end()
    return tokens


def _factor(part: str, text: str) -> tuple[sp.Expr, Dimension]:
    if part == "1":  # "1/m"
        return sp.Integer(1), Dimension()
    match = _FACTOR.match(part)
    named = None if match is None else unit_named(match["name"])
    if match is None or named is None:
        raise UnitError(f"unknown unit {part!r} in {_short(text)!r} (known: {_KNOWN})")
    power = _power(match["power"], text)
    si, of = named
    return si ** sp.Rational(power.numerator, power.denominator), of**power


@lru_cache(maxsize=1024)
def parse_unit(text: str) -> Unit:
    """Parse ``"kg/m^3"``, ``"m^2/s"``, ``"MJ/m^2"``, ``"kg^(1/2)/m"``, ``"J/(kg K)"``,
    ``"km"``, ``"^\\circ"``, ``"1"`` ... into a :class:`Unit`."""
    cleaned = _plain(text).strip()
    if cleaned in ("", "1", "-"):  # a pure number
        return Unit(cleaned if cleaned != "-" else "", sp.Integer(1), Dimension())
    tokens = _tokens(cleaned, text)
    stack: list[tuple[sp.Expr, Dimension, str]] = [(sp.Integer(1), Dimension(), "*")]
    operator = "*"
    for token in tokens:
        if token in "*/":
            operator = token
            continue
        if token == "(":
            if len(stack) > 1:
                raise UnitError(f"unit {_short(text)!r}: one level of parentheses at most")
            stack.append((sp.Integer(1), Dimension(), operator))
            operator = "*"
            continue
        if token == ")":
            if len(stack) == 1:
                raise UnitError(f"unit {_short(text)!r}: a ')' that no '(' opened")
            si, of, before = stack.pop()
        else:
            (si, of), before = _factor(token, text), operator
        scale, dimension, outer = stack[-1]
        if before == "/":
            stack[-1] = (scale / si, dimension / of, outer)
        else:
            stack[-1] = (scale * si, dimension * of, outer)
        operator = "*"
    if len(stack) != 1:
        raise UnitError(f"unit {_short(text)!r}: a '(' that no ')' closes")
    return Unit(" ".join(cleaned.split()), stack[0][0], stack[0][1])


def unit_tex(text: str) -> str:
    """A unit's text as TeX inside ``\\mathrm{}``: ``kg^(1/2)/m`` -> ``kg^{1/2}/m``,
    ``m^-1`` -> ``m^{-1}``, ``µm`` -> ``\\mu m`` (``m/s^2`` as it is)."""
    shown = re.sub(r"\^\((-?\d+/\d+)\)", r"^{\1}", text)
    shown = re.sub(r"\^(-?\d+\.\d+|-\d+|\d\d+)", r"^{\1}", shown)
    return shown.replace(MICRO, "\\mu ")


def unit_after_number(
    latex: str, offset: int, is_symbol: Callable[[str], bool], whole: Callable[[int], bool]
) -> tuple[str, int] | None:
    """The unit written at ``offset`` of an equation, right after a number, and where it ends.

    A lone factor that names a declared symbol (``2 g``, ``2W``), or letters that each
    name one (``2mg``), is the symbol, not the unit, unless the number and it are the
    whole side (``h_p = 35392m``): ``whole(end)`` says whether nothing but the number
    comes before ``offset`` and nothing after ``end``.
    """
    match = _after_number().match(latex, offset)
    if match is None:
        return None
    if match["deg"]:
        return "deg", match.end()
    if match["text"]:
        if latex[match.end() :].lstrip().startswith("^"):
            raise UnitError(_OUTSIDE.format(latex[offset:].strip()))
        return _plain(match["text"]), match.end()
    plain = match["plain"]
    name = re.sub(r"\^.*", "", plain)
    # A declared symbol wins over a unit's name: 2 g is twice g, 2mg is 2 m g (not milligrams).
    declared = is_symbol(name) or all(is_symbol(letter) for letter in name)
    if "/" not in plain and declared and not whole(match.end()):
        return None
    return _plain(plain), match.end()


def same_dimension(a: object, b: object) -> bool:
    """Whether two dimensions are the same in the SI (angle counts as dimensionless)."""
    return isinstance(a, Dimension) and a == b


DIMENSIONLESS = parse_unit("1")
