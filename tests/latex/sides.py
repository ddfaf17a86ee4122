"""Regenerate ``fixtures/sides.txt``: every normalised side the reader parses.

Run from the project root: ``python -m tests.latex.sides``. It checks the real exam, the
hand-made documents of the fixture files, the lines of ``test_reading.py`` and each
example of ``examples/`` (a project of its own, so in a process of its own) with
``reading._parse`` recording what it is given, and writes the distinct texts, sorted,
one a line.
"""

from __future__ import annotations

import contextlib
import json
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import sympy as sp

from reentry_exams.checks.exam import check_exam
from reentry_exams.derive.registry import load_registry
from reentry_exams.document import read_document
from reentry_exams.errors import ReentryExamsError
from reentry_exams.latex import reading

from ..conftest import EXAM, HEADER, ROOT
from ..fixtures import cases

SIDES = Path(__file__).with_name("fixtures") / "sides.txt"
FIXTURES = [
    ROOT / "tests" / "checks" / "fixtures" / "verdicts.md",
    ROOT / "tests" / "document" / "fixtures" / "malformed.md",
]
_CACHES = shutil.ignore_patterns("__pycache__")


def _recording(seen: set[str]) -> Callable[[str], sp.Expr]:
    parse = reading._parse

    def record(text: str) -> sp.Expr:
        seen.add(text)
        return parse(text)

    return record


def _check(paths: list[Path], root: Path) -> set[str]:
    """The sides read when checking ``paths`` (documents of the project at ``root``)."""
    seen: set[str] = set()
    reading._parse = _recording(seen)  # type: ignore[assignment]
    registry = load_registry(root)
    for path in paths:
        try:
            exam = read_document(path, registry)
        except ReentryExamsError:  # a malformed case: nothing of it is read as LaTeX
            continue
        check_exam(exam, registry, root)
    return seen


def _in_process_of_its_own(example: Path, folder: Path) -> set[str]:
    """An example's sides: its project is the project's derivations and its own."""
    project = folder / example.name
    shutil.copytree(ROOT / "derivations", project / "derivations", ignore=_CACHES)
    shutil.copytree(example / "derivations", project / "derivations", dirs_exist_ok=True)
    documents = [str(p) for p in sorted((example / "solutions").glob("*.md"))]
    command = [sys.executable, "-m", "tests.latex.sides", str(project), *documents]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, check=True)
    return set(json.loads(done.stdout))


def _test_lines() -> set[str]:
    """The sides of the lines that ``test_reading.py`` reads with the real exam's symbols."""
    from . import test_reading

    seen: set[str] = set()
    reading._parse = _recording(seen)  # type: ignore[assignment]
    table = read_document(EXAM, load_registry(ROOT)).symbols
    pairs = test_reading.GOOD_PAIRS + test_reading.FAILING_PAIRS
    for latex in [p[0] for p in pairs] + [b[0] for b in test_reading.BAD_STRINGS]:
        with contextlib.suppress(ReentryExamsError):  # a line refused still had sides read
            reading.read_equation(latex, table)
    return seen


def collect() -> set[str]:
    """The sides read from every document (and line of the reading tests)."""
    seen = _check(sorted((ROOT / "solutions").glob("*.md")), ROOT)
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        cased = []
        for fixture in FIXTURES:
            for number, case in enumerate(cases(fixture)):
                path = folder / f"{fixture.stem}-{number}.md"
                path.write_text(HEADER + case.input, encoding="utf-8")
                cased.append(path)
        seen |= _check(cased, ROOT)
        for example in sorted((ROOT / "examples").iterdir()):
            seen |= _in_process_of_its_own(example, folder)
    return seen | _test_lines()


def main(argv: list[str]) -> int:
    if argv:  # one example's project and documents: print their sides
        print(json.dumps(sorted(_check([Path(a) for a in argv[1:]], Path(argv[0])))))
        return 0
    sides = sorted(collect())
    SIDES.parent.mkdir(exist_ok=True)
    SIDES.write_text("".join(f"{side}\n" for side in sides), encoding="utf-8")
    print(f"{len(sides)} sides written to {SIDES}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
