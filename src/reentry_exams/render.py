"""One Jinja environment per output format, over the project's templates/ folder.

HTML autoescapes everything; the only markup let through unescaped is what
this module builds itself (MathML from :mod:`.mathml`, prose from
:mod:`.prose`, pybtex's escaped HTML), wrapped in ``Markup`` here, never with
``|safe`` in a template. LaTeX uses ``((* *))``-style delimiters so TeX's
braces need no escaping, and a ``tex`` filter for text outside math.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import jinja2
from markupsafe import Markup, escape

from .bibliography import Reference
from .errors import DocumentError
from .mathml import MathMLError, to_mathml
from .model import Location
from .prose import latex_escape, prose_html, prose_latex
from .report import Report
from .verdicts import Check, Status

__all__ = ("render_html", "render_index", "render_tex")


def _math(latex: str, location: Location | None = None, display: bool = False) -> Markup:
    """A document's TeX as MathML; with no location (engine output) a failure shows as code."""
    try:
        return Markup(to_mathml(latex, display=display))
    except MathMLError as error:
        if location is not None:
            raise DocumentError(location.path, location.line, f"{latex}: {error}") from None
        return Markup("<code>") + escape(latex) + Markup("</code>")


def _math_at(latex: str, where: str, display: bool = False) -> Markup:
    """A document's TeX known only by its ``file:line``; refused like any other."""
    path, _, line = where.rpartition(":")
    return _math(latex, Location(Path(path), int(line) if line.isdigit() else 1), display)


def _prose(text: str, location: Location, inline: bool = False) -> Markup:
    return Markup(prose_html(text, location, inline=inline))


def _detail(text: str) -> Markup:
    """An engine-written detail with inline ``$math$``."""
    try:
        return Markup(prose_html(text, Location(Path("detail"), 1), inline=True))
    except DocumentError:
        return escape(text)


def relative_difference(check: Check) -> float | None:
    if check.claimed is None or not check.computed:
        return None
    return (check.claimed - check.computed) / check.computed


def _environment(templates: Path, kind: str) -> jinja2.Environment:
    loader = jinja2.FileSystemLoader([templates / kind])
    if kind == "html":
        env = jinja2.Environment(
            loader=loader,
            autoescape=True,
            undefined=jinja2.StrictUndefined,
            keep_trailing_newline=True,
        )
        env.filters.update(math=_math, math_at=_math_at, prose=_prose, detail=_detail)
    else:
        env = jinja2.Environment(
            loader=loader,
            autoescape=False,
            undefined=jinja2.StrictUndefined,
            block_start_string="((*",
            block_end_string="*))",
            variable_start_string="(((",
            variable_end_string=")))",
            comment_start_string="((=",
            comment_end_string="=))",
            line_statement_prefix=None,
            trim_blocks=True,
            lstrip_blocks=True,
            keep_trailing_newline=True,
        )
        env.filters.update(tex=latex_escape, prose=prose_latex)
    env.globals.update(Status=Status, relative_difference=relative_difference)
    return env


def render_html(
    report: Report, references: list[Reference], templates: Path, figures: Mapping[str, str]
) -> str:
    """The exam's page; ``figures`` maps a figure name to its SVG file, relative to the page."""
    return (
        _environment(templates, "html")
        .get_template("exam.html.j2")
        .render(
            report=report,
            exam=report.exam,
            references=references,
            figures=figures,
            references_html={r.key: Markup(r.html) for r in references},
            labels={r.key: r.label for r in references},
        )
    )


def render_index(reports: list[Report], templates: Path) -> str:
    return _environment(templates, "html").get_template("index.html.j2").render(reports=reports)


def render_tex(
    report: Report,
    references: list[Reference],
    templates: Path,
    figures: Mapping[str, str],
) -> str:
    """The exam's ``report.tex``; ``figures`` maps a figure name to its PDF file."""
    return (
        _environment(templates, "tex")
        .get_template("report.tex.j2")
        .render(
            report=report,
            exam=report.exam,
            references=references,
            figures=figures,
        )
    )
