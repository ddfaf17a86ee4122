"""The A/B rows of ``make bench``: this tree against a baseline commit, side by side.

Each row runs the same command on both sides in turn, A B A B ..., each on its own copy
of its own real exam (a side checks the document as it stood in that commit), from an
empty build folder, and reports the medians of the wall and CPU seconds (the CPU of the
command and of every worker it started) and the median of the ratios pair by pair: a
ratio measured in one run holds when the machine's speed drifts from day to day.
"""

from __future__ import annotations

import shutil
import statistics
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from baseline import Side, Timing, timed

__all__ = ("Compared", "compare", "copies")


@dataclass(frozen=True)
class Compared:
    label: str
    new: list[Timing]
    old: list[Timing]

    def median(self, side: str, figure: str) -> float:
        runs = self.new if side == "new" else self.old
        return statistics.median(getattr(t, figure) for t in runs)

    def ratio(self, figure: str) -> float:
        """The median of new/old, pair by pair."""
        return statistics.median(
            getattr(n, figure) / getattr(o, figure) for n, o in zip(self.new, self.old, strict=True)
        )


def copies(side: Side, folder: Path, count: int = 1) -> list[Path]:
    """``count`` copies of ``side``'s real exam (with its .bib) in ``folder``, as
    ``exam-NN.md`` when more than one."""
    folder.mkdir(parents=True, exist_ok=True)
    made = []
    for index in range(count):
        name = side.exam.stem if count == 1 else f"exam-{index:02d}"
        for source in side.exam.parent.glob(f"{side.exam.stem}.*"):
            shutil.copyfile(source, folder / f"{name}{source.suffix}")
        made.append(folder / f"{name}.md")
    return made


def compare(
    label: str,
    sides: tuple[Side, Side],
    arguments: Callable[[Side, Path], list[str]],
    scratch: Path,
    runs: int,
) -> Compared:
    """``runs`` pairs of ``arguments(side, build folder)``, new then old, each from an
    empty build folder (``--no-cache`` in the arguments keeps them cold)."""
    new, old = sides
    timings: dict[str, list[Timing]] = {"new": [], "old": []}
    for run in range(runs):
        for key, side in (("new", new), ("old", old)):
            build = scratch / f"{key}-{run}"
            timings[key].append(timed(side, arguments(side, build)))
            shutil.rmtree(build, ignore_errors=True)
    return Compared(label, timings["new"], timings["old"])
