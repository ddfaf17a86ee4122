"""The figures of a build: which the cache has, and the pool's tasks that draw the rest.

An exam's figures are drawn in one task, one after the other: one worker pays
matplotlib's import and its first figure (fonts, the math parser), which cost more than
most figures. A figure is drawn as SVG, and as PDF too only for a build that compiles
report.pdf; a cached figure drawn in more formats serves a build that needs fewer.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..checks import pool
from ..checks.cache import CheckCache
from ..derive.registry import Registry
from ..document.exam import Exam
from .figures import (
    FORMATS,
    Drawn,
    FigureTask,
    as_record,
    draw_each,
    fail_each,
    figure_tasks,
    from_record,
)

__all__ = ("FigurePlan", "plan_figures")


@dataclass
class FigurePlan:
    """The figures the cache had (by exam, then name), and the groups left to draw."""

    drawn: dict[str, dict[str, Drawn]]
    groups: list[list[FigureTask]] = field(default_factory=list)
    cache: CheckCache | None = None

    @property
    def count(self) -> int:
        """How many figures are left to draw."""
        return sum(len(group) for group in self.groups)

    def tasks(self, limit: float) -> list[pool.Task]:
        """One task an exam, each figure allowed three time limits."""
        return [
            pool.Task(
                functools.partial(draw_each, group),
                3 * limit * len(group),
                functools.partial(fail_each, group),
            )
            for group in self.groups
        ]

    def collect(self, results: Sequence[list[Drawn]]) -> dict[str, dict[str, Drawn]]:
        """Every figure, the drawn ones (in task order) stored in the cache."""
        for group, figures in zip(self.groups, results, strict=True):
            for task, figure in zip(group, figures, strict=True):
                self.drawn[task.exam][task.name] = figure
                if self.cache is not None and figure.error is None:
                    key = self.cache.figure_key(task.plot, task.values or {}, task.formats)
                    self.cache.put_figure(key, as_record(figure))
        return self.drawn


def plan_figures(
    exams: Sequence[Exam], registry: Registry, cache: CheckCache | None, pdf: bool
) -> FigurePlan:
    """What each exam's figures need: the cache's, and the groups to draw."""
    formats = FORMATS if pdf else ("svg",)
    result = FigurePlan({exam.id: {} for exam in exams}, cache=cache)
    for exam in exams:
        group = []
        for figure in figure_tasks(exam, registry, formats):
            found = _cached(cache, figure) if cache is not None else None
            if found is None:
                group.append(figure)
            else:  # the same plot and values under another figure's name draw the same
                result.drawn[exam.id][figure.name] = dataclasses.replace(found, name=figure.name)
        if group:
            result.groups.append(group)
    return result


def _cached(cache: CheckCache, figure: FigureTask) -> Drawn | None:
    """The figure from the cache, drawn in its formats or in more, its own formats kept."""
    values = figure.values or {}
    known = cache.get_figure(cache.figure_key(figure.plot, values, figure.formats))
    if known is None and "pdf" not in figure.formats:
        known = cache.get_figure(cache.figure_key(figure.plot, values, FORMATS))
    found = from_record(known) if known is not None else None
    if found is None:
        return None
    files = {kind: data for kind, data in found.files.items() if kind in figure.formats}
    return dataclasses.replace(found, files=files)
