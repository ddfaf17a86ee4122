"""The command line: its commands, their options and their help."""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import __version__
from ..defaults import DEFAULT_LIMIT, FORMATS, JOBS, default_jobs
from .budget_options import budget_options

__all__ = ("command_line",)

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


def command_line() -> argparse.ArgumentParser:
    """The parser of every command."""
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
            help="project folder holding solutions/ and derivations/ (and templates/, to override "
            "the engine's; default: .)",
        )
        command.add_argument(
            "--build-dir", type=Path, default=None, help="output folder (default: ROOT/build)"
        )
        command.add_argument(
            "--time-limit",
            type=float,
            default=DEFAULT_LIMIT,
            help="seconds of CPU time allowed for one SymPy operation (default "
            f"{DEFAULT_LIMIT:g}; a busy machine does not make a check fail)",
        )
        budget_options(command)
        command.add_argument(
            "-j",
            "--jobs",
            type=int,
            default=default_jobs(),
            help=f"processes checking in parallel (default {default_jobs()}: ${JOBS} if set, "
            "else the cores, at most 4)",
        )
        command.add_argument("--quiet", action="store_true", help="print only the summary lines")
        _cache_options(command, "BUILD_DIR/.cache")
        if name == "verify":
            command.add_argument(
                "--format",
                choices=FORMATS,
                default="table",
                help="table (default, for a terminal); json (every verdict); github (an "
                "::error or ::warning workflow command per failed check and erratum, and per "
                "check --changed finds no longer checked, on its line); junit (a test case "
                "per check); sarif (SARIF 2.1.0). A format other than table prints the "
                "summary lines to stderr",
            )
            command.add_argument(
                "--output",
                type=Path,
                default=None,
                metavar="FILE",
                help="write the --format output to FILE instead of stdout",
            )
            command.add_argument(
                "--changed",
                nargs="?",
                const="",
                default=None,
                metavar="REF",
                help="check only the exams whose document or .bib changed since REF (write "
                "--changed=REF; default: the merge base with the main branch), asking git. A "
                "change under derivations/ checks every exam, and so does a run without git. "
                "REF's version of each changed document is checked too: a check it verified "
                "that is now unchecked or an input is a warning (the exit status stays the "
                "checks' own)",
            )
        if name in ("build", "serve"):
            command.add_argument(
                "--no-pdf", action="store_true", help="skip report.pdf even when TeX is installed"
            )
        if name == "serve":
            command.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    lint = sub.add_parser(
        "lint",
        help="check the course's citation rules (section 0.1 of a solution): every equation "
        "taken from a source cites it, with the source's name, author, place and page",
        description="Print one line per finding (file:line: warning: ...). A document that "
        "breaks these rules still builds; with --strict each finding is an error and the exit "
        "status is 1, for CI.",
    )
    lint.add_argument("documents", nargs="*", type=Path, help="default: every solutions/*.md")
    lint.add_argument("--root", type=Path, default=Path.cwd(), help="project folder (default: .)")
    lint.add_argument("--strict", action="store_true", help="a finding fails the run (exit 1)")
    new = sub.add_parser(
        "new",
        help="write the skeleton of a new solution document, solutions/EXAM-ID.md and its "
        ".bib, that builds as it is",
        description="Write solutions/EXAM-ID.md (the exam, symbols and inputs directives, one "
        "part with an equation checked against a derivation and a substituted number) and "
        "solutions/EXAM-ID.bib (the source it cites). Nothing is overwritten.",
    )
    new.add_argument("exam_id", metavar="EXAM-ID", help="e.g. ae4870b-2014-01-30")
    new.add_argument("--root", type=Path, default=Path.cwd(), help="project folder (default: .)")
    solve = sub.add_parser(
        "solve",
        help="recompute an exam's answers with other inputs",
        description="Print every quoted answer of the exam (or of one part), recomputed "
        "through the document's chain of numbers with the inputs --set changes, beside the "
        "original. Intermediate numbers are carried at full precision.",
    )
    solve.add_argument("exam", metavar="EXAM", help="an exam id (solutions/EXAM.md) or a document")
    solve.add_argument("part", nargs="?", help="a part, e.g. 2d (default: every part)")
    solve.add_argument(
        "--set",
        dest="settings",
        action="append",
        default=[],
        metavar="NAME=VALUE[UNIT]",
        help="an input of the inputs table, in any unit of its dimension: R_min=7000km",
    )
    solve.add_argument("--json", action="store_true", help="print JSON (see the README)")
    solve.add_argument("--root", type=Path, default=Path.cwd(), help="project folder (default: .)")
    init = sub.add_parser(
        "init-ci",
        help="write a GitHub Actions workflow for the course repository "
        "(.github/workflows/solutions.yml)",
        description="Write ROOT/.github/workflows/solutions.yml: on every pull request it "
        "installs reentry-exams, runs lint --strict and verify --changed --format github (a "
        "failed check is an annotation on its line), builds the site and uploads it as an "
        "artifact. An existing file is not replaced without --force.",
    )
    init.add_argument(
        "--install",
        default=None,
        metavar="SPEC",
        help=f"what the workflow pip-installs (default: reentry-exams=={__version__}; e.g. "
        "a git+https:// URL of the tool)",
    )
    init.add_argument("--force", action="store_true", help="replace an existing workflow")
    init.add_argument(
        "--root", type=Path, default=Path.cwd(), help="the course repository (default: .)"
    )
    variant = sub.add_parser(
        "variant",
        help="write a new solution document of an exam, with inputs drawn from the ranges of "
        "its inputs table, every quoted number recomputed and the errata corrected",
        description="Write OUT/EXAM-variant-SEED.md (and its .bib): the exam's text with the "
        "inputs that have a :range-NAME: drawn anew, every quoted number recomputed at the "
        "digits it is quoted at, and each erratum of the original corrected (each one is "
        "listed). The variant is checked before it is written and is written only if it "
        "verifies with no erratum. A seed gives the same variant on every machine.",
    )
    variant.add_argument(
        "exam", metavar="EXAM", help="an exam id (solutions/EXAM.md) or a document"
    )
    variant.add_argument("--seed", type=int, required=True, help="which variant: 0, 1, 2, ...")
    variant.add_argument(
        "--out", type=Path, default=None, help="folder to write it to (default: ROOT/solutions)"
    )
    variant.add_argument(
        "--force", action="store_true", help="replace a file of that name that differs"
    )
    variant.add_argument(
        "--root", type=Path, default=Path.cwd(), help="project folder (default: .)"
    )
    budget_options(variant)
    _cache_options(variant, "ROOT/build/.cache")
    return parser


def _cache_options(command: argparse.ArgumentParser, default: str) -> None:
    command.add_argument(
        "--no-cache",
        action="store_true",
        help="check everything again; by default a verdict is reused while the engine, "
        "derivations/ and what it reads of the document are unchanged",
    )
    command.add_argument(
        "--cache-dir",
        type=Path,
        default=None,
        help=f"where verdicts are cached (default: {default}); a CI job can keep it between runs",
    )
