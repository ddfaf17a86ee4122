"""The second example exam, written in the light form, catches the mistakes a student makes:
each planted in a copy of it, one at a time, fails the check it should, saying why.

The copy is verified once first, so that each planted mistake reruns only the block it
changes (the cache); each run is a process of its own, in the example's folder, and the
verdicts are read from verification.json.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from .conftest import ROOT

EXAMPLE = ROOT / "examples" / "heating"
DOCUMENT = Path("solutions") / "heating-2030-02-01.md"

#: (what is planted, the text replaced, its replacement, the check that fails, words of
#: its verdict).
MISTAKES = [
    ("a wrong number that ends a line", "= 6349m/s", "= 6394m/s", "answer-value-7-1",
     "should be 6349"),
    ("a wrong exponent in an equation", "V_E^3\\exp\\left(\\frac{3", "V_E^2\\exp\\left(\\frac{3",
     "equation-5-2-1", "No step of the derivations states this line"),
    ("a wrong power of ten", "13.7 \\times 10^{6}", "13.7 \\times 10^{5}", "answer-value-9-1",
     "should be 13.7e6"),
    ("a wrong number in prose", "13.7 MW/m^2.\n\n```{number} 13.7MW/m^2",
     "17.3 MW/m^2.\n\n```{number} 17.3MW/m^2", "answer-q-peak", "should be 13.7"),
    ("a wrong true/false answer", ":answer: false", ":answer: true", None,
     "not true as the document answers"),
    ("a quoted symbol's wrong value carried on", "= 0.143kg/m^3", "= 0.134kg/m^3",
     "answer-value-11-2", "should be 0.143"),
]  # fmt: skip


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    copy = tmp_path_factory.mktemp("heating") / "heating"
    shutil.copytree(EXAMPLE, copy, ignore=shutil.ignore_patterns("build"))
    assert _verify(copy) == 0
    return copy


def _verify(project: Path) -> int:
    """``verify`` in a process of its own, as an author runs it in the example's folder
    (the course's ``derivations`` package may be imported in this one already)."""
    done = subprocess.run(
        [sys.executable, "-m", "reentry_exams", "verify", "--quiet", str(DOCUMENT)],
        cwd=project, capture_output=True, text=True, check=False,
    )  # fmt: skip
    return done.returncode


def _checks(project: Path) -> dict[str, dict[str, Any]]:
    found = project / "build" / "heating-2030-02-01" / "verification.json"
    return {c["id"]: c for c in json.loads(found.read_text(encoding="utf-8"))["checks"]}


@pytest.mark.parametrize(
    ("planted", "old", "new", "check", "said"), MISTAKES, ids=[m[0] for m in MISTAKES]
)
def test_a_planted_mistake_is_caught(  # type: ignore[no-untyped-def]
    project: Path, planted, old, new, check, said
) -> None:
    document = project / DOCUMENT
    original = document.read_text(encoding="utf-8")
    assert original.count(old) == 1, f"{planted}: {old!r} is not in the example once"
    document.write_text(original.replace(old, new), encoding="utf-8")
    try:
        assert _verify(project) == 1, planted
        checks = _checks(project)
        failed = [c for c in checks.values() if c["status"] == "failed"]
        if check is None:
            assert any(said in c["detail"] for c in failed if c["kind"] == "claim"), failed
        else:
            assert checks[check]["status"] == "failed", checks[check]
            assert said in checks[check]["detail"], checks[check]["detail"]
    finally:
        document.write_text(original, encoding="utf-8")
