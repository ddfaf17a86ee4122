"""The command line's one entry point, :func:`main`: the parsed command, run (the
commands and their options are :mod:`.command_line`'s)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from ..defaults import jobs_setting_error
from ..errors import DerivationError, DocumentError, NewExamError, OutputError, ProjectError
from . import unchanged
from .command_line import command_line
from .project_folders import named_documents, refuse_links_out
from .terminal import unescaped, visible_streams

__all__ = ("main",)


def main(argv: Sequence[str] | None = None) -> int:
    """Exit 0 when nothing failed, 1 when a check failed, 2 on a malformed document, 130
    when stopped by Ctrl-C (what a command writes is written whole or not at all)."""
    with visible_streams():
        try:
            return _command(argv)
        except KeyboardInterrupt:
            print("reentry-exams: interrupted", file=sys.stderr)
            return 130


def _command(argv: Sequence[str] | None) -> int:
    parser = command_line()
    args = parser.parse_args(argv)
    jobs_error = jobs_setting_error()
    if jobs_error is not None:
        parser.error(jobs_error)
    if getattr(args, "output", None) is not None and args.format == "table":
        parser.error("--output writes a --format other than table (json, github, junit, sarif)")
    if getattr(args, "changed", None) and Path(args.changed).exists():
        parser.error(
            f"--changed {args.changed}: that is a file, not a git ref; write --changed=REF, "
            "or name the documents before --changed"
        )
    if getattr(args, "output", None) is not None and args.output.is_dir():
        parser.error(f"--output {args.output} is a folder; name the file to write")
    root = args.root.resolve()
    try:
        if args.command != "init-ci":
            refuse_links_out(root, named_documents(args))
    except ProjectError as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    if args.command == "new":
        return _new(root, args.exam_id)
    if args.command == "solve":
        from .solve import run_solve  # the command; ..solve is the stage

        return run_solve(args, root)
    if args.command == "init-ci":
        from .init_ci import init_ci

        return init_ci(args, root)
    if args.command == "variant":
        from .variant import run_variant

        return run_variant(args, root)
    documents = args.documents or sorted((root / "solutions").glob("*.md"))
    if not documents:
        print(f"reentry-exams: no solution documents in {root / 'solutions'}", file=sys.stderr)
        return 2
    try:
        return _run(args, root, documents)
    except (DocumentError, DerivationError, OutputError, FileNotFoundError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        if isinstance(error, DocumentError) and getattr(args, "format", "") == "github":
            # On the contributor's line, too: a command, whose values are visible already.
            print(_malformed(error, root), file=unescaped(sys.stdout), flush=True)
        return 2


def _run(args: argparse.Namespace, root: Path, documents: list[Path]) -> int:
    """Run the command; a build or verify whose inputs and outputs are as the last one left
    them is answered from its record, before SymPy, matplotlib or Jinja is imported."""
    if args.command == "serve":
        from .serve import serve

        return serve(args, root, documents)
    if args.command == "lint":
        from .lint import run_lint

        return run_lint(args, root, documents)
    run = unchanged.Run.of(args, root, documents)
    if not args.no_cache and _replayable(args):
        done = unchanged.replay(run)
        if done is not None:
            return done
    # The engine, imported only when there is work for it.
    from .commands import run_build, run_verify

    return (run_build if args.command == "build" else run_verify)(args, root, documents, run)


def _malformed(error: DocumentError, root: Path) -> str:
    """A malformed document as a GitHub workflow command on its line."""
    from ..output.github import error_command  # only for this format: no engine import before
    from .changed import repository_prefix

    try:
        shown = f"{repository_prefix(root)}{error.path.resolve().relative_to(root).as_posix()}"
    except ValueError:
        shown = str(error.path)
    return error_command(shown, error.line, "malformed document", error.message)


def _replayable(args: argparse.Namespace) -> bool:
    """Whether a run may be answered from the record of the last: only one that prints the
    table of every exam (another format, a file or a choice by git is always run)."""
    return getattr(args, "format", "table") == "table" and getattr(args, "changed", None) is None


def _new(root: Path, exam_id: str) -> int:
    from .new import new_exam

    try:
        written = new_exam(root, exam_id)
    except NewExamError as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    for path in written:
        print(f"wrote {path}")
    print(f"next: reentry-exams build {written[0].relative_to(root)}")
    return 0
