"""Parachutes sized by eq. (15) for an impact speed, their fall through the air integrated.

Eq. (15) gives the impact speed of a steady descent at one density. Each parachute is
sized for it at sea level; on its way down it falls through thinner air, where its
terminal speed is higher, and its speed lags that terminal speed. Integrated from the
opening of the parachute to the ground with the exponential atmosphere, and again in air
of constant density, which must give back eq. (15): that rerun is what names the cause.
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
    Vehicle,
    fly,
)

SPEEDS = ("V_f_1", "V_f_2", "V_f_3")
CAUSE = (
    "density taken constant in the sizing law: the parachute falls from thinner air, where its "
    "terminal speed is higher, and its speed lags the terminal speed of the air it is in"
)


def _descent(values: Mapping[str, float], design: float, constant: bool = False) -> Flight:
    """Straight down from the opening to the ground, sized for ``design`` at sea level."""
    earth = earth_of(values, math.inf) if constant else earth_of(values)
    # eq. (15) at sea level: rho_0 V_f^2 / (2 B) = g_0, B = m/(C_D S)
    vehicle = Vehicle(values["rho_0"] * design**2 / (2 * values["g_0"]))
    events = [
        ("within-1%", lambda t, y: y[0] - 1.01 * design, -1, 0),
        ("ground", lambda t, y: y[2], -1, 1),
    ]
    start = [values["V_open"], -math.pi / 2, values["h_open"], 0.0]
    return fly(earth, vehicle, start, events, duration=3600.0)


def _run(values: Mapping[str, float]) -> Outcome:
    comparisons = []
    for name in SPEEDS:
        design = values[name]
        full = _descent(values, design)
        within = full.events["within-1%"]
        note = (
            f"within 1 % of the sizing law only below {within[-1][2]:.0f} m"
            if within
            else "never within 1 % of the sizing law before the ground"
        )
        comparisons.append(
            Comparison(
                f"impact speed, parachute sized for {design:g} m/s",
                "m/s",
                design,
                float(full.at("ground")[0]),
                CAUSE,
                float(_descent(values, design, constant=True).at("ground")[0]),
                note,
            )
        )
    return Outcome((), tuple(comparisons))


def descent_versus_steady(**values: float) -> Plot:
    """Speed against altitude under the three parachutes: eq. (15), the local terminal
    speed and the integrated descent."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(6.5, 4.5), layout="constrained")
    axes = figure.subplots()
    heights = np.linspace(0.0, values["h_open"], 200)
    for index, name in enumerate(SPEEDS):
        design = values[name]
        full = _descent(values, design)
        colour = f"C{index}"
        axes.plot(full.states[0], full.states[2] / 1000, colour, label=f"sized for {design:g} m/s")
        terminal = design * np.exp(heights / (2 * values["H"]))
        axes.plot(terminal, heights / 1000, colour, linestyle=":", linewidth=1)
        axes.axvline(design, color=colour, linestyle="--", linewidth=0.8)
    axes.set_xlim(0, values["V_open"] * 1.05)
    axes.set_xlabel("descent speed $V$ [m/s]")
    axes.set_ylabel("altitude $h$ [km]")
    axes.grid(alpha=0.3)
    axes.legend(fontsize="small")
    caption = (
        r"The descents from the assumed opening (solid), the terminal speed of the air they "
        r"are in, $V_f \sqrt{\rho_0/\rho(h)}$ (dotted), and the sizing law's speed at sea "
        r"level (dashed), for each parachute sized by it."
    )
    alt = (
        "Descent speed against altitude for the three parachutes: each slows quickly to the "
        "terminal speed of the thin air, which falls to the sizing law's value only near the "
        "ground."
    )
    return Plot(figure, caption, {}, alt)


SIMULATIONS = {
    "descent": Simulation(
        title="Three parachute descents",
        roles=(
            *(Role(speed, "V_f", "m/s") for speed in SPEEDS),
            Role("h_open", r"h_{open}", "m"),
            Role("V_open", r"V_{open}", "m/s"),
            *EARTH_ROLES,
        ),
        end_condition="the ground, $h = 0$",
        run=_run,
        plot=descent_versus_steady,
    ),
}
