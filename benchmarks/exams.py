"""Every exam of the repository, each with the project folder it is built in.

The course's own exams are ``solutions/*.md``, built with the repository as the project
root. An example is a project of its own, ``examples/<name>/`` (its ``solutions/`` and
``derivations/``), and its exams are built with that folder as the root. The benchmarks
and the golden files go over all of them, so a new exam or example is measured and
pinned without its id written anywhere.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ("ROOT", "Exam", "exams", "projects")

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Exam:
    """One solution document and the project folder it is built in."""

    root: Path
    document: Path

    @property
    def id(self) -> str:
        return self.document.stem

    @property
    def project(self) -> str:
        """The project's folder relative to the repository: ``""`` for the course,
        ``examples/tutorial`` for an example."""
        relative = self.root.relative_to(ROOT).as_posix()
        return "" if relative == "." else relative


def projects(top: Path = ROOT) -> tuple[Path, ...]:
    """The course at ``top`` and every example under ``top/examples`` that holds exams."""
    examples = sorted(p for p in (top / "examples").glob("*") if (p / "solutions").is_dir())
    return (top, *examples)


def exams(root: Path | None = None) -> tuple[Exam, ...]:
    """The exams of the project ``root``, or of every project when none is named."""
    roots = projects() if root is None else (root,)
    return tuple(Exam(r, d) for r in roots for d in sorted((r / "solutions").glob("*.md")))
