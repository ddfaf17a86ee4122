"""The checkers on small hand-made documents: each case's verdicts and their wording, pinned.

The cases are in ``fixtures/verdicts.md``: a document body, then one line per check
(``id status [-> correction]: detail``). ``make golden`` rewrites the expected lines.
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from reentry_exams.checks.exam import check_exam
from reentry_exams.checks.verdict import Check, Status
from reentry_exams.derive.timelimit import within
from reentry_exams.document import read_document
from reentry_exams.errors import CheckTimeout
from reentry_exams.latex.text import dollars

from ..conftest import ROOT
from ..fixtures import Case, cases, expect

CASES = cases(Path(__file__).with_name("fixtures") / "verdicts.md")


def shown(check: Check) -> str:
    corrected = f" -> {check.corrected}" if check.corrected else ""
    return f"{check.id} {check.status}{corrected}: {dollars(check.detail)}"


@pytest.mark.parametrize("case", CASES, ids=str)
def test_verdicts(case: Case, write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    exam = read_document(write_doc(case.input), registry)
    checks = [c for _, block in check_exam(exam, registry, ROOT) for c in block]
    expect(case, "\n".join(shown(c) for c in checks))


def test_the_interval_of_a_verified_number_is_recorded(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    case = next(c for c in CASES if c.title.startswith("a right number"))
    exam = read_document(write_doc(case.input), registry)
    checks = [c for _, block in check_exam(exam, registry, ROOT) for c in block]
    (check,) = [c for c in checks if c.kind == "answer"]
    assert check.claimed_interval == (6156.5, 6157.5)
    assert check.computed_range is not None
    assert check.computed_range[0] < 6156.5 < 6157.5 < check.computed_range[1]


@pytest.mark.parametrize("part", [None, "claims", "equations"])
def test_a_relation_rests_on_its_number_in_whichever_part_is_checked(
    write_doc, registry, part: str | None
) -> None:  # type: ignore[no-untyped-def]
    # The claims are checked apart from the numbers: the number a relation quotes is checked
    # when it is asked for, never taken for verified because it was not checked yet.
    body = (
        "```{claim} 1a\n:answer: False\n:unchecked: a claim with a number in its reason\n"
        "(the lowest point is $V = 6257m/s${=@v-low})\n```\n\n"
        "```{number} 6257m/s\n:id: v-low\n:formula: skipping.velocity\n"
        ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n```\n"
    )
    exam = read_document(write_doc(body), registry)
    checks = [c for _, block in check_exam(exam, registry, ROOT, part) for c in block]
    relation = [c for c in checks if c.kind == "relation"]
    assert [c.status for c in relation] == ([Status.FAILED] if part != "equations" else [])


def test_a_check_that_hangs_times_out() -> None:
    def hang() -> None:
        while True:  # a computation: the limit counts CPU time, which waiting does not use
            sum(range(1000))

    started = time.perf_counter()
    with pytest.raises(CheckTimeout, match="timed out after 0.5 s"):
        within(0.5, hang)
    assert time.perf_counter() - started < 5
