"""Parachute sizing: the radius for a given descent velocity (document section 3e/3f).

.. math::
    R_p = \\sqrt{\\frac{2 m g}{\\rho V^2 C_{D_p} \\pi}} = \\frac{K}{V}
"""

from __future__ import annotations

import sympy as sp

from derivations.symbols import C_D, C_DEV, D_EV, S_EV, C_Dp, D, D_p, K, R_p, S_p, V, g, m, rho
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    Claim,
    Definition,
    Derivation,
    Formula,
    Given,
    Neglect,
    Solve,
    Step,
    Substitute,
    system,
)

STEADY = Assumption("steady vertical descent", "drag balances weight: $D_p + D_{EV} = m g$")
CAPSULE_DRAG = Assumption(
    "entry-vehicle drag negligible",
    r"$S_{EV} C_{D_{EV}} \ll S_p C_{D_p}$: the vehicle's drag area is dropped",
)
CIRCULAR = Assumption("circular canopy", r"$S_p = \pi R_p^2$", math=system((S_p, sp.pi * R_p**2)))


def _drag(area: sp.Expr, coefficient: sp.Expr) -> sp.Expr:
    return sp.Rational(1, 2) * rho * V**2 * area * coefficient


#: Each drag coefficient, by the drag law $D = \frac{1}{2} \rho V^2 S C_d$ of its body.
DRAG_COEFFICIENTS = (
    Definition(C_Dp, 2 * D_p / (rho * V**2 * S_p), r"$D_p = \frac{1}{2} \rho V^2 S_p C_{D_p}$"),
    Definition(
        C_DEV, 2 * D_EV / (rho * V**2 * S_EV), r"$D_{EV} = \frac{1}{2} \rho V^2 S_{EV} C_{D_{EV}}$"
    ),
)


_K_SQUARED = 2 * m * g / (rho * C_Dp * sp.pi)

chute = Derivation(
    name="parachute",
    title="Parachute radius for a given descent velocity",
    assumptions=(STEADY, CAPSULE_DRAG, CIRCULAR),
    steps=(
        equilibrium := Step(
            "equilibrium",
            Given("vertical equilibrium of a steady descent"),
            system(
                (D_p + D_EV, m * g),
            ),
            note="eq. (13)",
        ),
        Step(
            "drag",
            Given("aerodynamic drag of a body of reference area $S$"),
            system((D, _drag(S_ref, C_D))),
            note="3e: the general formula for drag",
        ),
        drag_law := Step(
            "drag-law",
            Substitute({D_p: _drag(S_p, C_Dp), D_EV: _drag(S_EV, C_DEV)}, DRAG_COEFFICIENTS),
            system(
                (sp.Rational(1, 2) * rho * V**2 * (S_p * C_Dp + S_EV * C_DEV), m * g),
            ),
            source=equilibrium,
            note="eq. (14)",
        ),
        Step(
            "impact-velocity",
            Solve(V**2),
            system(
                (V**2, 2 * m * g / rho / (S_p * C_Dp + S_EV * C_DEV)),
            ),
            note="eq. (15)",
        ),
        Step(
            "parachute-only",
            Neglect({S_EV * C_DEV: 0}, CAPSULE_DRAG),
            system(
                (sp.Rational(1, 2) * rho * V**2 * S_p * C_Dp, m * g),
            ),
            source=drag_law,
            note="eq. (16)",
        ),
        Step("area", Solve(S_p), system((S_p, 2 * m * g / (rho * V**2 * C_Dp))), note="eq. (17)"),
        Step(
            "circular",
            Substitute({S_p: sp.pi * R_p**2}, CIRCULAR),
            system(
                (sp.pi * R_p**2, 2 * m * g / (rho * V**2 * C_Dp)),
            ),
        ),
        radius := Step(
            "radius",
            Solve(R_p),
            system(
                (R_p, sp.sqrt(2 * m * g / (rho * V**2 * C_Dp * sp.pi))),
            ),
            note="eq. (18), first form",
        ),
        radius_constant := Step(
            "radius-constant",
            Given("definition of $K$, the velocity-independent factor of eq. (18)"),
            system((K, sp.sqrt(_K_SQUARED))),
        ),
        radius_over_velocity := Step(
            "radius-over-velocity",
            Substitute(
                {m: K**2 * rho * C_Dp * sp.pi / (2 * g)},
                r"$K^2 = 2 m g/(\rho C_{D_p} \pi)$",
                using=radius_constant,
            ),
            system(
                (R_p, K / V),
            ),
            source=radius,
            note="eq. (18), second form; the document quotes $K = 45.16$ m$^2$/s",
        ),
    ),
)

DERIVATIONS = (chute,)

FORMULAS = {
    "radius": Formula.from_step("radius", radius_over_velocity, "m"),
    "radius_constant": Formula.from_step("radius_constant", radius_constant, "m^2/s"),
}

CLAIMS: dict[str, Claim] = {}
