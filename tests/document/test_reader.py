"""Malformed documents: a message with file, line and what was expected; exit 2; nothing written."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.cli import main
from reentry_exams.document import read_document
from reentry_exams.errors import DocumentError

from ..conftest import HEADER, ROOT
from ..fixtures import Case, cases, expect

CASES = cases(Path(__file__).with_name("fixtures") / "malformed.md")


def _error(write_doc, registry, body: str) -> DocumentError:  # type: ignore[no-untyped-def]
    with pytest.raises(DocumentError) as caught:
        read_document(write_doc(body), registry)
    return caught.value


@pytest.mark.parametrize("case", CASES, ids=str)
def test_verify_and_build_refuse_the_same_documents(
    case: Case, write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(case.input)
    for command in ("verify", "build"):
        build = tmp_path / command
        code = main([command, "--quiet", "--root", str(ROOT), "--build-dir", str(build), str(path)])
        error = capsys.readouterr().err
        assert code == 2, f"{command} exit {code}: {error}"
        assert error.startswith(f"reentry-exams: {path}:") and "Traceback" not in error
        assert not build.exists(), f"{command} wrote into the build folder"


@pytest.mark.parametrize("case", CASES, ids=str)
def test_malformed(case: Case, write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(case.input)
    with pytest.raises(DocumentError) as caught:
        read_document(path, registry)
    error = caught.value
    assert error.path == path and str(error).startswith(f"{path}:{error.line}: ")
    expect(case, f"line {error.line - HEADER.count(chr(10))}: {error.message}")


def test_parser_artefact_cannot_be_declared(tmp_path: Path, registry) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.md"
    path.write_text(
        HEADER.replace("t | t | s | var | time", "d | t | s | var | time"), encoding="utf-8"
    )
    with pytest.raises(DocumentError, match="parser artefact"):
        read_document(path, registry)


def test_cli_exit_2_and_nothing_written(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc("```{equashun} (1)\n```\n")
    build = tmp_path / "build"
    assert main(["verify", "--root", str(ROOT), "--build-dir", str(build), str(path)]) == 2
    assert "unknown directive" in capsys.readouterr().err
    assert not build.exists()


@pytest.mark.parametrize(
    "text",
    [
        "See eq. (10.32[1]) and (28).",  # labels of equations
        "1. first\n2. second",  # list markers
        "With $V^2$ and $2 g$ it follows.",  # single digits
        "Read https://example.org/2013/04/18.",  # addresses
    ],
)
def test_what_is_not_a_quoted_number(write_doc, registry, text: str) -> None:  # type: ignore[no-untyped-def]
    read_document(write_doc(text + "\n"), registry)


def test_the_reference_list_quotes_no_numbers(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    read_document(
        write_doc("# References {#references}\n\n[1] A. Author, page 15, 2019-04-27.\n"),
        registry,
    )


def test_a_meaning_in_the_courses_own_terms_is_not_refused() -> None:
    """A ballistic coefficient is in kg/m², a load factor in units of g_0 is a number: the
    meaning rule names neither a quantity its unit cannot measure (a new user's false
    refusals)."""
    from reentry_exams.document.meanings import named_dimension

    assert named_dimension("ballistic coefficient") is None
    assert named_dimension("drag coefficient of the parachute") is None
    assert named_dimension("deceleration in units of standard gravity") is None
    assert named_dimension("entry velocity relative to the circular velocity") is None
    named = named_dimension("exit velocity of the first skip")
    assert named is not None and named[0] == "velocity"
