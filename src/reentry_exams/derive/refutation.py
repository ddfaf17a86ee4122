"""Proof that two equations are *not* equivalent: a point where one holds and the other not.

Two residuals ``a`` and ``b`` are equivalent when ``a = r b`` for a factor ``r`` that is
never zero. Then ``a`` and ``b`` vanish at the same points. So a single admissible point
where ``b = 0`` but ``a != 0`` (or the other way round) refutes the equivalence, and
finding one is far cheaper than the ``simplify`` that would otherwise be spent on ``r``.

The point is the fixed sample point of :mod:`.samples`, moved along one symbol at a
time: a sign change of ``b`` on a grid of admissible values brackets a root, bisection
finds it to 30 digits, and the root counts only if ``b`` is tiny there (not a pole), it
satisfies every expression the derivation declares positive, and ``a`` is clearly not
zero there, at twice the digits as well (a cancellation of large terms leaves noise that
more digits remove). Anything less proves nothing, and the caller goes on to ``simplify``.
Values go in with ``xreplace``, a tenth of the cost of ``subs``: the residuals hold no
integral (those are not refuted here), so no symbol is bound inside them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import mpmath
import sympy as sp

from .samples import sample_point

__all__ = ("refuted",)

_DIGITS = 30
#: Grid points along one symbol; roots between them are found by bisection.
_GRID = 48
#: At most this many symbols are moved along, per residual.
_SYMBOLS = 6
_DISCONTINUOUS = (sp.Piecewise, sp.sign, sp.floor, sp.ceiling, sp.Heaviside)


def _grid(symbol: sp.Symbol) -> list[mpmath.mpf]:
    """Admissible values of ``symbol``, from small to large magnitude."""
    magnitudes = [mpmath.mpf(10) ** (mpmath.mpf(k) / 8 - 3) for k in range(_GRID)]  # 1e-3..1e3
    if symbol.is_positive:
        return magnitudes
    if symbol.is_negative:
        return [-m for m in reversed(magnitudes)]
    negative = [-m for m in reversed(magnitudes)]
    return negative + ([] if symbol.is_nonzero else [mpmath.mpf(0)]) + magnitudes


def _real(value: object) -> mpmath.mpf | None:
    try:
        number = mpmath.mpmathify(value)
    except (TypeError, ValueError):
        return None
    if isinstance(number, mpmath.mpc):
        if abs(number.imag) > mpmath.mpf(10) ** -(_DIGITS - 5) * max(1, abs(number.real)):
            return None
        number = number.real
    return number if mpmath.isfinite(number) else None


def _function(expr: sp.Expr, symbol: sp.Symbol) -> Callable[[mpmath.mpf], mpmath.mpf | None]:
    compiled = sp.lambdify(symbol, expr, "mpmath")

    def call(value: mpmath.mpf) -> mpmath.mpf | None:
        try:
            return _real(compiled(value))
        except (ZeroDivisionError, ValueError, TypeError, OverflowError):
            return None

    return call


def _bisect(
    g: Callable[[mpmath.mpf], mpmath.mpf | None], a: mpmath.mpf, b: mpmath.mpf, steps: int
) -> tuple[mpmath.mpf, mpmath.mpf] | None:
    """The bracket ``[a, b]`` of a sign change of ``g`` narrowed ``steps`` times, or None."""
    ga = g(a)
    if ga is None:
        return None
    for _ in range(steps):
        middle = (a + b) / 2
        gm = g(middle)
        if gm is None:
            return None
        if (gm > 0) == (ga > 0):
            a, ga = middle, gm
        else:
            b = middle
    return a, b


def _roots(
    g: Callable[[mpmath.mpf], mpmath.mpf | None], grid: list[mpmath.mpf]
) -> Iterator[tuple[mpmath.mpf, mpmath.mpf]]:
    """Brackets, narrowed to the working precision, of each sign change of ``g`` on ``grid``."""
    values = [(x, g(x)) for x in grid]
    for (a, ga), (b, gb) in zip(values, values[1:], strict=False):
        if ga is None or gb is None or ga == 0 or gb == 0 or (ga > 0) == (gb > 0):
            continue
        bracket = _bisect(g, a, b, 110)
        if bracket is not None:
            yield bracket


def _scale(expr: sp.Expr, point: dict[sp.Symbol, object]) -> mpmath.mpf | None:
    """The size of ``expr``'s largest term at ``point`` (what "clearly not zero" is relative to)."""
    sizes = [_real(sp.N(term.xreplace(point), _DIGITS)) for term in sp.Add.make_args(expr)]
    known = [abs(s) for s in sizes if s is not None]
    return max(known) if known else None


def _holds_nowhere_else(
    a: sp.Expr, b: sp.Expr, point: dict[sp.Symbol, object], positive: Sequence[sp.Expr]
) -> bool:
    """Whether some admissible root of ``b`` (moving one symbol from ``point``) leaves ``a``
    clearly nonzero."""
    for symbol in sorted(b.free_symbols, key=sp.default_sort_key)[:_SYMBOLS]:
        others = {s: v for s, v in point.items() if s != symbol}
        g = _function(b.xreplace(others), symbol)
        for bracket in _roots(g, _grid(symbol)):
            root = sum(bracket) / 2
            at = {**others, symbol: sp.Float(root, _DIGITS)}
            size_b, value_b = _scale(b, at), g(root)
            if size_b is None or value_b is None:
                continue
            if abs(value_b) > mpmath.mpf(10) ** -20 * max(1, size_b):
                continue  # a pole, not a root
            for moved in _moves(a, b, at):
                if _refutes(a, g, symbol, {**others, **moved}, bracket, positive):
                    return True
    return False


def _moves(
    a: sp.Expr, b: sp.Expr, at: dict[sp.Symbol, object]
) -> Iterator[dict[sp.Symbol, object]]:
    """The point ``at`` as it is, then with one symbol that only ``a`` has moved along its
    grid: ``b`` stays at its root, and ``a`` may be real only elsewhere (a log of
    ``1 - V_E^2/V^2`` at a sample point where ``V < V_E``)."""
    yield {}
    for symbol in sorted(a.free_symbols - b.free_symbols, key=sp.default_sort_key)[:_SYMBOLS]:
        current = at.get(symbol)
        for value in _grid(symbol):
            if current is None or value != current:
                yield {symbol: sp.Float(value, _DIGITS)}


def _refutes(
    a: sp.Expr,
    g: Callable[[mpmath.mpf], mpmath.mpf | None],
    symbol: sp.Symbol,
    others: dict[sp.Symbol, object],
    bracket: tuple[mpmath.mpf, mpmath.mpf],
    positive: Sequence[sp.Expr],
) -> bool:
    """Whether ``a`` is clearly nonzero, and stays so, at the root of ``b`` in ``bracket``
    (along ``symbol``, the rest at ``others``), where every declared positive expression is."""
    at = {**others, symbol: sp.Float(sum(bracket) / 2, _DIGITS)}
    size_a, value_a = _scale(a, at), _real(sp.N(a.xreplace(at), _DIGITS))
    if size_a is None or value_a is None:
        return False
    inside = (_real(sp.N(p.xreplace(at), _DIGITS)) for p in positive)
    if not all(value is not None and value > 0 for value in inside):
        return False
    return abs(value_a) > mpmath.mpf(10) ** -8 * max(1, size_a) and _confirmed(
        a, g, symbol, others, bracket, value_a
    )


def _confirmed(
    a: sp.Expr,
    g: Callable[[mpmath.mpf], mpmath.mpf | None],
    symbol: sp.Symbol,
    others: dict[sp.Symbol, object],
    bracket: tuple[mpmath.mpf, mpmath.mpf],
    value_a: mpmath.mpf,
) -> bool:
    """Whether ``a`` stays the same at the root found to twice the digits. Where ``a`` is
    steep (``m (e^{50 x^2} - e^{100})`` beside ``x^2 - 2``), the root's last digit alone can
    make it large; then it shrinks with every digit gained, and it refutes nothing."""
    with mpmath.workdps(2 * _DIGITS):
        finer = _bisect(g, *bracket, 110)
        if finer is None:
            return False
        at = {**others, symbol: sp.Float(sum(finer) / 2, 2 * _DIGITS)}
        again = _real(sp.N(a.xreplace(at), 2 * _DIGITS))
    return again is not None and abs(again - value_a) <= mpmath.mpf(10) ** -6 * abs(value_a)


def refuted(a: sp.Expr, b: sp.Expr, positive: Sequence[sp.Expr] = ()) -> bool:
    """Whether residuals ``a`` and ``b`` provably do not vanish together: a root of one is
    found at an admissible point where the other is clearly not zero."""
    if a.has(*_DISCONTINUOUS) or b.has(*_DISCONTINUOUS) or a.has(sp.Integral) or b.has(sp.Integral):
        return False
    point = sample_point(a.free_symbols | b.free_symbols, positive)
    if point is None:
        return False
    with mpmath.workdps(_DIGITS):
        return _holds_nowhere_else(a, b, point, positive) or _holds_nowhere_else(
            b, a, point, positive
        )
