"""The range of an equilibrium glide, flown in full.

The analytic range (``gliding``) assumes a shallow equilibrium glide: gamma and its rate
near zero, the weight's component along the path dropped, g constant and r = R_e. Here
the same glide is integrated from equilibrium at V_E/V_c with the L/D that the range R
needs, in full, and again with those terms switched off (the rerun cannot switch off the
equilibrium itself: what it leaves is the part of the difference that the shallow,
quasi-steady glide accounts for).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from derivations.earth import EARTH_ROLES, earth_of
from reentry_exams.derive import Plot
from reentry_exams.dynamics import (
    Comparison,
    Derived,
    Earth,
    Flight,
    Outcome,
    Role,
    Simulation,
    Terms,
    Vehicle,
    fly,
)

FULL = Terms()
#: The analytic glide's equations: no g sin(gamma), g = g_0, r = R_e.
SHALLOW = Terms(along_path=False, inverse_square=False, altitude=False)
#: The end speeds, as fractions of V_c: the last is the end condition.
ENDS = (0.3, 0.2, 0.1)
CAUSE = (
    "weight along the path, and g and r taken constant: descending, the weight pushes the "
    "vehicle along (g sin(gamma) < 0 in dV/dt), and higher up g is smaller and the circle "
    "it flies larger"
)


def _setting(values: Mapping[str, float]) -> tuple[Earth, Vehicle, float, float]:
    earth = earth_of(values)
    circular = math.sqrt(values["g_0"] * values["R_e"])  # V_c^2 = g R_e, as in (11)
    x = values["V_E_over_V_c"] ** 2
    ld = -2 * (values["R"] / values["R_e"]) / math.log(1 - x)  # eq. (12), recomputed
    loading = values["w"]
    return earth, Vehicle(ld * loading / values["g_0"], ld), circular, x


def _glide(values: Mapping[str, float], terms: Terms, max_step: float = 5.0) -> Flight:
    """From equilibrium at V_E until V = 0.1 V_c (or the ground)."""
    earth, vehicle, circular, x = _setting(values)
    speed = values["V_E_over_V_c"] * circular
    g, ld, w = values["g_0"], vehicle.lift_to_drag, values["w"]
    # Equilibrium, L = m g (1 - V^2/V_c^2): rho = 2 (W/S)/C_L (1 - x)/V^2, and the angle
    # at which that altitude falls as V does: sin(gamma) = -(2 H g/(L/D)) (1/V_c^2 + (1-x)/V^2)
    height = -earth.scale_height * math.log(2 * w * (1 - x) / speed**2 / earth.rho_0)
    slope = -(2 * earth.scale_height * g / ld) * (1 / circular**2 + (1 - x) / speed**2)
    events = [
        *[(f"V={end}", (lambda e: lambda t, y: y[0] - e * circular)(end), -1, 0) for end in ENDS],
        ("end", lambda t, y: y[0] - ENDS[-1] * circular, -1, 1),
        ("ground", lambda t, y: y[2], -1, 1),
    ]
    start = [speed, math.asin(slope), height, 0.0]
    return fly(earth, vehicle, start, events, terms, duration=20_000.0, max_step=max_step)


def _run(values: Mapping[str, float]) -> Outcome:
    earth, vehicle, circular, x = _setting(values)
    full, shallow = _glide(values, FULL), _glide(values, SHALLOW)
    comparisons = []
    for end in (e for e in ENDS if e < values["V_E_over_V_c"]):  # a glide ends slower
        analytic = vehicle.lift_to_drag / 2 * values["R_e"] * math.log((1 - end**2) / (1 - x))
        reached = full.events[f"V={end}"]
        comparisons.append(
            Comparison(
                f"range to V = {end:g} V_c",
                "km",
                analytic / 1000,
                float(reached[0][3]) / 1000 if reached else None,
                CAUSE,
                float(shallow.at(f"V={end}")[3]) / 1000,
                "" if reached else f"the full glide ends first ({full.ended or 'time'})",
            )
        )
    derived = (
        Derived(
            "L/D",
            vehicle.lift_to_drag,
            "1",
            f"recomputed from the glide's range law for $R = {values['R'] / 1000:g}$ km, "
            r"$L/D = -2 (R/R_e)/\ln(1 - V_E^2/V_c^2)$",
        ),
    )
    return Outcome(derived, tuple(comparisons))


def glide_versus_analytic(**values: float) -> Plot:
    """Altitude and speed against the range flown, in full and in the analytic model."""
    from matplotlib.figure import Figure

    earth, vehicle, circular, x = _setting(values)
    figure = Figure(figsize=(6.5, 5.5), layout="constrained")
    height, speed = figure.subplots(2, 1, sharex=True)
    for terms, style, label in ((FULL, "C3-", "full planar dynamics"),
                                (SHALLOW, "C0--", "analytic model's equations")):  # fmt: skip
        flight = _glide(values, terms, max_step=20.0)
        height.plot(flight.states[3] / 1000, flight.states[2] / 1000, style, label=label)
        speed.plot(flight.states[3] / 1000, flight.states[0] / 1000, style, label=label)
    height.set_ylabel("altitude $h$ [km]")
    speed.set_ylabel("speed $V$ [km/s]")
    speed.set_xlabel("range flown $s$ [km]")
    for axes in (height, speed):
        axes.grid(alpha=0.3)
        axes.axvline(values["R"] / 1000, color="grey", linestyle=":", linewidth=1)
    height.legend(fontsize="small")
    caption = (
        f"The glide from equilibrium at $V_E = {values['V_E_over_V_c']:g} V_c$ with the "
        f"recomputed $L/D$, to $V = {ENDS[-1]:g} V_c$: in full (solid) and with the weight "
        r"along the path dropped and $g$, $r$ constant (dashed). The dotted line is the "
        f"{values['R'] / 1000:g} km the analytic glide flies to rest."
    )
    alt = "Altitude and speed against range for the glide, full and analytic."
    return Plot(figure, caption, {}, alt)


SIMULATIONS = {
    "glide": Simulation(
        title="An equilibrium glide",
        roles=(
            Role("V_E_over_V_c", "V_E/V_c", "1"),
            Role("R", "R", "m"),
            Role("w", r"(W/S)/C_L", "N/m^2"),
            *EARTH_ROLES,
        ),
        end_condition="$V = 0.1 V_c$; the range at $0.3$ and $0.2 V_c$ shows how it depends on it",
        run=_run,
        remainder=(
            "what is left is the shallow, quasi-steady glide itself ($\\gamma$ and "
            "$d\\gamma/dt$ near zero), an assumption about the solution, not a term of the "
            "equations; it grows as the glide steepens near its end"
        ),
        plot=glide_versus_analytic,
    ),
}
