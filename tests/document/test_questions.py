"""``{question}``: the exam's question of a part, read with its part, its numbers unchecked."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.document import read_document
from reentry_exams.document.model import QuestionBlock, of_kind
from reentry_exams.errors import DocumentError

from ..conftest import HEADER


def test_a_question_asks_the_part_of_the_heading_above_it(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "## b. {#1b}\n\n"
        "```{question}\n"
        "A capsule enters at 7900 m/s, at $\\gamma_E = -2$ deg.\n\n"
        "Compute its velocity at the peak.\n"
        "```\n\n"
        "The velocity is 8000 m/s.\n"
    )
    exam = read_document(write_doc(body), registry)
    (question,) = of_kind(exam.blocks, QuestionBlock)
    assert question.part == "1b" and question.anchor == "question-1b"
    # the body whole, its paragraphs kept; its numbers are the exam's and need no {number}
    assert question.text == (
        "A capsule enters at 7900 m/s, at $\\gamma_E = -2$ deg.\n\n"
        "Compute its velocity at the peak."
    )
    assert question.location.line == HEADER.count("\n") + 4  # its text's first line


def test_a_question_names_the_claim_that_is_a_part_of_its_own(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "```{question} 1a\nTrue or false: in ballistic flight $\\gamma$ is constant.\n```\n\n"
        "```{claim} 1a\n:answer: False\n:unchecked: no formula\n```\n"
    )
    (question,) = of_kind(read_document(write_doc(body), registry).blocks, QuestionBlock)
    assert question.part == "1a"


def test_a_question_above_every_heading_names_its_part(tmp_path: Path, registry) -> None:  # type: ignore[no-untyped-def]
    header = HEADER[: HEADER.index("# 1 Test")]
    path = tmp_path / "test-exam.md"
    path.write_text(header + "```{question}\nWhat is V?\n```\n\n# 1 Test {#1}\n\nText.\n")
    with pytest.raises(DocumentError) as caught:
        read_document(path, registry)
    assert caught.value.line == header.count("\n") + 1
    assert caught.value.message == (
        "{question} stands above every heading: put it in the part it asks, "
        "or name the part, ```{question} 1a"
    )
