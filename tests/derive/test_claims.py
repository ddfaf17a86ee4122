"""The claims' cheap computations against the costly ones they replace: the same
expressions (srepr), and a false statement still comes out false."""

from __future__ import annotations

import sympy as sp
from sympy.simplify.fu import TR8

from derivations import atmosphere, ballistic, gliding, skipping
from derivations.symbols import LD, V_E, R_e, R_gas, T, V_c, g, g_0, gamma, gamma_E, h, rho_0

_INVERSE_SQUARE = g_0 * R_e**2 / (R_e + h) ** 2


def _by_dsolve(gravity: sp.Expr) -> sp.Expr:
    """What the claim computed before: dsolve's linear hint, checked by checkodesol."""
    rho = sp.Function("rho")
    ode = sp.Eq(sp.diff(R_gas * T * rho(h), h), -rho(h) * gravity)
    solution = sp.dsolve(ode, rho(h), hint="1st_linear", ics={rho(0): rho_0})
    assert sp.checkodesol(ode, solution)[0]
    return solution.rhs


def test_the_density_profile_is_dsolves() -> None:
    for gravity in (g, _INVERSE_SQUARE):
        assert sp.srepr(atmosphere._density_profile(gravity)) == sp.srepr(_by_dsolve(gravity))
    # Another law than the claim's: the same function, if not written the same.
    linear = g_0 * (1 - h / R_e)
    difference = atmosphere._density_profile(linear) - _by_dsolve(linear)
    assert sp.simplify(difference) == 0


def test_the_ratio_of_the_profiles_is_simplifys_and_constant_only_for_constant_gravity() -> None:
    reference = rho_0 * sp.exp(-g_0 * h / (R_gas * T))
    quotient = atmosphere._density_profile(_INVERSE_SQUARE) / reference
    ratio = atmosphere._one_exponential(quotient)
    assert sp.srepr(ratio) == sp.srepr(sp.simplify(quotient))
    assert sp.cancel(sp.diff(ratio, h) / ratio) != 0
    # Had constant T alone given the exponential law, the claim would have found it.
    same = atmosphere._one_exponential(atmosphere._density_profile(g_0) / reference)
    assert same == 1 and sp.cancel(sp.diff(same, h) / same) == 0


def test_the_product_to_sum_rule_proves_the_exit_identity_and_no_other() -> None:
    outside = sp.cos(gamma) - sp.cos(gamma_E)
    product = -2 * sp.sin((gamma + gamma_E) / 2) * sp.sin((gamma - gamma_E) / 2)
    assert TR8(product - outside) == 0 == sp.simplify(sp.expand_trig(product - outside))
    assert TR8(-product - outside) != 0
    assert TR8(2 * sp.sin((gamma + gamma_E) / 2) * sp.cos((gamma - gamma_E) / 2) - outside) != 0
    fast = sp.solve(product, gamma, simplify=False)
    assert sp.srepr(fast) == sp.srepr(sp.solve(product, gamma))


def test_the_exit_angle_claim_is_computed() -> None:
    result = skipping._exit_angle_is_minus_entry_angle()
    assert result.holds and r"- \gamma_{E} + 2 \pi" in result.detail


def test_the_stationary_density_is_solves_on_the_sum() -> None:
    law = ballistic.deceleration_law.result[0]
    deceleration = -ballistic._rate(law, ballistic.V, ballistic.t)
    velocity = ballistic.velocity_law.result[0].rhs
    along = deceleration.subs(ballistic.V, velocity).subs(
        ballistic.B, ballistic.m / (ballistic.C_D * ballistic.S_ref)
    )
    slope = sp.diff(along.subs(sp.sin(gamma_E), -ballistic.sigma), ballistic.rho)
    fast = sp.solve(sp.factor_terms(slope), ballistic.rho)
    assert sp.srepr(fast) == sp.srepr(sp.solve(slope, ballistic.rho))


def test_the_range_limit_in_epsilon_is_the_limit_in_the_entry_velocity() -> None:
    entry = V_c * sp.sqrt(1 - gliding._SHORT_OF_CIRCULAR)
    ratio = gliding.range_ratio_divided.result[0].rhs
    assert gliding._range_grows_without_bound().holds
    assert sp.limit(ratio, V_E, V_c, "-") is sp.oo
    # A range that stays bounded is found bounded both ways.
    bounded = LD * (1 - V_E**2 / V_c**2)
    near = sp.limit(bounded.subs(V_E, entry), gliding._SHORT_OF_CIRCULAR, 0, "+")
    assert near == sp.limit(bounded, V_E, V_c, "-") == 0
