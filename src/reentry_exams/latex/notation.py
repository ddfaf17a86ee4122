"""Formulas printed in the document's own notation, their terms in reading order.

A derivation names its symbols for Python (``LD``, ``B``, ``R_over_Re``); a document's
nomenclature says how the solution writes them (``L/D``, ``\\beta``). Every formula a
verdict shows is printed through that map, so a student reads ``L/D`` where the solution
writes ``L/D``, and ``1 - V^2/V_c^2`` rather than SymPy's ``-V^2/V_c^2 + 1``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter

from .symbols import SymbolTable, is_differential

__all__ = ("Notation",)


class _Printer(LatexPrinter):  # type: ignore[misc]
    """SymPy's LaTeX with a sum's first term positive, where one is: ``1 - x``, ``V^2 - V_c^2``."""

    def _as_ordered_terms(self, expr: Any, order: Any = None) -> list[Any]:
        terms = list(super()._as_ordered_terms(expr, order=order))
        if isinstance(expr, sp.Add) and terms and terms[0].could_extract_minus_sign():
            first = next((t for t in terms if not t.could_extract_minus_sign()), None)
            if first is not None:
                terms.remove(first)
                terms.insert(0, first)
        return terms

    def _print_Mul(self, expr: Any) -> str:
        """``m \\frac{dV}{dt}``: a derivative written with differentials stays one fraction,
        its coefficients in front (SymPy would print ``\\frac{dV m}{dt}``)."""
        numerator, denominator = sp.fraction(expr)
        over = [f for f in sp.Mul.make_args(denominator) if is_differential(f)]
        up = [f for f in sp.Mul.make_args(numerator) if is_differential(f)]
        if len(over) != 1 or len(up) != 1:
            return str(super()._print_Mul(expr))
        if expr.could_extract_minus_sign():
            return f"- {self._print(-expr)}"
        rest = expr * over[0] / up[0]
        derivative = f"\\frac{{{self._print(up[0])}}}{{{self._print(over[0])}}}"
        if rest == 1:
            return derivative
        shown = self._print(rest)
        if isinstance(rest, sp.Add):
            shown = f"\\left({shown}\\right)"
        return f"{shown} {derivative}"


class Notation:
    """How one document writes each symbol of the derivations."""

    def __init__(self, names: Mapping[sp.Symbol, str]) -> None:
        # A name that is itself a quotient (L/D) is grouped, so that it reads as one factor.
        shown = {s: f"({n})" if "/" in n else n for s, n in names.items()}
        self._printer = _Printer({"symbol_names": shown, "ln_notation": True})
        self._names = dict(names)

    @classmethod
    def of(cls, table: SymbolTable, own: Mapping[sp.Symbol, str] | None = None) -> Notation:
        """The nomenclature's names, then the derivations' ``own`` names for the rest."""
        return cls({**(own or {}), **{entry.symbol: entry.latex for entry in table.entries}})

    def name(self, symbol: sp.Symbol) -> str:
        """The document's LaTeX for one symbol."""
        return self._names.get(symbol) or str(self._printer.doprint(symbol))

    def __call__(self, expr: sp.Basic) -> str:
        """``expr`` (an expression or an equation) as the document would write it."""
        if isinstance(expr, sp.Equality):
            return f"{self._side(expr.lhs)} = {self._side(expr.rhs)}"
        return str(self._printer.doprint(expr))

    def _side(self, expr: sp.Basic) -> str:
        if isinstance(expr, sp.Symbol) and expr in self._names:
            return str(self._names[expr])  # L/D = ..., not (L/D) = ...
        return str(self._printer.doprint(expr))
