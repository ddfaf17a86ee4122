"""The stages chained: read → check → report → render → write. Nothing else happens here.

Every stage takes typed data and returns typed data. A malformed document stops
the build in the first stage, before anything is written, so the previous build
stays as it was.
"""

from __future__ import annotations

import calendar
import dataclasses
import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .atomic import write_file
from .checks import pool
from .checks.budget import Budget
from .checks.cache import CheckCache
from .checks.plan import Checked, plan
from .derive.equivalence import before_workers as proofs_before_workers
from .derive.registry import Registry, load_registry
from .document import read_document
from .document.exam import Exam
from .dynamics.model import before_workers as integrators_before_workers
from .dynamics.simulation import as_record as outcome_record
from .dynamics.simulation import from_record as outcome_from
from .errors import DocumentError
from .output.dynamics import dynamics_json
from .output.folder import write_build
from .output.guard import SCRATCH, claimed, refuse_links
from .output.verification import verification_json
from .render.pdf import PdfResult, compile_pdf, tex_available
from .report.drawing import FigurePlan, plan_figures
from .report.figures import Drawn
from .simulate import Case, Simulated, cases, run_case, unfinished

if TYPE_CHECKING:  # imported by a build only, in build()
    from .report.model import Report

__all__ = ("Built", "Tick", "Verified", "build", "load", "verify")

Progress = Callable[[str], None]
Tick = Callable[[int, int, str], None]
"""Told, as each task of a run finishes: how many are done, of how many, and whose it was
(an exam id, ``derivations``, ``figures`` or ``dynamics``)."""


def _quiet(message: str) -> None:
    """Progress nobody asked to see."""


def load(root: Path, documents: Sequence[Path]) -> tuple[Registry, list[Exam]]:
    """The registry of ``root/derivations`` and every document, read whole (or DocumentError)."""
    registry = load_registry(root)
    exams = [read_document(path.absolute(), registry) for path in documents]
    first: dict[str, Exam] = {}
    for exam in exams:
        if exam.id in first:
            raise DocumentError(
                exam.path,
                1,
                f"another document, {first[exam.id].path}, has the exam id {exam.id!r}: "
                "each names its own folder",
            )
        first[exam.id] = exam
    return registry, exams


@dataclass(frozen=True)
class Verified:
    """The verdicts of every exam, and (for a build) the figures drawn beside them and the
    simulated cases."""

    checked: Checked
    drawn: dict[str, dict[str, Drawn]]
    simulated: dict[str, list[Simulated]] = dataclasses.field(default_factory=dict)


def _processes(jobs: int, tasks: int) -> str:
    processes = min(jobs, tasks)
    return f" on {processes} processes" if processes > 1 else ""


def verify(
    exams: Sequence[Exam],
    registry: Registry,
    root: Path,
    *,
    limit: float,
    jobs: int,
    cache: CheckCache | None = None,
    draw: bool = False,
    pdf: bool = False,
    progress: Progress = _quiet,
    tick: Tick | None = None,
    budget: Budget | None = None,
) -> Verified:
    """Every check of every exam (cached verdicts reused) and, with ``draw``, every figure
    (as SVG, and as PDF too for a build that compiles the PDF), within the run's ``budget``.

    Figures need no verdict: they are drawn on the same processes as the checks.
    """
    budget = budget or Budget()
    work = plan(exams, registry, root, limit, cache)
    nothing = FigurePlan({exam.id: {} for exam in exams})
    figures = plan_figures(exams, registry, cache, pdf) if draw else nothing
    if work.cached:
        progress(f"unchanged, verdicts from the cache: {', '.join(work.cached)}")
    doing = []
    if work.names:
        reused = sum(p.cached is not None for p in work.parts)
        again = f" ({reused} of {len(work.parts)} parts from the cache)" if reused else ""
        doing.append(f"checking {', '.join(work.names)}{again}")
    if figures.count:
        doing.append(f"drawing {figures.count} figure{'s' * (figures.count != 1)}")
    runs, simulated = _simulations(exams, registry, limit, cache) if draw else ([], {})
    if runs:
        doing.append(f"integrating {len(runs)} case{'s' * (len(runs) != 1)}")
    # The longest tasks go first, so that the last to finish are short ones.
    tasks = [
        *figures.tasks(limit),
        *(pool.Task(functools.partial(run_case, c, limit), 2 * limit, unfinished) for _, c in runs),
        *work.tasks,
    ]
    if doing:
        progress(f"{' and '.join(doing)}{_processes(jobs, len(tasks))} ...")
    groups = len(figures.groups)
    whose = [*(["figures"] * groups), *(["dynamics"] * len(runs)), *work.whose]
    finished = [0]

    def told(index: int) -> None:
        finished[0] += 1
        if tick is not None:
            tick(finished[0], len(whose), whose[index])

    if jobs > 1 and len(tasks) > 1:  # imported once here, not in each worker
        proofs_before_workers()
        if len(runs) > 1:
            integrators_before_workers()
    results = pool.run(tasks, jobs, told, budget)
    cases_end = groups + len(runs)
    drawn = figures.collect(results[:groups])
    for (exam, case), outcome in zip(runs, results[groups:cases_end], strict=True):
        simulated[exam].append(Simulated(case, outcome))
        if cache is not None and outcome.error is None:
            cache.put_simulation(
                cache.simulation_key(case.name, case.values), outcome_record(outcome)
            )
    for listed in simulated.values():
        listed.sort(key=lambda s: (s.name, s.id))

    def rerun(more: list[tuple[str, pool.Task]]) -> list[Any]:
        """The parts that shared a key with a computed one but read other values."""
        if not more:
            return []
        progress(f"checking {len(more)} blocks again, whose copies read other values ...")
        start = len(whose)
        whose.extend(name for name, _ in more)
        tasks = [task for _, task in more]
        return pool.run(tasks, jobs, lambda index: told(start + index), budget)

    return Verified(work.collect(results[cases_end:], rerun), drawn, simulated)


def _simulations(
    exams: Sequence[Exam], registry: Registry, limit: float, cache: CheckCache | None
) -> tuple[list[tuple[str, Case]], dict[str, list[Simulated]]]:
    """The cases to integrate, and those the cache holds (by exam)."""
    runs: list[tuple[str, Case]] = []
    simulated: dict[str, list[Simulated]] = {exam.id: [] for exam in exams}
    for exam in exams:
        for case in cases(exam, registry):
            record = (
                cache.get_simulation(cache.simulation_key(case.name, case.values))
                if cache
                else None
            )
            outcome = outcome_from(record) if record is not None else None
            if outcome is None:
                runs.append((exam.id, case))
            else:
                simulated[exam.id].append(Simulated(case, outcome))
    return runs, simulated


@dataclass(frozen=True)
class Built:
    report: Report
    folder: Path
    pdf: PdfResult | None


def _epoch(exam: Exam) -> int:
    """SOURCE_DATE_EPOCH for the PDF: the exam's date, so builds agree byte for byte."""
    try:
        return calendar.timegm(time.strptime(exam.metadata.get("date", ""), "%Y-%m-%d"))
    except ValueError:
        return 0


def _compile(
    exam: Exam, results: list[PdfResult], progress: Progress, scratch: Path, folder: Path
) -> None:
    """Compile the PDF in the staging folder, before it replaces the old build."""
    progress(f"{exam.id}: compiling report.pdf ...")
    results.append(compile_pdf(folder, _epoch(exam), scratch=scratch))


def build(
    root: Path,
    build_dir: Path,
    documents: Sequence[Path],
    *,
    limit: float,
    jobs: int,
    pdf: bool = True,
    cache: CheckCache | None = None,
    progress: Progress = _quiet,
    tick: Tick | None = None,
    budget: Budget | None = None,
) -> list[Built]:
    """Check and render every document into ``build_dir/<exam>/``, and the index of all."""
    refuse_links(build_dir)
    registry, exams = load(root, documents)
    verified = verify(
        exams,
        registry,
        root,
        limit=limit,
        jobs=jobs,
        cache=cache,
        draw=True,
        pdf=pdf and tex_available(),
        progress=progress,
        tick=tick,
        budget=budget,
    )
    # The renderers (Jinja, the bibliography, the report's model: 0.1 s) are imported by
    # a build, not by every run: verify, solve and lint render nothing.
    from .render.environment import stylesheet
    from .render.pages import render_index
    from .render.site import site_files
    from .report.assemble import make_report

    templates = root / "templates"  # the project's overrides, if any
    css = stylesheet(templates)
    rendered = []
    for exam in exams:
        checks = verified.checked.of(exam)
        simulated = verified.simulated.get(exam.id, [])
        report = make_report(exam, checks, registry, verified.drawn[exam.id], simulated)
        files = site_files(report, templates, css)
        files["verification.json"] = verification_json(exam.id, checks)
        if simulated:
            files["dynamics.json"] = dynamics_json(exam.id, simulated)
        rendered.append((report, files))
    built = []
    with claimed(build_dir, progress):
        for report, files in rendered:
            compiled: list[PdfResult] = []
            finish = (
                functools.partial(_compile, report.exam, compiled, progress, build_dir / SCRATCH)
                if pdf
                else None
            )
            folder = write_build(build_dir, report.exam.id, files, finish)
            built.append(Built(report, folder, compiled[0] if compiled else None))
        write_file(build_dir / "index.html", render_index([r for r, _ in rendered], templates))
        write_file(build_dir / "style.css", css)
    return built
