"""The symbols of the heating example's exam, with what SymPy may assume of them."""

from __future__ import annotations

from reentry_exams.derive import positive, real, vocabulary

m = positive("m")
V = positive("V")
V_E = positive("V_E")
D = positive("D")
rho = positive("rho")
rho_0 = positive("rho_0")
C_D = positive("C_D")
S = positive("S")
beta = positive("beta")
h = positive("h")
H = positive("H")
gamma_E = real("gamma_E")
t = positive("t")
q = positive("q")
k = positive("k")
R_N = positive("R_N")
a = positive("a")
g_0 = positive("g_0")

SYMBOLS = vocabulary(globals())
