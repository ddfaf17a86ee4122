"""A course repository for the CI tests: the project's derivations and the
real exam in a folder of their own, committed on ``main`` in a fresh git repository."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from .conftest import ROOT

__all__ = ("REAL", "course_repository", "git")

REAL = "ae4870b-2013-04-18"


def git(repo: Path, *arguments: str) -> None:
    subprocess.run(
        ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", *arguments],
        check=True,
        capture_output=True,
    )


def course_repository(project: Path, top: Path | None = None, real: bool = True) -> Path:
    """``project`` made a reentry-exams project (with the real exam unless not ``real``),
    and ``top`` (``project`` itself by default) a git repository holding it on ``main``.
    Anything written into ``project`` before the call is committed too."""
    shutil.copytree(
        ROOT / "derivations", project / "derivations", ignore=shutil.ignore_patterns("__pycache__")
    )
    (project / "solutions").mkdir(exist_ok=True)
    if real:
        for suffix in (".md", ".bib"):
            name = f"{REAL}{suffix}"
            shutil.copyfile(ROOT / "solutions" / name, project / "solutions" / name)
    top = top or project
    git(top, "init", "-q", "-b", "main")
    git(top, "add", ".")
    git(top, "commit", "-q", "-m", "the course")
    return project
