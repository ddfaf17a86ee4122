"""Nothing outside the project is read through a link it commits: issue 24, breach 8.

A pull request may commit ``solutions`` as a link to a folder outside the checkout (or a
folder in it, or a link in ``derivations/`` or ``templates/``); the run used to follow it
and check the documents it found there. Every command that reads the project refuses it
in one line, before it reads anything.
"""

from __future__ import annotations

import argparse
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

from reentry_exams.cli.main import main
from reentry_exams.cli.serve import Preview
from reentry_exams.cli.unchanged import _files

from ..conftest import HEADER, ROOT

EXAM = "linked-exam"
DOCUMENT = HEADER + (
    "## a. {#1a}\n\nThe velocity law:\n\n"
    "```{equation} (1)\n:1: gliding/eom[1]\n"
    "m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"
)
_REFUSAL = (
    "is a symbolic link: {name}/ is read from the project's own folders and files, never "
    "through a link"
)


def _project(tmp_path: Path) -> tuple[Path, Path]:
    """A project with the engine's derivations, and a folder outside it holding a good
    document and a secret; the two folders."""
    project, outside = tmp_path / "project", tmp_path / "outside"
    shutil.copytree(
        ROOT / "derivations", project / "derivations", ignore=shutil.ignore_patterns("__pycache__")
    )
    outside.mkdir()
    (outside / f"{EXAM}.md").write_text(DOCUMENT)
    (outside / "secret.py").write_text("raise SystemExit('imported from outside')\n")
    return project, outside


def _linked_solutions(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").symlink_to(outside, target_is_directory=True)
    return project / "solutions", []


def _linked_folder_in_solutions(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").mkdir()
    (project / "solutions" / "old").symlink_to(outside, target_is_directory=True)
    return project / "solutions" / "old", []


def _linked_derivations(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").mkdir()
    (project / "solutions" / f"{EXAM}.md").write_text(DOCUMENT)
    moved = outside / "derivations"
    (project / "derivations").rename(moved)
    (project / "derivations").symlink_to(moved, target_is_directory=True)
    return project / "derivations", []


def _linked_module(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").mkdir()
    (project / "solutions" / f"{EXAM}.md").write_text(DOCUMENT)
    (project / "derivations" / "secret.py").symlink_to(outside / "secret.py")
    return project / "derivations" / "secret.py", []


def _linked_templates(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").mkdir()
    (project / "solutions" / f"{EXAM}.md").write_text(DOCUMENT)
    (project / "templates").mkdir()
    (project / "templates" / "html").symlink_to(outside, target_is_directory=True)
    return project / "templates" / "html", []


def _named_through_a_link(project: Path, outside: Path) -> tuple[Path, list[str]]:
    (project / "solutions").mkdir()
    (project / "exams").symlink_to(outside, target_is_directory=True)
    return project / "exams", [str(project / "exams" / f"{EXAM}.md")]


SETUPS: dict[str, Callable[[Path, Path], tuple[Path, list[str]]]] = {
    "solutions-is-a-link": _linked_solutions,
    "a-folder-in-solutions-is-a-link": _linked_folder_in_solutions,
    "derivations-is-a-link": _linked_derivations,
    "a-module-is-a-link": _linked_module,
    "a-template-folder-is-a-link": _linked_templates,
    "a-named-documents-folder-is-a-link": _named_through_a_link,
}
COMMANDS: dict[str, Callable[[list[str]], list[str]]] = {
    "verify": lambda named: ["verify", "--no-cache", "-j", "1", *named],
    "build": lambda named: ["build", "--no-cache", "--no-pdf", "-j", "1", *named],
    "lint": lambda named: ["lint", *named],
    "solve": lambda named: ["solve", *(named or [EXAM])],
    "variant": lambda named: ["variant", *(named or [EXAM]), "--seed", "0", "--no-cache"],
    "new": lambda named: ["new", "a-new-exam"],
    "serve": lambda named: ["serve", "--port", "0", "--no-pdf", "-j", "1", *named],
}
CASES = [
    (setup, command)
    for setup in SETUPS
    for command in COMMANDS
    if not (setup == "a-named-documents-folder-is-a-link" and command == "new")
]


@pytest.mark.parametrize(("setup", "command"), CASES, ids=[f"{s}-{c}" for s, c in CASES])
def test_a_link_out_of_the_project_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], setup: str, command: str
) -> None:
    project, outside = _project(tmp_path)
    link, named = SETUPS[setup](project, outside)
    before = sorted(p.name for p in outside.iterdir())
    code = main([*COMMANDS[command](named), "--root", str(project)])
    captured = capsys.readouterr()
    name = link.relative_to(project).parts[0]
    assert (code, captured.out) == (2, "")
    assert captured.err == f"reentry-exams: {link} {_REFUSAL.format(name=name)}\n"
    assert sorted(p.name for p in outside.iterdir()) == before  # nothing written there
    assert not (project / "build").exists()


def test_a_preview_refuses_a_link_made_while_it_serves(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    project, outside = _project(tmp_path)
    link, _ = _linked_solutions(project, outside)
    args = argparse.Namespace(
        build_dir=project / "build", time_limit=20.0, jobs=1, no_pdf=True, quiet=True
    )
    assert Preview(args, project, []).rebuild() is None
    err = capsys.readouterr().err
    assert f"reentry-exams: {link} {_REFUSAL.format(name='solutions')}\n" in err
    assert not (project / "build" / EXAM).exists()


def test_a_document_named_outside_the_project_is_still_read(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # What a user names on the command line is theirs: only the project's folders are
    # the checkout's, and a document elsewhere (here through a link) is read as before.
    project, outside = _project(tmp_path)
    (project / "solutions").mkdir()
    (tmp_path / "mine").symlink_to(outside, target_is_directory=True)
    assert main(["lint", "--root", str(project), str(tmp_path / "mine" / f"{EXAM}.md")]) == 0


def test_a_link_in_solutions_is_not_read_for_the_runs_record(tmp_path: Path) -> None:
    (tmp_path / "solutions").mkdir()
    (tmp_path / "solutions" / "exam.md").write_text("x")
    (tmp_path / "secret").write_text("not the project's")
    (tmp_path / "solutions" / "notes.txt").symlink_to(tmp_path / "secret")
    assert _files(tmp_path / "solutions") == [tmp_path / "solutions" / "exam.md"]
