"""The LaTeX reader on the document's own formulas, in the way of SymPy's LaTeX tests.

``GOOD_PAIRS`` are lines of the 2013-04-18 solution with the reading they must give,
``BAD_STRINGS`` lines that must be refused rather than misread, ``FAILING_PAIRS`` the
known gaps: misreadings the reader does not prevent yet (each an expected failure, so
that a fix shows).
"""

from __future__ import annotations

import pytest
import sympy as sp

from reentry_exams.derive.registry import Registry, load_registry
from reentry_exams.document import read_document
from reentry_exams.errors import ReadingError
from reentry_exams.latex.reading import read_equation
from reentry_exams.latex.symbols import SymbolTable
from reentry_exams.latex.symbols import differential as d
from reentry_exams.latex.tokens import canonical, split_chain

from ..conftest import EXAM, ROOT

V_ = load_registry(ROOT).vocabulary
m, g, V, V_c, V_E, L, D, gamma, gamma_E = (
    V_[n] for n in ["m", "g", "V", "V_c", "V_E", "L", "D", "gamma", "gamma_E"]
)
t, s, h, r, x, x_1, x_2, R_f, R_p, rho, C_Dp = (
    V_[n] for n in ["t", "s", "h", "r", "x", "x_1", "x_2", "R_f", "R_p", "rho", "C_Dp"]
)
p, beta, W, S_ref, C_L, rho_p, rho_0, H, h_p = (
    V_[n] for n in ["p", "beta", "W", "S", "C_L", "rho_p", "rho_0", "H", "h_p"]
)

#: (line as the document writes it, the equations it must read as: one pair per '=').
GOOD_PAIRS = [
    (r"m\frac{dV}{dt} = -D - mg\sin(\gamma)", [(m * d(V) / d(t), -D - m * g * sp.sin(gamma))]),
    (
        r"mV\frac{d\gamma}{dt} = L - mg\cos(\gamma)(1 - \frac{V^2}{V_c^2})",
        [(m * V * d(gamma) / d(t), L - m * g * sp.cos(gamma) * (1 - V**2 / V_c**2))],
    ),
    (
        r"\frac{dr}{dt} = \frac{dh}{dt} = V\sin\gamma",
        [(d(r) / d(t), d(h) / d(t)), (d(h) / d(t), V * sp.sin(gamma))],
    ),
    (
        r"VdV = -\frac{D}{L}g(1 - \frac{V^2}{V_c^2})ds",
        [(V * d(V), -D / L * g * (1 - V**2 / V_c**2) * d(s))],
    ),
    (
        r"\frac{V_c^2}{2}dx = -\frac{D}{L}g(1-x)ds",
        [(V_c**2 / 2 * d(x), -D / L * g * (1 - x) * d(s))],
    ),
    (
        r"R_{f} = -\frac{L}{D} \frac{1}{g} \frac{V_{c}^{2}}{2} "
        r"\left[-\ln(1-x)\right]_{x_{1}}^{x_{2}}",
        [(R_f, -L / D / g * V_c**2 / 2 * (-sp.log(1 - x_2) + sp.log(1 - x_1)))],
    ),
    (
        r"\ln\left(\frac{V}{V_E}\right) = -\frac{D}{L} (\gamma - \gamma_E)",
        [(sp.log(V / V_E), -D / L * (gamma - gamma_E))],
    ),
    (
        r"R_p = \sqrt{\frac{2mg}{\rho V^2 C_{D_p} \pi}} = \frac{45.16m^2/s}{V}",
        [
            (R_p, sp.sqrt(2 * m * g / (rho * V**2 * C_Dp * sp.pi))),
            (sp.sqrt(2 * m * g / (rho * V**2 * C_Dp * sp.pi)), sp.Rational(4516, 100) / V),
        ],
    ),
    (
        r"V = 8000 \cdot \exp\left(-\frac{(0 - -0.262rad)}{1}\right) = 6157m/s",
        [
            (V, 8000 * sp.exp(-sp.Rational(262, 1000))),
            (8000 * sp.exp(-sp.Rational(262, 1000)), sp.Integer(6157)),
        ],
    ),
    (
        r"\frac{\partial p}{\partial t} = \frac{L}{mV} \frac{\partial p}{\partial \gamma}",
        [(d(p) / d(t), L / (m * V) * d(p) / d(gamma))],
    ),
    (
        r"\cos(\gamma) - \cos(\gamma_E) = \frac{g}{2\beta} \frac{1}{\frac{W/S}{C_L}} \rho",
        [(sp.cos(gamma) - sp.cos(gamma_E), g / (2 * beta) * C_L / (W / S_ref) * rho)],
    ),
    (
        r"\rho_p = \sin\left(\gamma_E/2\right)^2 \frac{4\beta}{g} \frac{W/S}{C_L}",
        [(rho_p, sp.sin(gamma_E / 2) ** 2 * 4 * beta / g * (W / S_ref) / C_L)],
    ),
    (r"h_p = -H \ln\left(\frac{\rho_p}{\rho_0}\right)", [(h_p, -H * sp.log(rho_p / rho_0))]),
    (r"\int_{0}^{R_{f}} ds = R_f", [(sp.Integral(1, (s, 0, R_f)), R_f)]),
    # One unit vocabulary: a newton and a pascal after a number are units, not symbols.
    (r"D = 5000 N", [(D, sp.Integer(5000))]),
    (r"p = 101325 Pa", [(p, sp.Integer(101325))]),
    (r"p = 101.325 kPa", [(p, sp.Integer(101325))]),
    (r"V = 4549\text{ m/s}", [(V, sp.Integer(4549))]),
    # A number and a unit name that is also a symbol: the unit when they are the whole side.
    (r"h_p=35392m", [(h_p, sp.Integer(35392))]),
    (r"\rho_p = \frac{W}{2W}", [(rho_p, sp.Rational(1, 2))]),
    # A number over a number is one fraction, as a reader takes 1/2 cos x.
    (
        r"\sin (\gamma_E/2)^2 = 1/2 - 1/2 \cos (\gamma_E)",
        [(sp.sin(gamma_E / 2) ** 2, sp.Rational(1, 2) - sp.cos(gamma_E) / 2)],
    ),
]

#: Lines the reader must refuse: what the bare parser would silently misread or drop.
BAD_STRINGS = [
    ("V = m -", "ends on an operator"),  # the parser drops a trailing '-'
    (r"\frac{dV}{dm} = 1", "'d' before the constant 'm'"),
    (r"h = \left[V\right]_{V_E}", "an evaluation bracket needs both limits"),
    ("V = ", "an empty side"),
    ("V", "not an equation"),
    (r"V = \left[V\right]_{V_E}^{V_c", "unbalanced braces"),
]

#: Known gaps: the reading they get is not what TeX sets. The reader keeps the parser's one
#: reading; a checker whose line fails tries the other (:mod:`reentry_exams.latex.misreading`)
#: and says which it is (tests/checks/fixtures/verdicts.md, "a function that swallows").
FAILING_PAIRS = [
    # A bracket after a function's bare argument taken into it: cos(gamma (1 - V^2/V_c^2)).
    (
        r"L = mg\cos\gamma\left(1 - \frac{V^2}{V_c^2}\right)",
        [(L, m * g * sp.cos(gamma) * (1 - V**2 / V_c**2))],
    ),
]


@pytest.fixture(scope="module")
def table(registry: Registry) -> SymbolTable:
    """The real document's nomenclature."""
    return read_document(EXAM, registry).symbols


def _reads_as(latex: str, table: SymbolTable, pairs: list[tuple[sp.Expr, sp.Expr]]) -> bool:
    reading = read_equation(latex, table)
    got = reading.pairs()
    return (
        not reading.undeclared
        and len(got) == len(pairs)
        and all(
            sp.simplify((a - b).doit()) == 0 and sp.simplify((c - e).doit()) == 0
            for (a, c), (b, e) in zip(got, pairs, strict=True)
        )
    )


@pytest.mark.parametrize(("latex", "pairs"), GOOD_PAIRS, ids=[p[0] for p in GOOD_PAIRS])
def test_good_pairs(latex: str, pairs: list[tuple[sp.Expr, sp.Expr]], table: SymbolTable) -> None:
    assert _reads_as(latex, table, pairs), read_equation(latex, table).pairs()


@pytest.mark.parametrize(("latex", "refusal"), BAD_STRINGS, ids=[b[0] for b in BAD_STRINGS])
def test_bad_strings(latex: str, refusal: str, table: SymbolTable) -> None:
    with pytest.raises(ReadingError, match=refusal.replace("[", r"\[").replace("(", r"\(")):
        read_equation(latex, table)


@pytest.mark.xfail(strict=True, reason="a known misreading (documented in FAILING_PAIRS)")
@pytest.mark.parametrize(("latex", "pairs"), FAILING_PAIRS, ids=[p[0] for p in FAILING_PAIRS])
def test_failing_pairs(
    latex: str, pairs: list[tuple[sp.Expr, sp.Expr]], table: SymbolTable
) -> None:
    assert _reads_as(latex, table, pairs)


def test_split_chain_ignores_braces() -> None:
    assert split_chain(r"a = b_{x=1} = c") == ["a ", " b_{x=1} ", " c"]


def test_canonical_braces_subscripts() -> None:
    assert canonical("V_c") == canonical("V_{c}") == "V_{c}"


def test_tag_is_stripped(table: SymbolTable) -> None:
    reading = read_equation(r"m\frac{dV}{dt} = -D - mg\sin(\gamma) \tag{1}", table)
    assert reading.sides == (m * d(V) / d(t), -D - m * g * sp.sin(gamma))


def test_an_undeclared_symbol_shows_in_the_reading(table: SymbolTable) -> None:
    reading = read_equation(r"0 = L - mg(1 - \frac{V^2}{V_e^2})", table)
    assert reading.undeclared == ("V_{e}",)


def test_quantities_keep_their_units(table: SymbolTable) -> None:
    reading = read_equation(
        r"V = 8000 \cdot \exp\left(-\frac{(0 - -0.262rad)}{1}\right) = 6157m/s", table
    )
    assert [(q.number.text, q.unit.text) for q in reading.quantities] == [
        ("0.262", "rad"),
        ("6157", "m/s"),
    ]
    assert reading.dimension_error is None


def test_a_lone_declared_symbol_after_a_number_is_the_symbol(table: SymbolTable) -> None:
    # 2 g is twice the gravity, not two grams: g is declared.
    reading = read_equation(r"D = 2 g m", table)
    assert reading.pairs() == [(D, 2 * g * m)]
    assert reading.dimension_error is None


def test_pi_is_the_constant(table: SymbolTable) -> None:
    reading = read_equation(r"R_p = \sqrt{\frac{2mg}{\pi}}", table)
    assert sp.pi in reading.sides[1].atoms(sp.NumberSymbol)


def test_a_dimension_clash_is_named(table: SymbolTable) -> None:
    reading = read_equation(r"m\frac{dV}{dt} = -D - m\sin(\gamma)", table)
    assert reading.dimension_error is not None and "adds" in reading.dimension_error


@pytest.mark.parametrize(
    "latex",
    [
        r"V = V_E\sin|\gamma_E|",
        r"V = V_E\sin\left|\gamma_E\right|",
        r"V = V_E\sin\left| \gamma_E \right|",
    ],
)
def test_a_sized_absolute_value_reads_as_a_bare_one(latex: str, table: SymbolTable) -> None:
    """SymPy's grammar has no rule for ``\\left|x\\right|``: read as ``|x|``, not cut short."""
    assert read_equation(latex, table).pairs() == [(V, V_E * sp.sin(sp.Abs(gamma_E)))]


def test_an_evaluation_bar_is_no_absolute_value(table: SymbolTable) -> None:
    """``\\right|`` closing ``\\left.`` is an evaluation bar, left to the parser as written."""
    with pytest.raises(ReadingError):
        read_equation(r"V = \left. V_E h \right|_{0}", table)
