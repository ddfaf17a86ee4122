"""The dual skip of 4b as a trajectory: the laws of one skip, and the arc between two skips.

Every law is a ``sympy.lambdify`` of a step result or formula of ``skipping``, so that the
figure cannot drift from the verification. What the derivation does not give (the
atmosphere's edge, the arc between the skips) is a stated model whose values the figure
takes through ``:with:`` and names in its caption.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from derivations import pull_up, skipping
from derivations.symbols import LD, V_E, H, V, W, gamma, gamma_E, h, rho, rho_0, rho_p, t
from reentry_exams.derive import Substitute
from reentry_exams.derive import differential as d
from reentry_exams.derive.solutions import solutions

#: Sample points per curve: enough for smooth lines, few enough for small SVGs.
SAMPLES = 300

Array = Any  # numpy arrays; numpy's own typing would add nothing a reader needs here


@cache
def skip_laws() -> dict[str, Callable[..., Any]]:
    """The laws of one skip as numpy functions, derived from the ``skipping`` steps.

    Built on first use, not on import: ``verify`` imports every derivation module.
    """
    # Path curvature d(gamma)/ds = L/(m V^2), from m V d(gamma)/dt = L with ds = V dt.
    turn = skipping.weightless.result[1]
    curvature = solutions(turn, d(gamma))[0] / (V * d(t))
    for step in (skipping.lift_law, skipping.weight):
        substitution = step.operation
        if not isinstance(substitution, Substitute):
            raise TypeError(f"{step.ref} is no longer a substitution")
        curvature = curvature.subs(substitution.mapping)
    # rho(gamma) from the angle law, with W/S C_L eliminated by the pull-up density.
    angle_law = solutions(skipping.angle_law.result[0], rho)[0]
    weight = solutions(pull_up.solved.result[0], W)[0]
    density = sp.simplify(angle_law.subs(W, weight))
    # W/S and C_L cancel: d(gamma)/ds = beta (cos(gamma) - cos(gamma_E)), beta = 1/H.
    curvature = sp.simplify(curvature.subs(rho, angle_law)).subs(skipping.DEFINITIONS)
    cosine = sp.Symbol("c")
    angle = sp.acos(solutions(sp.Eq(rho, density.subs(sp.cos(gamma), cosine)), cosine)[0])
    altitude = pull_up.FORMULAS["altitude"].expression
    velocity = skipping.FORMULAS["velocity"].expression
    scale = pull_up.scale_height.result[0].rhs
    return {
        "velocity": sp.lambdify((V_E, gamma, gamma_E, LD), velocity, "numpy"),
        "density": sp.lambdify((rho_p, gamma, gamma_E), density, "numpy"),
        "altitude": sp.lambdify((H, rho_0, rho), altitude.subs(rho_p, rho), "numpy"),
        "pull-up-altitude": sp.lambdify((H, rho_0, rho_p), altitude, "numpy"),
        "angle": sp.lambdify((rho_p, rho, gamma_E), angle, "numpy"),
        "interface-density": sp.lambdify((rho_0, h, H), scale, "numpy"),
        "downrange": sp.lambdify((H, gamma, gamma_E), downrange_antiderivative(), "numpy"),
        "downrange-slope": sp.lambdify((H, gamma, gamma_E), sp.cos(gamma) / curvature, "numpy"),
    }


def downrange_antiderivative() -> sp.Expr:
    """x(gamma): an antiderivative of dx/d(gamma) = cos(gamma)/(beta (cos(gamma) - cos(gamma_E))).

    Flat Earth, dx = cos(gamma) ds; valid for gamma_E < gamma < -gamma_E. SymPy's own
    integral takes logarithms of negative numbers there, so this closed form is written
    out and the tests differentiate it against the derived slope.
    """
    a = -gamma_E
    log_ratio = sp.log(sp.sin((a + gamma) / 2)) - sp.log(sp.sin((a - gamma) / 2))
    return H * (gamma + sp.cos(a) / sp.sin(a) * log_ratio)


def skip(
    laws: dict[str, Callable[..., Any]],
    entry_velocity: float,
    gamma_E: float,
    LD: float,
    rho_p: float,
    atmosphere: tuple[float, float, float],
) -> dict[str, Array]:
    """One skip, from the interface down to the lowest point and back up to the interface.

    ``atmosphere`` is (rho_0, H, h_i). The angle law puts the ends at rho = 0, infinitely
    far away in an exponential atmosphere, so the skip is cut where rho = rho(h_i).
    """
    rho_0, H, h_i = atmosphere
    rho_i = float(laws["interface-density"](rho_0, h_i, H))
    gamma_in = -float(laws["angle"](rho_p, rho_i, gamma_E))
    # Geometric spacing from either end: near the interface x grows like log(gamma - gamma_E).
    offsets = np.geomspace(gamma_in - gamma_E, -gamma_E, SAMPLES // 2)
    angles = np.concatenate([gamma_E + offsets, (-gamma_E - offsets)[-2::-1]])
    x = laws["downrange"](H, angles, gamma_E)
    return {
        "x": x - x[0],
        "h": laws["altitude"](H, rho_0, laws["density"](rho_p, angles, gamma_E)),
        "V": laws["velocity"](entry_velocity, angles, gamma_E, LD),
        "gamma": angles,
    }


def ballistic_arc(speed: float, angle: float, h_i: float, g_0: float) -> dict[str, Array]:
    """The arc above the atmosphere: flat Earth, constant g_0, no drag (a stated model).

    It is conservative, as the document assumes: it lands at h_i with the same speed
    and the angle mirrored, so the next skip enters at -angle.
    """
    vx, vy = speed * math.cos(angle), speed * math.sin(angle)
    time = np.linspace(0.0, 2 * vy / g_0, SAMPLES)
    return {
        "x": vx * time,
        "h": h_i + vy * time - g_0 * time**2 / 2,
        "V": np.hypot(vx, vy - g_0 * time),
    }
