"""``new`` takes no exam id with a line break (issue 24, tracebacks and unclear errors)."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.cli import main


@pytest.mark.parametrize("exam_id", ["abc-2030\n", "abc-2030\n\n", "abc-2030\r", "\nabc-2030"])
def test_an_exam_id_with_a_line_break_is_refused(tmp_path: Path, capsys, exam_id: str) -> None:  # type: ignore[no-untyped-def]
    assert main(["new", exam_id, "--root", str(tmp_path)]) == 2
    (error,) = capsys.readouterr().err.splitlines()
    assert error == (
        f"reentry-exams: {exam_id!r} is not an exam id: lower-case letters and digits, words "
        "joined by hyphens (it names the document and its folder of the site), e.g. "
        "ae4870b-2014-01-30"
    )
    assert not (tmp_path / "solutions").exists() or not list((tmp_path / "solutions").iterdir())
