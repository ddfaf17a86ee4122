"""The command line: ``reentry-exams verify`` (and ``build``, which for now verifies and writes)."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from .checking import check_all, default_jobs
from .document import read_document
from .errors import DocumentError
from .output import summary, table, verification_json, write_build
from .registry import load_registry
from .timelimit import DEFAULT_LIMIT
from .verdicts import Status

__all__ = ("main",)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="reentry-exams",
        description="Check a worked exam solution: every equation against a SymPy derivation, "
        "every quoted number against a recomputation at the precision it is quoted.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name, text in (
        ("verify", "check the exams and print a table of verdicts"),
        ("build", "check the exams and write build/<exam>/"),
    ):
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
            help="project folder holding solutions/ and derivations/ (default: .)",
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
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Exit 0 when nothing failed, 1 when a check failed, 2 on a malformed document."""
    args = _parser().parse_args(argv)
    root = args.root.resolve()
    documents = args.documents or sorted((root / "solutions").glob("*.md"))
    if not documents:
        print(f"reentry-exams: no solution documents in {root / 'solutions'}", file=sys.stderr)
        return 2
    try:
        registry = load_registry(root)
        exams = [read_document(path.resolve(), registry.vocabulary) for path in documents]
    except (DocumentError, FileNotFoundError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    started = time.perf_counter()
    checked = check_all(
        exams,
        registry,
        root,
        args.time_limit,
        args.jobs,
        progress=lambda message: print(message, file=sys.stderr, flush=True),
    )
    failed = any(c.status is Status.FAILED for c in checked.steps)
    for exam in exams:
        checks = checked.exams[exam.id] + checked.steps
        failed = failed or any(c.status is Status.FAILED for c in checks)
        if not args.quiet:
            print(table(checks))
        target = write_build(
            args.build_dir or root / "build",
            exam.id,
            {"verification.json": verification_json(exam.id, checks)},
        )
        print(f"{exam.id}: {summary(checks)} -> {target / 'verification.json'}")
    print(f"checked in {time.perf_counter() - started:.1f} s", file=sys.stderr)
    return 1 if failed else 0
