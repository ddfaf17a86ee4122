"""Mutants checked as ``verify`` checks a document: the pipeline, with its process pool and
its cache, never an in-process shortcut.

The project is copied to a scratch folder: its derivations and the document (with its
``.bib``). Document mutants are written there beside the original, each a document of its
own (``<exam>-m<i>.md``), and checked together by one :func:`reentry_exams.pipeline.verify`
with ``jobs`` and the cache the original's check filled, as ``verify`` checks a folder of
documents: a mutant reuses the verdicts of the blocks it leaves as they were.
"""

from __future__ import annotations

import shutil
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from reentry_exams.checks.cache import CheckCache
from reentry_exams.defaults import DEFAULT_LIMIT
from reentry_exams.derive.registry import Registry
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.errors import DocumentError
from reentry_exams.pipeline import verify

from .judge import Checked

__all__ = ("Project", "check_documents", "copy_project")


@dataclass(frozen=True)
class Project:
    """A scratch copy of a project with one document."""

    root: Path
    document: Path
    """The document, as copied."""

    def sibling(self, name: str) -> Path:
        """Where a mutant of the document called ``name`` is written (with the .bib)."""
        path = self.document.with_name(f"{name}.md")
        for other in self.document.parent.glob(f"{self.document.stem}.*"):
            if other.suffix != ".md":
                shutil.copyfile(other, path.with_suffix(other.suffix))
        return path


def copy_project(source: Path, document: Path, scratch: Path) -> Project:
    """``source``'s derivations and ``document`` (with its siblings) under ``scratch``."""
    shutil.copytree(
        source / "derivations",
        scratch / "derivations",
        ignore=shutil.ignore_patterns("__pycache__"),
    )
    solutions = scratch / "solutions"
    solutions.mkdir(parents=True)
    for sibling in document.parent.glob(f"{document.stem}.*"):
        shutil.copyfile(sibling, solutions / sibling.name)
    return Project(scratch, solutions / document.name)


def _read(path: Path, registry: Registry) -> Exam | Checked:
    try:
        return read_document(path, registry)
    except DocumentError as error:
        return Checked(malformed=(error.line, tuple(error.related), error.message))


def _tick(done: int, of: int, whose: str) -> None:
    """Progress to stderr, each tenth of the run's tasks."""
    if done == of or (done * 10) // of != ((done - 1) * 10) // of:
        print(f"  {done}/{of} tasks checked", file=sys.stderr, flush=True)


def check_documents(
    project: Project,
    registry: Registry,
    texts: Sequence[str | None],
    jobs: int,
    limit: float = DEFAULT_LIMIT,
) -> list[Checked]:
    """Each text as a document of the project (None: the original itself), all checked by
    one run of the pipeline, with the project's cache."""
    exams: list[Exam] = []
    read: list[Exam | Checked] = []
    for index, text in enumerate(texts):
        path = project.document
        if text is not None:
            path = project.sibling(f"{project.document.stem[:50]}-m{index}")
            path.write_text(text, encoding="utf-8")
        found = _read(path, registry)
        read.append(found)
        if isinstance(found, Exam):
            exams.append(found)
    cache = CheckCache(project.root / "build" / ".cache", project.root, limit)
    verified = verify(
        exams, registry, project.root, limit=limit, jobs=jobs, cache=cache, tick=_tick
    )
    out = []
    for found in read:
        if isinstance(found, Checked):
            out.append(found)
            continue
        checks = verified.checked.of(found)
        out.append(Checked([c.as_json() for c in checks], checks, found))
    return out
