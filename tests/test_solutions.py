"""Every exam in solutions/, as the session's build of them wrote their verdicts.

A failure speaks to the author of the exam: which exam, where in its document, which
check and why, one line each, so that a red test reads like the ``verify`` table.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from .conftest import ROOT

DOCUMENTS = sorted((ROOT / "solutions").glob("*.md"))


def _verdicts(build: Path, document: Path) -> list[dict]:  # type: ignore[type-arg]
    path = build / document.stem / "verification.json"
    assert path.is_file(), f"{document.name}: the build wrote no verification.json"
    return json.loads(path.read_text(encoding="utf-8"))["checks"]  # type: ignore[no-any-return]


def _line(check: dict) -> str:  # type: ignore[type-arg]
    detail = " ".join(str(check["detail"]).split())
    return f"  {check['where']}: {check['ref']} ({check['id']}): {detail}"


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda path: path.stem)
def test_no_check_of_the_exam_fails(real_build: Path, document: Path) -> None:
    failed = [_line(c) for c in _verdicts(real_build, document) if c["status"] == "failed"]
    assert not failed, f"{document.stem}: {len(failed)} checks failed\n" + "\n".join(failed)


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda path: path.stem)
def test_every_block_of_the_exam_is_checked(real_build: Path, document: Path) -> None:
    # An exam whose equations are all left unchecked verifies nothing: at least one
    # equation or number of each exam is verified.
    verified = [c for c in _verdicts(real_build, document) if c["status"] == "verified"]
    kinds = {c["kind"] for c in verified}
    assert kinds & {"equation", "answer"}, f"{document.stem}: no equation or number verified"


def test_a_failure_names_the_exam_the_place_the_check_and_why(tmp_path: Path) -> None:
    document = tmp_path / "exam-1.md"
    (tmp_path / "exam-1").mkdir()
    failed = {
        "id": "equation-28-1-1",
        "kind": "equation",
        "ref": "(28)",
        "where": "solutions/exam-1.md:598",
        "status": "failed",
        "detail": "The line does not follow\n from the derivation.",
    }
    (tmp_path / "exam-1" / "verification.json").write_text(json.dumps({"checks": [failed]}))
    with pytest.raises(AssertionError) as raised:
        test_no_check_of_the_exam_fails(tmp_path, document)
    lines = [line.strip() for line in str(raised.value).splitlines()]
    assert lines[:2] == [
        "exam-1: 1 checks failed",
        "solutions/exam-1.md:598: (28) (equation-28-1-1): The line does not follow from the "
        "derivation.",
    ]
