"""Ballistic entry after Allen and Eggers: straight line, gravity neglected (document 1a, 1j).

.. math::
    V = V_E \\exp\\left(\\frac{\\rho}{2 B \\beta \\sin\\gamma_E}\\right), \\quad
    B = \\frac{m}{C_D S}, \\quad
    \\left(-\\frac{dV}{dt}\\right)_{max} = \\frac{\\beta V_E^2 |\\sin\\gamma_E|}{2 e}
"""

from __future__ import annotations

import sympy as sp

from derivations import eom
from derivations.symbols import (
    C_D,
    V_E,
    B,
    D,
    L,
    V,
    V_c,
    beta,
    g,
    gamma,
    gamma_E,
    h,
    m,
    r,
    rho,
    rho_0,
    rho_E,
    t,
)
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    ChangeVariable,
    Claim,
    ClaimResult,
    Definition,
    Derivation,
    Divide,
    Integrate,
    Neglect,
    Separate,
    Solve,
    Step,
    Substitute,
    system,
)
from reentry_exams.derive import differential as d

NO_LIFT = Assumption("ballistic flight", "no lift: $L = 0$")
NO_GRAVITY = Assumption(
    "gravity negligible",
    "the gravity terms are small against drag and against the inertia of the flight path "
    r"(Allen-Eggers): $m g \sin\gamma \ll D$, $g \cos\gamma \left(1 - V^2/V_c^2\right) \to 0$",
)
STRAIGHT = Assumption(
    "straight-line flight",
    r"$\gamma = \gamma_E$ is constant (follows from $d\gamma/dt = 0$)",
    math=system((gamma, gamma_E)),
)
EXPONENTIAL = Assumption("exponential atmosphere", r"$\rho = \rho_0 \exp(-\beta h)$")
EMPTY_TOP = Assumption("top of the atmosphere", r"the density at entry $\rho_E \approx 0$")
DRAG = Definition(C_D, 2 * D / (rho * V**2 * S_ref), r"$D = \frac{1}{2} \rho V^2 C_d S$")
BALLISTIC_COEFFICIENT = Definition(B, m / (C_D * S_ref), "$B = m/(C_d S)$")

_BALLISTIC = system(
    (m * d(V) / d(t), -D),
    (m * V * d(gamma) / d(t), 0),
    (d(h) / d(t), V * sp.sin(gamma)),
    (d(r) / d(t), d(h) / d(t)),
)

ballistic = Derivation(
    name="ballistic",
    title="Velocity along a straight-line ballistic entry (Allen-Eggers)",
    assumptions=(NO_LIFT, NO_GRAVITY, STRAIGHT, EXPONENTIAL, EMPTY_TOP),
    steps=(
        eom.start(),
        no_lift := Step(
            "no-lift",
            Neglect({L: 0}, NO_LIFT),
            system(
                (m * d(V) / d(t), -D - m * g * sp.sin(gamma)),
                (m * V * d(gamma) / d(t), -m * g * sp.cos(gamma) * (1 - V**2 / V_c**2)),
                eom.EQUATIONS[2],
                eom.EQUATIONS[3],
            ),
        ),
        without_gravity := Step("ballistic", Neglect({g: 0}, NO_GRAVITY), _BALLISTIC),
        straight_line := Step(
            "straight-line",
            Substitute({gamma: gamma_E}, STRAIGHT),
            system(
                (m * d(V) / d(t), -D),
                (m * V * d(gamma) / d(t), 0),
                (d(h) / d(t), V * sp.sin(gamma_E)),
                (d(r) / d(t), d(h) / d(t)),
            ),
        ),
        Step(
            "drag-law",
            Substitute({D: sp.Rational(1, 2) * rho * V**2 * C_D * S_ref}, DRAG, on=1),
            system(
                (m * d(V) / d(t), -sp.Rational(1, 2) * rho * V**2 * C_D * S_ref),
            ),
        ),
        Step(
            "ballistic-coefficient",
            Substitute({m: B * C_D * S_ref}, BALLISTIC_COEFFICIENT),
            system(
                (B * C_D * S_ref * d(V) / d(t), -sp.Rational(1, 2) * rho * V**2 * C_D * S_ref),
            ),
        ),
        deceleration_law := Step(
            "deceleration", Divide(C_D * S_ref), system((B * d(V) / d(t), -rho * V**2 / 2))
        ),
        Step(
            "per-altitude",
            Substitute(
                {d(t): d(h) / (V * sp.sin(gamma_E))},
                r"$dh/dt = V \sin\gamma_E$",
                using=straight_line,
            ),
            system(
                (B * V * sp.sin(gamma_E) * d(V) / d(h), -rho * V**2 / 2),
            ),
        ),
        Step(
            "per-density",
            ChangeVariable(h, rho, -sp.log(rho / rho_0) / beta),
            system(
                (-B * beta * rho * V * sp.sin(gamma_E) * d(V) / d(rho), -rho * V**2 / 2),
            ),
            note=r"$\rho = \rho_0 \exp(-\beta h)$, so $dh = -d\rho/(\beta \rho)$",
        ),
        Step(
            "separated",
            Separate(V, rho),
            system(
                (d(V) / V, d(rho) / (2 * B * beta * sp.sin(gamma_E))),
            ),
        ),
        Step(
            "velocity-integral",
            Integrate((V, V_E, V), (rho, rho_E, rho)),
            system(
                (sp.log(V / V_E), (rho - rho_E) / (2 * B * beta * sp.sin(gamma_E))),
            ),
        ),
        Step(
            "from-empty-top",
            Neglect({rho_E: 0}, EMPTY_TOP),
            system(
                (sp.log(V / V_E), rho / (2 * B * beta * sp.sin(gamma_E))),
            ),
        ),
        velocity_law := Step(
            "velocity-law",
            Solve(V),
            system(
                (V, V_E * sp.exp(rho / (2 * B * beta * sp.sin(gamma_E)))),
            ),
            note=r"$\sin\gamma_E < 0$ on the way down: "
            r"$V = V_E \exp\left(-\rho/(2 B \beta |\sin\gamma_E|)\right)$",
        ),
    ),
)

DERIVATIONS = (ballistic,)


def _rate(equation: sp.Eq, top: sp.Symbol, bottom: sp.Symbol) -> sp.Expr:
    """d(top)/d(bottom) from an equation written in differentials."""
    rate = sp.Symbol("rate")
    (solution,) = sp.solve((equation.lhs - equation.rhs).subs(d(top), rate * d(bottom)), rate)
    return sp.simplify(solution)


#: |sin(gamma_E)| of a descending entry, sin(gamma_E) = -sigma.
sigma = sp.Symbol("sigma", positive=True)


def _max_deceleration_depends_on_drag_coefficient() -> ClaimResult:
    deceleration = -_rate(deceleration_law.result[0], V, t)
    velocity = velocity_law.result[0].rhs
    along = deceleration.subs(V, velocity).subs(B, m / (C_D * S_ref)).subs(sp.sin(gamma_E), -sigma)
    along = sp.simplify(along)
    # With the exponential factored out, solve takes the factors one by one (in a fifth of
    # the time it takes on the sum).
    critical = sp.solve(sp.factor_terms(sp.diff(along, rho)), rho)
    if len(critical) != 1:
        raise ValueError(f"stationary densities {critical}, not one")
    (rho_star,) = critical
    curvature = sp.simplify(sp.diff(along, rho, 2).subs(rho, rho_star))
    if not curvature.is_negative:
        raise ValueError(f"the stationary point at rho = {rho_star} is not a maximum")
    peak = sp.simplify(along.subs(rho, rho_star))
    depends = C_D in peak.free_symbols
    return ClaimResult(
        depends,
        f"$-\\frac{{dV}}{{dt}} = {sp.latex(along)}$ with $|\\sin\\gamma_E| = \\sigma$; maximum at "
        f"$\\rho = {sp.latex(rho_star)}$ (second derivative ${sp.latex(curvature)}$), value "
        f"${sp.latex(peak)}$, {'with' if depends else 'free of'} $C_d$ (only the density where "
        "it occurs depends on $C_d$)",
    )


def _flight_path_angle_changes() -> ClaimResult:
    ballistic_rate = _rate(without_gravity.result[1], gamma, t)
    lift_only = _rate(no_lift.result[1], gamma, t)
    return ClaimResult(
        ballistic_rate != 0,
        f"with $L = 0$ (ballistic) alone $\\frac{{d\\gamma}}{{dt}} = {sp.latex(lift_only)}$; "
        "neglecting gravity as well (Allen-Eggers) "
        f"$\\frac{{d\\gamma}}{{dt}} = {sp.latex(ballistic_rate)}$",
    )


CLAIMS = {
    "max_deceleration_depends_on_drag_coefficient": Claim(
        "max_deceleration_depends_on_drag_coefficient",
        "the maximum deceleration of a ballistic entry depends on the drag coefficient",
        (NO_LIFT, NO_GRAVITY, STRAIGHT, EXPONENTIAL, EMPTY_TOP),
        _max_deceleration_depends_on_drag_coefficient,
        reasons=(("maximum deceleration independent of drag coefficient", False),),
    ),
    "flight_path_angle_changes": Claim(
        "flight_path_angle_changes",
        r"in ballistic flight the flight-path angle changes along the trajectory "
        r"($d\gamma/dt \neq 0$)",
        (NO_LIFT, NO_GRAVITY),
        _flight_path_angle_changes,
        reasons=((r"($\frac{d\gamma}{dt} = 0$ for ballistic flight)", False),),
    ),
}
