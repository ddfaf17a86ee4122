"""``build()``: load, check, report, render, write, one stage after another.

Every stage takes typed data and returns typed data; this module only chains
them. A malformed document stops the build before anything is written, so the
previous build stays as it was.
"""

from __future__ import annotations

import calendar
import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from .bibliography import references
from .cache import CheckCache
from .checking import check_all
from .document import read_document
from .figures import Drawn
from .model import EquationBlock, Exam
from .output import verification_json, write_build, write_file
from .pdf import PdfResult, compile_pdf
from .registry import Registry, load_registry
from .render import render_html, render_index, render_tex
from .report import Report, figure_tasks, make_report
from .verdicts import Check

__all__ = ("Built", "build", "load")


@dataclass(frozen=True)
class Built:
    report: Report
    folder: Path
    pdf: PdfResult | None


def load(root: Path, documents: Sequence[Path]) -> tuple[Registry, list[Exam]]:
    """The registry of ``root/derivations`` and every document, read whole (or DocumentError)."""
    registry = load_registry(root)
    return registry, [read_document(path.resolve(), registry.vocabulary) for path in documents]


def _epoch(exam: Exam) -> int:
    """SOURCE_DATE_EPOCH for the PDF: the exam's date, so builds agree byte for byte."""
    try:
        return calendar.timegm(time.strptime(exam.metadata.get("date", ""), "%Y-%m-%d"))
    except ValueError:
        return 0


def _render(
    report: Report, root: Path, checks: list[Check], stylesheet: str
) -> dict[str, str | bytes]:
    """Every file of ``build/<exam>/``: verification.json, the page, report.tex, figures."""
    exam = report.exam
    cited_at = {
        b.cite: b.location.line for b in exam.blocks if isinstance(b, EquationBlock) and b.cite
    }
    refs = references(report.bibliography, report.citations, cited_at)
    files: dict[str, str | bytes] = {"verification.json": verification_json(exam.id, checks)}
    svg, pdf = {}, {}
    for entry in report.entries:
        if entry.plot is not None:
            name = entry.plot.name
            svg[name], pdf[name] = f"figures/{name}.svg", f"figures/{name}.pdf"
            files[svg[name]], files[pdf[name]] = entry.plot.files["svg"], entry.plot.files["pdf"]
    templates = root / "templates"
    files["index.html"] = render_html(report, refs, templates, svg)
    files["style.css"] = stylesheet
    files["report.tex"] = render_tex(report, refs, templates, pdf)
    return files


def _finish(
    exam: Exam, results: list[PdfResult], progress: Callable[[str], None], folder: Path
) -> None:
    """Compile the PDF in the staging folder, before it replaces the old build."""
    progress(f"{exam.id}: compiling report.pdf ...")
    results.append(compile_pdf(folder, _epoch(exam)))


def build(
    root: Path,
    build_dir: Path,
    documents: Sequence[Path],
    *,
    limit: float,
    jobs: int,
    pdf: bool = True,
    cache: CheckCache | None = None,
    progress: Callable[[str], None] = lambda message: None,
) -> list[Built]:
    """Check and render every document into ``build_dir/<exam>/``, and the index of all."""
    registry, exams = load(root, documents)
    # Figures do not depend on the verdicts: they are drawn beside the checks.
    figures = [
        (exam.id, name, task)
        for exam in exams
        for name, task in figure_tasks(exam, registry).items()
    ]
    count = len(figures)
    checked, pictures = check_all(
        exams,
        registry,
        root,
        limit,
        jobs,
        progress,
        cache,
        also=[task for _, _, task in figures],
        also_doing=f"drawing {count} figure{'s' * (count != 1)}",
    )
    drawn: dict[str, dict[str, Drawn]] = {exam.id: {} for exam in exams}
    for (exam_id, name, _), figure in zip(figures, pictures, strict=True):
        drawn[exam_id][name] = figure
    stylesheet = (root / "templates" / "html" / "style.css").read_text(encoding="utf-8")
    reports = []
    for exam in exams:
        checks = checked.exams[exam.id] + checked.steps
        report = make_report(exam, checks, registry, drawn[exam.id])
        reports.append((report, _render(report, root, checks, stylesheet)))
    built = []
    for report, files in reports:
        compiled: list[PdfResult] = []
        finish = functools.partial(_finish, report.exam, compiled, progress) if pdf else None
        folder = write_build(build_dir, report.exam.id, files, finish)
        built.append(Built(report, folder, compiled[0] if compiled else None))
    write_file(build_dir / "index.html", render_index([r for r, _ in reports], root / "templates"))
    write_file(build_dir / "style.css", stylesheet)
    return built
