"""Every exam's output, byte for byte, against the golden files in ``tests/golden/``.

As pelican diffs a whole generated site against ``tests/output/basic``: any change to
what a student reads (the page, the LaTeX report, the verdicts) shows as a diff of
these files, to be reviewed. Every exam is pinned, the course's (``solutions/``) and each
example's (``examples/<name>/solutions/``, built with its folder as the project root),
each project's files under the golden folder of the project's path:
``tests/golden/<exam-id>/`` for the course, ``tests/golden/examples/<name>/<exam-id>/``
for an example, with the project's index beside them. ``make golden`` writes them anew
from the current engine.
"""

from __future__ import annotations

import difflib
import os
from pathlib import Path

import pytest

from .conftest import ROOT, projects
from .shared_build import SharedBuild

GOLDEN = Path(__file__).resolve().parent / "golden"
UPDATE = os.environ.get("REENTRY_EXAMS_UPDATE_GOLDEN") == "1"


def _pinned(project: Path) -> list[str]:
    """What is pinned of a project's build, relative to its build folder."""
    exams = sorted(p.stem for p in (project / "solutions").glob("*.md"))
    files = ("verification.json", "index.html", "report.tex")
    return [f"{exam}/{name}" for exam in exams for name in files] + ["index.html"]


EXAMPLE_FILES = [
    (e.relative_to(ROOT).as_posix(), name) for e in projects()[1:] for name in _pinned(e)
]


def _compare(built: Path, golden: Path, name: str) -> None:
    text = built.read_text(encoding="utf-8")
    if UPDATE:
        golden.parent.mkdir(parents=True, exist_ok=True)
        golden.write_text(text, encoding="utf-8")
        return
    assert golden.is_file(), f"{name} has no golden file: make golden writes it; review it"
    expected = golden.read_text(encoding="utf-8")
    if text != expected:
        diff = difflib.unified_diff(
            expected.splitlines(), text.splitlines(), f"golden/{name}", f"built/{name}",
            lineterm="",
        )  # fmt: skip
        shown = "\n".join(list(diff)[:80])
        pytest.fail(f"{name} differs from its golden file (make golden rewrites it):\n{shown}")


@pytest.mark.parametrize("name", _pinned(ROOT))
def test_the_courses_output_matches_the_golden_file(real_build: Path, name: str) -> None:
    _compare(real_build / name, GOLDEN / name, name)


@pytest.mark.parametrize(("project", "name"), EXAMPLE_FILES)
def test_an_examples_output_matches_the_golden_file(
    example_builds: dict[str, SharedBuild], project: str, name: str
) -> None:
    folder = example_builds[project].folder
    _compare(folder / name, GOLDEN / project / name, f"{project}/{name}")
