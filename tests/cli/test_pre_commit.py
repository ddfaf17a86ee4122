"""The hooks of `.pre-commit-hooks.yaml`, run by pre-commit itself (`pre-commit try-repo`)
on a fixture course repository: they pass on the real exam and stop a broken equation."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
import yaml

from ..conftest import ROOT
from ..course import REAL, course_repository, git

PRE_COMMIT = Path(sys.executable).parent / "pre-commit"


@pytest.fixture(scope="module")
def home(tmp_path_factory) -> Path:  # type: ignore[no-untyped-def]
    """pre-commit's own folder (its log), shared by the module."""
    return tmp_path_factory.mktemp("pre-commit-home")  # type: ignore[no-any-return]


@pytest.fixture
def course(tmp_path: Path, warm_cache) -> Path:  # type: ignore[no-untyped-def]
    """A course repository whose cache holds what the session's build of the real exam
    computed: these tests are about the hooks, not about checking the exam cold."""
    made = course_repository(tmp_path / "course")
    warm_cache(made / "build" / ".cache")
    return made


def _try_repo(course: Path, home: Path) -> subprocess.CompletedProcess[str]:
    # try-repo makes the hooks' environment anew on each run, in a store of its own. pip
    # installs the project into it from the clone at HEAD (and its build backend), but finds
    # the dependencies already there: those of this interpreter, on PYTHONPATH. Installing
    # SciPy, SymPy and matplotlib again would be four fifths of the run and tests pip, not
    # the hooks. PYTHONPATH runs no .pth file, so the project imported is the installed one.
    dependencies = sysconfig.get_paths()["purelib"]
    environment = dict(
        os.environ, PRE_COMMIT_HOME=str(home), PRE_COMMIT_COLOR="never", PYTHONPATH=dependencies
    )
    return subprocess.run(
        [str(PRE_COMMIT), "try-repo", str(ROOT), "--all-files"],
        cwd=course,
        env=environment,
        capture_output=True,
        text=True,
        timeout=900,
    )


def test_the_hooks_file_offers_lint_and_verify() -> None:
    hooks = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text(encoding="utf-8"))
    assert [h["id"] for h in hooks] == ["reentry-exams-lint", "reentry-exams-verify"]


def test_the_hooks_pass_on_the_real_exam(course: Path, home: Path) -> None:
    done = _try_repo(course, home)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "reentry-exams lint (the course's citation rules)" in done.stdout
    assert done.stdout.count("Passed") == 2


def test_the_verify_hook_stops_a_broken_equation(course: Path, home: Path) -> None:
    document = course / "solutions" / f"{REAL}.md"
    text = document.read_text(encoding="utf-8")
    line = "\\frac{1}{2}\\rho V^2 S_p C_{D_p} = mg\n"  # (16)
    assert text.count(line) == 1
    document.write_text(text.replace(line, line.replace("= mg", "= 2mg")), encoding="utf-8")
    git(course, "commit", "-q", "-am", "a factor 2 too many")
    done = _try_repo(course, home)
    assert done.returncode == 1
    verify = done.stdout[done.stdout.index("reentry-exams verify") :]
    assert "Failed" in verify and "failed" in verify
