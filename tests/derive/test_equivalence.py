"""The equivalence engine: cheap proofs, numeric witnesses, simplify last."""

from __future__ import annotations

import time

import pytest
import sympy as sp

from reentry_exams.derive.equivalence import _witness, doubtful_factor, equivalent, vanishes
from reentry_exams.derive.timelimit import within
from reentry_exams.errors import CheckTimeout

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


def test_the_limit_counts_cpu_time_not_time_on_the_clock() -> None:
    """What a busy machine does to a check: it waits for a core. Waiting is not computing,
    so a check gets the same verdict however busy the machine is."""
    assert within(0.2, lambda: time.sleep(0.5) or "done") == "done"


def test_an_inner_limit_does_not_cancel_the_outer_one() -> None:
    def hang_after_inner_check() -> None:
        within(5, lambda: None)
        while True:  # a computation: the limit counts CPU time, which waiting does not use
            sum(range(1000))

    started = time.perf_counter()
    with pytest.raises(CheckTimeout):
        within(0.5, hang_after_inner_check)
    assert time.perf_counter() - started < 3


gamma_E = sp.Symbol("gamma_E", real=True)
u, w = sp.symbols("u w", real=True)


@pytest.mark.parametrize(
    "expr",
    [
        sp.log(gamma * gamma_E) - sp.log(gamma) - sp.log(gamma_E),  # false for two negative angles
        sp.log(gamma**2) - 2 * sp.log(gamma),  # false for gamma < 0
    ],
)
def test_logarithms_of_real_symbols_are_not_split(expr: sp.Expr) -> None:
    assert not vanishes(expr)


def test_an_equation_is_not_its_square_in_disguise() -> None:
    assert not equivalent((sp.log(gamma**2), 0), (sp.log(gamma), 0))


def test_declared_positive_expressions_let_logarithms_split() -> None:
    # 1 - x > 0 below circular velocity: a derivation declares it, with the assumption's name.
    expr = sp.log((1 - u) / (1 - w)) - sp.log(1 - u) + sp.log(1 - w)
    assert vanishes(expr, positive=(1 - u, 1 - w))
    assert not vanishes(expr)


def test_no_witness_for_assumptions_the_sample_cannot_honour() -> None:
    # |z|^2 + z^2 is 0 for imaginary z; a real sample point would "prove" it nonzero.
    z = sp.Symbol("z", imaginary=True)
    assert not _witness(sp.Abs(z) ** 2 + z**2)
    n = sp.Symbol("n", even=True)
    assert not _witness(sp.cos(sp.pi * n) - 1)


def test_a_wrong_step_is_refuted_without_simplify(monkeypatch: pytest.MonkeyPatch) -> None:
    # dV/dt = -D/m against the mutant dV/dt = -D/m + 1: D = m (1 + dV/dt)... a root of one
    # residual where the other is 1. Found numerically, so simplify is never needed.
    from reentry_exams.derive import equivalence

    def forbidden(*args: object, **kwargs: object) -> sp.Expr:
        raise AssertionError("simplify ran")

    monkeypatch.setattr(equivalence.sp, "simplify", forbidden)
    m, D = sp.symbols("m D", positive=True)
    dVdt = sp.Symbol("dVdt", real=True)
    assert not equivalent(sp.Eq(m * dVdt, -D), sp.Eq(dVdt, -D / m + 1))


def test_a_root_outside_the_declared_domain_refutes_nothing() -> None:
    from reentry_exams.derive.refutation import refuted

    # |V_c - V| = V_c - V below circular velocity (declared positive), so a = b there; the
    # root V = 1 of b lies above V_c = 0.3..0.9, outside the domain, and refutes nothing.
    V, V_c = sp.symbols("V V_c", positive=True)
    b = V - 1
    a = sp.sqrt((V_c - V) ** 2) - (V_c - V) + b
    assert not refuted(a, b, (V_c - V,))
    assert refuted(a, b)  # without the declaration, V = 1 is admissible


def test_a_symbol_only_one_side_has_is_moved_to_where_that_side_is_real() -> None:
    from reentry_exams.derive import equivalence
    from reentry_exams.derive.refutation import refuted
    from reentry_exams.derive.samples import sample_point

    # (11) read with the parentheses meant, V where V_c is meant: ln(1 - V_E^2/V^2) is
    # real only where V > V_E, and the derivations' sample point has V < V_E. At every root
    # of the derivation's side (which has no V) the misread one was complex, so simplify
    # was spent on proving them different. V moved along its grid refutes them. (The
    # sample point here is another: the log is written to be complex at it, either way.)
    LD, R, R_e, V, V_E, V_c = sp.symbols("LD R R_e V V_E V_c", positive=True)
    positive = (V_c**2 - V_E**2,)  # the glide is below circular velocity
    point = sample_point({LD, R, R_e, V, V_E, V_c}, positive)
    assert point is not None
    below = point[V] < point[V_E]
    ratio = V_E**2 / V**2 if below else V**2 / V_E**2
    a = LD + 2 * R / (R_e * sp.log(1 - ratio))
    b = LD + 2 * R / (R_e * sp.log(1 - V_E**2 / V_c**2))
    assert a.xreplace(point).evalf().is_real is False  # complex where the search starts
    assert refuted(a, b, positive)
    assert not equivalence.equivalent(sp.Eq(LD, LD - a), sp.Eq(LD, LD - b), 20.0, positive)
    # Where no admissible V makes the log real, it refutes nothing.
    assert not refuted(a, b, (*positive, V_E**2 - V**2 if below else V**2 - V_E**2))


def test_a_steep_residual_at_a_root_known_to_30_digits_refutes_nothing() -> None:
    from reentry_exams.derive.refutation import refuted

    # Both vanish exactly where x^2 = 2; at the root found to 30 digits, a's steepness
    # (e^100) still makes it about 1e15. At twice the digits it shrinks: no refutation.
    x, m = sp.symbols("x m", positive=True)
    assert not refuted(m * (sp.exp(50 * x**2) - sp.exp(100)), x**2 - 2)
    # A steep residual that truly differs is still refuted.
    assert refuted(m * (sp.exp(50 * x**2) - sp.exp(101)), x**2 - 2)


def test_a_witness_is_taken_inside_the_declared_domain() -> None:
    # |y - x| - (y - x) vanishes where y > x, and only there.
    x, y = sp.symbols("x y", positive=True)
    expr = sp.sqrt((y - x) ** 2) - (y - x)
    assert not _witness(expr, (y - x,))
    assert _witness(expr, (x - y,))


def test_an_equation_that_sets_a_differential_to_zero_is_not_any_other() -> None:
    # dh/dt = 0 (the lowest point) against dV/dt = 0: the ratio dV/dh of two nonzero
    # differentials is a "never-zero factor", but the equations say different things.
    from reentry_exams.latex.symbols import differential as d

    V, h, s, t = sp.symbols("V h s t", positive=True)
    assert equivalent((d(h) / d(t), 0), (d(h) / d(t), 0))
    assert equivalent((d(h) / d(t), 0), (2 * d(h) / d(t), 0))
    assert not equivalent((d(V) / d(t), 0), (d(h) / d(t), 0))
    # dt/dh = 0 says dt = 0, not dh = 0: the same differentials, the other one set to zero.
    assert not equivalent((d(t) / d(h), 0), (d(h) / d(t), 0))
    # What it divides the zero differential by does not matter: dh = 0 is dh/dV = 0.
    assert equivalent((d(h), 0), (d(h) / d(t), 0))
    assert equivalent((d(h) / d(V), 0), (d(h) / d(t), 0))
    # A factor beside the differential that may vanish is not a never-zero one.
    assert not equivalent(((V - s) * d(h), 0), (d(h), 0))
    # An equation that sets a differential to zero is no equation that does not.
    assert not equivalent((d(h) / d(t), 0), (d(h) / d(t), V))
    # Dividing by a differential ratio where the equation says more stays allowed:
    # dV/dt = V dV/ds is ds/dt = V wherever dV is not zero.
    assert equivalent((d(V) / d(t), V * d(V) / d(s)), (d(s) / d(t), V))


def test_a_time_limit_is_not_swallowed_by_except_exception() -> None:
    # SymPy catches Exception in many places; the limit must still stop the computation.
    def stubborn() -> None:
        while True:
            try:
                sum(range(1000))
            except Exception:  # noqa: BLE001,S112 - what SymPy's heuristics do
                continue

    started = time.perf_counter()
    with pytest.raises(CheckTimeout):
        within(0.3, stubborn)
    assert time.perf_counter() - started < 3


def test_a_factor_that_might_be_zero_is_named() -> None:
    # The line divided by sin(gamma_E), with gamma_E only real: not proven, and why.
    gamma_E = sp.Symbol("gamma_E", real=True)
    line = (x * sp.sin(gamma_E), y * sp.sin(gamma_E))
    assert not equivalent(line, (x, y))
    assert doubtful_factor(line, (x, y)) == sp.sin(gamma_E)
    assert doubtful_factor((x / sp.cos(gamma), y / sp.cos(gamma)), (x, y)) == sp.cos(gamma)


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ((x, y), (x, -y)),  # unrelated: the ratio (x - y)/(x + y) is not a simple factor
        ((x * gamma, y), (x, y)),  # the factor is not between the residuals
        ((2 * x, 2 * y), (x, y)),  # equivalent: no factor in doubt
    ],
)
def test_no_factor_is_named_where_none_is_in_doubt(a: tuple, b: tuple) -> None:  # type: ignore[type-arg]
    assert doubtful_factor(a, b) is None


def test_a_factor_the_derivation_declares_positive_is_never_zero() -> None:
    # sin(gamma_E) < 0 for an entry below the horizon: declared once as -sin(gamma_E) > 0,
    # the line divided by it is equivalent, and no factor is left in doubt.
    gamma_E = sp.Symbol("gamma_E", real=True)
    line = (x * sp.sin(gamma_E), y * sp.sin(gamma_E))
    declared = (-sp.sin(gamma_E),)
    assert equivalent(line, (x, y), positive=declared)
    assert doubtful_factor(line, (x, y), positive=declared) is None
    assert not equivalent((x * sp.cos(gamma), y * sp.cos(gamma)), (x, y), positive=declared)


def test_the_cheap_stage_proves_a_plain_factor_and_decides_nothing_else() -> None:
    """A search tries it for every candidate first: a True is a proof, a False only hands
    the candidate on to the whole rule, which may still prove it."""
    from reentry_exams.derive.equivalence import plainly_equivalent

    m, v, t, d = sp.symbols("m V t D", positive=True)
    assert plainly_equivalent((m * v / t, -d), (v / t, -d / m))  # the factor m
    assert not plainly_equivalent((m * v / t, -d), (v / t, d / m))  # another equation
    x = sp.Symbol("x", positive=True)
    trig = (v, sp.sin(2 * x)), (v, 2 * sp.sin(x) * sp.cos(x))
    assert equivalent(*trig) and not plainly_equivalent(*trig)  # the whole rule's to prove
