"""Terminal velocity of a capsule under its parachute: the tutorial's derivation."""

from __future__ import annotations

import sympy as sp

from derivations.symbols import C_D, D, V, g, m, rho
from derivations.symbols import S as S_ref
from reentry_exams.derive import (
    Assumption,
    Definition,
    Derivation,
    Formula,
    Given,
    Solve,
    Step,
    Substitute,
    system,
)

STEADY = Assumption("steady descent", "the drag balances the weight, $D = m g$")
DRAG = sp.Rational(1, 2) * rho * V**2 * C_D * S_ref
#: C_D, named by the drag law: a definition names a symbol no earlier equation holds.
DRAG_LAW = Definition(
    C_D, 2 * D / (rho * V**2 * S_ref), r"the drag law, $D = \frac{1}{2} \rho V^2 C_d S$"
)

fall = Derivation(
    name="terminal",
    title="Terminal velocity of a falling capsule",
    assumptions=(STEADY,),
    steps=(
        Step("balance", Given("a steady vertical descent"), system((D, m * g))),
        Step(
            "drag-law",
            Substitute({D: DRAG}, DRAG_LAW),
            system((DRAG, m * g)),
        ),
        speed := Step("speed", Solve(V)),  # the result is computed: Solve(V) determines it
    ),
)

DERIVATIONS = (fall,)
FORMULAS = {"speed": Formula.from_step("speed", speed, "m/s")}
