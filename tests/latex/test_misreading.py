"""The other readings a line is tried with when it does not hold as the parser reads it."""

from __future__ import annotations

import pytest

from reentry_exams.latex.misreading import rewrites


@pytest.mark.parametrize(
    ("latex", "rewritten", "read"),
    [
        (
            r"L = mg\cos\gamma\left(1 - x\right)",
            r"L = mg\cos(\gamma)\left(1 - x\right)",
            r"\cos\left(\gamma\left(1 - x\right)\right)",
        ),
        (r"a = \sin\gamma_E (1+x)", r"a = \sin(\gamma_E) (1+x)", r"\sin\left(\gamma_E(1+x)\right)"),
        (
            r"a = V\sin\gamma_E\frac{dV}{dh} + 1",
            r"a = V\sin(\gamma_E)\frac{dV}{dh} + 1",
            r"\sin\left(\gamma_E\frac{dV}{dh}\right)",
        ),
        (
            r"k = \frac{1}{\ln 1 - 0.64}",
            r"k = \frac{1}{\ln\left(1 - 0.64\right) }",
            r"\ln(1) - 0.64",
        ),
        (r"y = \ln x - 1 = 2", r"y = \ln\left(x - 1\right) = 2", r"\ln(x) - 1"),
    ],
)
def test_a_bare_argument_gets_its_parentheses(latex: str, rewritten: str, read: str) -> None:
    (found,) = rewrites(latex)
    assert (found.latex, found.read) == (rewritten, read)


@pytest.mark.parametrize(
    "latex",
    [
        r"L = mg\cos(\gamma)\left(1 - x\right)",  # delimited already
        r"y = \ln\left(1 - x\right)",
        r"y = \ln{x} - 1",
        r"y = \cos\gamma + 1",  # nothing after the symbol to swallow
        r"y = \ln x",  # one term: nothing more was meant
        r"y = \exp -x + 1",  # only a logarithm runs on
    ],
)
def test_a_delimited_or_single_argument_has_no_other_reading(latex: str) -> None:
    assert list(rewrites(latex)) == []


def test_what_the_parser_took_into_the_argument_is_named() -> None:
    """The fraction, up to the sign that ends the product: the sine's argument as read."""
    (found,) = rewrites(r"a = V\sin\gamma_E\frac{dV}{dh} + \cos\gamma")
    assert (found.taken, found.meant) == (r"\frac{dV}{dh}", r"\sin(\gamma_E)\frac{dV}{dh}")
    (short,) = rewrites(r"y = \ln x - 1")
    assert short.taken == ""
