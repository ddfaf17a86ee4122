"""Figures as a derivation module draws them: a plot function returns a :class:`Plot`.

A plot function takes SI floats by keyword (the figure's ``:with:`` values,
resolved like a formula's) and returns the matplotlib figure, a caption naming
what it assumes, and the key values it drew, so a test can hold them against
the verification.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ("Plot", "PlotFunction")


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
