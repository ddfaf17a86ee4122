"""When two equations say the same thing.

Proofs go from cheap to dear: a rational normal form (``cancel``) settles most
checks in milliseconds, ``simplify`` only the rest. The opposite verdict, *not*
zero, is proven by a witness: the expression evaluated to 40 digits at a point
that satisfies every symbol's assumptions and found clearly nonzero there; that two
equations are *not* equivalent, by a point where one holds and the other does not
(:mod:`.refutation`), before ``simplify`` is tried.
"""

from __future__ import annotations

import cmath
from functools import lru_cache

import sympy as sp

# simplify imports SymPy's unit system the first time it runs (0.2 s); imported with the
# proof engine, it is there already in every check worker forked from this process.
import sympy.physics.units  # noqa: F401

from ..latex.symbols import differentials
from .refutation import refuted
from .samples import DIGITS, sample_point
from .signs import under_signs
from .timelimit import DEFAULT_LIMIT, within

__all__ = (
    "Positive",
    "before_workers",
    "doubtful_factor",
    "equivalent",
    "identical",
    "residual",
    "says_nothing",
    "vanishes",
)


def before_workers() -> None:
    """Import what the proofs import the first time they integrate (manualintegrate and
    risch, 0.15 s), here, once, before several check workers fork: else each of them
    imports it. A run that checks nothing, or checks on one process, is spared it."""
    import sympy.integrals.manualintegrate  # noqa: F401
    import sympy.integrals.risch  # noqa: F401


def carry_out(expr: sp.Expr) -> sp.Expr:
    """``expr`` with its integrals done, by manualintegrate first.

    manualintegrate keeps ``log(1 - x)`` real, where the default algorithm
    returns ``log(x - 1)``, complex for the x < 1 of a glide.
    """

    def integrate(integral: sp.Integral) -> sp.Expr:
        done = integral.doit(manual=True)
        return integral.doit() if done.has(sp.Integral) else done

    return expr.replace(lambda e: isinstance(e, sp.Integral), integrate).doit()


def residual(
    equation: sp.Eq | tuple[sp.Expr, sp.Expr], positive: tuple[sp.Expr, ...] = ()
) -> sp.Expr:
    """``lhs - rhs`` with integrals carried out, and what the declared signs decide of it
    decided: ``|e|`` and the branch of a ``Piecewise`` (:mod:`.signs`), under the symbols'
    assumptions and the ``positive`` expressions of a derivation."""
    lhs, rhs = (equation.lhs, equation.rhs) if isinstance(equation, sp.Eq) else equation
    return under_signs(carry_out(lhs - rhs), positive)


Positive = tuple[sp.Expr, ...]
"""Expressions a derivation declares positive on its physical domain, such as ``1 - x``
for a glide below circular velocity (x = V^2/V_c^2), named by one of its assumptions."""

#: Proofs remembered per process: the same equation met again (a document rebuilt with one
#: line changed, a mutant of it) is not proven twice. Every argument is immutable.
_MEMO = 8192


def _split_logs(expr: sp.Expr, positive: Positive) -> sp.Expr:
    """``log(a b / c)`` as ``log a + log b - log c`` where every factor is known positive.

    Known positive: by the symbols' assumptions, or one of the ``positive``
    expressions. ``expand_log(force=True)`` alone would also split ``log(g^2)``
    into ``2 log g`` for a negative angle g, which is false.
    """

    def known(factor: sp.Expr) -> bool:
        base = factor.base if factor.is_Pow and factor.exp.is_real else factor
        return bool(base.is_positive) or any(sp.expand(base - p) == 0 for p in positive)

    def split(logarithm: sp.log) -> sp.Expr:
        numerator, denominator = sp.fraction(sp.together(logarithm.args[0]))
        factors = [*sp.Mul.make_args(numerator), *sp.Mul.make_args(denominator)]
        if all(known(f) for f in factors):
            return sp.expand_log(logarithm, force=True)
        return logarithm

    return expr.replace(lambda e: isinstance(e, sp.log), split)


@lru_cache(maxsize=_MEMO)
def _cheap(expr: sp.Expr, positive: Positive = ()) -> sp.Expr:
    """A normal form that costs little: logs split where that is true, then a rational function.

    Remembered: a proof asks for the form of the same residual more than once."""
    return sp.cancel(_split_logs(sp.expand_log(expr), positive))


@lru_cache(maxsize=_MEMO)
def _witness(expr: sp.Expr, positive: Positive = ()) -> bool:
    """Whether ``expr`` is provably nonzero at some admissible point (remembered:
    :func:`says_nothing` asks first, and :func:`vanishes` again after its normal form).

    The point is a fixed pseudo-random one inside the declared domain (see
    :mod:`.samples`). The value is compared with the size of the terms, so
    cancellation at 40 digits is not mistaken for a nonzero result.
    """
    point = sample_point(expr.free_symbols, positive)
    if point is None:
        return False
    terms = sp.Add.make_args(expr)
    try:
        value = complex(expr.evalf(DIGITS, subs=point))
        scale = max(abs(complex(t.evalf(DIGITS, subs=point))) for t in terms)
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        return False
    if not (cmath.isfinite(value) and cmath.isfinite(scale)):
        return False
    return abs(value) > 1e-25 * max(scale, 1.0)


@lru_cache(maxsize=_MEMO)
def vanishes(expr: sp.Expr, limit: float = DEFAULT_LIMIT, positive: Positive = ()) -> bool:
    """Whether ``expr`` is identically zero: cheap form, then witness, then simplify; what
    the declared signs decide of it (``|e|``, a ``Piecewise``) decided first."""

    def compute() -> bool:
        decided = under_signs(expr, positive)
        if _cheap(decided, positive) == 0:
            return True
        if _witness(decided, positive):
            return False
        return bool(sp.simplify(_split_logs(decided, positive)) == 0)

    return within(limit, compute)


def says_nothing(expr: sp.Expr, limit: float, positive: Positive) -> bool:
    """:func:`vanishes` for a residual that is most likely not zero (an equation's): the
    witness is tried first, since a value at one point costs less than a normal form. The
    answer is the same either way: no witness is found for a zero expression."""
    return within(limit, lambda: not _witness(expr, positive) and vanishes(expr, limit, positive))


def _stationary(expr: sp.Expr) -> tuple[frozenset[sp.Symbol], sp.Expr] | None:
    """When the residual ``expr`` = 0 says that differentials vanish, which ones and the
    factor beside them: its numerator is differentials times factors free of them (``dh``,
    ``m dV``); not ``ds - V dt``, nor ``dV (ds - V dt)``, which says ``ds = V dt`` where
    ``dV`` is not zero. None when it says no such thing."""
    numerator, _ = sp.fraction(sp.together(expr))
    factors = sp.Mul.make_args(numerator)
    bare = [f for f in factors if (f.base if f.is_Pow else f) in differentials(f)]
    rest = [f for f in factors if f not in bare]
    if not bare or any(differentials(f) for f in rest):
        return None
    return frozenset((f.base if f.is_Pow else f) for f in bare), sp.Mul(*rest)


def _factors(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """The factors of ``expr``'s numerator and of its denominator, once it is factored."""
    numerator, denominator = sp.fraction(sp.factor(expr))
    return (*sp.Mul.make_args(numerator), *sp.Mul.make_args(denominator))


def _declared(base: sp.Expr, positive: Positive) -> bool:
    """Whether ``base`` or its negative is one of the expressions the derivation declares
    positive (``-gamma_E`` for an entry below the horizon, ``1 - x``): it is never zero."""
    return any(sp.expand(base - p) == 0 or sp.expand(base + p) == 0 for p in positive)


def _never_zero(factor: sp.Expr, positive: Positive = ()) -> bool:
    """Whether ``factor`` is finite and nonzero wherever the symbols' assumptions and the
    derivation's declared positive expressions hold: by SymPy's assumptions, or factor by
    factor of its numerator and denominator."""
    if factor.is_zero is False and factor.is_finite:
        return True
    if not positive:
        return False
    for part in _factors(factor):
        base = part.base if part.is_Pow and part.exp.is_Integer else part
        if not ((base.is_zero is False and base.is_finite) or _declared(base, positive)):
            return False
    return True


def _first_stage(first: sp.Expr, second: sp.Expr, limit: float, positive: Positive) -> bool | None:
    """What the cheap stage of :func:`equivalent` decides of two residuals: True or False,
    or None when only the costly stage (refutation, then ``simplify``) can."""
    first_zero = says_nothing(first, limit, positive)
    second_zero = says_nothing(second, limit, positive)
    if first_zero or second_zero:
        return first_zero and second_zero
    # Differentials are nonzero (Leibniz), so a ratio of them is a never-zero factor; but an
    # equation that sets a differential to zero (dh/dt = 0, the lowest point) is not met
    # under that rule at all: dt/dh = 0 would pass for dh/dt = 0. Such an equation is
    # equivalent only to another that sets the same differentials to zero, whatever it
    # divides them by (dh = 0, dh/dV = 0), beside a factor that differs by a never-zero one.
    cheap = (_cheap(first, positive), _cheap(second, positive))
    one, other = _stationary(cheap[0]), _stationary(cheap[1])
    if one is not None or other is not None:
        if one is None or other is None:
            return False
        return one[0] == other[0] and _never_zero(_cheap(one[1] / other[1], positive), positive)
    if _never_zero(_cheap(first / second, positive), positive):
        return True
    return None


@lru_cache(maxsize=_MEMO)
def equivalent(
    a: sp.Eq | tuple[sp.Expr, sp.Expr],
    b: sp.Eq | tuple[sp.Expr, sp.Expr],
    limit: float = DEFAULT_LIMIT,
    positive: Positive = (),
) -> bool:
    """Whether equation ``a`` is equation ``b`` times a factor that is never zero.

    ``m dV/dt = -D`` and ``dV/dt = -D/m`` are equivalent (factor m > 0); so are
    ``dV/dgamma = -V D/L`` and ``dV/V = -(D/L) dgamma`` (factor dgamma/V). An equation that
    sets differentials to zero is equivalent only to one that sets the same ones to zero:
    ``dh = 0`` is ``dh/dt = 0``; ``dV/dt = 0`` and ``dt/dh = 0`` are not.
    Two identities are equivalent; an identity and an equation are not.
    """

    def compute() -> bool:
        first, second = residual(a, positive), residual(b, positive)
        decided = _first_stage(first, second, limit, positive)
        if decided is not None:
            return decided
        if refuted(first, second, positive):
            return False
        ratio = sp.simplify(_split_logs(sp.expand_log(first / second), positive))
        return _never_zero(ratio, positive)

    return within(limit, compute)


@lru_cache(maxsize=_MEMO)
def plainly_equivalent(
    a: sp.Eq | tuple[sp.Expr, sp.Expr],
    b: sp.Eq | tuple[sp.Expr, sp.Expr],
    limit: float = DEFAULT_LIMIT,
    positive: Positive = (),
) -> bool:
    """Whether :func:`equivalent`'s first, cheap stage alone proves ``a`` and ``b``
    equivalent. True is a proof; False says only that the cheap stage does not (a search
    tries this for every candidate first, and the whole rule after)."""
    return bool(
        within(
            limit,
            lambda: _first_stage(residual(a, positive), residual(b, positive), limit, positive),
        )
    )


@lru_cache(maxsize=_MEMO)
def identical(
    a: sp.Eq | tuple[sp.Expr, sp.Expr],
    b: sp.Eq | tuple[sp.Expr, sp.Expr],
    limit: float = DEFAULT_LIMIT,
    positive: Positive = (),
) -> bool:
    """Whether equation ``a`` is equation ``b`` itself, its sides perhaps swapped.

    Stricter than :func:`equivalent`: the factor between the residuals must be 1 or -1,
    so that a step that divides by 42 is not the step that divides by ``m``.
    """

    def compute() -> bool:
        first, second = residual(a, positive), residual(b, positive)
        return vanishes(first - second, limit, positive) or vanishes(
            first + second, limit, positive
        )

    return within(limit, compute)


@lru_cache(maxsize=_MEMO)
def doubtful_factor(
    a: sp.Eq | tuple[sp.Expr, sp.Expr],
    b: sp.Eq | tuple[sp.Expr, sp.Expr],
    limit: float = DEFAULT_LIMIT,
    positive: Positive = (),
) -> sp.Expr | None:
    """When equation ``a`` is ``b`` times a factor that might be zero, and so is not proven
    equivalent, that factor: the part of it the symbols' assumptions do not make nonzero.

    Only a product of simple factors counts, each in one symbol and free of differentials
    (``\\sin\\gamma_E``, ``\\cos\\gamma``): two unrelated equations have a ratio too, but
    not one of that kind. None when there is no such factor.
    """

    def compute() -> sp.Expr | None:
        first, second = residual(a, positive), residual(b, positive)
        if says_nothing(first, limit, positive) or says_nothing(second, limit, positive):
            return None
        doubtful = []
        for factor in _factors(_cheap(first / second, positive)):
            base = factor.base if factor.is_Pow and factor.exp.is_number else factor
            if base.is_number or _never_zero(base, positive):
                continue
            if differentials(base) or len(base.free_symbols) != 1:
                return None
            doubtful.append(base)
        return sp.Mul(*doubtful) if doubtful else None

    return within(limit, compute)
