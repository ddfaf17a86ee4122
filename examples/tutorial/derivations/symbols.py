"""The symbols of the tutorial's exam, with what SymPy may assume of them.

The tutorial's project is the course's, whose ``derivations/symbols.py`` names every
symbol of every exam; this example is a project of its own, and names only the symbols
its document and its derivation use, each declared as the course declares it.
"""

from __future__ import annotations

from reentry_exams.derive import positive, vocabulary

m = positive("m")
g = positive("g")
V = positive("V")
D = positive("D")
rho = positive("rho")
C_D = positive("C_D")
S = positive("S")
t = positive("t")

SYMBOLS = vocabulary(globals())
