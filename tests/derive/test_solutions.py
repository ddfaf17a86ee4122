"""The cheap solutions of a linear equation are ``sympy.solve``'s, for every equation the
derivations solve: a Solve step's, a separation's, and each line a substitution rests on."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import sympy as sp

from reentry_exams.derive import Derivation, Given, Solve, Step, Substitute, system
from reentry_exams.derive.calculus import Separate
from reentry_exams.derive.equivalence import residual, vanishes
from reentry_exams.derive.operations import equation
from reentry_exams.derive.solutions import _linear, solutions
from reentry_exams.latex.symbols import differential

from .test_derivations import REGISTRY

Case = tuple[str, sp.Expr | sp.Eq, sp.Expr]


def _lines(derivation: Derivation, index: int, on: int | None) -> tuple[sp.Eq, ...]:
    lines = derivation.input_of(index)
    return lines if on is None else (lines[on - 1],)


def _asked() -> Iterator[Case]:
    """Every equation checking the derivations solves, with what it solves for: more than
    it asks (a substitution tries its lines only until one backs the replacement)."""
    for derivation in REGISTRY.derivations.values():
        for index, step in enumerate(derivation.steps):
            operation, where = step.operation, f"{derivation.name}/{step.name}"
            if isinstance(operation, Solve):
                for line in _lines(derivation, index, operation.on):
                    yield where, line, operation.symbol
            if isinstance(operation, Separate):
                dx, dy = differential(operation.dependent), differential(operation.independent)
                rate = sp.Symbol("rate")
                for line in _lines(derivation, index, operation.on):
                    yield where, equation(line.lhs, line.rhs).subs(dx, rate * dy), rate
            if isinstance(operation, Substitute):
                lines = [line for used in operation.uses for line in used.result]
                for old in operation.mapping:
                    for number, line in enumerate(lines, 1):
                        difference = residual(line)
                        if vanishes(difference, 20, derivation.positive):
                            continue
                        yield f"{where} {old} line {number}", difference, old
                        free = sp.Dummy()
                        yield f"{where} {old} line {number}, bare", difference.subs(old, free), free


ASKED = list(_asked())


def _solved(equation: sp.Expr | sp.Eq, symbol: sp.Expr) -> list[sp.Expr] | type[Exception]:
    try:
        return sp.solve(equation, symbol)  # type: ignore[no-any-return]
    except (NotImplementedError, ValueError) as error:
        return type(error)


@pytest.mark.parametrize(("where", "equation", "symbol"), ASKED, ids=[c[0] for c in ASKED])
def test_the_derivations_equations_have_sympys_solutions(
    where: str, equation: sp.Expr | sp.Eq, symbol: sp.Expr
) -> None:
    expected = _solved(equation, symbol)
    if isinstance(expected, type):
        with pytest.raises(expected):
            solutions(equation, symbol)
        return
    assert sp.srepr(solutions(equation, symbol)) == sp.srepr(expected)


def test_most_of_them_take_the_cheap_path() -> None:
    """The comparison above tests the cheap path, not only SymPy against itself."""
    residuals = [(e.lhs - e.rhs if isinstance(e, sp.Eq) else e, s) for _, e, s in ASKED]
    cheap = [r for r in residuals if _linear(*r) is not None]
    assert len(cheap) >= 3 * len(ASKED) // 4


V, g, h, m, a, b = sp.symbols("V g h m a b", positive=True)
x, y = sp.symbols("x y", real=True)
z = sp.Symbol("z")
dV, dt = differential(V), differential(sp.Symbol("t", positive=True))


@pytest.mark.parametrize(
    ("equation", "symbol"),
    [
        (sp.Eq(V**2, 2 * g * h), V),  # the negative root is no speed
        (sp.Eq(x**2, 2 * g * h), x),  # both roots, in SymPy's order
        (sp.Eq(x**2, -g, evaluate=False), x),  # no real root
        (sp.Eq(z**2, -g), z),
        (sp.Eq(x**2, -g), x),  # False already
        (sp.Eq(m * dV / dt, -g), dt),
        (sp.Eq(a / x, 0, evaluate=False), x),  # no finite x
        (sp.Eq(sp.sqrt(V), a), V),
        (sp.Eq(sp.sqrt(x), -a), x),  # sqrt(x) is never negative: no solution
        (sp.Eq(sp.sqrt(z), y), z),  # the sign of y decides: SymPy's to say
        (sp.Eq(V**2 * a / 2, g * m), V**2),
        (V**2 + g, V**2),  # V^2 is the unknown: SymPy does not ask whether it is positive
        (sp.Eq(a * x + b, a * y - b * x), x),
        (sp.Eq(a * (x + 1), b), x),  # linear, but not term by term as written
        (sp.Eq(V, -a, evaluate=False), V),  # ruled out by V > 0
        (sp.Eq(g * h, a), V),  # V is not in it
        (sp.Eq(x + 1 / x, a), x),  # x and 1/x: not linear in one power
        (sp.Eq(sp.log(V), a), V),
        (sp.Eq(0.5 * x, a), x),  # a float: SymPy makes it rational and back
        (sp.Eq(sp.I * x, a, evaluate=False), x),
    ],
)
def test_a_small_equation_has_sympys_solutions(equation: sp.Eq, symbol: sp.Expr) -> None:
    assert sp.srepr(solutions(equation, symbol)) == sp.srepr(sp.solve(equation, symbol))


def test_a_wrong_solve_step_still_fails() -> None:
    law = Step("law", Given("a steady descent"), system((m * g, a * V**2)))
    right = Step("speed", Solve(V), system((V, sp.sqrt(g) * sp.sqrt(m) / sp.sqrt(a))))
    wrong = Step("speed", Solve(V), system((V, 2 * sp.sqrt(g) * sp.sqrt(m) / sp.sqrt(a))))
    assert Derivation("fall", "fall", (), (law, right)).check_step(1, 20).holds
    outcome = Derivation("fall", "fall", (), (law, wrong)).check_step(1, 20)
    assert not outcome.holds and outcome.line == 1
    assert outcome.produced == right.result


def test_the_figures_laws_solve_as_sympy_does(monkeypatch: pytest.MonkeyPatch) -> None:
    """The dual skip's laws (``derivations/skip_trajectory.py``) solve with the cheap path
    too: each equation they solve gives SymPy's own expressions, so the figure is drawn
    from what ``sympy.solve`` would have given."""
    from derivations import skip_trajectory

    asked: list[tuple[sp.Eq | sp.Expr, sp.Expr]] = []

    def recorded(equation: sp.Eq | sp.Expr, symbol: sp.Expr) -> list[sp.Expr]:
        asked.append((equation, symbol))
        return solutions(equation, symbol)

    monkeypatch.setattr(skip_trajectory, "solutions", recorded)
    skip_trajectory.skip_laws.__wrapped__()
    assert len(asked) == 4
    for said, symbol in asked:
        assert sp.srepr(solutions(said, symbol)) == sp.srepr(sp.solve(said, symbol))
    cheap = [(e, s) for e, s in asked if _linear(e.lhs - e.rhs, s) is not None]
    assert len(cheap) == 3  # the angle's equation, a product, goes to sympy.solve itself
