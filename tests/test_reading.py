"""The fixed normalisations, each on its own, and the misreadings they prevent."""

from __future__ import annotations

import pytest
import sympy as sp

from reentry_exams.document import read_document
from reentry_exams.errors import ReadingError
from reentry_exams.reading import read_equation, split_chain
from reentry_exams.symbols import canonical, differential


@pytest.fixture
def table(write_doc, registry):  # type: ignore[no-untyped-def]
    return read_document(write_doc(""), registry.vocabulary).symbols


def test_split_chain_ignores_braces() -> None:
    assert split_chain(r"a = b_{x=1} = c") == ["a ", " b_{x=1} ", " c"]


def test_canonical_braces_subscripts() -> None:
    assert canonical("V_c") == canonical("V_{c}") == "V_{c}"


def test_tag_stripped_and_symbols_declared(table, registry) -> None:  # type: ignore[no-untyped-def]
    reading = read_equation(r"m\frac{dV}{dt} = -D - mg\sin(\gamma) \tag{1}", table)
    V, t, m, D, g, gamma = (registry.vocabulary[n] for n in ["V", "t", "m", "D", "g", "gamma"])
    assert reading.sides[0] == m * differential(V) / differential(t)
    assert reading.sides[1] == -D - m * g * sp.sin(gamma)
    assert reading.undeclared == ()


def test_function_call_misreading_prevented(table, registry) -> None:  # type: ignore[no-untyped-def]
    # The bare parser reads g(1 - x) as a function g applied to 1 - x.
    reading = read_equation(r"L = mg(1 - \frac{V^2}{V_c^2})", table)
    g = registry.vocabulary["g"]
    assert g in reading.sides[1].free_symbols


def test_undeclared_symbol_shows(table) -> None:  # type: ignore[no-untyped-def]
    reading = read_equation(r"0 = L - mg(1 - \frac{V^2}{V_e^2})", table)
    assert reading.undeclared == ("V_{e}",)


def test_quantity_and_rounded_number(table) -> None:  # type: ignore[no-untyped-def]
    reading = read_equation(
        r"V = 8000 \cdot \exp\left(-\frac{(0 - -0.262rad)}{1}\right) = 6157m/s", table
    )
    assert [(q.number.text, q.unit.text) for q in reading.quantities] == [
        ("0.262", "rad"),
        ("6157", "m/s"),
    ]
    assert reading.pairs()[1][1] == 6157
    assert reading.dimension_error is None


def test_pi_is_the_constant(table, registry) -> None:  # type: ignore[no-untyped-def]
    reading = read_equation(r"R_p = \sqrt{\frac{2mg}{\pi}}", table)
    assert sp.pi in reading.sides[1].atoms(sp.NumberSymbol)


def test_dimension_clash(table) -> None:  # type: ignore[no-untyped-def]
    reading = read_equation(r"m\frac{dV}{dt} = -D - m\sin(\gamma)", table)
    assert reading.dimension_error is not None
    assert "adds" in reading.dimension_error


def test_trailing_operator_refused(table) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ReadingError, match="ends on an operator"):
        read_equation("V = m -", table)


def test_evaluation_bracket_keeps_its_limits(table, registry) -> None:  # type: ignore[no-untyped-def]
    # The bare parser drops _{a}^{b} of \left[F\right] silently.
    reading = read_equation(r"h = \left[V\right]_{V_E}^{V_c}", table)
    V_E, V_c = registry.vocabulary["V_E"], registry.vocabulary["V_c"]
    assert reading.sides[1] == V_c - V_E
