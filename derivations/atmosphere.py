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
    """rho(h) from d(rho R T)/dh = -rho g(h) at constant T, with rho(0) = rho_0."""
    rho = sp.Function("rho")
    ode = sp.Eq(sp.diff(R_gas * T * rho(h), h), -rho(h) * gravity)
    # The default hint (separable) answers implicitly in log(rho); the linear one explicitly.
    solution = sp.dsolve(ode, rho(h), hint="1st_linear", ics={rho(0): rho_0})
    solves, _ = sp.checkodesol(ode, solution)
    if solution.lhs != rho(h) or not solves:
        raise ValueError(f"dsolve gave {solution}, not a solution of {ode}")
    return solution.rhs


def _assumes_constant_temperature_and_gravity() -> ClaimResult:
    constant = _density_profile(g)
    scale_height = R_gas * T / g
    exponential = sp.simplify(constant - rho_0 * sp.exp(-h / scale_height)) == 0
    inverse_square = _density_profile(g_0 * R_e**2 / (R_e + h) ** 2)
    ratio = sp.simplify(inverse_square / (rho_0 * sp.exp(-g_0 * h / (R_gas * T))))
    still_exponential = sp.simplify(sp.diff(ratio, h)) == 0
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
    ),
}
