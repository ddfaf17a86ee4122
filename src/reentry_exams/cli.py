"""The command line: ``reentry-exams verify``, ``build`` and ``serve``."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from .build import build, load
from .cache import CheckCache
from .checking import check_all
from .errors import DocumentError
from .output import summary, table, verification_json, write_file
from .parallel import default_jobs
from .timelimit import DEFAULT_LIMIT
from .verdicts import Status

__all__ = ("main",)

_COMMANDS = (
    (
        "verify",
        "check the exams, print a table of verdicts and write build/<exam>/verification.json",
    ),
    (
        "build",
        "check the exams and write the report: build/<exam>/ (HTML page, figures, "
        "report.tex, report.pdf when TeX is installed, verification.json) and build/index.html",
    ),
    (
        "serve",
        "build, serve the site on localhost and rebuild on every change to solutions/, "
        "derivations/ or templates/",
    ),
)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="reentry-exams",
        description="Check a worked exam solution: every equation against a SymPy derivation, "
        "every quoted number against a recomputation at the precision it is quoted. "
        "Exit status: 0 nothing failed, 1 a check failed, 2 a malformed document.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name, text in _COMMANDS:
        command = sub.add_parser(name, help=text, description=text)
        command.add_argument(
            "documents",
            nargs="*",
            type=Path,
            help="solution documents (default: every solutions/*.md)",
        )
        command.add_argument(
            "--root",
            type=Path,
            default=Path.cwd(),
            help="project folder holding solutions/, derivations/ and templates/ (default: .)",
        )
        command.add_argument(
            "--build-dir", type=Path, default=None, help="output folder (default: ROOT/build)"
        )
        command.add_argument(
            "--time-limit",
            type=float,
            default=DEFAULT_LIMIT,
            help=f"seconds allowed for one SymPy operation (default {DEFAULT_LIMIT:g})",
        )
        command.add_argument(
            "-j",
            "--jobs",
            type=int,
            default=default_jobs(),
            help=f"processes checking in parallel (default {default_jobs()}: the cores, at most 4)",
        )
        command.add_argument("--quiet", action="store_true", help="print only the summary lines")
        command.add_argument(
            "--no-cache",
            action="store_true",
            help="check everything again; by default a verdict is reused while the engine, "
            "derivations/ and the document are unchanged (BUILD_DIR/.cache)",
        )
        if name in ("build", "serve"):
            command.add_argument(
                "--no-pdf", action="store_true", help="skip report.pdf even when TeX is installed"
            )
        if name == "serve":
            command.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    return parser


def _say(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _cache(args: argparse.Namespace, root: Path) -> CheckCache | None:
    if getattr(args, "no_cache", False):
        return None
    return CheckCache((args.build_dir or root / "build") / ".cache", root, args.time_limit)


def _verify(args: argparse.Namespace, root: Path, documents: list[Path]) -> int:
    registry, exams = load(root, documents)
    started = time.perf_counter()
    checked, _ = check_all(
        exams, registry, root, args.time_limit, args.jobs, progress=_say, cache=_cache(args, root)
    )
    failed = False
    for exam in exams:
        checks = checked.exams[exam.id] + checked.steps
        failed = failed or any(c.status is Status.FAILED for c in checks)
        if not args.quiet:
            print(table(checks))
        # Only this file: the rest of build/<exam>/ (the report) stays as the last build left it.
        target = (args.build_dir or root / "build") / exam.id / "verification.json"
        write_file(target, verification_json(exam.id, checks))
        print(f"{exam.id}: {summary(checks)} -> {target}")
    _say(f"checked in {time.perf_counter() - started:.1f} s")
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
        progress=_say,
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
    _say(f"built in {time.perf_counter() - started:.1f} s")
    return 1 if failed else 0


def main(argv: Sequence[str] | None = None) -> int:
    """Exit 0 when nothing failed, 1 when a check failed, 2 on a malformed document."""
    args = _parser().parse_args(argv)
    root = args.root.resolve()
    documents = args.documents or sorted((root / "solutions").glob("*.md"))
    if not documents:
        print(f"reentry-exams: no solution documents in {root / 'solutions'}", file=sys.stderr)
        return 2
    try:
        if args.command == "verify":
            return _verify(args, root, documents)
        if args.command == "build":
            return run_build(args, root, documents)
        from .serve import serve

        return serve(args, root, documents)
    except (DocumentError, FileNotFoundError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
