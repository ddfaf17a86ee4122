"""Render a report: the exam's HTML page, the index of all exams, and report.tex."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from ..report.model import Report
from .bibliography import Reference
from .environment import environment

__all__ = ("render_html", "render_index", "render_tex")


def render_html(
    report: Report, references: Sequence[Reference], templates: Path, figures: Mapping[str, str]
) -> str:
    """The exam's page; ``figures`` maps a figure name to its SVG file, relative to the page."""
    return (
        environment(templates, "html")
        .get_template("exam.html.j2")
        .render(
            report=report,
            exam=report.exam,
            references=references,
            figures=figures,
            labels={r.key: r.label for r in references},
        )
    )


def render_index(reports: Sequence[Report], templates: Path) -> str:
    return environment(templates, "html").get_template("index.html.j2").render(reports=reports)


def render_tex(
    report: Report,
    references: Sequence[Reference],
    templates: Path,
    figures: Mapping[str, str],
) -> str:
    """The exam's ``report.tex``; ``figures`` maps a figure name to its PDF file."""
    return (
        environment(templates, "tex")
        .get_template("report.tex.j2")
        .render(report=report, exam=report.exam, references=references, figures=figures)
    )
