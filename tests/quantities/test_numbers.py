from __future__ import annotations

from decimal import Decimal

import mpmath
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st
from mpmath import iv

from reentry_exams.errors import NumberError, UnitError
from reentry_exams.latex.allowed import refusal
from reentry_exams.quantities.evaluate import evaluate_interval, evaluate_point
from reentry_exams.quantities.numbers import Number, meets
from reentry_exams.quantities.units import parse_unit


def test_interval_of_last_digit() -> None:
    low, high = Number("6157").interval().a, Number("6157").interval().b
    assert (float(low), float(high)) == (6156.5, 6157.5)


def test_every_written_digit_counts() -> None:
    assert Number("6000").significant_digits == 4
    assert Number("0.0078").significant_digits == 2
    assert float(Number("0.0078").half_unit) == 0.00005


def test_not_a_number() -> None:
    with pytest.raises(NumberError):
        Number("6.1.5")


@given(st.decimals(min_value=Decimal("-1e6"), max_value=Decimal("1e6"), places=3, allow_nan=False))
def test_interval_contains_the_value_and_is_one_unit_wide(value: Decimal) -> None:
    number = Number(f"{value:.3f}")
    interval = number.interval()
    assert float(interval.a) <= float(number.value) <= float(interval.b)
    assert abs(float(interval.b - interval.a) - 0.001) < 1e-9


def test_skip_velocity_with_rounded_angle() -> None:
    # (30): 8000 exp(-0.262) with 0.262 standing for [0.2615, 0.2625].
    x = sp.Symbol("x")
    computed = evaluate_interval(8000 * sp.exp(-x), {x: Number("0.262").interval()})
    assert meets(computed, Number("6157").interval())
    assert not meets(computed, Number("6160").interval())


@pytest.mark.parametrize(
    "written",
    ["m/s^2", r"\mathrm{m/s^2}", r"\ \mathrm{m/s^2}", r"\,\text{m/s^2}", r"~\mathrm{m/s^2}"],
)
def test_one_unit_spelling_whatever_the_spacing(written: str) -> None:
    assert parse_unit(written).text == "m/s^2"


def test_a_power_outside_a_spelled_unit_is_refused_with_the_way_to_write_it() -> None:
    with pytest.raises(UnitError, match=r"write it inside the unit, as \\text\{m/s\^2\}"):
        parse_unit(r"\text{m/s}^2")


def test_tex_that_cannot_set_a_script_in_text_is_refused_at_the_gate() -> None:
    # latex2mathml shows \text{ m/s^2}; TeX stops with "Missing $ inserted" in the PDF.
    assert "write a unit as \\mathrm{m/s^2}" in (refusal(r"g = 516\text{ m/s^2}") or "")
    assert refusal(r"g = 516\mathrm{m/s^2}") is None


def test_an_absolute_value_evaluates_as_a_point_and_as_a_sure_enclosure() -> None:
    # sin|gamma_E| of a formula written for a negative entry angle (issue: authoring).
    gamma = sp.Symbol("gamma", real=True)
    expr = sp.sin(sp.Abs(gamma))
    point = evaluate_point(expr, {gamma: mpmath.mpf("-0.262")})
    assert abs(point - mpmath.sin(mpmath.mpf("0.262"))) < 1e-15
    given = iv.mpf(["-0.1", "0.2"])
    around = evaluate_interval(sp.Abs(gamma), {gamma: given})
    assert around.a == 0 and around.b == given.b  # [-0.1, 0.2] -> [0, 0.2], not [0.1, 0.2]


def test_round_like_writes_plain_decimals_however_small_or_large() -> None:
    assert Number("0.00000078").round_like(mpmath.mpf("4.9e-7")) == "0.00000049"
    with mpmath.workdps(50):
        assert Number("35392").round_like(mpmath.mpf("1.5e40")) == "15" + "0" * 39


def test_round_like_moves_the_power_of_ten_not_the_mantissas_point() -> None:
    """A new user's wrong power, 13.7e5 for 1.374e7: the correction is 13.7e6, with the
    digits the mantissa was written with, not 137.4e5."""
    assert Number("13.7e5").round_like(mpmath.mpf("1.374e7")) == "13.7e6"
    assert Number("1.988e6").round_like(mpmath.mpf("1.9876e6")) == "1.988e6"
    assert Number("1.988e6").round_like(mpmath.mpf("2.0e5")) == "2.000e5"
    assert Number("1.9e3").round_like(mpmath.mpf("9995")) == "1.0e4"
