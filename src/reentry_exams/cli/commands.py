"""``verify`` and ``build`` as the command line runs them: the pipeline, then what to print."""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from ..atomic import write_file
from ..checks.budget import Budget
from ..checks.cache import CheckCache
from ..checks.lapsed import Lapsed
from ..checks.summary import summary
from ..checks.verdict import Check, Status
from ..defaults import DEFAULT_LIMIT
from ..derive.registry import Registry
from ..document.exam import Exam
from ..errors import OutputError
from ..latex import mathml
from ..output.console import table
from ..output.findings import lapsed_sentence
from ..output.formats import formatted
from ..output.guard import claimed, refuse_links
from ..output.named import write_named
from ..output.verification import verification_json
from ..pipeline import build, load, verify
from ..render.pdf import PdfResult
from ..visible import visible
from .base_verdicts import lapsed_since
from .changed import Base, repository_prefix, select
from .progress import Progress
from .step_lines import step_lines
from .terminal import unescaped
from .unchanged import Run, record

__all__ = ("budget_of", "cache_of", "run_build", "run_verify", "say")


def say(message: str) -> None:
    """Progress, to stderr, so that stdout stays the result."""
    print(message, file=sys.stderr, flush=True)


def cache_of(args: argparse.Namespace, root: Path) -> CheckCache | None:
    """The verdict cache the options name (``--cache-dir``, else BUILD_DIR/.cache), or None
    with ``--no-cache``."""
    if getattr(args, "no_cache", False):
        return None
    build_dir = getattr(args, "build_dir", None) or root / "build"
    folder = getattr(args, "cache_dir", None) or build_dir / ".cache"
    return CheckCache(folder, root, getattr(args, "time_limit", DEFAULT_LIMIT))


def budget_of(args: argparse.Namespace) -> Budget:
    """The run's budget the options set (``--budget``, ``--memory-budget``), else the
    defaults."""
    budget = Budget()
    seconds = getattr(args, "budget", None)
    memory = getattr(args, "memory_budget", None)
    return Budget(
        budget.seconds if seconds is None else seconds,
        budget.memory if memory is None else int(memory * 1024**3),
    )


class _Said:
    """What a command prints to stdout, kept to be recorded (see :mod:`.unchanged`)."""

    def __init__(self) -> None:
        self.lines: list[str] = []

    def __call__(self, text: str) -> None:
        print(text, flush=True)
        self.lines.append(text)


@contextlib.contextmanager
def _conversions(cache: CheckCache | None) -> Iterator[None]:
    """The TeX-to-MathML conversions earlier runs of this engine made, and after a run that
    ends, this run's, kept in the cache beside the verdicts."""
    if cache is not None:
        mathml.remember(cache.get_mathml())
    yield
    if cache is not None:
        cache.put_mathml(mathml.known())


def _prune(args: argparse.Namespace, cache: CheckCache | None, *kinds: str) -> None:
    """After a run over every document (none named), drop the entries of ``kinds`` no key
    reached (a verify reads no figure: it keeps them)."""
    if cache is not None and not getattr(args, "documents", None):
        cache.prune(kinds)


def run_verify(
    args: argparse.Namespace, root: Path, documents: list[Path], run: Run | None = None
) -> int:
    """Check every document, print the table and a summary line, write verification.json."""
    run = run or Run.of(args, root, documents)
    said, written = _Said(), []
    build_dir = args.build_dir or root / "build"
    refuse_links(build_dir)
    cache = cache_of(args, root)
    base: Base | None = None
    lapsed: dict[str, list[Lapsed]] = {}
    budget = budget_of(args)  # one for the run: this version's checks and the base's
    with _conversions(cache):
        registry, exams = load(root, documents)
        if getattr(args, "changed", None) is not None:
            exams, lines, base = select(root, exams, args.changed or None)
            for line in lines:
                say(line)
        started = time.perf_counter()
        with _progress(args) as ticks:
            verified = verify(
                exams,
                registry,
                root,
                limit=args.time_limit,
                jobs=args.jobs,
                cache=cache,
                progress=say,
                tick=ticks,
                budget=budget,
            )
        if base is not None:
            now = {exam.id: verified.checked.of(exam) for exam in exams}
            lapsed = _lapsed(args, root, base, exams, now, registry, cache, budget)
    if getattr(args, "changed", None) is None:
        _prune(args, cache, "checks", "mathml")
    failed = False
    machine = getattr(args, "format", "table") != "table"
    with claimed(build_dir, say):
        for exam in exams:
            checks = verified.checked.of(exam)
            failed = failed or any(c.status is Status.FAILED for c in checks)
            if not args.quiet and not machine:
                said(table(checks))
            # Only this file: the rest of build/<exam>/ (the report) stays as the last build
            # left it.
            target = build_dir / exam.id / "verification.json"
            write_file(target, verification_json(exam.id, checks))
            written.append(target)
            (say if machine else said)(f"{exam.id}: {summary(checks)} -> {target}")
            for item in lapsed.get(exam.id, ()):
                (say if machine else said)(f"{item.check.where}: warning: {lapsed_sentence(item)}")
    if machine:
        verdicts = [(e.id, verified.checked.of(e)) for e in exams]
        _machine(args, root, verdicts, registry.modules, lapsed)
    say(f"checked in {time.perf_counter() - started:.1f} s")
    status = 1 if failed else 0
    if not getattr(args, "no_cache", False) and not machine and args.changed is None:
        record(run, written, said.lines, status, Run.of(args, root, documents))
    return status


def _lapsed(
    args: argparse.Namespace,
    root: Path,
    base: Base,
    exams: list[Exam],
    now: dict[str, list[Check]],
    registry: Registry,
    cache: CheckCache | None,
    budget: Budget,
) -> dict[str, list[Lapsed]]:
    """What the base's version of each exam checked that this run's verdicts do not (see
    :mod:`.base_verdicts`), with progress of its own."""
    with _progress(args) as ticks:

        def tick(done: int, total: int, whose: str) -> None:
            if ticks is not None:
                ticks(done, total, f"{base.name}'s {whose}")

        return lapsed_since(
            base,
            root,
            exams,
            now,
            registry,
            limit=args.time_limit,
            jobs=args.jobs,
            cache=cache,
            say=say,
            tick=tick,
            budget=budget,
        )


@contextlib.contextmanager
def _progress(args: argparse.Namespace) -> Iterator[Progress | None]:
    """The progress line of a long check (none with --quiet), closed however it ends."""
    ticks = None if args.quiet else Progress()
    try:
        yield ticks
    finally:
        if ticks is not None:
            ticks.close()


def _machine(
    args: argparse.Namespace,
    root: Path,
    verdicts: list[tuple[str, list[Check]]],
    modules: dict[str, str],
    lapsed: dict[str, list[Lapsed]],
) -> None:
    """The verdicts in ``--format``, to ``--output`` (written whole) or stdout."""
    prefix = repository_prefix(root)
    text = formatted(args.format, verdicts, modules, prefix, step_lines(root), lapsed)
    if args.output is not None:
        try:
            write_named(args.output, text if text.endswith("\n") or not text else text + "\n")
        except OSError as error:
            raise OutputError(f"--output {args.output}: {error.strerror or error}") from None
        say(f"{args.format}: {args.output}")
    elif text:
        # Workflow commands are meant; every value in them is made visible by the format.
        stream = unescaped(sys.stdout) if args.format == "github" else sys.stdout
        print(text.rstrip("\n"), file=stream, flush=True)


def _ended(say: Callable[[str], None], ticks: Progress | None) -> Callable[[str], None]:
    """``say``, with the updating line of ``ticks`` cleared first (a build says more after
    its tasks: writing, the PDF)."""
    if ticks is None:
        return say

    def said(message: str) -> None:
        ticks.close()
        say(message)

    return said


def _pdf_failure(document: Path, root: Path, pdf: PdfResult) -> str:
    """A PDF that failed, said in the document's terms: its file and line, the line's text,
    and report.tex's line as a second hint."""
    if pdf.source_line is None:
        return f"{document.stem}: {pdf.message}"
    where = document.relative_to(root) if document.is_relative_to(root) else document
    lines = document.read_text(encoding="utf-8", errors="replace").splitlines()
    text = lines[pdf.source_line - 1].strip() if pdf.source_line <= len(lines) else ""
    hint = f" (report.tex:{pdf.tex_line})" if pdf.tex_line else ""
    said = f"{visible(str(where))}:{pdf.source_line}: {visible(pdf.message)}{hint}"
    return f"{said}\n    {visible(text)}"


def run_build(
    args: argparse.Namespace, root: Path, documents: list[Path], run: Run | None = None
) -> int:
    """One build; prints a summary line per exam. Raises DocumentError on a malformed document."""
    run = run or Run.of(args, root, documents)
    said = _Said()
    started = time.perf_counter()
    build_dir = args.build_dir or root / "build"
    cache = cache_of(args, root)
    ticks = None if args.quiet else Progress()
    with _conversions(cache):
        try:
            built = build(
                root,
                build_dir,
                documents,
                limit=args.time_limit,
                jobs=args.jobs,
                pdf=not args.no_pdf,
                cache=cache,
                progress=_ended(say, ticks),
                tick=ticks,
                budget=budget_of(args),
            )
        finally:
            if ticks is not None:
                ticks.close()
    _prune(args, cache, "checks", "mathml", "figure", "simulation")
    failed = False
    written = [build_dir / "index.html", build_dir / "style.css"]
    for result in built:
        report = result.report
        failed = failed or report.failed
        written += [p for p in result.folder.rglob("*") if p.is_file()]
        said(f"{report.exam.id}: {report.summary} -> {result.folder / 'index.html'}")
        if result.pdf is not None:
            if result.pdf.status == "built":
                said(f"{report.exam.id}: report.pdf -> {result.folder / 'report.pdf'}")
            else:
                said(_pdf_failure(report.exam.path, root, result.pdf))
                failed = failed or result.pdf.status == "failed"
        elif args.no_pdf:
            said(f"{report.exam.id}: PDF skipped (--no-pdf)")
    said(f"site: {build_dir / 'index.html'}")
    say(f"built in {time.perf_counter() - started:.1f} s")
    status = 1 if failed else 0
    if not getattr(args, "no_cache", False):  # --no-cache neither reads nor writes records
        record(run, written, said.lines, status, Run.of(args, root, documents))
    return status
