"""Ballistic entry (Allen-Eggers): the velocity law, the peak heat flux, the peak deceleration."""

from __future__ import annotations

import sympy as sp

from derivations.symbols import (
    C_D,
    R_N,
    V_E,
    D,
    H,
    V,
    a,
    beta,
    g_0,
    gamma_E,
    h,
    k,
    m,
    q,
    rho,
    rho_0,
    t,
)
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    Claim,
    ClaimResult,
    Definition,
    Derivation,
    Differentiate,
    Divide,
    DivideEquations,
    Formula,
    Given,
    Integrate,
    Separate,
    Solve,
    Step,
    Substitute,
    assuming,
    system,
)
from reentry_exams.derive import differential as d

BELOW = assuming(gamma_E < 0, sp.sin(gamma_E) < 0)
DRAG = sp.Rational(1, 2) * rho * V**2 * C_D * S_ref
DRAG_LAW = Definition(
    C_D, 2 * D / (rho * V**2 * S_ref), r"the drag law, $D = \frac{1}{2} \rho V^2 C_D S$"
)
BALLISTIC = Definition(
    beta, m / (C_D * S_ref), r"the ballistic coefficient, $\beta = \frac{m}{C_D S}$"
)
PEAK_HEAT = Assumption(
    "peak heat flux", r"the heat flux is stationary at its peak, $dq = 0$", system((d(q), 0))
)
PEAK_DECELERATION = Assumption(
    "peak deceleration", r"the deceleration is stationary at its peak, $da = 0$", system((d(a), 0))
)
#: the velocity along the ballistic trajectory, as the velocity law gives it
ALONG = V_E * sp.exp(rho * H / (2 * beta * sp.sin(gamma_E)))
#: the heat flux and the deceleration along it, the factors their stationary points divide by
HEAT_ALONG = k * sp.sqrt(rho / R_N) * ALONG**3
DECELERATION_ALONG = rho * ALONG**2 / (2 * beta)

atmosphere = Derivation(
    name="atmosphere",
    title="The altitude of a density in an exponential atmosphere",
    assumptions=(),
    steps=(
        Step(
            "exponential",
            Given("an isothermal, exponential atmosphere"),
            system((rho, rho_0 * sp.exp(-h / H))),
        ),
        Step("altitude", Solve(h)),
        dh_drho := Step("differential", Differentiate((h, rho))),
    ),
)

entry = Derivation(
    name="ballistic",
    title="Ballistic entry at a constant flight-path angle",
    assumptions=(PEAK_HEAT,),
    positive=BELOW,
    steps=(
        eom := Step(
            "eom",
            Given(
                "the equations of motion of a ballistic entry, gravity neglected, and the"
                r" Sutton-Graves stagnation-point heat flux, $q = k \sqrt{\rho / R_N}\, V^3$"
            ),
            system(
                (m * d(V) / d(t), -D),
                (d(h) / d(t), V * sp.sin(gamma_E)),
                (q, k * sp.sqrt(rho / R_N) * V**3),
            ),
        ),
        Step("per-altitude", DivideEquations(1, 2)),
        Step("drag", Substitute({D: DRAG}, DRAG_LAW)),
        Step("per-mass", Divide(m)),
        Step("beta", Substitute({m: beta * C_D * S_ref}, BALLISTIC)),
        Step("density", Substitute({d(h): -H * d(rho) / rho}, using=dh_drho)),
        Step("separate", Separate(V, rho)),
        Step("integrate", Integrate((V, V_E, V), (rho, 0, rho))),
        velocity := Step("velocity", Solve(V)),
        heat_along := Step("heat-along", Substitute({V: ALONG}, using=velocity, on=3), source=eom),
        Step("heat-differential", Differentiate((q, rho))),
        Step("heat-stationary", Substitute({d(q): 0}, PEAK_HEAT)),
        Step("heat-condition", Divide(HEAT_ALONG * d(rho))),
        rho_heat := Step("rho-peak-heat", Solve(rho)),
        Step(
            "v-peak-heat",
            Substitute({rho: -beta * sp.sin(gamma_E) / (3 * H)}, using=rho_heat),
            source=velocity,
        ),
        q_peak := Step(
            "q-peak",
            Substitute({rho: -beta * sp.sin(gamma_E) / (3 * H)}, using=rho_heat),
            source=heat_along,
        ),
    ),
)

deceleration = Derivation(
    name="deceleration",
    title="The peak deceleration of a ballistic entry",
    assumptions=(PEAK_DECELERATION,),
    positive=BELOW,
    steps=(
        Step("newton", Given("Newton's second law along the flight path"), system((a, D / m))),
        Step("drag", Substitute({D: DRAG}, DRAG_LAW)),
        Step("beta", Substitute({m: beta * C_D * S_ref}, BALLISTIC)),
        decel_along := Step("along", Substitute({V: ALONG}, using=velocity)),
        Step("differential", Differentiate((a, rho))),
        Step("stationary", Substitute({d(a): 0}, PEAK_DECELERATION)),
        Step("condition", Divide(DECELERATION_ALONG * d(rho))),
        rho_decel := Step("rho-peak", Solve(rho)),
        Step(
            "a-peak",
            Substitute({rho: -beta * sp.sin(gamma_E) / H}, using=rho_decel),
            source=decel_along,
        ),
        Step("n-peak", Divide(g_0)),
    ),
)

DERIVATIONS = (atmosphere, entry, deceleration)
FORMULAS = {"q_peak": Formula.from_step("q-peak", q_peak, "W/m^2")}


def _doubling_beta() -> ClaimResult:
    """The peak heat flux at twice the ballistic coefficient, over the peak heat flux."""
    peak = q_peak.result[0].rhs
    ratio = sp.simplify(peak.subs(beta, 2 * beta) / peak)
    return ClaimResult(
        ratio == 1,
        rf"doubling $\beta$ multiplies the peak heat flux by ${sp.latex(ratio)}$",
    )


CLAIMS = {
    "doubling_beta": Claim(
        "doubling_beta",
        "doubling the ballistic coefficient leaves the peak heat flux unchanged",
        (),
        _doubling_beta,
        reasons=(
            (r"the peak heat flux grows as $\sqrt{\beta}$", False),
            (r"the peak heat flux does not depend on $\beta$", True),
        ),
    ),
}
