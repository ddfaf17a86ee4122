"""An integral to infinity (issue 22, item 3): ``\\infty`` has the dimension of the variable it
bounds, so ``\\int_0^\\infty e^{-\\beta h}\\,dh`` is a length and is checked as usual."""

from __future__ import annotations

import pytest

from reentry_exams.checks.exam import check_exam
from reentry_exams.checks.verdict import Check, Status
from reentry_exams.document import read_document
from reentry_exams.latex.text import dollars

from ..conftest import ROOT

#: beta, the inverse scale height, beside the header's altitude h (in m).
SYMBOLS = "```{symbols}\n\\beta | beta | 1/m | - | inverse scale height\n```\n\n"


def _line(write_doc, registry, latex: str) -> Check:  # type: ignore[no-untyped-def]
    """The one check of a document whose one equation line is ``latex``, bound to identity."""
    body = f"{SYMBOLS}## a. {{#1a}}\n\n```{{equation}} (1)\n:1: identity\n{latex}\n```\n"
    exam = read_document(write_doc(body), registry)
    (check,) = [c for _, block in check_exam(exam, registry, ROOT) for c in block]
    return check


@pytest.mark.parametrize(
    "latex",
    [
        r"\int_0^\infty e^{-\beta h}\,dh = \frac{1}{\beta}",
        r"\int_0^{\infty} e^{-\beta h}\,dh = \frac{1}{\beta}",
        r"\int_{0}^{+\infty} e^{-\beta h}\,dh = \frac{1}{\beta}",
        r"\int_{-\infty}^{0} e^{\beta h}\,dh = \frac{1}{\beta}",
    ],
)
def test_an_integral_to_infinity_has_the_dimension_of_its_variable(
    write_doc, registry, latex: str
) -> None:  # type: ignore[no-untyped-def]
    check = _line(write_doc, registry, latex)
    assert check.status is Status.VERIFIED, dollars(check.detail)


def test_a_wrong_integral_to_infinity_fails_as_a_wrong_identity(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _line(write_doc, registry, r"\int_0^\infty e^{-\beta h}\,dh = \frac{2}{\beta}")
    assert check.status is Status.FAILED
    said = dollars(check.detail)
    assert "is not an identity" in said and "dimension" not in said


def test_a_finite_limit_of_another_dimension_still_fails(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    """Only infinity takes the variable's dimension: a bare 1 is no altitude."""
    check = _line(write_doc, registry, r"\int_1^\infty e^{-\beta h}\,dh = \frac{1}{\beta}")
    assert check.status is Status.FAILED
    assert "a limit of $h$ has another dimension" in dollars(check.detail)
