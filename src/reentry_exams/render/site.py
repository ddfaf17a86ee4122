"""Every file of an exam's page: the HTML, its stylesheet, report.tex and the figures."""

from __future__ import annotations

from pathlib import Path

from ..report.model import Report
from .bibliography import references
from .environment import DEFAULT_TEMPLATES
from .pages import render_html, render_tex

__all__ = ("site_files",)


def site_files(report: Report, templates: Path, stylesheet: str) -> dict[str, str | bytes]:
    """``{name: content}`` of ``build/<exam>/``, verification.json aside."""
    refs = references(report.exam)
    files: dict[str, str | bytes] = {}
    svg, pdf = {}, {}
    plots = [e.plot for e in report.entries] + [d.plot for e in report.entries for d in e.dynamics]
    for plot in plots:
        if plot is not None and plot.error is None:
            name = plot.name
            svg[name], pdf[name] = f"figures/{name}.svg", f"figures/{name}.pdf"
            # The PDF figures are drawn only for a build that compiles report.pdf.
            for kind, path in (("svg", svg[name]), ("pdf", pdf[name])):
                if kind in plot.files:
                    files[path] = plot.files[kind]
    if report.script is not None:
        files["calculators.js"] = report.script
    files["index.html"] = render_html(report, refs, templates, svg)
    files["style.css"] = stylesheet
    # the engine's own, which opens every detail for printing: the same for every exam
    files["print.js"] = (DEFAULT_TEMPLATES / "html" / "print.js").read_text(encoding="utf-8")
    if report.studied:  # the engine's own, as print.js: "Try it first" on each part
        files["study.js"] = (DEFAULT_TEMPLATES / "html" / "study.js").read_text(encoding="utf-8")
    files["report.tex"] = render_tex(report, refs, templates, pdf)
    return files
