"""Why a number disagrees, named (:mod:`reentry_exams.checks.diagnosis`, and the rounding
of an input): a unit slip is said as one, with the unit the digits are right in."""

from __future__ import annotations

from pathlib import Path

from .test_precision import _answer, answer_of


def test_a_unit_slip_is_named_with_the_unit_the_digits_are_right_in(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    """6157 km/s: the useless 'should be 6' becomes the unit slip it is."""
    answer = _answer(write_doc, tmp_path, "6157", unit="km/s")
    assert answer["status"] == "failed"
    assert "is 1000 times the recomputation: its digits are right in" in answer["detail"]
    assert "should be 6 " not in answer["detail"]
    assert answer["changes"] == "6157 km/s → 6157 m/s"


ROUNDED = (
    "The entry angle is ${v}$.\n\n```{{number}} {v}\n:id: gamma-entry\n:input: gamma_E_rad\n```\n"
)


def _verdict(write_doc, tmp_path: Path, body: str) -> dict:  # type: ignore[no-untyped-def]
    return answer_of(write_doc, tmp_path, body)


def test_a_rounding_written_in_the_wrong_unit_says_what_the_document_wrote(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    """0.262 in degrees: the verdict says the document wrote 0.262 degrees, and that its
    digits round -15 degrees in rad."""
    answer = _verdict(write_doc, tmp_path, ROUNDED.format(v="-0.262^\\circ"))
    assert answer["status"] == "failed"
    assert answer["detail"].startswith(
        "The document writes $-0.262^{\\circ}$, which does not round it"
    )
    assert (
        "its digits round it in $-0.262\\ \\mathrm{rad}$, so the unit is the slip"
        in answer["detail"]
    )
    right = _verdict(write_doc, tmp_path / "rad", ROUNDED.format(v="-0.262rad"))
    assert right["status"] == "verified", right["detail"]


def test_a_wrong_zero_is_no_unit_slip(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """0 m/s meets a thousandfold unit's zero as well: that is no slip to name."""
    answer = _answer(write_doc, tmp_path, "0")
    assert answer["status"] == "failed"
    assert "the unit is the slip" not in answer["detail"]
