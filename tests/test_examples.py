"""Each example (``examples/<name>/``) is a project of its own and builds as it stands.

Its users run ``cd examples/tutorial`` and ``reentry-exams build``: the session's build of
each example does exactly that, in a copy of the folder (nothing is written into the
repository), and so does a ``verify`` here.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from .conftest import EXAMPLE_BUILDS
from .shared_build import SharedBuild

PROJECTS = sorted(EXAMPLE_BUILDS)


def _failed(folder: Path, exam: str) -> list[str]:
    checks = json.loads((folder / exam / "verification.json").read_text(encoding="utf-8"))
    return [f"{c['where']}: {c['ref']}: {c['detail']}" for c in checks["checks"]
            if c["status"] == "failed"]  # fmt: skip


def test_there_is_an_example() -> None:
    assert "examples/tutorial" in PROJECTS


@pytest.mark.parametrize("project", PROJECTS)
def test_the_example_builds_in_its_own_folder_with_nothing_failed(
    example_builds: dict[str, SharedBuild], project: str
) -> None:
    build = example_builds[project]
    err = (build.home / "err").read_text(encoding="utf-8")
    assert build.status == 0, f"{project}: build exited {build.status}:\n{err}"
    assert build.exams, f"{project} holds no exam"
    for exam in build.exams:
        failed = _failed(build.folder, exam)
        assert not failed, f"{project}/{exam}: checks failed:\n" + "\n".join(failed)
    assert (build.folder / "index.html").is_file()


@pytest.mark.parametrize("project", PROJECTS)
def test_the_example_verifies_in_its_own_folder(
    example_builds: dict[str, SharedBuild], project: str, tmp_path: Path
) -> None:
    # A fresh copy of the example, without the session's build or its cache.
    copy = tmp_path / "example"
    shutil.copytree(example_builds[project].root, copy, ignore=shutil.ignore_patterns("build"))
    done = subprocess.run(
        [sys.executable, "-m", "reentry_exams", "verify", "--quiet"],
        cwd=copy, capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, f"{project}: verify exited {done.returncode}:\n{done.stderr}"
    for exam in example_builds[project].exams:
        assert not _failed(copy / "build", exam)
