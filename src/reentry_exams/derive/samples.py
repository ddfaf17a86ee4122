"""Admissible sample points: values that satisfy every symbol's declared assumptions.

A numeric argument about an expression (a witness that it is not zero, a root that
refutes an equivalence) is only as good as its point: each value lies in (0.3, 0.9)
(or its negative, for a nonpositive symbol), where ``1 - x`` and ``cos x`` stay
positive. A symbol whose assumptions ask for more than a sign gets no value.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Sequence
from functools import cache

import sympy as sp

__all__ = ("DIGITS", "sample_point")

#: Digits of numeric evaluation; a zero expression evaluates to ~1e-40 there.
DIGITS = 40

#: Assumptions a sample point cannot honour: a symbol that has any of them gets no value,
#: since a value at such a point would prove nothing.
_UNHONOURED = [
    "zero",
    "infinite",
    "imaginary",
    "antihermitian",
    "algebraic",
    "transcendental",
    "rational",
    "irrational",
    "integer",
    "noninteger",
    "even",
    "odd",
    "prime",
    "composite",
]


def _sample(symbol: sp.Symbol, chooser: random.Random) -> sp.Float | None:
    """A value satisfying ``symbol``'s assumptions, or None if they ask for more than a sign."""
    if symbol.is_real is not True or any(symbol.assumptions0.get(k) for k in _UNHONOURED):
        return None
    value = sp.Float(chooser.uniform(0.3, 0.9), DIGITS)
    return -value if symbol.is_nonpositive else value


#: How many seeds are tried for a point inside the declared domain.
_TRIES = 64


def sample_point(
    symbols: Iterable[sp.Symbol], positive: Sequence[sp.Expr] = ()
) -> dict[sp.Symbol, sp.Float] | None:
    """A fixed pseudo-random admissible point (seeded, so runs agree), or None.

    Admissible: every symbol's assumptions hold, and so does every expression a
    derivation declares positive (``V_c^2 - V^2`` below circular velocity). None when a
    symbol has assumptions no sample can honour, or no tried point is in the domain.
    """
    wanted = set(symbols) | {s for p in positive for s in p.free_symbols}
    found = _point(tuple(sorted(wanted, key=sp.default_sort_key)), tuple(positive))
    return None if found is None else dict(found)


@cache
def _point(
    wanted: tuple[sp.Symbol, ...], positive: tuple[sp.Expr, ...]
) -> tuple[tuple[sp.Symbol, sp.Float], ...] | None:
    for seed in range(_TRIES):
        chooser = random.Random(seed)
        point = {}
        for symbol in wanted:
            value = _sample(symbol, chooser)
            if value is None:
                return None
            point[symbol] = value
        # xreplace, not subs: a point is plain symbols to numbers, and subs costs ten times.
        if all(sp.N(p.xreplace(point), DIGITS) > 0 for p in positive):
            return tuple(point.items())
    return None
