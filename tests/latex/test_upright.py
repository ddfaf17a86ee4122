"""Units upright on the page: what the reader takes for a unit, and nothing else."""

from __future__ import annotations

import pytest

from reentry_exams.latex.upright import upright_units

DECLARED = {"m", "g", "W", "V", "h_p"}


@pytest.mark.parametrize(
    ("written", "shown"),
    [
        ("h_p = 35392m", r"h_p = 35392\ \mathrm{m}"),
        ("V = 6157m/s = 6.157 km/s", r"V = 6157\ \mathrm{m/s} = 6.157\ \mathrm{km/s}"),
        (r"\rho_p=0.0078kg/m^3", r"\rho_p=0.0078\ \mathrm{kg/m^3}"),
        ("L = 2W + D", "L = 2W + D"),  # a declared symbol after a number is the symbol...
        ("P = 2W", r"P = 2\ \mathrm{W}"),  # ... unless the two are the whole side, as read
        (r"V = 4549\text{ m/s}", r"V = 4549\text{ m/s}"),  # upright already
        (r"\gamma = -15^\circ", r"\gamma = -15^\circ"),
        (r"x = 2\frac{V^2}{g}", r"x = 2\frac{V^2}{g}"),
    ],
)
def test_a_unit_after_a_number_is_set_upright(written: str, shown: str) -> None:
    assert upright_units(written, DECLARED.__contains__) == shown
