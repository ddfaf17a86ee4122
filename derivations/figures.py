"""Figures of the 2013-04-18 solution, drawn from the same SymPy objects the checks evaluate.

Every curve is a ``sympy.lambdify`` of a formula or step result of ``skipping`` (through
:mod:`derivations.skip_trajectory`), ``parachute`` or ``gliding``, so a figure cannot drift
from the verification. What the derivations do not give (the atmosphere's edge, the arc
between two skips) is a stated model whose values come in through ``:with:`` and are named
in the caption.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp

from derivations import gliding, parachute, skip_trajectory, symbols
from derivations.symbols import LD, V_E, V, V_c
from reentry_exams.derive import Plot, plot

#: Sample points per curve: enough for smooth lines, few enough for small SVGs.
_SAMPLES = skip_trajectory.SAMPLES


# -- the dual skip -----------------------------------------------------------------


def _mark(axes: Any, x: float, y: float, label: str, offset: tuple[float, float] = (0, 8)) -> None:
    """A dot with its label, offset (in points) so it does not sit on the curve."""
    axes.plot([x], [y], "o", color="black", markersize=4)
    axes.annotate(
        label,
        (x, y),
        xytext=offset,
        textcoords="offset points",
        ha="center" if offset[0] == 0 else ("left" if offset[0] > 0 else "right"),
        fontsize=8,
    )


@plot(
    V_E="m/s",
    gamma_E="rad",
    LD="1",
    V_E2="m/s",
    rho_p="kg/m^3",
    H="m",
    rho_0="kg/m^3",
    h_i="m",
    g_0="m/s^2",
)
def dual_skip(
    *,
    V_E: float,
    gamma_E: float,
    LD: float,
    V_E2: float,
    rho_p: float,
    H: float,
    rho_0: float,
    h_i: float,
    g_0: float,
) -> Plot:
    """The dual-skip trajectory: altitude and velocity against downrange distance.

    ``V_E2`` is skip 2's entry speed, bound to the quoted exit speed of skip 1 as the
    document substitutes it; both skips share ``gamma_E``, ``LD`` and ``rho_p``.
    """
    from matplotlib.figure import Figure

    laws = skip_trajectory.skip_laws()
    atmosphere = (rho_0, H, h_i)
    first = skip_trajectory.skip(laws, V_E, gamma_E, LD, rho_p, atmosphere)
    arc = skip_trajectory.ballistic_arc(float(first["V"][-1]), float(first["gamma"][-1]), h_i, g_0)
    arc["x"] = arc["x"] + first["x"][-1]
    second = skip_trajectory.skip(laws, V_E2, gamma_E, LD, rho_p, atmosphere)
    second["x"] = second["x"] + arc["x"][-1]
    # The angle law's own ends (rho -> 0) are at gamma = +-gamma_E, by the exit-angle claim.
    lowest = float(laws["pull-up-altitude"](H, rho_0, rho_p))
    data = {
        "skip-1-lowest-velocity": float(laws["velocity"](V_E, 0.0, gamma_E, LD)),
        "skip-1-exit-velocity": float(laws["velocity"](V_E, -gamma_E, gamma_E, LD)),
        "skip-2-lowest-velocity": float(laws["velocity"](V_E2, 0.0, gamma_E, LD)),
        "skip-2-exit-velocity": float(laws["velocity"](V_E2, -gamma_E, gamma_E, LD)),
        "skip-1-lowest-altitude": lowest,
        "skip-2-lowest-altitude": lowest,
        "ballistic-arc-range": float(arc["x"][-1] - arc["x"][0]),
        "ballistic-arc-apex-altitude": float(arc["h"].max()),
    }

    figure = Figure(figsize=(7.0, 5.5), layout="constrained")
    top, bottom = figure.subplots(2, 1, sharex=True)
    for part, style in ((first, "-"), (arc, "--"), (second, "-")):
        top.plot(part["x"] / 1e3, part["h"] / 1e3, style, color="tab:blue")
        bottom.plot(part["x"] / 1e3, part["V"] / 1e3, style, color="tab:red")
    for n, part in ((1, first), (2, second)):
        middle = len(part["x"]) // 2  # the sample at gamma = 0
        x_low, x_exit = part["x"][middle] / 1e3, part["x"][-1] / 1e3
        low_v, exit_v = data[f"skip-{n}-lowest-velocity"], data[f"skip-{n}-exit-velocity"]
        _mark(top, x_low, lowest / 1e3, f"lowest point {n}: {lowest / 1e3:.1f} km", (0, -14))
        _mark(top, x_exit, h_i / 1e3, f"exit {n}")
        _mark(bottom, x_low, low_v / 1e3, f"lowest {n}: {low_v:.0f} m/s", (8, 6))
        _mark(bottom, x_exit, exit_v / 1e3, f"exit {n}: {exit_v:.0f} m/s", (0, -14))
    apex = int(np.argmax(arc["h"]))
    top.annotate(
        "ballistic arc (flat Earth, constant $g_0$)",
        (arc["x"][apex] / 1e3, arc["h"][apex] / 1e3),
        xytext=(0, 6),
        textcoords="offset points",
        ha="center",
        fontsize=8,
    )
    top.axhline(h_i / 1e3, color="grey", linewidth=0.6, linestyle=":")
    top.set_ylabel("altitude $h$ [km]")
    top.set_ylim(0, arc["h"].max() / 1e3 * 1.15)
    bottom.set_ylabel("velocity $V$ [km/s]")
    bottom.set_xlabel("downrange distance [km]")
    bottom.set_xlim(-0.03 * second["x"][-1] / 1e3, 1.06 * second["x"][-1] / 1e3)
    bottom.set_ylim(0, V_E / 1e3 * 1.1)
    for axes in (top, bottom):
        axes.grid(True, linewidth=0.3)
    figure.align_ylabels()

    caption = (
        "Dual-skip trajectory, reconstructed from the skip's velocity law and angle law "
        f"with $L/D = {LD:g}$, $\\gamma_E = {gamma_E:g}$ rad and "
        f"$\\rho_p = {rho_p:g}$ kg/m$^3$ for both skips; skip 2 enters with the quoted "
        f"{V_E2:g} m/s. Assumed: an isothermal exponential atmosphere with "
        f"$\\rho_0 = {rho_0:g}$ kg/m$^3$ and $H = {H / 1e3:g}$ km; each skip starts and ends "
        f"at the interface altitude $h_i = {h_i / 1e3:g}$ km, and between the skips the "
        f"vehicle flies a drag-free ballistic arc over a flat Earth with constant "
        f"$g_0 = {g_0:g}$ m/s$^2$ (dashed)."
    )
    alt = (
        "Two panels against downrange distance: altitude dips twice to the same lowest point "
        "with a ballistic arc between, and velocity falls in two steps from entry to the exit "
        "of the second skip."
    )
    return Plot(figure, caption, data, alt)


# -- the parachute radius -----------------------------------------------------------


@plot(K="m^2/s", V_1="m/s", V_2="m/s", V_3="m/s")
def parachute_radius(*, K: float, V_1: float, V_2: float, V_3: float) -> Plot:
    """R_p = K/V against the impact speed, with the speeds the solution takes marked."""
    from matplotlib.figure import Figure

    radius = sp.lambdify((symbols.K, V), parachute.FORMULAS["radius"].expression, "numpy")
    cases = (V_1, V_2, V_3)
    speeds = np.linspace(0.5 * min(cases), 1.5 * max(cases), _SAMPLES)
    data = {f"radius-at-{speed:g}": float(radius(K, speed)) for speed in cases}

    figure = Figure(figsize=(6.0, 4.0), layout="constrained")
    axes = figure.subplots()
    axes.plot(speeds, radius(K, speeds), color="tab:blue")
    for speed in cases:
        value = data[f"radius-at-{speed:g}"]
        axes.plot([speed], [value], "o", color="black", markersize=4)
        axes.annotate(
            f"{speed:g} m/s: {value:.2f} m",
            (speed, value),
            xytext=(6, 6),
            textcoords="offset points",
            fontsize=8,
        )
    axes.set_xlabel("impact speed $V$ [m/s]")
    axes.set_ylabel("parachute radius $R_p$ [m]")
    axes.set_ylim(bottom=0)
    axes.grid(True, linewidth=0.3)
    caption = (
        f"Parachute radius $R_p = K/V$ with the solution's $K = {K:g}$ m$^2$/s, against the "
        "impact speed; the three speeds the solution takes are marked."
    )
    alt = "A falling hyperbola of parachute radius against impact speed, three points marked."
    return Plot(figure, caption, data, alt)


# -- the gliding range --------------------------------------------------------------

#: The V_E/V_c of the family of curves; the document's case is drawn on top of them.
_VELOCITY_RATIOS = (0.6, 0.7, 0.8, 0.9)


@plot(R_e="m", R="m", k="1", x="1", quoted="1")
def gliding_range(*, R_e: float, R: float, k: float, x: float, quoted: float) -> Plot:
    """Range against L/D for several V_E/V_c, with the L/D a glide needs for range R.

    ``k`` and ``x`` are the -2R/R_e and V_E^2/V_c^2 the document substitutes;
    ``quoted`` is its (erroneous) answer, marked apart from the recomputed one.
    """
    from matplotlib.figure import Figure

    ratio = gliding.range_ratio_divided.result[0].rhs
    ratio = ratio.subs(V_E, sp.sqrt(symbols.x) * V_c)  # as lift_to_drag_needed substitutes
    range_of = sp.lambdify((symbols.R_e, LD, symbols.x), symbols.R_e * ratio, "numpy")
    needed_formula = gliding.FORMULAS["lift_to_drag_needed"].expression
    needed = float(sp.lambdify((gliding.k, symbols.x), needed_formula)(k, x))
    data = {
        "needed-lift-to-drag": needed,
        "range-at-needed": float(range_of(R_e, needed, x)),
        "range-at-quoted": float(range_of(R_e, quoted, x)),
    }

    figure = Figure(figsize=(6.5, 4.5), layout="constrained")
    axes = figure.subplots()
    ratios = np.linspace(0.0, 3.0, _SAMPLES)
    case = math.sqrt(x)
    for velocity_ratio in _VELOCITY_RATIOS:
        width = 2.0 if math.isclose(velocity_ratio, case) else 1.0
        axes.plot(
            ratios,
            range_of(R_e, ratios, velocity_ratio**2) / 1e3,
            linewidth=width,
            label=f"$V_E/V_c = {velocity_ratio:g}$",
        )
    axes.axhline(R / 1e3, color="grey", linestyle="--", linewidth=0.8)
    axes.annotate(
        f"required range {R / 1e3:g} km",
        (0.05, R / 1e3),
        xytext=(0, 4),
        textcoords="offset points",
        fontsize=8,
    )
    axes.plot([needed], [data["range-at-needed"] / 1e3], "o", color="black", markersize=5)
    axes.annotate(
        f"needed $L/D = {needed:.3f}$",
        (needed, data["range-at-needed"] / 1e3),
        xytext=(8, -14),
        textcoords="offset points",
        fontsize=8,
    )
    verdict = _quoted_verdict(quoted, needed, k * math.log(1 - x))
    axes.plot([quoted], [data["range-at-quoted"] / 1e3], "x", color="tab:red", markersize=7)
    axes.annotate(
        f"the document's {quoted:g}" + ("" if verdict is None else " (erratum)"),
        (quoted, data["range-at-quoted"] / 1e3),
        xytext=(-8, 8),
        textcoords="offset points",
        ha="right",
        fontsize=8,
        color="tab:red",
    )
    axes.set_xlabel("lift-to-drag ratio $L/D$")
    axes.set_ylabel("range $R$ [km]")
    axes.set_xlim(0, ratios[-1])
    axes.set_ylim(bottom=0)
    axes.grid(True, linewidth=0.3)
    axes.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0.0, 0.93))
    reached = data["range-at-needed"] >= R
    caption = (
        "Range of an equilibrium glide, $R = -R_e \\frac{L}{D} \\frac{1}{2} "
        "\\ln(1 - V_E^2/V_c^2)$, against $L/D$ for several $V_E/V_c$, with the assumed "
        f"$R_e = {R_e / 1e3:.10g}$ km. For the solution's case ($V_E/V_c = {case:g}$) the dot "
        f"marks the $L/D = {needed:.4g}$ that the law gives from the document's $-2R/R_e = {k:g}$ "
        f"(a range of {data['range-at-needed'] / 1e3:.5g} km, which "
        f"{'reaches' if reached else 'falls short of'} {R / 1e3:g} km); the cross marks the "
        f"document's {quoted:g}, {verdict or 'which is that ratio as rounded'}."
    )
    larger = "larger" if quoted > needed else "smaller"
    alt = (
        "Straight lines of range against lift-to-drag ratio, steeper for higher entry "
        f"velocity, with the needed ratio and the document's {larger} one marked on the "
        f"{case:g} line."
    )
    return Plot(figure, caption, data, alt)


def _quoted_verdict(quoted: float, needed: float, multiplied: float) -> str | None:
    """What the caption says of the document's ratio: None when it is the needed one as
    rounded to its digits, else what it is (the ratio multiplied by the logarithm where
    the law divides, when it is that)."""
    written = repr(quoted)
    decimals = len(written.split(".")[1]) if "." in written and "e" not in written else 0
    half = 0.5 * 10.0**-decimals
    if abs(quoted - needed) <= half:
        return None
    if abs(quoted - multiplied) <= half:
        return "which multiplies by the logarithm where the law divides by it"
    return f"which is not the recomputed {needed:.{decimals}f}"


PLOTS = {
    "dual_skip": dual_skip,
    "parachute_radius": parachute_radius,
    "gliding_range": gliding_range,
}
