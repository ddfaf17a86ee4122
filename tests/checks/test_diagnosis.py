"""Why a number disagrees, named (:mod:`reentry_exams.checks.diagnosis`): a unit slip is
said as one, with the unit the digits are right in."""

from __future__ import annotations

from pathlib import Path

from .test_precision import _answer


def test_a_unit_slip_is_named_with_the_unit_the_digits_are_right_in(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    """6157 km/s: the useless 'should be 6' becomes the unit slip it is."""
    answer = _answer(write_doc, tmp_path, "6157", unit="km/s")
    assert answer["status"] == "failed"
    assert "is 1000 times the recomputation: its digits are right in" in answer["detail"]
    assert "should be 6 " not in answer["detail"]
    assert answer["changes"] == "6157 km/s → 6157 m/s"
