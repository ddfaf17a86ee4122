"""Two ballistic entries integrated in full, against the Allen-Eggers maximum deceleration.

Allen and Eggers neglect the weight; then the maximum deceleration of a straight
ballistic entry, ``V_E^2 beta |sin(gamma_E)| / (2e)``, does not depend on the drag
coefficient, only the density at which it occurs does (``ballistic``). Integrated with
the weight at two ballistic coefficients ten times apart, and again without it, which
must give the analytic maximum back at both.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from derivations.earth import EARTH_ROLES, earth_of
from reentry_exams.derive import Plot
from reentry_exams.dynamics import (
    Comparison,
    Flight,
    Outcome,
    Role,
    Simulation,
    Terms,
    Vehicle,
    fly,
)
from reentry_exams.dynamics.model import equations

COEFFICIENTS = ("B_1", "B_2")
FULL = Terms()
WEIGHTLESS = Terms(weight=False, curvature=False)
CAUSE = (
    "weight neglected (Allen-Eggers): gravity bends the path down, steeper into denser air, "
    "the more so the longer the entry takes, so the peak depends on the ballistic coefficient"
)


def _entry(
    values: Mapping[str, float], name: str, terms: Terms = FULL, spacing: float | None = None
) -> Flight:
    """From the interface to the ground (or 2000 s), with the peak of D/m as an event."""
    earth = earth_of(values)
    vehicle = Vehicle(values[name])
    rates = equations(earth, vehicle, terms)

    def deceleration_rate(t: float, y: np.ndarray) -> float:
        """d(D/m)/dt, D/m = rho(h) V^2/(2B): zero at the peak."""
        speed_rate, _, climb, _ = rates(t, y)
        speed, h = float(y[0]), float(y[2])
        rho = earth.density(h)
        return (-rho / earth.scale_height * climb * speed**2 + 2 * rho * speed * speed_rate) / (
            2 * vehicle.ballistic
        )

    events = [
        ("peak", deceleration_rate, -1, 0),
        ("ground", lambda t, y: y[2], -1, 1),
        ("slow", lambda t, y: y[0] - 50.0, -1, 1),
    ]
    start = [values["V_E"], values["gamma_E"], values["h_i"], 0.0]
    return fly(earth, vehicle, start, events, terms, duration=2000.0, spacing=spacing)


def _peak(values: Mapping[str, float], flight: Flight, name: str) -> float:
    """The largest D/m, in g_0, at the first peak of the flight."""
    speed, _, h, _ = flight.at("peak")
    return float(earth_of(values).density(h) * speed**2 / (2 * values[name]) / values["g_0"])


def _run(values: Mapping[str, float]) -> Outcome:
    analytic = (
        values["V_E"] ** 2 * abs(math.sin(values["gamma_E"])) / (2 * math.e * values["H"])
    ) / values["g_0"]
    comparisons = []
    for name in COEFFICIENTS:
        full = _peak(values, _entry(values, name), name)
        off = _peak(values, _entry(values, name, WEIGHTLESS), name)
        label = f"maximum deceleration D/m, B = {values[name]:g} kg/m^2"
        comparisons.append(Comparison(label, "g_0", analytic, full, CAUSE, off))
    return Outcome((), tuple(comparisons))


def peaks(**values: float) -> Plot:
    """Deceleration against altitude for both coefficients, with and without weight."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(6.5, 4.5), layout="constrained")
    axes = figure.subplots()
    earth = earth_of(values)
    for index, name in enumerate(COEFFICIENTS):
        for terms, style in ((FULL, "-"), (WEIGHTLESS, "--")):
            flight = _entry(values, name, terms, spacing=0.25)
            density = np.array([earth.density(h) for h in flight.states[2]])
            load = density * flight.states[0] ** 2 / (2 * values[name]) / values["g_0"]
            label = f"B = {values[name]:g} kg/m$^2$" + ("" if terms.weight else ", no weight")
            axes.plot(load, flight.states[2] / 1000, f"C{index}{style}", label=label)
    axes.set_xlabel("deceleration $D/m$ [$g_0$]")
    axes.set_ylabel("altitude $h$ [km]")
    axes.set_ylim(0, values["h_i"] / 1000)
    axes.grid(alpha=0.3)
    axes.legend(fontsize="small")
    caption = (
        f"Ballistic entries from the assumed $V_E = {values['V_E']:g}$ m/s, "
        f"$\\gamma_E = {math.degrees(values['gamma_E']):g}^\\circ$ at two "
        r"ballistic coefficients: the full dynamics (solid) and Allen-Eggers, weight "
        r"neglected (dashed). Without weight both peak at the same deceleration, at "
        r"different altitudes."
    )
    alt = "Deceleration against altitude for two ballistic coefficients, with and without weight."
    return Plot(figure, caption, {}, alt)


SIMULATIONS = {
    "peak_deceleration": Simulation(
        title="Two ballistic entries",
        roles=(
            Role("V_E", "V_E", "m/s"),
            Role("gamma_E", r"\gamma_E", "rad"),
            Role("B_1", "B_1", "kg/m^2"),
            Role("B_2", "B_2", "kg/m^2"),
            Role("h_i", "h_i", "m"),
            *EARTH_ROLES,
        ),
        end_condition="the ground, or the speed down to 50 m/s",
        run=_run,
        plot=peaks,
    ),
}
