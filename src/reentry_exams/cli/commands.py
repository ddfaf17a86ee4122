"""``verify`` and ``build`` as the command line runs them: the pipeline, then what to print."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from ..atomic import write_file
from ..checks.cache import CheckCache
from ..checks.summary import summary
from ..checks.verdict import Status
from ..output.console import table
from ..output.guard import claimed, refuse_links
from ..output.verification import verification_json
from ..pipeline import build, load, verify

__all__ = ("run_build", "run_verify", "say")


def say(message: str) -> None:
    """Progress, to stderr, so that stdout stays the result."""
    print(message, file=sys.stderr, flush=True)


def _cache(args: argparse.Namespace, root: Path) -> CheckCache | None:
    if getattr(args, "no_cache", False):
        return None
    folder = getattr(args, "cache_dir", None) or (args.build_dir or root / "build") / ".cache"
    return CheckCache(folder, root, args.time_limit)


def run_verify(args: argparse.Namespace, root: Path, documents: list[Path]) -> int:
    """Check every document, print the table and a summary line, write verification.json."""
    build_dir = args.build_dir or root / "build"
    refuse_links(build_dir)
    registry, exams = load(root, documents)
    started = time.perf_counter()
    verified = verify(
        exams,
        registry,
        root,
        limit=args.time_limit,
        jobs=args.jobs,
        cache=_cache(args, root),
        progress=say,
    )
    failed = False
    with claimed(build_dir, say):
        for exam in exams:
            checks = verified.checked.of(exam)
            failed = failed or any(c.status is Status.FAILED for c in checks)
            if not args.quiet:
                print(table(checks))
            # Only this file: the rest of build/<exam>/ (the report) stays as the last build
            # left it.
            target = build_dir / exam.id / "verification.json"
            write_file(target, verification_json(exam.id, checks))
            print(f"{exam.id}: {summary(checks)} -> {target}")
    say(f"checked in {time.perf_counter() - started:.1f} s")
    return 1 if failed else 0


def run_build(args: argparse.Namespace, root: Path, documents: list[Path]) -> int:
    """One build; prints a summary line per exam. Raises DocumentError on a malformed document."""
    started = time.perf_counter()
    build_dir = args.build_dir or root / "build"
    built = build(
        root,
        build_dir,
        documents,
        limit=args.time_limit,
        jobs=args.jobs,
        pdf=not args.no_pdf,
        cache=_cache(args, root),
        progress=say,
    )
    failed = False
    for result in built:
        report = result.report
        failed = failed or report.failed
        print(f"{report.exam.id}: {report.summary} -> {result.folder / 'index.html'}")
        if result.pdf is not None:
            if result.pdf.status == "built":
                print(f"{report.exam.id}: report.pdf -> {result.folder / 'report.pdf'}")
            else:
                print(f"{report.exam.id}: {result.pdf.message}")
                failed = failed or result.pdf.status == "failed"
        elif args.no_pdf:
            print(f"{report.exam.id}: PDF skipped (--no-pdf)")
    print(f"site: {build_dir / 'index.html'}")
    say(f"built in {time.perf_counter() - started:.1f} s")
    return 1 if failed else 0
