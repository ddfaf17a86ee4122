"""`verify --changed [REF]`: git says which exams changed; the others are skipped, each
with the reason, and without git every exam is checked."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..course import REAL, course_repository, git

SMALL = "ae4870b-2014-01-30"


@pytest.fixture
def repo(tmp_path: Path, warm_cache) -> Path:  # type: ignore[no-untyped-def]
    """A course repository: the real exam and a small second one, committed on main, then
    a branch ``pr`` to edit on; beside it, the cache of the session's build of the real
    exam (these tests are about which exams are checked, not about checking them)."""
    warm_cache(tmp_path / "cache")
    root = course_repository(tmp_path / "course")
    assert main(["new", SMALL, "--root", str(root)]) == 0
    git(root, "add", ".")
    git(root, "commit", "-q", "-m", "a second exam")
    git(root, "checkout", "-q", "-b", "pr")
    return root


def _changed(repo: Path, capsys, *arguments: str) -> tuple[int, str, str]:  # type: ignore[no-untyped-def]
    cache = ["--cache-dir", str(repo.parent / "cache")]
    code = main(["verify", "--quiet", "--root", str(repo), *cache, "--changed", *arguments])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _edit(path: Path) -> None:
    path.write_text(path.read_text(encoding="utf-8") + "\nOne more sentence.\n", encoding="utf-8")


def test_only_the_edited_exam_is_checked(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _edit(repo / "solutions" / f"{SMALL}.md")
    git(repo, "commit", "-q", "-am", "edit the small exam")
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


def test_a_change_under_derivations_checks_every_exam_and_says_why(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """The modules' definitions and sign assumptions are merged for every exam's
    identities and substitutions: no module is one exam's alone."""
    _edit_module(repo / "derivations" / "parachute.py")
    code, out, err = _changed(repo, capsys)
    assert code == 0 and "skipped" not in err
    assert "--changed: derivations/parachute.py changed since" in err
    assert "derivations reach every exam, so every exam is checked" in err
    assert f"{SMALL}: " in out and f"{REAL}: " in out


def test_compiled_files_under_derivations_do_not_count(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (repo / "derivations" / "__pycache__").mkdir(exist_ok=True)
    (repo / "derivations" / "__pycache__" / "x.cpython-311.pyc").write_bytes(b"\0")
    code, _, err = _changed(repo, capsys)
    assert code == 0 and f"skipped {REAL}" in err and f"skipped {SMALL}" in err


def _edit_module(path: Path) -> None:
    path.write_text(path.read_text(encoding="utf-8") + "\n# edited\n", encoding="utf-8")


def test_a_path_git_would_quote_is_still_an_exams(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """A course in a folder with a non-ASCII name, inside a larger repository."""
    top = tmp_path / "mono"
    course = top / "Kurs Übung"
    course.mkdir(parents=True)
    assert main(["new", SMALL, "--root", str(course)]) == 0
    course_repository(course, top, real=False)
    _edit(course / "solutions" / f"{SMALL}.md")
    code, _, err = _changed(course, capsys, "main")
    assert code == 0 and f"checking {SMALL}: changed since main: {SMALL}.md" in err


def test_a_document_after_changed_is_a_usage_error(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    document = repo / "solutions" / f"{SMALL}.md"
    with pytest.raises(SystemExit) as exited:
        main(["verify", "--root", str(repo), "--changed", str(document)])
    assert exited.value.code == 2
    assert "that is a file, not a git ref; write --changed=REF" in capsys.readouterr().err


def test_an_unknown_ref_checks_everything_and_says_so(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    code, out, err = _changed(repo, capsys, "no-such-branch")
    assert code == 0
    assert "--changed: git knows no commit 'no-such-branch'; checking every exam" in err
    assert f"{SMALL}: " in out and f"{REAL}: " in out


def test_without_a_repository_everything_is_checked(repo: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    shutil.rmtree(repo / ".git")
    code, _, err = _changed(repo, capsys)
    assert code == 0 and "is not in a git repository; checking every exam" in err
