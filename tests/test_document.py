"""Malformed documents: a message with file, line and what was expected; exit 2; nothing written."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.cli import main
from reentry_exams.document import read_document
from reentry_exams.errors import DocumentError

from .conftest import HEADER, ROOT


def _error(write_doc, registry, body: str) -> DocumentError:  # type: ignore[no-untyped-def]
    with pytest.raises(DocumentError) as caught:
        read_document(write_doc(body), registry.vocabulary)
    return caught.value


def test_unknown_directive(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    error = _error(write_doc, registry, "```{equashun} (1)\n:1: identity\nV = V\n```\n")
    assert error.line == HEADER.count("\n") + 1
    assert "unknown directive {equashun}" in str(error)
    assert str(error).startswith(f"{error.path}:{error.line}: ")


def test_number_without_unit(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = "The speed is 6157.\n\n```{number} 6157\n:id: v\n:unchecked: x\n```\n"
    error = _error(write_doc, registry, body)
    assert "has no unit" in error.message


def test_undeclared_input(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "It is 6157m/s.\n\n```{number} 6157m/s\n:id: v\n"
        ":formula: skipping.velocity\n:with: V_E=V_entry\n```\n"
    )
    error = _error(write_doc, registry, body)
    assert "undeclared input 'V_entry'" in error.message


def test_number_not_in_the_text(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    error = _error(
        write_doc, registry, "It is 6157m/s.\n\n```{number} 6158m/s\n:id: v\n:unchecked: x\n```\n"
    )
    assert "does not occur in the block before it" in error.message


def test_parser_artefact_cannot_be_declared(tmp_path: Path, registry) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.md"
    path.write_text(
        HEADER.replace("t | t | s | var | time", "d | t | s | var | time"), encoding="utf-8"
    )
    with pytest.raises(DocumentError, match="parser artefact"):
        read_document(path, registry.vocabulary)


def test_equation_line_without_binding(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    error = _error(write_doc, registry, "```{equation} (1)\nV = V\n```\n")
    assert "has no :1: option" in error.message


def test_cli_exit_2_and_nothing_written(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc("```{equashun} (1)\n```\n")
    build = tmp_path / "build"
    assert main(["verify", "--root", str(ROOT), "--build-dir", str(build), str(path)]) == 2
    assert "unknown directive" in capsys.readouterr().err
    assert not build.exists()


def test_a_quoted_number_needs_a_directive(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "The speed is 6157 m/s,\nthen 4737 m/s.\n\n"
        "```{number} 6157 m/s\n:id: v\n:unchecked: x\n```\n"
    )
    error = _error(write_doc, registry, body)
    assert error.line == HEADER.count("\n") + 2
    assert error.message.startswith("4737 is quoted without a {number} directive after its block")


def test_a_number_in_an_equation_needs_a_directive(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = "```{equation} (1)\n:1: identity\nV = 0.5 V\n```\n"
    error = _error(write_doc, registry, body)
    assert error.line == HEADER.count("\n") + 3 and "0.5 is quoted" in error.message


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
    read_document(write_doc(text + "\n"), registry.vocabulary)


def test_the_reference_list_quotes_no_numbers(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    read_document(
        write_doc("# References {#references}\n\n[1] A. Author, page 15, 2019-04-27.\n"),
        registry.vocabulary,
    )


def test_an_equation_number_is_used_once(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    equation = "```{equation} (1)\n:1: identity\nV = V\n```\n"
    error = _error(write_doc, registry, equation + "\n" + equation)
    assert error.message == f"equation (1) is already used at line {HEADER.count(chr(10)) + 1}"
