"""The equivalence engine: cheap proofs, numeric witnesses, simplify last."""

from __future__ import annotations

import time

import pytest
import sympy as sp

from reentry_exams.equivalence import equivalent, vanishes
from reentry_exams.errors import CheckTimeout
from reentry_exams.timelimit import within

x, y = sp.symbols("x y", positive=True)
gamma = sp.Symbol("gamma", real=True)


@pytest.mark.parametrize(
    "expr",
    [
        (x + y) ** 2 - x**2 - 2 * x * y - y**2,
        sp.log(x * y) - sp.log(x) - sp.log(y),
        sp.sin(gamma) ** 2 + sp.cos(gamma) ** 2 - 1,  # needs simplify: the witness is ~0
        sp.exp(sp.log(x) / 2) - sp.sqrt(x),
    ],
)
def test_identities_vanish(expr: sp.Expr) -> None:
    assert vanishes(expr)


@pytest.mark.parametrize(
    "expr",
    [x - 1, sp.log(1 - x) - sp.log(x - 1), sp.sin(gamma) - gamma, x * y - x - y + 1 - 1e-12 * x],
)
def test_non_identities_do_not(expr: sp.Expr) -> None:
    assert not vanishes(expr)


def test_equivalent_up_to_a_never_zero_factor() -> None:
    V, m, D = sp.symbols("V m D", positive=True)
    dVdt = sp.Symbol("dVdt", real=True)
    assert equivalent(sp.Eq(m * dVdt, -D), sp.Eq(dVdt, -D / m))
    assert not equivalent(sp.Eq(m * dVdt, -D), sp.Eq(dVdt, -2 * D / m))
    # an identity is not equivalent to an equation
    assert not equivalent((V, V), sp.Eq(V, m))
    assert equivalent((V, V), (m, m))


def test_an_inner_limit_does_not_cancel_the_outer_one() -> None:
    def hang_after_inner_check() -> None:
        within(5, lambda: None)
        while True:
            time.sleep(0.01)

    started = time.perf_counter()
    with pytest.raises(CheckTimeout):
        within(0.5, hang_after_inner_check)
    assert time.perf_counter() - started < 3
