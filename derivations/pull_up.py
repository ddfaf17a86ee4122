"""The lowest point of a skip: its density and its altitude (document 4c).

.. math::
    \\rho_p = \\sin^2\\left(\\frac{\\gamma_E}{2}\\right) \\frac{4\\beta}{g} \\frac{W/S}{C_L},
    \\quad h_p = -H \\ln\\frac{\\rho_p}{\\rho_0}
"""

from __future__ import annotations

import sympy as sp

from derivations import skipping
from derivations.symbols import C_L, V_E, H, W, beta, g, gamma, gamma_E, h, h_p, rho, rho_0, rho_p
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    Claim,
    ClaimResult,
    Definition,
    Derivation,
    Formula,
    Given,
    Identity,
    Solve,
    Step,
    Substitute,
    system,
)

#: beta is 1/H, as in the skip.
DEFINITIONS = dict(skipping.DEFINITIONS)

LOWEST_POINT = Assumption(
    "the lowest point",
    r"at the lowest point $dh/dt = V \sin\gamma = 0$, so $\gamma = 0$",
    math=system((gamma, 0)),
)
PULL_UP_DENSITY = Definition(rho_p, rho, r"$\rho_p$, the density at the lowest point")
PULL_UP_ALTITUDE = Definition(h_p, h, "$h_p$, the altitude of the lowest point")
HALF_ANGLE = Identity(r"$1 - \cos\gamma_E = 2 \sin^2(\gamma_E/2)$")

pull_up = Derivation(
    name="pull-up",
    title="Density and altitude of the lowest point of a skip",
    assumptions=(skipping.CONSTANT_CL, skipping.ISOTHERMAL, skipping.EMPTY_TOP, LOWEST_POINT),
    steps=(
        Step(
            "angle-law",
            Given("the angle law of the skip, eq. (29)"),
            skipping.angle_law.result,
            note="eq. (29)",
        ),
        Step(
            "lowest-point",
            Substitute({gamma: 0}, LOWEST_POINT),
            system((1 - sp.cos(gamma_E), g / (2 * beta) * rho / ((W / S_ref) / C_L))),
            note="eq. (32)",
        ),
        Step(
            "named",
            Substitute({rho: rho_p}, PULL_UP_DENSITY),
            system((1 - sp.cos(gamma_E), g / (2 * beta) * rho_p / ((W / S_ref) / C_L))),
        ),
        solved := Step(
            "solved",
            Solve(rho_p),
            system((rho_p, (1 - sp.cos(gamma_E)) * 2 * beta / g * (W / S_ref) / C_L)),
        ),
        density_law := Step(
            "density",
            Substitute({sp.cos(gamma_E): 1 - 2 * sp.sin(gamma_E / 2) ** 2}, HALF_ANGLE),
            system((rho_p, sp.sin(gamma_E / 2) ** 2 * 4 * beta / g * (W / S_ref) / C_L)),
            note=r"eq. (33): $2 \sin^2(\gamma_E/2) \frac{2\beta}{g} \frac{W/S}{C_L} "
            r"= \sin^2(\gamma_E/2) \frac{4\beta}{g} \frac{W/S}{C_L}$",
        ),
        exponential_atmosphere := Step(
            "exponential-atmosphere",
            Given(r"isothermal exponential atmosphere, $\beta = 1/H$"),
            system(
                (rho, rho_0 * sp.exp(-beta * h)),
                (beta, 1 / H),
            ),
            note="eq. (34)",
        ),
        scale_height := Step(
            "scale-height",
            Substitute({beta: 1 / H}, r"$\beta = 1/H$", on=1, using=exponential_atmosphere),
            system((rho, rho_0 * sp.exp(-h / H))),
            note="eq. (34), second form",
        ),
        Step(
            "at-lowest-point",
            Substitute({rho: rho_p, h: h_p}, (PULL_UP_DENSITY, PULL_UP_ALTITUDE)),
            system((rho_p, rho_0 * sp.exp(-h_p / H))),
        ),
        altitude_law := Step(
            "altitude",
            Solve(h_p),
            system((h_p, -H * sp.log(rho_p / rho_0))),
            note="eq. (35)",
        ),
    ),
)

DERIVATIONS = (pull_up,)

FORMULAS = {
    "density": Formula.from_step("density", density_law, "kg/m^3"),
    "altitude": Formula.from_step("altitude", altitude_law, "m"),
}


def _density_free_of_entry_velocity() -> ClaimResult:
    density = density_law.result[0].rhs
    derivative = sp.simplify(sp.diff(density, V_E))
    free = V_E not in density.free_symbols
    return ClaimResult(
        derivative == 0 and free,
        f"$\\rho_p = {sp.latex(density)}$, "
        f"$\\partial \\rho_p/\\partial V_E = {sp.latex(derivative)}$",
    )


CLAIMS = {
    "density_independent_of_entry_velocity": Claim(
        "density_independent_of_entry_velocity",
        "the density at the lowest point of a skip does not depend on the entry velocity",
        (skipping.NO_WEIGHT, skipping.CONSTANT_CL, skipping.ISOTHERMAL, skipping.EMPTY_TOP),
        _density_free_of_entry_velocity,
        reasons=(("this is independent of the entrance velocity", True),),
    ),
}
