"""Figures: what a plot function of ``derivations/`` returns, and its reproducible files.

A plot function takes SI floats by keyword (the figure's ``:with:`` values,
resolved like a formula's) and returns a :class:`Plot`: the matplotlib figure,
a caption naming what it assumes, and the key values it drew, so a test can
hold them against the verification. The same figure is written as SVG (for
the HTML) and PDF (for LaTeX), byte-identical from one build to the next.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ("Drawn", "Plot", "PlotFunction", "draw", "render")


@dataclass(frozen=True)
class Plot:
    figure: Any
    """A ``matplotlib.figure.Figure`` made with ``Figure()``, not pyplot (no global state)."""
    caption: str
    """Plain text with inline ``$math$``; names every assumed value the plot uses."""
    data: Mapping[str, float] = field(default_factory=dict)
    """Key values drawn, in SI units, by name (e.g. ``skip-1-lowest-altitude``)."""
    alt: str = ""
    """A one-sentence description for readers who cannot see the figure."""


PlotFunction = Callable[..., Plot]

#: Fixed metadata: no dates, no version strings, so two builds give the same bytes.
_SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}
_PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}


def render(plot: Plot) -> dict[str, bytes]:
    """``{"svg": ..., "pdf": ...}``: the figure in both formats, reproducibly.

    ``svg.hashsalt`` fixes the ids matplotlib would otherwise draw at random;
    the metadata above drops the dates. SVG text stays text (selectable, and
    three times faster to write than glyph paths); a plot lays itself out
    (``layout="constrained"``), so no second drawing pass is needed to trim it.
    """
    import matplotlib

    files: dict[str, bytes] = {}
    with matplotlib.rc_context(
        {"svg.hashsalt": "reentry-exams", "svg.fonttype": "none", "pdf.fonttype": 3}
    ):
        for kind, metadata in (("svg", _SVG_METADATA), ("pdf", _PDF_METADATA)):
            buffer = io.BytesIO()
            plot.figure.savefig(buffer, format=kind, metadata=metadata)
            files[kind] = buffer.getvalue()
    return files


@dataclass(frozen=True)
class Drawn:
    """A plot as the report uses it: its files and words, no matplotlib object."""

    name: str
    caption: str
    alt: str
    data: Mapping[str, float]
    files: Mapping[str, bytes]
    """``{"svg": ..., "pdf": ...}``."""


def draw(name: str, function: PlotFunction, values: Mapping[str, float]) -> Drawn:
    """Call a plot function with its SI values and render it; a plain, picklable result."""
    plot = function(**values)
    return Drawn(name, plot.caption, plot.alt, dict(plot.data), render(plot))
