"""The isothermal exponential atmosphere and what it assumes (document 1f).

Hydrostatic equilibrium ``dp/dh = -rho g`` with the ideal gas law ``p = rho R T``
gives ``rho = rho_0 exp(-h/H)``, ``H = R T/g``, only if both T and g are constant.
"""

from __future__ import annotations

import sympy as sp

from derivations.symbols import R_e, R_gas, T, g, g_0, h, rho_0
from reentry_exams.derive import Assumption, Claim, ClaimResult

HYDROSTATIC = Assumption("hydrostatic equilibrium", r"$dp/dh = -\rho g$")
IDEAL_GAS = Assumption("ideal gas", r"$p = \rho R T$")
CONSTANT_T = Assumption("constant temperature", "$T$ does not vary with $h$")


def _density_profile(gravity: sp.Expr) -> sp.Expr:
    """rho(h) from d(rho R T)/dh = -rho g(h) at constant T, with rho(0) = rho_0.

    The equation is linear, ``rho' = -P rho`` with ``P = g/(R T)``: its solutions are
    ``C exp(-G)``, G an antiderivative of P, and ``rho(0) = rho_0`` gives
    ``C = rho_0 exp(G(0))`` (the form dsolve's 1st_linear hint gives, at a tenth of its
    cost). The result is checked by substitution into the equation and at h = 0.
    """
    # Risch is what costs in integrate; an antiderivative found otherwise is checked below.
    antiderivative = sp.factor(sp.integrate(gravity / (R_gas * T), h, risch=False))
    if antiderivative.has(sp.Integral):
        raise ValueError(f"no antiderivative of {gravity / (R_gas * T)} in {h}")
    profile = rho_0 * sp.exp(antiderivative.subs(h, 0)) * sp.exp(-antiderivative)
    residual = sp.diff(R_gas * T * profile, h) + profile * gravity
    if sp.simplify(residual) != 0 or profile.subs(h, 0) != rho_0:
        raise ValueError(f"{profile} does not solve d(rho R T)/dh = -rho ({gravity})")
    return profile


def _one_exponential(expr: sp.Expr) -> sp.Expr:
    """A product of exponentials as one, its exponent factored (as simplify leaves it)."""
    combined = sp.powsimp(expr, combine="exp")
    return combined.replace(lambda e: isinstance(e, sp.exp), lambda e: sp.exp(sp.factor(e.exp)))


def _assumes_constant_temperature_and_gravity() -> ClaimResult:
    constant = _density_profile(g)
    scale_height = R_gas * T / g
    exponential = sp.simplify(constant - rho_0 * sp.exp(-h / scale_height)) == 0
    inverse_square = _density_profile(g_0 * R_e**2 / (R_e + h) ** 2)
    ratio = _one_exponential(inverse_square / (rho_0 * sp.exp(-g_0 * h / (R_gas * T))))
    # The ratio is constant where its logarithmic derivative vanishes: a rational function
    # of h here, zero exactly when its cancelled form is.
    growth = sp.cancel(sp.diff(ratio, h) / ratio)
    if not growth.is_rational_function(h):
        raise ValueError(f"the ratio {ratio} is no exponential of a rational function of h")
    still_exponential = growth == 0
    # The law needs both when constant T and g give it, and constant T alone does not.
    needs_both = exponential and not still_exponential
    return ClaimResult(
        needs_both,
        f"constant $T$ and $g$: $\\rho = {sp.latex(constant)}$, "
        f"{'exponential' if exponential else 'not exponential'} with "
        f"$H = {sp.latex(scale_height)}$; constant $T$ and "
        f"$g = {sp.latex(g_0 * R_e**2 / (R_e + h) ** 2)}$: $\\rho = {sp.latex(inverse_square)}$, "
        f"whose ratio to $\\rho_0 e^{{-g_0 h/(R T)}}$ is ${sp.latex(ratio)}$, "
        f"{'constant' if still_exponential else 'not constant'} in $h$",
    )


CLAIMS = {
    "assumes_constant_temperature_and_gravity": Claim(
        "assumes_constant_temperature_and_gravity",
        "the exponential atmosphere rests on a constant temperature and a constant gravity",
        (HYDROSTATIC, IDEAL_GAS, CONSTANT_T),
        _assumes_constant_temperature_and_gravity,
        reasons=(("it only assumes constant temperature", False),),
    ),
}
