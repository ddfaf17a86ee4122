"""A document's file is read safely: a regular file of bounded size, UTF-8, a safe name."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from reentry_exams.document import read_document
from reentry_exams.document.source import MAX_BYTES, exam_id, read_source
from reentry_exams.errors import DocumentError

from ..conftest import HEADER

BODY = "Some prose.\n"


def _refusal(path: Path) -> DocumentError:
    with pytest.raises(DocumentError) as caught:
        read_source(path)
    assert caught.value.path == path
    return caught.value


def test_a_symbolic_link_is_not_followed(tmp_path: Path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("the contents of another file\n")
    link = tmp_path / "exam.md"
    link.symlink_to(secret)
    assert "symbolic link" in _refusal(link).message


def test_a_fifo_is_refused_without_waiting_on_it(tmp_path: Path) -> None:
    fifo = tmp_path / "exam.md"
    os.mkfifo(fifo)
    assert "not a regular file" in _refusal(fifo).message


def test_a_directory_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "exam.md"
    folder.mkdir()
    assert "not a regular file" in _refusal(folder).message


def test_a_missing_file_says_so(tmp_path: Path) -> None:
    assert "cannot read it" in _refusal(tmp_path / "exam.md").message


def test_a_document_over_the_limit_is_not_read(tmp_path: Path) -> None:
    big = tmp_path / "exam.md"
    big.write_bytes(b"x" * (MAX_BYTES + 1))
    assert f"the limit is {MAX_BYTES}" in _refusal(big).message


def test_bytes_that_are_not_utf8_are_refused_at_their_line(tmp_path: Path) -> None:
    path = tmp_path / "exam.md"
    path.write_bytes(b"one\ntwo\nthree \xff\n")
    error = _refusal(path)
    assert error.line == 3 and "not UTF-8" in error.message


def test_a_nul_character_is_refused_at_its_line(tmp_path: Path) -> None:
    path = tmp_path / "exam.md"
    path.write_text("one\ntwo\0\n")
    error = _refusal(path)
    assert error.line == 2 and "NUL" in error.message


def test_a_byte_order_mark_is_read_as_nothing(tmp_path: Path) -> None:
    path = tmp_path / "exam.md"
    path.write_bytes(b"\xef\xbb\xbfone\n")
    assert read_source(path) == "one\n"


@pytest.mark.parametrize(
    "name", ["-rf.md", "a b.md", "<x>.md", "é.md", f"{'a' * 65}.md", "exam.txt", ".md"]
)
def test_a_file_name_that_cannot_be_an_exam_id_is_refused(tmp_path: Path, name: str) -> None:
    with pytest.raises(DocumentError, match="must be <exam-id>.md"):
        exam_id(tmp_path / name)


@pytest.mark.parametrize("name", ["ae4870b-2013-04-18.md", "A_1.md", f"{'a' * 64}.md"])
def test_a_safe_file_name_is_its_exam_id(tmp_path: Path, name: str) -> None:
    assert exam_id(tmp_path / name) == name.removesuffix(".md")


def test_a_linked_bibliography_is_refused(write_doc, registry, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    secret = tmp_path / "secret.bib"
    secret.write_text("@misc{k, title={t}}\n")
    path = write_doc(BODY)
    path.with_suffix(".bib").symlink_to(secret)
    with pytest.raises(DocumentError, match="symbolic link") as caught:
        read_document(path, registry)
    assert caught.value.path == path.with_suffix(".bib")


def test_a_bibliography_syntax_error_names_its_line(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(BODY)
    path.with_suffix(".bib").write_text("@misc{good, title={t}}\n\n@misc{bad, title={t}\n")
    with pytest.raises(DocumentError, match="cannot read the bibliography") as caught:
        read_document(path, registry)
    assert caught.value.line > 1


def test_a_second_exam_directive_is_refused(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    second = HEADER.split("```{symbols}")[0]
    with pytest.raises(
        DocumentError, match=r"a second \{exam\} directive \(the first is at line 1\)"
    ):
        read_document(write_doc(second + BODY), registry)


def test_a_date_that_is_not_a_date_is_refused(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(BODY)
    path.write_text(path.read_text().replace(":date: 2013-04-18", ":date: <b>soon</b>"))
    with pytest.raises(DocumentError, match="a date is written YYYY-MM-DD"):
        read_document(path, registry)
