"""The engine on small hand-made documents: each case gives the verdict the README promises."""

from __future__ import annotations

import time

import pytest

from reentry_exams.document import read_document
from reentry_exams.errors import CheckTimeout
from reentry_exams.timelimit import within
from reentry_exams.verdicts import Status
from reentry_exams.verify import verify_exam

from .conftest import ROOT


def _verdicts(write_doc, registry, body: str) -> dict[str, object]:  # type: ignore[no-untyped-def]
    exam = read_document(write_doc(body), registry.vocabulary)
    return {c.id: c for c in verify_exam(exam, registry, ROOT)}


EOM = "```{equation} (1)\n:1: gliding/eom[0]\n%s\n```\n"


def test_right_equation_verifies(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    checks = _verdicts(write_doc, registry, EOM % r"m\frac{dV}{dt} = -D - mg\sin(\gamma)")
    assert checks["equation-1-1-1"].status is Status.VERIFIED


def test_wrong_equation_fails(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _verdicts(write_doc, registry, EOM % r"m\frac{dV}{dt} = -D + mg\sin(\gamma)")[
        "equation-1-1-1"
    ]
    assert check.status is Status.FAILED
    assert "not equivalent to gliding/eom" in check.detail


def test_misparse_caught_by_the_symbol_table(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _verdicts(write_doc, registry, EOM % r"m\frac{dV}{dt} = -D - m g_0\sin(\gamma)")[
        "equation-1-1-1"
    ]
    assert check.status is Status.FAILED
    assert "undeclared symbols g_{0}" in check.detail


def test_dimensionally_wrong_equation(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _verdicts(write_doc, registry, EOM % r"m\frac{dV}{dt} = -D - m\sin(\gamma)")[
        "equation-1-1-1"
    ]
    assert check.status is Status.FAILED
    assert check.detail.startswith("dimensionally inconsistent")


def test_recorded_correction_is_an_erratum(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "```{equation} (1)\n:1: gliding/eom[0]\n"
        r":correct-1-1: m\frac{dV}{dt} = -D - mg\sin(\gamma)"
        "\n:erratum-1-1: The sign of the weight is wrong.\n"
        r"m\frac{dV}{dt} = -D + mg\sin(\gamma)"
        "\n```\n"
    )
    check = _verdicts(write_doc, registry, body)["equation-1-1-1"]
    assert check.status is Status.ERRATUM
    assert check.corrected == r"m\frac{dV}{dt} = -D - mg\sin(\gamma)"


SKIP = (
    "The lowest point of the skip: $V = {quoted}$.\n\n"
    "```{{number}} {quoted}\n:id: v-low\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n{extra}```\n"
)


def test_right_number_verifies_over_the_rounded_input(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _verdicts(write_doc, registry, SKIP.format(quoted="6157m/s", extra=""))["answer-v-low"]
    assert check.status is Status.VERIFIED
    assert check.computed_range[0] < 6156.5 < 6157.5 < check.computed_range[1]


def test_wrong_number_fails_without_erratum(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    check = _verdicts(write_doc, registry, SKIP.format(quoted="6257m/s", extra=""))["answer-v-low"]
    assert check.status is Status.FAILED
    assert check.corrected == "6156"


def test_wrong_number_with_erratum(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = SKIP.format(quoted="6257m/s", extra=":erratum: A slip of the pen.\n")
    check = _verdicts(write_doc, registry, body)["answer-v-low"]
    assert check.status is Status.ERRATUM and check.corrected == "6156"


def test_few_digits_are_checked_at_their_own_precision(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    # 6.2 km/s stands for [6.15, 6.25] km/s, which holds 6.156: verified at two digits.
    assert (
        _verdicts(write_doc, registry, SKIP.format(quoted="6.2 km/s", extra=""))[
            "answer-v-low"
        ].status
        is Status.VERIFIED
    )
    # 6.20 km/s claims three digits: [6.195, 6.205] misses the range, so it fails.
    assert (
        _verdicts(write_doc, registry, SKIP.format(quoted="6.20 km/s", extra=""))[
            "answer-v-low"
        ].status
        is Status.FAILED
    )


def test_a_check_that_hangs_times_out() -> None:
    def hang() -> None:
        while True:
            time.sleep(0.01)

    started = time.perf_counter()
    with pytest.raises(CheckTimeout, match="timed out after 0.5 s"):
        within(0.5, hang)
    assert time.perf_counter() - started < 5
