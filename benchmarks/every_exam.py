"""The rows of ``make bench`` that every exam of the repository has: a cold and a no-op build.

The other rows of the fast-feedback table edit one equation and one word of the real
exam's text, serve it, and compare it with a baseline commit, which has neither this
tree's other exams nor its examples as projects of their own; they stay on the real exam.
These two are measured for every exam ``benchmarks/exams.py`` finds, each on a copy of
its own: an example's whole folder, built as the project it is; a course exam's
document, beside the course's derivations.
"""

from __future__ import annotations

import shutil
import statistics
from pathlib import Path

from baseline import Side, timed
from exams import ROOT, Exam, exams

__all__ = ("Measured", "table")

#: Seconds on the clock of each run: the cold builds, then the no-op builds.
Measured = tuple[list[float], list[float]]


def _copied(exam: Exam, folder: Path) -> tuple[Side, Path]:
    """The side that builds a copy of ``exam``, and the copy's document."""
    if exam.project:
        root = folder / "project"
        ignored = shutil.ignore_patterns("__pycache__", "build")
        shutil.copytree(exam.root, root, ignore=ignored)
        return Side("this tree", root, ROOT / "src"), root / "solutions" / exam.document.name
    (folder / "solutions").mkdir(parents=True)
    for source in exam.document.parent.glob(f"{exam.id}.*"):
        shutil.copyfile(source, folder / "solutions" / source.name)
    return Side("this tree", exam.root, ROOT / "src"), folder / "solutions" / exam.document.name


def _measured(exam: Exam, folder: Path, runs: int) -> Measured:
    side, document = _copied(exam, folder)
    build = ["build", "--quiet", "--no-pdf", "--build-dir", str(folder / "build")]
    cold = [timed(side, [*side.command(*build, "--no-cache"), str(document)]).wall
            for _ in range(runs)]  # fmt: skip
    timed(side, [*side.command(*build), str(document)])  # fills the record a no-op reads
    noop = [timed(side, [*side.command(*build), str(document)]).wall for _ in range(runs)]
    return cold, noop


def table(scratch: Path, runs: int, known: dict[Path, Measured]) -> list[str]:
    """The table's lines: one row per exam, its medians and ranges; an exam whose document
    is in ``known`` (the real exam, measured by the main table) is not run again."""
    lines = [
        "| exam | project | cold build --no-pdf --no-cache | no-op build --no-pdf |",
        "|---|---|---|---|",
    ]
    for exam in exams():
        measured = known.get(exam.document) or _measured(exam, scratch / exam.id, runs)
        cells = [
            f"{statistics.median(times):.2f} s ({min(times):.2f}-{max(times):.2f})"
            for times in measured
        ]
        lines.append(f"| {exam.id} | {exam.project or 'the course'} | {' | '.join(cells)} |")
        print(lines[-1], flush=True)
    return lines
