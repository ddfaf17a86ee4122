"""Skipping re-entry: velocity and flight-path angle of a skip (document section 4).

.. math::
    \\frac{V}{V_E} = \\exp\\left(-\\frac{\\gamma - \\gamma_E}{L/D}\\right), \\quad
    \\cos\\gamma - \\cos\\gamma_E = \\frac{g}{2\\beta}\\frac{\\rho}{(W/S)/C_L}

The lowest point and its altitude are :mod:`derivations.pull_up`.
"""

from __future__ import annotations

import sympy as sp
from sympy.simplify.fu import TR8

from derivations import eom
from derivations.symbols import (
    C_L,
    LD,
    V_E,
    V_E2,
    V_F1,
    D,
    H,
    L,
    V,
    V_h,
    W,
    beta,
    g,
    gamma,
    gamma_E,
    gamma_E2,
    gamma_F1,
    h,
    m,
    p,
    p_E,
    r,
    rho,
    rho_E,
    t,
)
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    Claim,
    ClaimResult,
    Definition,
    Derivation,
    Divide,
    DivideEquations,
    Formula,
    Given,
    Integrate,
    Multiply,
    Neglect,
    Root,
    Separate,
    Solve,
    Step,
    Substitute,
    SubtractEquations,
    system,
)
from reentry_exams.derive import differential as d

NO_WEIGHT = Assumption(
    "weight negligible",
    r"$W \ll L, D$: the weight terms $m g \sin\gamma$ and "
    r"$m g \cos\gamma \left(1 - V^2/V_c^2\right)$ are dropped",
)
CONSTANT_LD = Assumption("constant $L/D$", "the lift-to-drag ratio is constant along the skip")
CONSTANT_CL = Assumption(
    "constant $C_L$", "the lift coefficient and $W/S$ are constant along the skip"
)
ISOTHERMAL = Assumption(
    "isothermal exponential atmosphere",
    r"$dp/dh = -\rho g$ and $p = \rho R T$ with $T$ and $g$ constant: "
    r"$p = \rho g/\beta$, $\rho = \rho_0 \exp(-\beta h)$",
)
EMPTY_TOP = Assumption("top of the atmosphere", r"the density at entry $\rho_E \approx 0$")
AT_EXIT = Assumption(
    "edge of the atmosphere", r"the density where the vehicle leaves is $\rho \approx 0$"
)

EXIT_1 = Assumption(
    "the exit of skip 1",
    r"where skip 1 leaves the atmosphere, $V = V_{F1}$ and $\gamma = \gamma_{F1}$",
    math=system((V, V_F1), (gamma, gamma_F1)),
)

#: The document writes L/D as a ratio of two symbols; the derivation names it LD.
DEFINITIONS = {D: L / LD, beta: 1 / H}
INVERSE_SCALE_HEIGHT = Definition(beta, 1 / H, r"$\beta = 1/H$")
LIFT_COEFFICIENT = Definition(
    C_L, 2 * L / (rho * V**2 * S_ref), r"$L = \frac{1}{2} \rho C_L V^2 S$"
)
WEIGHT = Definition(W, m * g, "$W = m g$")

#: The weight-less equations of motion, eq. (20).
_SKIP = system(
    (m * d(V) / d(t), -D),
    (m * V * d(gamma) / d(t), L),
    (d(h) / d(t), V * sp.sin(gamma)),
    (d(r) / d(t), d(h) / d(t)),
)
_LIFT_LAW = sp.Rational(1, 2) * rho * C_L * V**2 * S_ref

skip = Derivation(
    name="skipping",
    title="Velocity and flight-path angle of a skipping entry",
    assumptions=(NO_WEIGHT, CONSTANT_LD, CONSTANT_CL, ISOTHERMAL, EMPTY_TOP, AT_EXIT, EXIT_1),
    steps=(
        eom.start(),
        weightless := Step("skip", Neglect({g: 0}, NO_WEIGHT), _SKIP, note="eq. (20)"),
        Step(
            "ratio",
            DivideEquations(1, 2),
            system((d(V) / d(t) / (V * d(gamma) / d(t)), -D / L)),
            note="eq. (21)",
        ),
        Step("slope", Multiply(V), system((d(V) / d(gamma), -V * D / L)), note="eq. (22)"),
        Step(
            "lift-over-drag",
            Substitute(DEFINITIONS, (eom.LIFT_TO_DRAG, INVERSE_SCALE_HEIGHT)),
            system((d(V) / d(gamma), -V / LD)),
        ),
        Step("separated", Separate(V, gamma), system((d(V) / V, -d(gamma) / LD)), note="eq. (23)"),
        Step(
            "velocity-integral",
            Integrate((V, V_E, V), (gamma, gamma_E, gamma)),
            system((sp.log(V / V_E), -(gamma - gamma_E) / LD)),
            note="eq. (24), second line",
        ),
        Step("velocity", Solve(V), system((V, V_E * sp.exp(-(gamma - gamma_E) / LD)))),
        velocity_law := Step(
            "velocity-law",
            Divide(V_E),
            system((V / V_E, sp.exp(-(gamma - gamma_E) / LD))),
            note="eq. (24), third line",
        ),
        lowest_point := Step(
            "lowest-point-condition",
            Given("at the lowest point of a skip the altitude is stationary"),
            system((d(h) / d(t), 0)),
        ),
        Step(
            "level-flight",
            Substitute({d(h): 0}, "$dh/dt = 0$ at the lowest point", on=3, using=lowest_point),
            system((0, V * sp.sin(gamma))),
            source=weightless,
        ),
        Step("level", Solve(gamma), system((gamma, 0)), note=r"4b, 4c: $\gamma = 0$ there"),
        hydrostatic := Step(
            "hydrostatic", Given("hydrostatic equilibrium"), system((d(p) / d(h), -rho * g))
        ),
        Step(
            "pressure-rate",
            Multiply(d(p) / (m * V * d(gamma)), on=2),
            system((d(p) / d(t), L / (m * V) * d(p) / d(gamma))),
            source=weightless,
            note="eq. (26), first line, from the second equation of (20)",
        ),
        Step(
            "per-altitude",
            Substitute(
                {d(t): d(h) / (V * sp.sin(gamma))}, r"$dh/dt = V \sin\gamma$", using=weightless
            ),
            system((V * sp.sin(gamma) * d(p) / d(h), L / (m * V) * d(p) / d(gamma))),
        ),
        Step(
            "per-pressure",
            Substitute({d(h): -d(p) / (rho * g)}, r"$dp/dh = -\rho g$", using=hydrostatic),
            system((-rho * g * V * sp.sin(gamma), L / (m * V) * d(p) / d(gamma))),
        ),
        Step(
            "per-pressure-divided",
            Divide(-rho * g),
            system((-L / (rho * g * m * V) * d(p) / d(gamma), V * sp.sin(gamma))),
            note="eq. (26), second line; the document's $q$ is $g$",
        ),
        Step(
            "angle-separated",
            Separate(gamma, p),
            system((sp.sin(gamma) * d(gamma), -L / (rho * g * m) / V**2 * d(p))),
            note="eq. (27), first line",
        ),
        lift_law := Step(
            "lift-law",
            Substitute({L: _LIFT_LAW}, LIFT_COEFFICIENT),
            system((sp.sin(gamma) * d(gamma), -_LIFT_LAW / (rho * g * m) / V**2 * d(p))),
            note="eq. (27), second line",
        ),
        weight := Step(
            "weight",
            Substitute({m: W / g}, WEIGHT),
            system((sp.sin(gamma) * d(gamma), -C_L * S_ref / (2 * W) * d(p))),
            note=r"eq. (27), third line; the document keeps a factor $\rho$ that cancels",
        ),
        angle_integral := Step(
            "angle-integral",
            Integrate((gamma, gamma_E, gamma), (p, p_E, p)),
            system((sp.cos(gamma) - sp.cos(gamma_E), C_L * S_ref / (2 * W) * (p - p_E))),
            note="eq. (28)",
        ),
        ideal_gas := Step(
            "ideal-gas",
            Given(
                r"ideal gas at constant temperature: $p = \rho R T = \rho g/\beta$, "
                r"$\beta = g/(R T)$"
            ),
            system((p, g * rho / beta), (p_E, g * rho_E / beta)),
        ),
        Step(
            "pressure-difference",
            SubtractEquations(1, 2),
            system((p - p_E, g / beta * (rho - rho_E))),
            note="4a, the text before (29)",
        ),
        Step(
            "density",
            Substitute(
                {p: g * rho / beta, p_E: g * rho_E / beta},
                ISOTHERMAL.statement,
                using=ideal_gas,
            ),
            system(
                (sp.cos(gamma) - sp.cos(gamma_E), C_L * S_ref / (2 * W) * g / beta * (rho - rho_E))
            ),
            source=angle_integral,
        ),
        angle_law := Step(
            "angle-law",
            Neglect({rho_E: 0}, EMPTY_TOP),
            system((sp.cos(gamma) - sp.cos(gamma_E), g / (2 * beta) * rho / ((W / S_ref) / C_L))),
            note="eq. (29)",
        ),
        Step(
            "exit",
            Neglect({rho: 0}, AT_EXIT),
            system((sp.cos(gamma) - sp.cos(gamma_E), 0)),
            note="4b: the exit of the atmosphere",
        ),
        Step(
            "exit-angle",
            Root(gamma, -gamma_E, "the root other than the entry angle itself"),
            system((gamma, -gamma_E)),
        ),
        horizontal_velocity := Step(
            "horizontal-velocity",
            Given(r"kinematics: the horizontal velocity is $V \cos\gamma$"),
            system((V_h, V * sp.cos(gamma))),
        ),
        Step(
            "conservative-arc",
            Given("no friction above the atmosphere: the arc between the skips is conservative"),
            system((V_E2, V_F1), (gamma_E2, -gamma_F1)),
            note="4b: skip 2 enters as skip 1 left, its angle mirrored",
        ),
        Step(
            "horizontal-at-exit",
            Substitute({V: V_F1, gamma: gamma_F1}, EXIT_1),
            system((V_h, V_F1 * sp.cos(gamma_F1))),
            source=horizontal_velocity,
        ),
    ),
)

DERIVATIONS = (skip,)

_HORIZONTAL = horizontal_velocity.result[0].rhs

FORMULAS = {
    "velocity": Formula.from_step("velocity", velocity_law, "m/s", solve_for=V),
    "horizontal_velocity": Formula.from_step("horizontal_velocity", horizontal_velocity, "m/s"),
    "cosine": Formula(
        "cosine",
        sp.Symbol("cos(gamma)"),
        sp.simplify(_HORIZONTAL / V),
        "1",
        horizontal_velocity,
    ),
    # The document multiplies by the rounded cosine it quotes (4737 * 0.966), so the
    # check takes that cosine, with its interval, as the argument.
    "horizontal_velocity_from_cosine": Formula(
        "horizontal_velocity_from_cosine",
        V_h,
        _HORIZONTAL.subs(sp.cos(gamma), sp.Symbol("cos_gamma", positive=True)),
        "m/s",
        horizontal_velocity,
    ),
}


#: How the solution writes the symbols only these formulas use.
NOTATION = {
    sp.Symbol("cos(gamma)"): r"\cos\gamma",
    sp.Symbol("cos_gamma", positive=True): r"\cos\gamma",
}


def _exit_angle_is_minus_entry_angle() -> ClaimResult:
    law = angle_law.result[0]
    outside = law.lhs.subs(rho, 0) - law.rhs.subs(rho, 0)
    # cos a - cos b = -2 sin((a+b)/2) sin((a-b)/2): solve gives the angles, not acos(cos).
    product = -2 * sp.sin((gamma + gamma_E) / 2) * sp.sin((gamma - gamma_E) / 2)
    # The product-to-sum rule (fu's TR8) proves the identity in a step; simplify searched.
    identity = TR8(product - outside) == 0
    # Each solution is checked below by substitution: solve need not simplify them.
    solutions = sp.solve(product, gamma, simplify=False)
    satisfied = all(sp.simplify(outside.subs(gamma, s)) == 0 for s in solutions)
    nontrivial = [s for s in solutions if sp.simplify(s - gamma_E) != 0]
    holds = identity and satisfied and any(sp.simplify(s + gamma_E) == 0 for s in nontrivial)
    return ClaimResult(
        holds,
        f"with $\\rho = 0$ in eq. (29): ${sp.latex(outside)} = {sp.latex(product)} = 0$, "
        f"solutions $\\gamma \\in \\{{{', '.join(sp.latex(s) for s in solutions)}\\}}$; "
        "besides the entry angle itself, $\\gamma = -\\gamma_E$ "
        "(and the same angles plus $2\\pi$)",
    )


CLAIMS = {
    "exit_angle_is_minus_entry_angle": Claim(
        "exit_angle_is_minus_entry_angle",
        r"the vehicle leaves the atmosphere ($\rho \approx 0$) at the flight-path angle "
        r"$-\gamma_E$",
        (NO_WEIGHT, CONSTANT_CL, ISOTHERMAL, EMPTY_TOP),
        _exit_angle_is_minus_entry_angle,
        reasons=(
            (r"thus $\cos(\gamma) - \cos(\gamma_E) = 0$, leading to $\gamma = -\gamma_E$", True),
        ),
    ),
}
