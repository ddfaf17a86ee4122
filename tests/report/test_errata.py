"""The errata list: one entry per mistake, the same mistake at several places once."""

from __future__ import annotations

from reentry_exams.checks.verdict import Check, Status
from reentry_exams.report.errata import errata


def _erratum(pair: int, changes: str) -> Check:
    return Check(
        id=f"equation-12-1-{pair}",
        kind="equation",
        ref="(12)",
        where="solutions/x.md:328",
        status=Status.ERRATUM,
        detail=("why",),
        block="eq-12",
        line=1,
        pair=pair,
        latex="a = 1.5 = b = 2.5",
        corrected="a = 1.6",
        changes=changes,
    )


def test_the_same_change_at_two_equals_signs_is_one_mistake() -> None:
    found = errata(
        [_erratum(1, "+ \\left(; + \\right)"), _erratum(2, "+ \\left(; + \\right); 1.5 → 1.6")], {}
    )
    assert [e.where for e in found] == ["(12), first and second equalities"]


def test_two_numbers_changed_at_two_equals_signs_are_two_mistakes() -> None:
    found = errata([_erratum(1, "1.5 → 1.6"), _erratum(3, "2.5 → 2.6")], {})
    assert [e.where for e in found] == ["(12), first equality", "(12), third equality"]
