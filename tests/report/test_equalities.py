"""Where a check is on its block, in a reader's words; the line's ``=`` numbered to match."""

from __future__ import annotations

from reentry_exams.checks.verdict import Check, Status
from reentry_exams.report.equalities import landing, numbered, said_place


def _check(latex: str, line: int | None = 1, pair: int | None = 1, kind: str = "equation") -> Check:
    return Check(
        id=f"{kind}-1-{line}-{pair}",
        kind=kind,
        ref="(1)",
        where="solutions/x.md:3",
        status=Status.VERIFIED,
        detail=("why",),
        block="eq-1",
        line=line,
        pair=pair,
        latex=latex,
    )


def test_an_equality_of_a_chain_is_named_in_words() -> None:
    assert said_place(_check("a = b = c", pair=2)) == "second equality"
    assert said_place(_check("a = b = c = d", pair=1), pairs=[3, 1]) == (
        "first and third equalities"
    )


def test_a_line_of_several_is_named_in_words_and_a_lone_equation_not_at_all() -> None:
    assert said_place(_check("a = b", line=2), lines=3) == "second line"
    assert said_place(_check("a = b = c", line=3, pair=2), lines=3) == (
        "third line, second equality"
    )
    assert said_place(_check("a = b"), lines=1) == ""


def test_the_equals_signs_are_numbered_only_when_a_verdict_names_one_of_several() -> None:
    chain = "x = y + 1 = 2"
    assert numbered(chain, [_check(chain, pair=2)]) == r"x \overset{1}{=} y + 1 \overset{2}{=} 2"
    assert numbered("x = 2", [_check("x = 2")]) == "x = 2"
    assert numbered(chain, []) == chain


def test_a_link_to_an_equations_check_lands_on_its_line() -> None:
    assert landing(_check("a = b", line=2)) == "eq-1-line-2"
    assert landing(_check("a = b", kind="relation")) == "check-relation-1-1-1"
