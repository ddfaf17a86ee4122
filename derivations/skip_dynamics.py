"""A dual skip integrated with the full planar equations of motion.

The analytic skip (``skipping``, ``pull-up``) drops the weight: the terms
``m g sin(gamma)`` and ``m g cos(gamma) (1 - V^2/V_c^2)``, the second holding the
centrifugal ``V^2/r``. Here the same entry is integrated with them, and again without
them, which must give back the analytic answers: that rerun is what says the weight is
the cause of the difference.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import cache

import numpy as np
import sympy as sp

from derivations import pull_up, skipping
from derivations.earth import EARTH_ROLES, earth_of
from derivations.symbols import C_L, LD, V_E, W, beta, g, gamma, gamma_E, rho_p
from derivations.symbols import S as S_ref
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
from reentry_exams.dynamics.model import Event

#: The analytic model: no weight, and so no term of the Earth's curvature either.
WEIGHTLESS = Terms(weight=False, curvature=False)
CAUSE = (
    "weight neglected in the skip: gravity pulls the path down against the lift, so the "
    "vehicle dives deeper into denser air, turns up later and leaves slower"
)

_LOADING = sp.Symbol("w", positive=True)


@cache
def _loading_law() -> sp.Expr:
    """(W/S)/C_L, the lift loading, solved from eq. (33) for the document's rho_p (when a
    case runs: every command loads this module, few integrate)."""
    law = pull_up.density_law.result[0].subs(W, _LOADING * S_ref * C_L)
    return sp.solve(law, _LOADING)[0].subs(beta, 1 / sp.Symbol("H", positive=True))


def _events(interface: float, exits: int) -> list[Event]:
    """The lowest points and the exits of the skips; the flight ends at exit ``exits``, at
    its second highest point (the arc, then a second skip that stays below the
    interface), or on the ground."""
    return [
        ("lowest", lambda t, y: y[1], 1, 0),
        ("exit", lambda t, y: y[2] - interface, 1, exits),
        ("top", lambda t, y: y[1], -1, 2),
        ("ground", lambda t, y: y[2], -1, 1),
    ]


def _weightless(
    earth: Earth, vehicle: Vehicle, start: list[float], interface: float
) -> tuple[Flight, Flight]:
    """Both skips without weight, the arc between them the document's: skip 2 enters as
    skip 1 left, its angle mirrored."""
    first = fly(earth, vehicle, start, _events(interface, 1), WEIGHTLESS)
    speed, angle, _, _ = first.at("exit")
    second = fly(earth, vehicle, [speed, -angle, interface, 0.0], _events(interface, 1), WEIGHTLESS)
    return first, second


def _loading(values: Mapping[str, float]) -> float:
    """(W/S)/C_L from eq. (33) with the document's rho_p."""
    known = {rho_p: values["rho_p"], gamma_E: values["gamma_E"], g: values["g_0"]}
    return float(_loading_law().subs(known).subs(sp.Symbol("H", positive=True), values["H"]))


def _setting(values: Mapping[str, float]) -> tuple[Earth, Vehicle, list[float]]:
    """The Earth, the vehicle and the entry state of the case, from its SI values."""
    earth = earth_of(values)
    # B = m/(C_D S) = (W/S)/(g C_D) = (L/D) (W/S)/(g C_L)
    vehicle = Vehicle(values["LD"] * _loading(values) / values["g_0"], values["LD"])
    return earth, vehicle, [values["V_E"], values["gamma_E"], values["h_i"], 0.0]


def _run(values: Mapping[str, float]) -> Outcome:
    earth, vehicle, start = _setting(values)
    loading = _loading(values)
    full = fly(earth, vehicle, start, _events(values["h_i"], 2))
    first, second = _weightless(earth, vehicle, start, values["h_i"])

    velocity = sp.lambdify((V_E, gamma, gamma_E, LD), skipping.FORMULAS["velocity"].expression)
    altitude = sp.lambdify(
        tuple(sorted(pull_up.FORMULAS["altitude"].arguments, key=str)),
        pull_up.FORMULAS["altitude"].expression,
    )
    entry, ld = values["gamma_E"], values["LD"]
    low_1 = velocity(values["V_E"], 0.0, entry, ld)
    exit_1 = velocity(values["V_E"], -entry, entry, ld)
    low_2 = velocity(exit_1, 0.0, entry, ld)
    exit_2 = velocity(exit_1, -entry, entry, ld)
    h_p = altitude(values["H"], values["rho_0"], values["rho_p"])

    def compare(
        quantity: str, unit: str, analytic: float, full_value: float, off: float
    ) -> Comparison:
        return Comparison(quantity, unit, float(analytic), float(full_value), CAUSE, float(off))

    degrees = math.degrees
    comparisons: tuple[Comparison, ...] = (
        compare("speed at the lowest point of skip 1", "m/s", low_1,
                full.at("lowest")[0], first.at("lowest")[0]),
        compare("altitude of the lowest point of skip 1", "m", h_p,
                full.at("lowest")[2], first.at("lowest")[2]),
        compare("speed at the exit of skip 1", "m/s", exit_1,
                full.at("exit")[0], first.at("exit")[0]),
        compare("flight-path angle at the exit of skip 1", "deg", degrees(-entry),
                degrees(full.at("exit")[1]), degrees(first.at("exit")[1])),
        compare("speed at the lowest point of skip 2", "m/s", low_2,
                full.at("lowest", 1)[0], second.at("lowest")[0]),
    )  # fmt: skip
    if len(full.events["exit"]) > 1:
        exit_2_full, note = float(full.at("exit", 1)[0]), ""
    else:
        top = full.at("top", 1)
        exit_2_full = None
        note = (
            f"with its weight the vehicle does not leave after skip 2: its highest point is "
            f"at {top[2] / 1000:.1f} km, below the interface, at {top[0]:.0f} m/s"
        )
    comparisons += (
        Comparison("speed at the exit of skip 2", "m/s", exit_2, exit_2_full, CAUSE,
                   float(second.at("exit")[0]), note),
    )  # fmt: skip
    derived = Derived(
        r"(W/S)/C_L",
        loading,
        "N/m^2",
        r"the lift loading that gives the document's $\rho_p$ through the pull-up law, "
        r"$\frac{W/S}{C_L} = \frac{\rho_p g}{4 \beta \sin^2(\gamma_E/2)}$ with "
        r"$\beta = 1/H$",
    )
    return Outcome((derived,), comparisons)


def skip_versus_full(**values: float) -> Plot:
    """h(V) and gamma(V) of both skips: the analytic laws, and the full dynamics."""
    from matplotlib.figure import Figure

    earth, vehicle, start = _setting(values)
    full = fly(earth, vehicle, start, _events(values["h_i"], 2), spacing=1.0)
    entry, ld, rho_p = values["gamma_E"], values["LD"], values["rho_p"]
    figure = Figure(figsize=(6.5, 6.0), layout="constrained")
    height, angle = figure.subplots(2, 1, sharex=True)
    speed_in = values["V_E"]
    for skip in (1, 2):
        gammas = entry * np.cos(np.linspace(0.0, np.pi, 400))  # dense at the ends
        speeds = speed_in * np.exp(-(gammas - entry) / ld)
        density = rho_p * (np.cos(gammas) - np.cos(entry)) / (1 - np.cos(entry))
        inside = density > earth.density(values["h_i"])
        altitude = -earth.scale_height * np.log(density[inside] / earth.rho_0)
        label = "analytic (no weight)" if skip == 1 else None
        height.plot(speeds[inside] / 1000, altitude / 1000, "C0--", label=label)
        angle.plot(speeds / 1000, np.degrees(gammas), "C0--", label=label)
        speed_in = float(speeds[-1])
    inside = full.states[2] <= values["h_i"] * 1.5
    height.plot(full.states[0][inside] / 1000, full.states[2][inside] / 1000, "C3-",
                label="full planar dynamics")  # fmt: skip
    angle.plot(full.states[0] / 1000, np.degrees(full.states[1]), "C3-",
               label="full planar dynamics")  # fmt: skip
    height.set_ylabel("altitude $h$ [km]")
    angle.set_ylabel(r"flight-path angle $\gamma$ [deg]")
    angle.set_xlabel("speed $V$ [km/s]")
    for axes in (height, angle):
        axes.invert_xaxis()
        axes.grid(alpha=0.3)
    height.legend(loc="upper right", fontsize="small")
    data = {"skip-1-exit-angle-full": float(full.at("exit")[1])}
    caption = (
        r"Both skips: the analytic laws (dashed, weight neglected) and the full planar "
        f"equations of motion (solid), from $V_E = {values['V_E']:g}$ m/s, "
        f"$\\gamma_E = {math.degrees(entry):g}^\\circ$, $L/D = {ld:g}$ at the assumed "
        r"interface altitude $h_i$, with the lift loading that gives the document's $\rho_p$. "
        r"Speed decreases to the left."
    )
    alt = "Altitude and flight-path angle against speed for the two skips, analytic and full."
    return Plot(figure, caption, data, alt)


SIMULATIONS = {
    "dual_skip": Simulation(
        title="A dual skip",
        roles=(
            Role("V_E", "V_E", "m/s"),
            Role("gamma_E", r"\gamma_E", "rad"),
            Role("LD", "L/D", "1"),
            Role("rho_p", r"\rho_p", "kg/m^3"),
            Role("h_i", "h_i", "m"),
            *EARTH_ROLES,
        ),
        end_condition=(
            "the second exit (the altitude back at the interface $h_i$, climbing), or the "
            "highest point after the second skip where the vehicle does not leave"
        ),
        run=_run,
        plot=skip_versus_full,
    ),
}
