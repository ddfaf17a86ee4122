"""Check ids: made of the document's labels and of what a line says, never of a line of the
file, so that text inserted above renames nothing; and each its own within an exam."""

from __future__ import annotations

import shutil
from pathlib import Path

from reentry_exams.checks.exam import checked, stand_in
from reentry_exams.checks.steps import unfinished_steps
from reentry_exams.derive.registry import Registry
from reentry_exams.digest import digest
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.document.model import NumberBlock

from ..conftest import EXAM, ROOT, inserted_above


def _checks(exam: Exam, registry: Registry) -> list[tuple[str, str]]:
    """(id, where) of every check the exam can give, in document order, then its steps: a
    task that cannot finish gives each of them, failed, with the ids its checks give."""
    indices = sorted(
        {*checked(exam), *(i for i, b in enumerate(exam.blocks) if isinstance(b, NumberBlock))}
    )
    blocks = [c for _, checks in stand_in(exam, ROOT, indices, "-") for c in checks]
    steps = [
        c for name in exam.derivations for c in unfinished_steps(registry.derivations[name], "-")
    ]
    return [(c.id, c.where) for c in blocks + steps]


def test_every_check_id_of_the_real_exam_is_its_own(registry: Registry) -> None:
    ids = [id for id, _ in _checks(read_document(EXAM, registry), registry)]
    assert len(ids) == len(set(ids))
    kinds = {id.split("-")[0] for id in ids}
    assert kinds == {"equation", "relation", "answer", "claim", "figure", "step"}
    assert sum(id.startswith("relation-") for id in ids) >= 39


def test_a_paragraph_inserted_above_renames_no_check_of_the_real_exam(
    registry: Registry, tmp_path: Path
) -> None:
    copy = tmp_path / EXAM.name
    copy.write_text(inserted_above(EXAM.read_text(encoding="utf-8")), encoding="utf-8")
    shutil.copyfile(EXAM.with_suffix(".bib"), copy.with_suffix(".bib"))
    before = _checks(read_document(EXAM, registry), registry)
    after = _checks(read_document(copy, registry), registry)
    assert [id for id, _ in after] == [id for id, _ in before]
    moved = [
        int(w.rpartition(":")[2]) - int(v.rpartition(":")[2])
        for (_, v), (_, w) in zip(before, after, strict=True)
        if ".md:" in v
    ]
    assert set(moved) == {3}  # each check stands three lines lower, under its old name


def _names(exam: Exam) -> list[str]:
    return [r.name for b in exam.blocks for r in getattr(b, "relations", ())]


def test_a_relation_written_again_in_its_part_is_told_apart_by_its_order(
    write_doc, registry: Registry
) -> None:  # type: ignore[no-untyped-def]
    """A relation's name is its part, a digest of its LaTeX and which of the part's relations
    writing that LaTeX it is: in a paragraph, its order there; then on into the next."""
    body = (
        "Twice $D = D${=identity} and $D  =  D${=identity}, once $V = 2 V${=identity}.\n\n"
        "Again $D = D${=identity}.\n\n# 2 Other {#2}\n\nAnd $D = D${=identity}.\n"
    )
    same, other = digest([b"D = D"], 6), digest([b"V = 2 V"], 6)
    names = _names(read_document(write_doc(body), registry))
    assert names == [f"1-{same}-1", f"1-{same}-2", f"1-{other}-1", f"1-{same}-3", f"2-{same}-1"]
    # An edit renames the relation it edits, and no other.
    edited = _names(read_document(write_doc(body.replace("2 V", "3 V")), registry))
    assert [a == b for a, b in zip(names, edited, strict=True)] == [True, True, False, True, True]
