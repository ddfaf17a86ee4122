"""`verify --changed [REF]`: git says which exams changed; the others are skipped, each
with the reason, and without git every exam is checked."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT

REAL = "ae4870b-2013-04-18"
SMALL = "ae4870b-2014-01-30"


def _git(repo: Path, *arguments: str) -> None:
    subprocess.run(
        ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", *arguments],
        check=True,
        capture_output=True,
    )


@pytest.fixture
def repo(tmp_path: Path) -> Path:
    """A course repository: the project's derivations and templates, the real exam and a
    small second one, committed on main, then a branch ``pr`` to edit on."""
    root = tmp_path / "course"
    for folder in ("derivations", "templates"):
        shutil.copytree(ROOT / folder, root / folder, ignore=shutil.ignore_patterns("__pycache__"))
    (root / "solutions").mkdir()
    for suffix in (".md", ".bib"):
        shutil.copyfile(
            ROOT / "solutions" / f"{REAL}{suffix}", root / "solutions" / f"{REAL}{suffix}"
        )
    assert main(["new", SMALL, "--root", str(root)]) == 0
    _git(root, "init", "-q", "-b", "main")
    _git(root, "add", ".")
    _git(root, "commit", "-q", "-m", "two exams")
    _git(root, "checkout", "-q", "-b", "pr")
    return root


def _changed(repo: Path, capsys, *arguments: str) -> tuple[int, str, str]:  # type: ignore[no-untyped-def]
    code = main(["verify", "--quiet", "--root", str(repo), "--changed", *arguments])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _edit(path: Path) -> None:
    path.write_text(path.read_text(encoding="utf-8") + "\nOne more sentence.\n", encoding="utf-8")


def test_only_the_edited_exam_is_checked(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _edit(repo / "solutions" / f"{SMALL}.md")
    _git(repo, "commit", "-q", "-am", "edit the small exam")
    code, out, err = _changed(repo, capsys)
    assert code == 0
    assert f"checking {SMALL}: changed since the merge base with the main branch" in err
    assert f"{SMALL}.md" in err
    assert f"skipped {REAL}: its document, .bib and derivations are unchanged" in err
    assert f"{SMALL}: " in out and f"{REAL}: " not in out


def test_an_uncommitted_edit_and_a_new_bib_count(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    bib = repo / "solutions" / f"{REAL}.bib"
    bib.write_text(bib.read_text(encoding="utf-8") + "\n", encoding="utf-8")  # not committed
    code, _, err = _changed(repo, capsys, "main")
    assert code == 0 and f"checking {REAL}: changed since main: {REAL}.bib" in err
    assert f"skipped {SMALL}" in err


def test_a_derivation_module_counts_for_the_exams_that_rest_on_it(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _edit_module(repo / "derivations" / "parachute.py")  # only the real exam uses it
    code, _, err = _changed(repo, capsys)
    assert code == 0
    assert f"checking {REAL}: changed since" in err and "derivations/parachute.py" in err
    assert f"skipped {SMALL}" in err


def test_a_module_every_module_imports_counts_for_every_exam(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _edit_module(repo / "derivations" / "symbols.py")
    code, _, err = _changed(repo, capsys)
    assert code == 0 and "skipped" not in err
    assert f"checking {REAL}" in err and f"checking {SMALL}" in err


def _edit_module(path: Path) -> None:
    path.write_text(path.read_text(encoding="utf-8") + "\n# edited\n", encoding="utf-8")


def test_an_unknown_ref_checks_everything_and_says_so(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    code, out, err = _changed(repo, capsys, "no-such-branch")
    assert code == 0
    assert "--changed: git knows no commit 'no-such-branch'; checking every exam" in err
    assert f"{SMALL}: " in out and f"{REAL}: " in out


def test_without_a_repository_everything_is_checked(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    shutil.rmtree(repo / ".git")
    code, _, err = _changed(repo, capsys)
    assert code == 0 and "is not in a git repository; checking every exam" in err
