"""Mutants checked as ``verify`` checks a document: the pipeline, with its process pool and
its cache, never an in-process shortcut.

The project is copied to a scratch folder: its derivations and the document (with its
``.bib``). Document mutants are written there beside the original, each a document of its
own (``<exam>-m<i>.md``), and checked together by one :func:`reentry_exams.pipeline.verify`
with ``jobs`` and the cache the original's check filled, as ``verify`` checks a folder of
documents: a mutant reuses the verdicts of the blocks it leaves as they were. A derivation
edit changes the key of every cached verdict, and its module would collide with the
``derivations`` package this process has imported: each is a copy of the project checked
by the command line in a process of its own (``python -m reentry_exams verify --format
json``), and judged by the verification.json it writes.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import reentry_exams
from reentry_exams.checks.cache import CheckCache
from reentry_exams.defaults import DEFAULT_LIMIT
from reentry_exams.derive.registry import Registry
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.errors import DocumentError
from reentry_exams.pipeline import verify

from .judge import Checked
from .kinds import Mutant

__all__ = ("Project", "check_documents", "check_modules", "copy_project")

#: The engine this process runs, for the processes it starts (an absolute path: a relative
#: one would import another checkout's).
ENGINE = Path(reentry_exams.__file__).resolve().parent.parent
#: Seconds a derivation edit's whole check may take before it counts as not finished.
PROJECT_DEADLINE = 900.0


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


def _check_project(project: Project, mutant: Mutant, folder: Path) -> Checked:
    """``mutant``'s module in a copy of ``project``, checked by the command line."""
    copy = copy_project(project.root, project.document, folder)
    (copy.root / str(mutant.module)).write_text(mutant.text, encoding="utf-8")
    command = [sys.executable, "-m", "reentry_exams", "verify", "--root", str(copy.root)]
    command += ["--format", "json", "--quiet", "-j", "1"]
    environment = {**os.environ, "PYTHONPATH": str(ENGINE)}
    try:
        done = subprocess.run(
            command,
            cwd=copy.root,
            env=environment,
            capture_output=True,
            text=True,
            timeout=PROJECT_DEADLINE,
            check=False,
        )
    except subprocess.TimeoutExpired:
        return Checked(unfinished=f"verify ran past {PROJECT_DEADLINE:g} s")
    said = done.stderr.strip().splitlines()
    if done.returncode == 2:
        message = (said[-1] if said else "").removeprefix("reentry-exams: ")
        return Checked(refused=message.replace(f"{copy.root}/", ""))
    written = copy.root / "build" / copy.document.stem / "verification.json"
    if done.returncode not in (0, 1) or not written.is_file():
        return Checked(unfinished=f"verify exited {done.returncode}: {' '.join(said[-3:])}")
    records = json.loads(written.read_text(encoding="utf-8"))["checks"]
    shutil.rmtree(copy.root, ignore_errors=True)
    return Checked(records)


def check_modules(project: Project, mutants: Sequence[Mutant], jobs: int) -> list[Checked]:
    """Each derivation edit in a copy of the project of its own, ``jobs`` copies at a time
    (each checked on one worker process: ``verify -j 1``)."""
    folders = [project.root.parent / f"{project.root.name}-d{i}" for i in range(len(mutants))]
    with ThreadPoolExecutor(max(1, jobs)) as threads:
        return list(threads.map(functools.partial(_check_project, project), mutants, folders))
