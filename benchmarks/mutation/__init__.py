"""Mistakes planted in a solution document and in the derivations it rests on, the way a
student editing them would make them, and whether the checker catches each.

:data:`CLASSES` names the classes. :func:`mutants` plants those of a document
(``equations``, ``quoted``, ``prose``), :func:`module_mutants` those of the derivation
modules (``modules``); :mod:`.runs` checks them as ``verify`` does, and :func:`judge`
says what became of each (:mod:`.judge`).
"""

from __future__ import annotations

import random
from collections.abc import Iterable
from pathlib import Path

from reentry_exams.derive.registry import Registry
from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock

from .edits import Document
from .equations import cover_ups, edited_lines, edited_relations, exchanged_labels
from .judge import Checked, judge
from .kinds import CLASSES, RESULTS, Mutant, Outcome
from .modules import module_edits
from .prose import edited_claims, edited_nomenclature, unread_numbers
from .quoted import changed_answers, changed_inputs, changed_units, errata, more_digits
from .runs import Project, check_documents, check_modules, copy_project

__all__ = (
    "CLASSES",
    "RESULTS",
    "Checked",
    "Mutant",
    "Outcome",
    "Project",
    "check_documents",
    "check_modules",
    "copy_project",
    "judge",
    "module_mutants",
    "mutants",
)


def _truths(exam: Exam, document: Document) -> Iterable[Mutant]:
    """Each tested true/false answer flipped (its verdict names the claim's directive)."""
    for block in exam.blocks:
        if isinstance(block, ClaimBlock) and block.answer and block.test:
            flipped = "True" if block.answer == "False" else "False"
            line = document.options(block.location.line).get("answer")
            text = document.replaced((line, block.answer, flipped)) if line else None
            if line is not None and text is not None:
                description = f"{block.part}: {block.answer} -> {flipped}"
                yield Mutant("truth", description, text, (line, block.location.line))


def _drawn(found: dict[str, list[Mutant]], per_class: int, chooser: random.Random) -> list[Mutant]:
    chosen: list[Mutant] = []
    for kind in CLASSES:
        every = found.get(kind, [])
        chosen += every if len(every) <= per_class else chooser.sample(every, per_class)
    return chosen


def mutants(exam: Exam, text: str, per_class: int = 40, seed: int = 2013) -> list[Mutant]:
    """Up to ``per_class`` mutants of each class of a document, drawn with a fixed seed
    (runs agree)."""
    chooser = random.Random(seed)
    document = Document(text)
    found = {kind: list(edited_lines(exam, document, kind)) for kind in ("sign", "symbol", "form")}
    found["answer"] = list(changed_answers(exam, document, chooser))
    found["input"] = list(changed_inputs(exam, document, chooser))
    found["truth"] = list(_truths(exam, document))
    found["relation"] = list(edited_relations(exam, document))
    found["unit"] = list(changed_units(exam, document))
    found["unread"] = list(unread_numbers(exam, document))
    found["erratum"] = list(errata(exam, document, chooser))
    found["claim"] = list(edited_claims(exam, document))
    found["nomenclature"] = list(edited_nomenclature(exam, document))
    found["label"] = list(exchanged_labels(exam, document))
    found["digit"] = list(more_digits(exam, document))
    found["cover-up"] = list(cover_ups(exam, document))
    return _drawn(found, per_class, chooser)


def module_mutants(
    root: Path, registry: Registry, exam: Exam, count: int = 12, seed: int = 2013
) -> list[Mutant]:
    """Up to ``count`` edits of the derivation modules under ``root`` that ``exam``'s checks
    rest on, drawn with a fixed seed, as many of each kind of edit (sign, exponent, symbol,
    constant) as there are."""
    chooser = random.Random(seed)
    by_kind: dict[str, list[Mutant]] = {}
    for kind, mutant in module_edits(root, registry, exam):
        by_kind.setdefault(kind, []).append(mutant)
    for found in by_kind.values():
        chooser.shuffle(found)
    chosen: list[Mutant] = []
    while len(chosen) < count and any(by_kind.values()):
        for found in by_kind.values():
            if found and len(chosen) < count:
                chosen.append(found.pop())
    return chosen
