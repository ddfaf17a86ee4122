"""`reentry-exams lint`: the course's citation rules, as warnings or, with --strict, errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT

EQUATION = (
    "```{{equation}} (1)\n{options}:1: gliding/eom[1]\n"
    "m\\frac{{dV}}{{dt}} = -D - mg\\sin(\\gamma)\n```\n"
)
COMPLETE = (
    "@misc{notes, author={A. Lecturer}, title={Planar motion},\n"
    "  howpublished={lecture 2 of AE4870B, slide 12}}\n"
)


def _lint(path: Path, *extra: str) -> int:
    return main(["lint", "--root", str(ROOT), *extra, str(path)])


#: The test document's rounded input, quoted once so that its rounding is checked.
ROUNDING = (
    "\nThe entry angle, rounded: $-0.262 rad$.\n\n"
    "```{number} -0.262rad\n:id: g\n:input: gamma_E_rad\n```\n"
)


def test_a_complete_citation_has_no_finding(write_doc, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(EQUATION.format(options=":cite: notes\n") + ROUNDING)
    path.with_suffix(".bib").write_text(COMPLETE)
    assert _lint(path, "--strict") == 0
    captured = capsys.readouterr()
    assert captured.out == "" and "0 findings in 1 document" in captured.err


def test_an_entry_that_does_not_say_where_the_equation_is_is_named(write_doc, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(EQUATION.format(options=":cite: notes\n") + ROUNDING)
    path.with_suffix(".bib").write_text("@misc{notes, title={Planar motion}}\n")
    assert _lint(path) == 0  # a warning by default
    line = capsys.readouterr().out.strip()
    assert line.endswith(
        ": warning: (1) cites 'notes', whose entry lacks its author (author); where it is "
        "(url or howpublished); the page or slide (pages, or 'page 15' / 'slide 12' in "
        "howpublished)"
    )
    assert line.startswith(f"{path}:") and line.split(":")[1].isdigit()
    assert _lint(path, "--strict") == 1
    assert ": error: (1) cites 'notes'" in capsys.readouterr().out


def test_an_equation_taken_from_a_source_without_a_citation_is_named(write_doc, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(EQUATION.format(options=":taken-from: the slides of lecture 3\n"))
    assert _lint(path, "--strict") == 1
    assert (
        "(1) is taken from the slides of lecture 3 but cites nothing: add :cite: with its "
        "entry in the .bib" in capsys.readouterr().out
    )


@pytest.mark.parametrize("bib", [None, "@misc{other, title={x}}\n"])
def test_a_citation_of_an_undefined_key_is_a_malformed_document(
    write_doc, capsys, bib: str | None
) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(EQUATION.format(options=":cite: notes\n"))
    if bib is not None:
        path.with_suffix(".bib").write_text(bib)
    assert _lint(path) == 2
    assert "cites 'notes', which test-exam.bib does not define" in capsys.readouterr().err


def test_the_real_exam_follows_its_own_citation_rules(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["lint", "--strict", "--root", str(ROOT)]) == 0
    assert capsys.readouterr().out == ""


def test_a_rounded_input_that_no_number_quotes_is_named(write_doc, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(EQUATION.format(options=""))
    assert _lint(path, "--strict") == 1
    out = capsys.readouterr().out
    assert (
        ": error: input gamma_E_rad is the solution's rounding of -15 deg, but no {number} "
        "quotes it, so the rounding is not checked: quote it once, with a {number} -0.262 rad "
        "that has :input: gamma_E_rad"
    ) in out
    assert out.startswith(f"{path}:")


def test_a_symbol_after_a_number_that_also_writes_a_unit_is_named(write_doc, capsys) -> None:  # type: ignore[no-untyped-def]
    """``15.2\\,V\\cos\\gamma`` is 15.2 times the velocity V, which the nomenclature
    declares; a reader may take it for 15.2 volt. ``2mg`` (a coefficient), ``35392m`` (the
    whole side: the unit) and ``0.8V_c`` (subscripted) are not named, nor is a unit no
    symbol shadows."""
    body = (
        "$V_c = 15.2\\,V\\cos\\gamma${=unchecked a multiple of V} and "
        "$h = 35392m${=unchecked a height}, "
        "$D = 2mg${=unchecked twice the weight}, $V_E = 15 km/s${=unchecked a speed}, "
        "$V_E = 0.8V_c${=unchecked a ratio}.\n\n"
        "```{number} 0.8\n:id: d\n:unit: 1\n:unchecked: a ratio\n```\n\n"
        "```{number} 15.2\n:id: a\n:unit: 1\n:unchecked: a factor\n```\n\n"
        "```{number} 35392m\n:id: b\n:unchecked: a height\n```\n\n"
        "```{number} 15km/s\n:id: c\n:unchecked: a speed\n```\n" + ROUNDING
    )
    path = write_doc(EQUATION.format(options=":cite: notes\n") + body)
    path.with_suffix(".bib").write_text(COMPLETE)
    assert _lint(path, "--strict") == 1
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1, out
    assert out[0].endswith(
        ": error: $V_c = 15.2\\,V\\cos\\gamma$ reads 15.2 times the symbol V (velocity) "
        "where 15.2 V might be meant: write 15.2\\,\\mathrm{V} for the unit"
    )
