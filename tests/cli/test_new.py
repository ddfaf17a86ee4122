"""`reentry-exams new`: a skeleton that builds as written, and the refusals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT


def test_the_skeleton_builds_with_every_check_passing(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["new", "ae4870b-2030-01-01", "--root", str(tmp_path)]) == 0
    document = tmp_path / "solutions" / "ae4870b-2030-01-01.md"
    assert document.is_file() and document.with_suffix(".bib").is_file()
    assert "next: reentry-exams build solutions/ae4870b-2030-01-01.md" in capsys.readouterr().out
    build = tmp_path / "build"
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "--no-pdf", "-j", "1"]
    assert main([*arguments, str(document)]) == 0
    checks = json.loads((build / document.stem / "verification.json").read_text())["checks"]
    statuses = {c["id"]: c["status"] for c in checks if c["kind"] != "step"}
    assert statuses["equation-1-1-1"] == "verified"
    assert statuses["answer-v-low"] == "verified"
    assert "failed" not in statuses.values() and "erratum" not in statuses.values()


@pytest.mark.parametrize("exam_id", ["AE4870B", "exam 1", "../escape", "x-", ""])
def test_an_id_that_is_not_one_is_refused(exam_id: str, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["new", exam_id, "--root", str(tmp_path)]) == 2
    assert "is not an exam id: lower-case letters and digits" in capsys.readouterr().err
    assert not (tmp_path / "solutions").exists()


def test_an_existing_document_is_never_overwritten(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (tmp_path / "solutions").mkdir()
    mine = tmp_path / "solutions" / "exam-1.bib"
    mine.write_text("@misc{mine, title={mine}}\n")
    assert main(["new", "exam-1", "--root", str(tmp_path)]) == 2
    assert "exam-1.bib exists already; nothing was written" in capsys.readouterr().err
    assert mine.read_text() == "@misc{mine, title={mine}}\n"
    assert not (tmp_path / "solutions" / "exam-1.md").exists()
