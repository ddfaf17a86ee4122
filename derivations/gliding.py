"""Gliding re-entry: the range of an equilibrium glide (document section 2).

.. math::
    \\frac{R}{R_e} = -\\frac{1}{2}\\frac{L}{D}\\ln\\left(1 - \\frac{V_E^2}{V_c^2}\\right)
"""

from __future__ import annotations

import sympy as sp

from derivations import eom
from derivations.symbols import (
    LD,
    V_E,
    V_F,
    D,
    L,
    R,
    R_e,
    R_f,
    V,
    V_c,
    g,
    gamma,
    h,
    m,
    r,
    s,
    t,
    x,
    x_1,
    x_2,
)
from reentry_exams.derive import (
    Assumption,
    ChangeVariable,
    Claim,
    ClaimResult,
    Definition,
    Derivation,
    Differentiate,
    Divide,
    Formula,
    Given,
    Integrate,
    Multiply,
    Neglect,
    Solve,
    Step,
    Substitute,
    assuming,
    system,
)
from reentry_exams.derive import differential as d

SHALLOW = Assumption(
    "shallow glide",
    r"$\gamma \approx 0$ and $d\gamma/dt \approx 0$: $\sin\gamma \to 0$, $\cos\gamma \to 1$",
)
GROUND_SPEED = Assumption("ground speed", r"$ds/dt = V \cos\gamma \approx V$ in a shallow glide")
CONSTANT_LD = Assumption("constant $L/D$", "the lift-to-drag ratio is constant along the glide")
CONSTANT_G = Assumption("constant $g$", r"$g$ is constant, $h \ll R_e$")
ENDS_AT_REST = Assumption("ends at rest", r"the final velocity $V_F \approx 0$")
BELOW_CIRCULAR = Assumption(
    "below circular velocity",
    "$V < V_c$ along the glide: $x = V^2/V_c^2 < 1$, so $1 - x > 0$ and $V_c^2 - V^2 > 0$",
)
SURFACE_ORBIT = Assumption(
    "circular velocity at the surface",
    r"$V_c^2 = g R_e$ ($h \ll R_e$)",
    math=system((V_c**2, g * R_e)),
)

#: The document writes L/D as a ratio of two symbols; the derivation names it LD.
DEFINITIONS = {D: L / LD}
AT_ENTRY = (
    Definition(x_1, x, "$x_1$, the value of $x$ at entry"),
    Definition(V_E, V, "$V_E$, the velocity at entry"),
)
AT_END = (
    Definition(x_2, x, "$x_2$, the value of $x$ at the end"),
    Definition(V_F, V, "$V_F$, the velocity at the end"),
)
RANGE = Definition(R, R_f, "$R$, the range $R_f$ of the glide")

glide = Derivation(
    name="gliding",
    title="Range of an equilibrium glide",
    assumptions=(
        SHALLOW,
        GROUND_SPEED,
        CONSTANT_LD,
        CONSTANT_G,
        ENDS_AT_REST,
        BELOW_CIRCULAR,
        SURFACE_ORBIT,
    ),
    # BELOW_CIRCULAR: what lets log((1 - x_2)/(1 - x_1)) split into two logarithms.
    positive=assuming(
        x < 1,
        x_1 < 1,
        x_2 < 1,
        V_c**2 > V**2,
        V_c**2 > V_E**2,
        V_c**2 > V_F**2,
        V_E**2 / V_c**2 < 1,
        V_F**2 / V_c**2 < 1,
    ),
    steps=(
        eom.start(),
        Step(
            "lift-over-drag",
            Substitute(DEFINITIONS, eom.LIFT_TO_DRAG),
            system(
                (m * d(V) / d(t), -L / LD - m * g * sp.sin(gamma)),
                eom.EQUATIONS[1],
                eom.EQUATIONS[2],
                eom.EQUATIONS[3],
            ),
        ),
        equilibrium_glide := Step(
            "glide",
            Neglect({sp.sin(gamma): 0, sp.cos(gamma): 1, d(gamma): 0}, SHALLOW),
            system(
                (m * d(V) / d(t), -L / LD),
                (0, L - m * g * (1 - V**2 / V_c**2)),
                (d(h) / d(t), 0),
                (d(r) / d(t), d(h) / d(t)),
            ),
        ),
        ground_speed := Step(
            "ground-speed",
            Given(r"kinematics, $ds/dt = V \cos\gamma \approx V$"),
            system((d(s) / d(t), V)),
        ),
        Step(
            "per-distance",
            Substitute({d(t): d(s) / V}, "$ds/dt = V$", on=1, using=ground_speed),
            system(
                (m * V * d(V) / d(s), -L / LD),
            ),
            source=equilibrium_glide,
            note="first equation of the glide",
        ),
        per_distance := Step(
            "per-distance-divided", Divide(m), system((V * d(V) / d(s), -L / (LD * m)))
        ),
        equilibrium_lift := Step(
            "equilibrium-lift",
            Solve(L, on=2),
            system((L, m * g * (1 - V**2 / V_c**2))),
            source=equilibrium_glide,
        ),
        Step(
            "slope",
            Substitute(
                {L: m * g * (1 - V**2 / V_c**2)},
                "equilibrium glide, eq. (2)",
                using=equilibrium_lift,
            ),
            system((V * d(V) / d(s), -g * (1 - V**2 / V_c**2) / LD)),
            source=per_distance,
        ),
        Step(
            "slope-divided", Divide(V), system((d(V) / d(s), -g * (1 - V**2 / V_c**2) / (LD * V)))
        ),
        separated := Step(
            "separated",
            Multiply(V * d(s)),
            system((V * d(V), -g * (1 - V**2 / V_c**2) * d(s) / LD)),
        ),
        x_variable := Step(
            "x-variable",
            Given("the integration variable of 2b, defined"),
            system((x, V**2 / V_c**2)),
        ),
        Step("x-differential", Differentiate((x, V)), system((d(x), 2 * V / V_c**2 * d(V)))),
        Step("dV-in-x", Solve(d(V)), system((d(V), V_c**2 / (2 * V) * d(x)))),
        Step(
            "in-x",
            ChangeVariable(V, x, V_c * sp.sqrt(x)),
            system(
                (V_c**2 / 2 * d(x), -g * (1 - x) * d(s) / LD),
            ),
            source=separated,
        ),
        Step(
            "ds",
            Multiply(-LD / (g * (1 - x))),
            system(
                (-LD / g * V_c**2 / 2 / (1 - x) * d(x), d(s)),
            ),
        ),
        range_integral := Step(
            "range-integral",
            Integrate((x, x_1, x_2), (s, 0, R_f)),
            system(
                (LD / g * V_c**2 / 2 * sp.log((1 - x_2) / (1 - x_1)), R_f),
            ),
        ),
        x_at_entry := Step(
            "x-at-entry",
            Substitute({x: x_1, V: V_E}, AT_ENTRY),
            system((x_1, V_E**2 / V_c**2)),
            source=x_variable,
        ),
        x_at_end := Step(
            "x-at-end",
            Substitute({x: x_2, V: V_F}, AT_END),
            system((x_2, V_F**2 / V_c**2)),
            source=x_variable,
        ),
        range_velocities := Step(
            "range-velocities",
            Substitute(
                {x_1: V_E**2 / V_c**2, x_2: V_F**2 / V_c**2},
                "$x_1 = V_E^2/V_c^2$, $x_2 = V_F^2/V_c^2$",
                using=(x_at_entry, x_at_end),
            ),
            system(
                (LD / g * V_c**2 / 2 * sp.log((1 - V_F**2 / V_c**2) / (1 - V_E**2 / V_c**2)), R_f),
            ),
            source=range_integral,
        ),
        Step(
            "range-at-rest",
            Neglect({V_F: 0}, ENDS_AT_REST),
            system(
                (-LD / g * V_c**2 / 2 * sp.log(1 - V_E**2 / V_c**2), R_f),
            ),
        ),
        range_ratio := Step(
            "range-ratio",
            Substitute({g: V_c**2 / R_e, R_f: R}, (SURFACE_ORBIT, RANGE)),
            system(
                (-LD * R_e / 2 * sp.log(1 - V_E**2 / V_c**2), R),
            ),
        ),
        range_ratio_divided := Step(
            "range-ratio-divided",
            Divide(R_e),
            system(
                (R / R_e, -LD / 2 * sp.log(1 - V_E**2 / V_c**2)),
            ),
        ),
        lift_to_drag_needed := Step(
            "lift-to-drag-needed",
            Solve(LD),
            system(
                (LD, -2 * R / R_e / sp.log(1 - V_E**2 / V_c**2)),
            ),
        ),
    ),
)

DERIVATIONS = (glide,)

#: Symbols the formulas below take that are not physical symbols of their own.
k, v = sp.Symbol("k", real=True), sp.Symbol("v", positive=True)
R_over_R_e = sp.Symbol("R_over_R_e", positive=True)

FORMULAS = {
    "range_ratio": Formula(
        "range_ratio",
        sp.Symbol("R/R_e"),
        R / R_e,
        "1",
        range_ratio,
        domain=((R, "a range is a positive distance"),),
    ),
    # Eq. (12) doubles the quoted R/R_e of eq. (11).
    "minus_two_range_ratio": Formula(
        "minus_two_range_ratio",
        sp.Symbol("-2R/R_e"),
        -2 * R_over_R_e,
        "1",
        lift_to_drag_needed,
    ),
    "velocity_ratio_squared": Formula(
        "velocity_ratio_squared", sp.Symbol("V_E^2/V_c^2"), v**2, "1", range_velocities
    ),
    # Eq. (12) substitutes -2R/R_e = k and V_E^2/V_c^2 = x into the solved range formula.
    "lift_to_drag_needed": Formula(
        "lift_to_drag_needed",
        LD,
        lift_to_drag_needed.result[0].rhs.subs({R: -k * R_e / 2, V_E: sp.sqrt(x) * V_c}),
        "1",
        lift_to_drag_needed,
        domain=(
            (
                1 - x,
                "it needs V_E < V_c, and at V_E = V_c the range is infinite: "
                "the orbital limit of 2e",
            ),
        ),
    ),
}


#: How the solution writes the symbols only these formulas and steps use.
NOTATION = {
    LD: r"L/D",
    R_over_R_e: r"R/R_e",
    sp.Symbol("R/R_e"): r"R/R_e",
    sp.Symbol("-2R/R_e"): r"-2R/R_e",
    sp.Symbol("V_E^2/V_c^2"): r"V_E^2/V_c^2",
    v: r"V_E/V_c",
}


#: How far the entry is below circular velocity, ``1 - V_E^2/V_c^2``.
_SHORT_OF_CIRCULAR = sp.Symbol("epsilon", positive=True)


def _range_grows_without_bound() -> ClaimResult:
    ratio = range_ratio_divided.result[0].rhs
    # With V_E = V_c sqrt(1 - epsilon), epsilon = 1 - V_E^2/V_c^2 falls to 0 from above as V_E
    # rises to V_c: the same limit, which gruntz takes in a fifth of the time in epsilon.
    entry = V_c * sp.sqrt(1 - _SHORT_OF_CIRCULAR)
    if entry.subs(_SHORT_OF_CIRCULAR, 1 - V_E**2 / V_c**2) != V_E:
        raise ValueError(f"V_E = {entry} is not the entry velocity")
    limit = sp.limit(ratio.subs(V_E, entry), _SHORT_OF_CIRCULAR, 0, "+")
    return ClaimResult(limit is sp.oo, f"$\\lim_{{V_E \\to V_c^-}} R/R_e = {sp.latex(limit)}$")


CLAIMS = {
    "range_infinite_at_circular": Claim(
        "range_infinite_at_circular",
        "when the entry velocity $V_E$ approaches the circular velocity $V_c$, the flight range "
        "approaches infinity",
        (SHALLOW, CONSTANT_LD, ENDS_AT_REST, SURFACE_ORBIT),
        _range_grows_without_bound,
    ),
}
