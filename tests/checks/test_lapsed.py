"""What lapsed since the base: a check of the same id, kind and label that checks less now
than it did there; and the sentence a reviewer reads (issue 21, hole 9)."""

from __future__ import annotations

import dataclasses

import pytest

from reentry_exams.checks.lapsed import lapsed
from reentry_exams.checks.verdict import Check, Status
from reentry_exams.output.findings import lapsed_sentence

LINE = Check(
    "equation-12-3-1",
    "equation",
    "(12)",
    "solutions/x.md:40",
    Status.VERIFIED,
    ("The line follows.",),
    line=3,
    pair=1,
    latex="a = b",
)


def _as(check: Check, status: Status, **changes: object) -> Check:
    return dataclasses.replace(check, status=status, **changes)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("was", "now", "said"),
    [
        (Status.VERIFIED, Status.UNCHECKED, "(12), line 3: was verified on main, now unchecked"),
        (Status.VERIFIED, Status.INPUT, "(12), line 3: was verified on main, now an input"),
        (Status.FAILED, Status.UNCHECKED, "(12), line 3: failed on main, now unchecked"),
        (
            Status.ERRATUM,
            Status.UNCHECKED,
            "(12), line 3: was an erratum on main (its correction verified), now unchecked",
        ),
        (
            Status.INPUT,
            Status.UNCHECKED,
            "(12), line 3: was checked against the inputs table on main, now unchecked",
        ),
    ],
)
def test_a_check_that_checks_less_now_has_lapsed(was: Status, now: Status, said: str) -> None:
    (found,) = lapsed([_as(LINE, was)], [_as(LINE, now)], "main")
    assert (found.was, found.check.status) == (was, now)
    assert lapsed_sentence(found) == said


@pytest.mark.parametrize(
    ("was", "now"),
    [
        (Status.UNCHECKED, Status.UNCHECKED),
        (Status.INPUT, Status.INPUT),
        (Status.UNCHECKED, Status.INPUT),
        (Status.VERIFIED, Status.FAILED),  # a failure says so itself
        (Status.VERIFIED, Status.ERRATUM),
        (Status.FAILED, Status.INPUT),  # a quoted input put right
    ],
)
def test_a_check_that_checks_as_much_or_more_has_not(was: Status, now: Status) -> None:
    assert lapsed([_as(LINE, was)], [_as(LINE, now)], "main") == []


def test_checks_are_matched_by_id_not_by_line() -> None:
    moved = _as(LINE, Status.UNCHECKED, where="solutions/x.md:52")
    assert [f.check for f in lapsed([LINE], [moved], "main")] == [moved]
    other = _as(LINE, Status.UNCHECKED, id="equation-12-4-1")
    assert lapsed([LINE], [other], "main") == []


def test_another_kind_or_label_under_the_same_id_is_another_check() -> None:
    for changed in ({"kind": "relation"}, {"ref": "(13)"}):
        assert lapsed([LINE], [_as(LINE, Status.UNCHECKED, **changed)], "main") == []


def test_an_id_the_base_has_twice_is_not_compared() -> None:
    assert lapsed([LINE, LINE], [_as(LINE, Status.UNCHECKED)], "main") == []


def test_the_sentence_names_a_relation_a_number_and_a_chains_equals_sign() -> None:
    relation = _as(LINE, Status.VERIFIED, kind="relation", ref="2b", line=2, latex="x = y")
    number = Check("answer-v", "answer", "4b", "s.md:9", Status.VERIFIED, (), claimed_text="6157")
    chain = _as(LINE, Status.VERIFIED, pair=2, latex="a = b = c")
    shown = [
        lapsed_sentence(found)
        for check in (relation, number, chain)
        for found in lapsed([check], [_as(check, Status.UNCHECKED)], "0123456789")
    ]
    assert shown == [
        "2b, line 2, relation in the text: was verified on 0123456789, now unchecked",
        "4b, the number 6157: was verified on 0123456789, now unchecked",
        "(12), line 3, second =: was verified on 0123456789, now unchecked",
    ]
