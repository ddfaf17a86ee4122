"""Figures: which plots an exam asks for, drawn with their ``:with:`` values, and their files.

The same figure is written as SVG (for the HTML) and PDF (for LaTeX),
byte-identical from one build to the next. Drawing needs no verdict, so the
pipeline draws figures beside the checks.
"""

from __future__ import annotations

import base64
import binascii
import functools
import io
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..checks.bindings import plot_values
from ..derive.plots import Plot
from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import FigureBlock
from ..latex.text import Math, Text, authored, plain
from ..simulate import cases

__all__ = (
    "FORMATS",
    "Drawn",
    "FigureTask",
    "as_record",
    "draw",
    "draw_each",
    "fail_each",
    "failed",
    "figure_tasks",
    "from_record",
    "render",
)

#: Fixed metadata: no dates, no version strings, so two builds give the same bytes.
_SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}
_PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}


#: The formats a figure is drawn in: SVG for the page, PDF for report.pdf (only when the
#: PDF is compiled: a build without it draws no PDF figures).
FORMATS = ("svg", "pdf")


def render(plot: Plot, formats: tuple[str, ...] = FORMATS) -> dict[str, bytes]:
    """``{"svg": ..., "pdf": ...}``: the figure in ``formats``, reproducibly.

    ``svg.hashsalt`` fixes the ids matplotlib would otherwise draw at random;
    the metadata above drops the dates. SVG text stays text (selectable, and
    three times faster to write than glyph paths); a plot lays itself out
    (``layout="constrained"``), so no second drawing pass is needed to trim it,
    and the PDF takes the layout the SVG found rather than finding it again.
    """
    import matplotlib

    files: dict[str, bytes] = {}
    with matplotlib.rc_context(
        {"svg.hashsalt": "reentry-exams", "svg.fonttype": "none", "pdf.fonttype": 3}
    ):
        for kind, metadata in (("svg", _SVG_METADATA), ("pdf", _PDF_METADATA)):
            if kind not in formats:
                continue
            buffer = io.BytesIO()
            plot.figure.savefig(buffer, format=kind, metadata=metadata)
            files[kind] = buffer.getvalue()
            plot.figure.set_layout_engine("none")
    return files


@dataclass(frozen=True)
class Drawn:
    """A plot as the report uses it: its files and words, no matplotlib object."""

    name: str
    caption: Text
    """What the plot assumes, its math split out of the author's ``$...$``."""
    alt: str
    """A one-sentence description for readers who cannot see it (the caption if none)."""
    data: Mapping[str, float]
    files: Mapping[str, bytes]
    """``{"svg": ..., "pdf": ...}``."""
    error: str | None = None
    """Why it could not be drawn (its values, its time), when it could not."""


def as_record(drawn: Drawn) -> dict[str, Any]:
    """A drawn figure as JSON, for the cache (its files in base64)."""
    return {
        "name": drawn.name,
        "caption": [s if isinstance(s, str) else {"math": s.latex} for s in drawn.caption],
        "alt": drawn.alt,
        "data": dict(drawn.data),
        "files": {kind: base64.b64encode(data).decode() for kind, data in drawn.files.items()},
    }


def from_record(data: Mapping[str, Any]) -> Drawn | None:
    """The inverse of :func:`as_record`; None for a record that is not one whole."""
    try:
        caption = tuple(s if isinstance(s, str) else Math(str(s["math"])) for s in data["caption"])
        files = {str(k): base64.b64decode(v, validate=True) for k, v in data["files"].items()}
        values = {str(k): float(v) for k, v in data["data"].items()}
        return Drawn(str(data["name"]), caption, str(data["alt"]), values, files)
    except (KeyError, TypeError, ValueError, AttributeError, binascii.Error):
        return None


def draw(
    name: str,
    function: Callable[..., Plot],
    values: Mapping[str, float],
    formats: tuple[str, ...] = FORMATS,
) -> Drawn:
    """Call a plot function with its SI values and render it; a plain, picklable result.

    A document's values may be any numbers: a plot that cannot be drawn with them is a
    failed figure, not a crashed build.
    """
    try:
        plot = function(**values)
        files = render(plot, formats)
    except (ArithmeticError, ValueError, TypeError, RuntimeError, MemoryError) as error:
        return failed(name, f"the plot cannot be drawn with these values: {error}")
    caption = authored(plot.caption)
    return Drawn(name, caption, plot.alt or plain(caption), dict(plot.data), files)


def failed(name: str, reason: str) -> Drawn:
    """The figure ``name`` that could not be drawn, and why."""
    return Drawn(name, (), "", {}, {}, reason)


@dataclass(frozen=True)
class FigureTask:
    """One figure to draw: which exam it belongs to, its name, and the drawing."""

    exam: str
    name: str
    draw: Callable[[], Drawn]
    plot: str = ""
    """``module.name`` of the plot, and the values it is drawn with: what the figure is."""
    values: Mapping[str, float] | None = None
    formats: tuple[str, ...] = FORMATS

    def instead(self, reason: str) -> Drawn:
        return failed(self.name, f"the plot {reason}")


def draw_each(figures: list[FigureTask]) -> list[Drawn]:
    """Draw ``figures`` one after the other, in one process: matplotlib is imported and
    warmed once (its fonts, its math parser), which costs more than most figures."""
    return [figure.draw() for figure in figures]


def fail_each(figures: list[FigureTask], reason: str) -> list[Drawn]:
    """What :func:`draw_each` gives when it could not finish: each figure failed."""
    return [figure.instead(reason) for figure in figures]


def figure_tasks(
    exam: Exam, registry: Registry, formats: tuple[str, ...] = FORMATS
) -> list[FigureTask]:
    """Every plotted figure of ``exam`` (the reader has resolved each plot and its values),
    to draw in ``formats``."""
    tasks = []
    for block in exam.blocks:
        if isinstance(block, FigureBlock) and block.plot is not None:
            values = plot_values(exam, block.arguments)
            plot = registry.plots[block.plot]
            drawing = functools.partial(draw, block.name, plot, values, formats)
            tasks.append(FigureTask(exam.id, block.name, drawing, block.plot, values, formats))
    for case in cases(exam, registry):  # the full dynamics beside the analytic answers
        if case.simulation.plot is not None:
            name = dynamics_figure(case.id)
            drawing = functools.partial(draw, name, case.simulation.plot, case.values, formats)
            tasks.append(FigureTask(exam.id, name, drawing, case.name, case.values, formats))
    return tasks


def dynamics_figure(case: str) -> str:
    """The name of the figure of the simulated case the document names ``case``."""
    return f"dynamics-{case}"
