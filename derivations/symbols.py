"""The symbols every derivation shares, with what SymPy may assume of them.

A derivation module imports them by name (``from derivations.symbols import m, V``); a
document's nomenclature names them by the same name. Magnitudes are positive, angles real
(a descending flight-path angle is negative).
"""

from __future__ import annotations

from reentry_exams.derive import positive, real, vocabulary

m = positive("m")
g = positive("g")
V = positive("V")
V_c = positive("V_c")
V_E = positive("V_E")
V_F = positive("V_F")
L = positive("L")
D = positive("D")
LD = positive("LD")
h = positive("h")
r = positive("r")
s = positive("s")
t = positive("t")
x = positive("x")
x_1 = positive("x_1")
x_2 = positive("x_2")
R_f = positive("R_f")
R = positive("R")
R_e = positive("R_e")
D_p = positive("D_p")
D_EV = positive("D_EV")
S_p = positive("S_p")
C_Dp = positive("C_Dp")
S_EV = positive("S_EV")
C_DEV = positive("C_DEV")
R_p = positive("R_p")
rho = positive("rho")
rho_E = positive("rho_E")
rho_0 = positive("rho_0")
rho_p = positive("rho_p")
p = positive("p")
p_E = positive("p_E")
beta = positive("beta")
H = positive("H")
C_L = positive("C_L")
C_D = positive("C_D")
S = positive("S")
W = positive("W")
h_p = positive("h_p")
T = positive("T")
R_gas = positive("R_gas")
g_0 = positive("g_0")
K = positive("K")
k_R_p = positive("k_R_p")
V_h = positive("V_h")
B = positive("B")
V_F1 = positive("V_F1")
V_E2 = positive("V_E2")
V_F2 = positive("V_F2")

gamma = real("gamma")
gamma_E = real("gamma_E")
gamma_F = real("gamma_F")
gamma_F1 = real("gamma_F1")
gamma_E2 = real("gamma_E2")
gamma_F2 = real("gamma_F2")

SYMBOLS = vocabulary(globals())
