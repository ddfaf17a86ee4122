"""End to end: the 2013-04-18 solution, as the session's build of it wrote its verdicts."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from .conftest import EXAM


@pytest.fixture(scope="module")
def result(real_build: Path) -> dict:  # type: ignore[type-arg]
    return json.loads((real_build / EXAM.stem / "verification.json").read_text())  # type: ignore[no-any-return]


def test_schema(result) -> None:  # type: ignore[no-untyped-def]
    data = result
    assert data["schema_version"] == 4 and data["exam"] == EXAM.stem
    ids = [c["id"] for c in data["checks"]]
    assert len(ids) == len(set(ids))
    for check in data["checks"]:
        assert check["kind"] in ("equation", "relation", "step", "answer", "claim", "figure")
        assert check["status"] in ("verified", "erratum", "input", "unchecked", "failed")
        if check["kind"] != "step":
            assert re.match(r"solutions/.+\.md:\d+$", check["where"])
        if check["kind"] == "answer" and check["formula"]:  # what a recomputation rests on
            assert check["step"].startswith(check["derivation"] + "/")
            assert check["inputs"] and all(
                set(i) == {"symbol", "value", "unit", "kind", "source_ref"} for i in check["inputs"]
            )


def test_every_numbered_equation_line_by_line(result) -> None:  # type: ignore[no-untyped-def]
    data = result
    refs = {c["ref"] for c in data["checks"] if c["kind"] == "equation"}
    assert {f"({n})" for n in range(1, 36)} <= refs
    lines = {(c["ref"], c["line"]) for c in data["checks"] if c["kind"] == "equation"}
    assert {("(8)", 1), ("(8)", 2), ("(8)", 3)} <= lines


@pytest.mark.parametrize(
    ("id", "corrected"),
    [
        ("answer-range-ratio", "0.9407"),  # 6000/6378.137
        ("answer-ld-needed", "1.841"),  # -(-1.881)/ln(0.36); the document multiplied
    ],
)
def test_errata_carry_the_recomputed_value(result, id: str, corrected: str) -> None:  # type: ignore[no-untyped-def]
    data = result
    check = next(c for c in data["checks"] if c["id"] == id)
    assert check["status"] == "erratum"
    assert check["corrected"] == corrected


@pytest.mark.parametrize(
    "id", ["equation-2-2-1", "equation-10-1-1", "equation-11-1-1", "equation-12-1-1"]
)
def test_equation_errata(result, id: str) -> None:  # type: ignore[no-untyped-def]
    data = result
    check = next(c for c in data["checks"] if c["id"] == id)
    assert check["status"] == "erratum" and check["corrected"]


def test_no_verified_badge_beside_the_wrong_lift_to_drag_ratio(result) -> None:  # type: ignore[no-untyped-def]
    # 1.922 is the document's erratum: wherever it is written, the check is not verified.
    quoting = [c for c in result["checks"] if "1.922" in f"{c['latex']} {c['claimed_text']}"]
    assert quoting and all(c["status"] != "verified" for c in quoting), [
        (c["id"], c["status"]) for c in quoting
    ]


def test_the_correction_of_12_holds_the_recomputed_ratio(result) -> None:  # type: ignore[no-untyped-def]
    check = next(c for c in result["checks"] if c["id"] == "equation-12-1-2")
    assert check["status"] == "erratum" and check["corrected"].endswith("= 1.841")
    assert "1.922 → 1.841" in check["changes"]


def test_every_inline_relation_has_a_verdict(result, registry) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.document import read_document

    exam = read_document(EXAM, registry)
    written = [r for b in exam.blocks for r in getattr(b, "relations", ())]
    checked = {(c["where"], c["line"]) for c in result["checks"] if c["kind"] == "relation"}
    assert len(written) >= 30 and len(checked) == len(written)


def _errata_entries(real_build: Path) -> list[tuple[str, str]]:
    """(where, entry markup) of each item of the page's errata list."""
    page = (real_build / EXAM.stem / "index.html").read_text(encoding="utf-8")
    start = page.index('<section id="errata"')
    section = page[start : page.index("</section>", start)]
    items = re.findall(
        r'<li class="\w+" id="erratum-\d+"><a href="#[\w-]+">(.*?)</a>(.*?)</li>', section, re.S
    )
    return [(where, body) for where, body in items]


def test_the_errata_name_each_mistake_once_at_its_place(real_build: Path) -> None:
    # (12) misses the same parentheses at both of its = signs: one mistake; its 1.922 is
    # another; the 2d line that repeats 1.922, and the (11) line that quotes 0.9408, are not.
    assert [where for where, _ in _errata_entries(real_build)] == [
        "1f",
        "(2), second line",
        "(10)",
        "(11), first equality",
        "(11): 0.9408",
        "(12), first and second equalities",
        "(12): 1.922",
        "(26), second line",
        "(27), third line",
        "(28), first line",
        "(28), second line",
        "4c: 35392",
    ]


def test_each_erratum_shows_the_written_and_the_corrected_form_with_the_change_marked(
    real_build: Path,
) -> None:
    for where, body in _errata_entries(real_build):
        if where == "1f":  # a claim: its answer, not a formula
            continue
        assert 'class="side-by-side"' in body, where
        written, corrected = body.split("Corrected</span>", 1)
        # What was written is marked where something was taken out or changed, the
        # correction where something was put in: every entry marks one side at least.
        assert 'mathcolor="Red"' in written or 'mathcolor="teal"' in corrected, where
        assert "<code>" not in body, where  # both forms pass the gate and render as math


def test_each_equation_erratum_names_its_change_in_words(real_build: Path) -> None:
    named = {where: body for where, body in _errata_entries(real_build)}
    assert "written for" in named["(2), second line"]  # V_e for V_c
    assert "missing" in named["(12), first and second equalities"]  # the parentheses
    assert "too many" in named["(27), third line"]  # the density that cancels
