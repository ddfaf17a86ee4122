"""What's wrong, in one minute: the ranking, computed from what each answer rests on."""

from __future__ import annotations

from pathlib import Path

from reentry_exams.checks.verdict import Check, Status
from reentry_exams.document.model import (
    Block,
    ClaimBlock,
    EquationBlock,
    EquationLine,
    Location,
    NumberBlock,
)
from reentry_exams.latex.text import dollars
from reentry_exams.quantities.numbers import Number
from reentry_exams.quantities.units import parse_unit
from reentry_exams.report.errata import errata
from reentry_exams.report.wrong import overview, typesetting

AT = Location(Path("solutions/x.md"), 1)


def _equation(label: str) -> EquationBlock:
    return EquationBlock(label, (EquationLine("a = b", AT, ("d/s",)),), None, AT)


def _number(id: str, text: str, arguments: tuple[tuple[str, str], ...] = ()) -> NumberBlock:
    return NumberBlock(
        text, Number(text), parse_unit("1"), id, "(3)", "d.f", arguments, None, None, None,
        None, AT,
    )  # fmt: skip


def _claim(part: str) -> ClaimBlock:
    return ClaimBlock(part, "False", "", "d.t", None, None, AT, statement="the sky is blue")


def _check(id: str, kind: str, block: Block, status: Status, **more: object) -> Check:
    ref = getattr(block, "label", None) or getattr(block, "part", None) or "(3)"
    return Check(id, kind, ref, "solutions/x.md:1", status, ("why",), block.anchor, **more)  # type: ignore[arg-type]


# A derivation d: s1 -> s2 -> s3 (each step resting on the one before); t stands alone.
CHAIN = {"d/s1": {"d/s1"}, "d/s2": {"d/s1", "d/s2"}, "d/s3": {"d/s1", "d/s2", "d/s3"}}


def _upstream(ref: str) -> frozenset[str]:
    return frozenset(CHAIN.get(ref, {ref}))


def _small_exam() -> tuple[list[Block], list[Check]]:
    early, late, lone = _equation("(1)"), _equation("(2)"), _equation("(4)")
    base, result = _number("base", "2.0"), _number("result", "4.1", (("x", "@base"),))
    claim = _claim("1f")
    blocks: list[Block] = [early, late, base, result, lone, claim]
    checks = [
        # (1): a factor too many (s1), which both numbers of (3) rest on (s2, s3).
        _check("eq-1", "equation", early, Status.ERRATUM, line=1, pair=1, step="d/s1",
               latex="a = b", changes="- \\rho"),
        # (2): brackets only (s2): the number rests on it, but only the setting changed.
        _check("eq-2", "equation", late, Status.ERRATUM, line=1, pair=1, step="d/s2",
               latex="a = b", changes="+ \\left(; + \\right)"),
        _check("n-base", "answer", base, Status.VERIFIED, step="d/s2", claimed_text="2.0"),
        _check("n-result", "answer", result, Status.ERRATUM, step="d/s3", claimed=4.1,
               computed=4.0, claimed_text="4.1", corrected="4.0"),
        # (4): a symbol (step t) that no answer rests on.
        _check("eq-4", "equation", lone, Status.ERRATUM, line=1, pair=1, step="t/x",
               latex="a = b", changes="q → g"),
        _check("claim-1f", "claim", claim, Status.ERRATUM),
    ]  # fmt: skip
    return blocks, checks


def test_wrong_answers_come_first_then_what_answers_rest_on_then_the_slips() -> None:
    blocks, checks = _small_exam()
    found = overview(errata(checks, {b.anchor: b for b in blocks}), checks, blocks, _upstream)
    assert [w.erratum.check.id for w in found.wrong] == ["claim-1f", "n-result", "eq-1"]
    assert [a.check.id for a in found.wrong[2].rests] == ["n-base", "n-result"]
    slips = [[e.check.id for e in g.items] for g in found.slips]
    assert slips == [["eq-2"], ["eq-4"]]
    assert found.said == "5 errata: 3 change an answer, 2 slips change none."


def test_each_sentence_is_made_of_the_checked_values() -> None:
    blocks, checks = _small_exam()
    found = overview(errata(checks, {b.anchor: b for b in blocks}), checks, blocks, _upstream)
    said = [dollars(w.said) for w in found.wrong]
    assert said[0] == "1f: the answer is \u201cTrue\u201d, not \u201cFalse\u201d: the sky is blue."
    assert said[1] == "(3): 4.1 should be 4.0."
    assert said[2] == "(1): $\\rho$ too many; 2.0 of (3) and 4.1 of (3) rest on it."
    assert dollars(found.slips[0].what) == "$($ missing; $)$ missing"


def test_an_answer_before_a_mistake_does_not_rest_on_it() -> None:
    blocks, checks = _small_exam()
    blocks = [blocks[2], blocks[3], *blocks[:2], *blocks[4:]]  # the numbers before (1), (2)
    found = overview(errata(checks, {b.anchor: b for b in blocks}), checks, blocks, _upstream)
    assert "eq-1" not in [w.erratum.check.id for w in found.wrong]


def test_a_wrong_number_ranks_by_its_relative_error() -> None:
    blocks, checks = _small_exam()
    small = Check(**{**_fields(checks[3]), "id": "n-small", "claimed": 4.001, "computed": 4.0})
    found = overview(errata([small, checks[3]], {}), [small, checks[3]], blocks, _upstream)
    assert [w.erratum.check.id for w in found.wrong] == ["n-result", "n-small"]


def _fields(check: Check) -> dict[str, object]:
    return {name: getattr(check, name) for name in check.__dataclass_fields__}


def test_only_brackets_is_typesetting() -> None:
    assert typesetting("+ \\left(; + \\right)")
    assert not typesetting("+ \\left(; V → V_c; + \\right)")
    assert not typesetting("- \\rho")
    assert not typesetting("")
