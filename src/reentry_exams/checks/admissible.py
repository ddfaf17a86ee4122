"""Values the derivations admit: what a ``:with:`` binds to a symbol, against what the
derivations assume of that symbol.

The engine proves a derivation on the domain its symbols' declared signs and its
``positive=`` expressions describe (a sample point honours both, see
:mod:`..derive.samples`). A number recomputed with a value outside that domain rests on a
proof about other values: ``gamma_E`` declared positive and bound to -0.262 rad, or a
derivation that assumes ``x < 1`` (``1 - x`` positive) given ``x = 1.21``. Such a number
fails, however well it agrees with its recomputation.

Two rules:

- each value against the sign its symbol is declared with (positive, negative,
  nonnegative, nonpositive, nonzero or zero). No other assumption is checked: ``real``
  holds of every value a document writes, and a symbol declared more than a sign (an
  integer) gets no sample point, so no proof rests on its values;
- each expression the formula's derivation declares positive whose symbols all have a
  value in the binding, evaluated there. One with a symbol left unbound is not checked:
  it says nothing about the values the document gives.

Both are decided by the point of each value, the value as written, not by its interval: a
rounded ``x = 1.00`` stands for [0.995, 1.005], which straddles ``x < 1``, and the document
still writes ``x = 1``, which the derivation excludes. The interval is the rounding's
uncertainty about one value, not a second value the document offers.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mpmath
import sympy as sp

from ..errors import NumberError
from ..latex.text import Text
from ..quantities.evaluate import evaluate_point
from . import number_wording
from .bindings import Value
from .context import Checker

__all__ = ("Assumed", "Contradiction", "Declared", "contradictions", "refused")

#: The signs a symbol may be declared with, strongest first, and what each asks of a value.
SIGNS: dict[str, Callable[[mpmath.mpf], bool]] = {
    "positive": lambda v: bool(v > 0),
    "negative": lambda v: bool(v < 0),
    "nonnegative": lambda v: bool(v >= 0),
    "nonpositive": lambda v: bool(v <= 0),
    "nonzero": lambda v: bool(v != 0),
    "zero": lambda v: bool(v == 0),
}


@dataclass(frozen=True)
class Declared:
    """A value of another sign than its symbol is declared with."""

    symbol: sp.Symbol
    sign: str
    """The strongest sign the symbol is declared with, as SymPy names it (``positive``)."""
    value: Value

    @property
    def plain(self) -> str:
        """For the command line: ``gamma_E is declared positive, not -0.262 rad``."""
        value = f"{self.value.number} {self.value.unit}".rstrip()
        return f"{self.symbol} is declared {self.sign}, not {value}"


@dataclass(frozen=True)
class Assumed:
    """An expression the derivation declares positive, which the values make zero or less."""

    expression: sp.Expr
    """As the derivation declares it: ``1 - x`` for ``x < 1``."""
    values: tuple[tuple[sp.Symbol, Value], ...]
    """The values of its symbols, in the binding's order."""
    point: mpmath.mpf
    """The expression at the values' points."""

    @property
    def relation(self) -> tuple[sp.Expr, sp.Expr]:
        """``(lesser, greater)``: the inequality the expression stands for, as
        ``assuming(...)`` was given it: ``1 - x`` is ``x < 1``, ``-gamma_E`` is
        ``gamma_E < 0``, ``V_c**2 - V**2`` is ``V**2 < V_c**2``."""
        terms = sp.Add.make_args(self.expression)
        lesser = sp.Add(*(-t for t in terms if t.could_extract_minus_sign()))
        greater = sp.Add(*(t for t in terms if not t.could_extract_minus_sign()))
        return lesser, greater

    @property
    def plain(self) -> str:
        """For the command line: ``x < 1 does not hold``."""
        lesser, greater = self.relation
        said = f"{lesser} < {greater}" if lesser.free_symbols else f"{greater} > {lesser}"
        return f"{said} does not hold"


Contradiction = Declared | Assumed


def _declared(symbol: sp.Symbol) -> str | None:
    return next((name for name in SIGNS if getattr(symbol, f"is_{name}") is True), None)


def contradictions(
    arguments: Sequence[tuple[sp.Symbol, Value]], positive: Sequence[sp.Expr]
) -> tuple[Contradiction, ...]:
    """What the values bound to ``arguments`` contradict: their symbols' declared signs,
    then the ``positive`` expressions (a derivation's) whose symbols they all bind."""
    found: list[Contradiction] = []
    for symbol, value in arguments:
        sign = _declared(symbol)
        if sign is not None and not SIGNS[sign](value.point):
            found.append(Declared(symbol, sign, value))
    points = {symbol: value.point for symbol, value in arguments}
    for expression in positive:
        if not expression.free_symbols <= points.keys():
            continue
        try:
            point = evaluate_point(expression, points)
        except (ValueError, ZeroDivisionError, NumberError):
            continue  # undefined there: the recomputation says so in its own words
        if not isinstance(point, mpmath.mpf):
            continue  # complex there (a root of a negative value): the same
        if not point > 0:
            used = tuple((s, v) for s, v in arguments if s in expression.free_symbols)
            found.append(Assumed(expression, used, point))
    return tuple(found)


def refused(
    checker: Checker, formula: str, arguments: Sequence[tuple[sp.Symbol, Value]]
) -> list[Text]:
    """What the values a number binds to formula ``formula`` (``module.name``) contradict,
    one clause each, in the document's notation; empty when the derivations admit them."""
    recipe = checker.registry.formulas[formula]
    derivation = checker.registry.derivations[recipe.derivation]
    module = f"derivations/{formula.split('.', 1)[0]}.py"
    shared = set(checker.registry.vocabulary.values())
    clauses = []
    for found in contradictions(arguments, derivation.positive):
        if isinstance(found, Declared):
            where = "derivations/symbols.py" if found.symbol in shared else module
            name = checker.notation.name(found.symbol)
            clauses.append(number_wording.declared(name, found.sign, where, found.value))
        else:
            lesser, greater = found.relation
            values = [(checker.notation.name(s), v) for s, v in found.values]
            derived = f"derivations/{checker.registry.modules[derivation.name]}.py"
            clauses.append(
                number_wording.assumed(
                    checker.notation, lesser, greater, derivation.title, derived, values
                )
            )
    return clauses
