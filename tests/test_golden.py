"""The real exam's output, byte for byte, against the golden files in ``tests/golden/``.

As pelican diffs a whole generated site against ``tests/output/basic``: any change to
what a student reads (the page, the LaTeX report, the verdicts) shows as a diff of
these files, to be reviewed. ``make golden`` writes them anew from the current engine.
"""

from __future__ import annotations

import difflib
import os
from pathlib import Path

import pytest

from .conftest import EXAM

GOLDEN = Path(__file__).resolve().parent / "golden"
#: What is pinned, relative to the build folder.
FILES = (
    f"{EXAM.stem}/verification.json",
    f"{EXAM.stem}/index.html",
    f"{EXAM.stem}/report.tex",
    "index.html",
)
UPDATE = os.environ.get("REENTRY_EXAMS_UPDATE_GOLDEN") == "1"


@pytest.mark.parametrize("name", FILES)
def test_output_matches_the_golden_file(real_build: Path, name: str) -> None:
    built = (real_build / name).read_text(encoding="utf-8")
    golden = GOLDEN / name
    if UPDATE:
        golden.parent.mkdir(parents=True, exist_ok=True)
        golden.write_text(built, encoding="utf-8")
        return
    expected = golden.read_text(encoding="utf-8")
    if built != expected:
        diff = difflib.unified_diff(
            expected.splitlines(),
            built.splitlines(),
            f"golden/{name}",
            f"built/{name}",
            lineterm="",
        )
        shown = "\n".join(list(diff)[:80])
        pytest.fail(f"{name} differs from its golden file (make golden rewrites it):\n{shown}")
