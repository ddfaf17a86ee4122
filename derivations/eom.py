"""The planar equations of motion of an entry vehicle over a non-rotating spherical Earth.

.. math::
    m \\dot V = -D - m g \\sin\\gamma, \\quad
    m V \\dot\\gamma = L - m g \\cos\\gamma \\left(1 - V^2/V_c^2\\right), \\quad
    \\dot h = \\dot r = V \\sin\\gamma

Source: the lecture notes of AE4870B (Mooij, Re-entry Systems), as written in the
document's eqs. (1) and (19). Derivatives are ratios of differentials.
"""

from __future__ import annotations

import sympy as sp

from derivations.symbols import LD, D, L, V, V_c, g, gamma, h, m, r, t
from reentry_exams.derive import Definition, Given, Step, system
from reentry_exams.derive import differential as d

EQUATIONS = system(
    (m * d(V) / d(t), -D - m * g * sp.sin(gamma)),
    (m * V * d(gamma) / d(t), L - m * g * sp.cos(gamma) * (1 - V**2 / V_c**2)),
    (d(h) / d(t), V * sp.sin(gamma)),
    (d(r) / d(t), d(h) / d(t)),
)


#: The document writes L/D as a ratio of two symbols; the derivations name it LD.
LIFT_TO_DRAG = Definition(LD, L / D, "the lift-to-drag ratio $L/D$")


def start(name: str = "eom") -> Step:
    """The first step of every entry derivation: the equations of motion, given."""
    return Step(name, Given("planar equations of motion, lecture notes AE4870B"), EQUATIONS)
