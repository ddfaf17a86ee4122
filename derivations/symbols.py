"""The symbols every derivation shares, with what SymPy may assume of them.

A document's nomenclature names these by ``name``; magnitudes are positive,
angles real (a descending flight-path angle is negative).
"""

from __future__ import annotations

import sympy as sp

_POSITIVE = [
    "m",
    "g",
    "V",
    "V_c",
    "V_E",
    "V_F",
    "L",
    "D",
    "LD",
    "h",
    "r",
    "s",
    "t",
    "x",
    "x_1",
    "x_2",
    "R_f",
    "R",
    "R_e",
    "D_p",
    "D_EV",
    "S_p",
    "C_Dp",
    "S_EV",
    "C_DEV",
    "R_p",
    "rho",
    "rho_E",
    "rho_0",
    "rho_p",
    "p",
    "p_E",
    "beta",
    "H",
    "C_L",
    "C_D",
    "S",
    "W",
    "h_p",
    "T",
    "R_gas",
    "g_0",
    "K",
    "k_R_p",
    "V_h",
    "B",
    "V_F1",
    "V_E2",
    "V_F2",
]
_REAL = ["gamma", "gamma_E", "gamma_F", "gamma_F1", "gamma_E2", "gamma_F2"]

SYMBOLS: dict[str, sp.Symbol] = {name: sp.Symbol(name, positive=True) for name in _POSITIVE}
SYMBOLS.update({name: sp.Symbol(name, real=True) for name in _REAL})

globals().update(SYMBOLS)
