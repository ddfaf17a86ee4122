"""The unit language: every SI unit with every SI prefix, powers whole, fractional and
negative, a denominator in parentheses, TeX's spellings; and a clear refusal of the rest."""

from __future__ import annotations

import re
from fractions import Fraction

import pytest
import sympy as sp

from reentry_exams.errors import UnitError
from reentry_exams.quantities.dimension import Dimension
from reentry_exams.quantities.units import parse_unit, unit_after_number, unit_tex

_HEAT_FLUX = Dimension.of(mass=1, time=-3)
_ENERGY_PER_AREA = Dimension.of(mass=1, time=-2)


@pytest.mark.parametrize(
    ("written", "factor", "dimension"),
    [
        ("MJ/m^2", 10**6, _ENERGY_PER_AREA),
        ("kW/m^2", 1000, _HEAT_FLUX),
        ("MW/m^2", 10**6, _HEAT_FLUX),
        ("MPa", 10**6, Dimension.of(mass=1, length=-1, time=-2)),
        ("hPa", 100, Dimension.of(mass=1, length=-1, time=-2)),
        ("µm", sp.Rational(1, 10**6), Dimension.of(length=1)),
        ("um", sp.Rational(1, 10**6), Dimension.of(length=1)),
        (r"\mu m", sp.Rational(1, 10**6), Dimension.of(length=1)),
        ("g/cm^3", 1000, Dimension.of(mass=1, length=-3)),
        ("kg", 1, Dimension.of(mass=1)),
        ("mg", sp.Rational(1, 10**6), Dimension.of(mass=1)),
        ("t", 1000, Dimension.of(mass=1)),
        ("km/h", sp.Rational(5, 18), Dimension.of(length=1, time=-1)),
        ("J/(kg K)", 1, Dimension.of(length=2, time=-2, temperature=-1)),
        ("kg m^-3", 1, Dimension.of(mass=1, length=-3)),
        ("m s^-2", 1, Dimension.of(length=1, time=-2)),
        ("kg^(1/2)/m", 1, Dimension.of(mass=Fraction(1, 2), length=-1)),
        ("kg^{1/2}/m", 1, Dimension.of(mass=Fraction(1, 2), length=-1)),
        (r"\mathrm{kg^{1/2}/m}", 1, Dimension.of(mass=Fraction(1, 2), length=-1)),
        ("kg^0.5/m", 1, Dimension.of(mass=Fraction(1, 2), length=-1)),
        ("g^(1/2)", sp.sqrt(sp.Rational(1, 1000)), Dimension.of(mass=Fraction(1, 2))),
        ("bar", 10**5, Dimension.of(mass=1, length=-1, time=-2)),
        ("kmol", 1000, Dimension.of(amount=1)),
        ("mA", sp.Rational(1, 1000), Dimension.of(current=1)),
        ("deg", sp.pi / 180, Dimension()),
        ("min", 60, Dimension.of(time=1)),
    ],
)
def test_a_unit_is_its_si_factor_and_dimension(
    written: str, factor: object, dimension: Dimension
) -> None:
    unit = parse_unit(written)
    assert sp.simplify(unit.factor - factor) == 0, unit
    assert unit.dimension == dimension


@pytest.mark.parametrize(
    ("written", "says"),
    [
        ("furlong", "unknown unit 'furlong'"),
        ("kg^-1/2", "unknown unit '2'"),  # a fraction of a power is written in parentheses
        ("kg^(1/0)", "zero denominator"),
        ("m^13", "at most 12"),
        ("J/(kg", "no ')' closes"),
        ("J/kg)", "no '(' opened"),
        ("m/(s/(kg))", "one level"),
        ("m^", "unknown unit '^'"),
    ],
)
def test_a_unit_that_is_none_is_refused_with_what_is_wrong(written: str, says: str) -> None:
    with pytest.raises(UnitError, match=re.escape(says)):
        parse_unit(written)


def test_a_declared_symbol_after_a_number_wins_over_a_unit_name() -> None:
    declared = {"g", "g_0", "m", "V"}.__contains__
    nowhere = lambda end: False  # noqa: E731 - not the whole side
    assert unit_after_number(r"15.2 g_0", 4, declared, nowhere) is None
    assert unit_after_number(r"2 g", 1, declared, nowhere) is None
    assert unit_after_number(r"2mg", 1, declared, nowhere) is None  # m g, not milligrams
    assert unit_after_number(r"2 dV", 1, declared, nowhere) is None  # a differential
    assert unit_after_number(r"3 kW", 1, declared, nowhere) == ("kW", 4)
    assert unit_after_number(r"35392m", 5, declared, lambda end: True) == ("m", 6)


def test_a_unit_is_typeset_as_tex_reads_it() -> None:
    assert unit_tex("kg^(1/2)/m") == "kg^{1/2}/m"
    assert unit_tex("kg m^-3") == "kg m^{-3}"
    assert unit_tex("m/s^2") == "m/s^2"
    assert unit_tex("µm") == r"\mu m"
