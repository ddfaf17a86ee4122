"""The Jinja environments, one per output format, over the engine's templates.

The engine's own templates (``render/templates/``) render every project; a project may
override any of them with a file of the same name in its own ``templates/`` folder
(``templates/html/exam.html.j2``), which is looked in first. A project without one needs
no templates of its own.

HTML autoescapes everything; the only markup let through unescaped is what the
renderers build themselves (MathML, prose, pybtex's escaped HTML), wrapped in
``Markup`` by a filter, never with ``|safe`` in a template. LaTeX uses
``((* *))``-style delimiters so TeX's braces need no escaping, and a ``tex``
filter for text outside math. Each environment is built once per folder.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any

import jinja2
from markupsafe import Markup

from ..checks.verdict import Check, Status
from ..latex.text import Text, authored
from ..report.contents import contents
from ..report.equalities import landing, line_anchor, said_place
from .escape import latex_escape, pdf_string_escape
from .prose import (
    marked_html,
    marked_latex,
    math_html,
    prose_html,
    prose_latex,
    text_html,
    text_latex,
)

__all__ = ("DEFAULT_TEMPLATES", "environment", "stylesheet")

DEFAULT_TEMPLATES = Path(__file__).resolve().parent / "templates"
"""The engine's templates, ``html/`` and ``tex/``: what a project does not override."""


def relative_difference(check: Check) -> float | None:
    if check.claimed is None or not check.computed:
        return None
    return (check.claimed - check.computed) / check.computed


def _markup(function: Callable[..., str]) -> Callable[..., Markup]:
    def wrapped(*args: Any, **kwargs: Any) -> Markup:
        return Markup(function(*args, **kwargs))

    return wrapped


def _html_filters() -> dict[str, Callable[..., Markup]]:
    def math(latex: str, display: bool = False) -> str:
        return math_html(latex, display)

    def text(value: Text) -> str:
        return text_html(value)

    def note(value: str) -> str:
        return text_html(authored(value))

    return {
        "math": _markup(math),
        "prose": _markup(prose_html),
        "text": _markup(text),
        "note": _markup(note),
        "marked": _markup(marked_html),
    }


@cache
def environment(templates: Path, kind: str) -> jinja2.Environment:
    """The environment of ``kind`` (``html`` or ``tex``) over the project's
    ``templates/<kind>`` (which need not exist), then the engine's."""
    loader = jinja2.FileSystemLoader([templates / kind, DEFAULT_TEMPLATES / kind])
    if kind == "html":
        env = jinja2.Environment(
            loader=loader,
            autoescape=True,
            undefined=jinja2.StrictUndefined,
            keep_trailing_newline=True,
        )
        env.filters.update(_html_filters())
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
        env.filters.update(
            tex=latex_escape,
            pdfstring=pdf_string_escape,
            prose=prose_latex,
            text=text_latex,
            note=lambda value: text_latex(authored(value)),
            marked=marked_latex,
        )
    env.globals.update(
        Status=Status,
        relative_difference=relative_difference,
        said_place=said_place,
        landing=landing,
        line_anchor=line_anchor,
        contents=contents,
    )
    return env


def stylesheet(templates: Path) -> str:
    """The site's ``style.css``: the project's ``templates/html/style.css`` if it has one,
    else the engine's."""
    own = templates / "html" / "style.css"
    chosen = own if own.is_file() else DEFAULT_TEMPLATES / "html" / "style.css"
    return chosen.read_text(encoding="utf-8")
