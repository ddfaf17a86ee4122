"""Fixture files in the style of markdown-it-py's: many small cases in one file.

Each case is a title line, then ``.``, the input, ``.``, the expected output, ``.``.
With ``REENTRY_EXAMS_UPDATE_GOLDEN=1`` (``make golden``) a test writes what it got
as the expected output instead, so that a change of wording shows as a diff.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from markdown_it.utils import read_fixture_file

__all__ = ("Case", "cases", "expect")

UPDATE = os.environ.get("REENTRY_EXAMS_UPDATE_GOLDEN") == "1"


@dataclass(frozen=True)
class Case:
    path: Path
    line: int
    title: str
    input: str
    expected: str

    def __str__(self) -> str:
        return self.title


def cases(path: Path) -> list[Case]:
    return [
        Case(path, line, title, given, expected)
        for line, title, given, expected in read_fixture_file(path)
    ]


def expect(case: Case, got: str) -> None:
    """Assert that ``got`` is the case's expected output (or record it, when updating)."""
    got = got.rstrip("\n") + "\n"
    if UPDATE:
        text = case.path.read_text(encoding="utf-8")
        old = f"{case.title}\n.\n{case.input}.\n{case.expected}.\n"
        new = f"{case.title}\n.\n{case.input}.\n{got}.\n"
        if old not in text:
            raise AssertionError(f"{case.path}:{case.line}: cannot find the case to update")
        case.path.write_text(text.replace(old, new, 1), encoding="utf-8")
        return
    assert got == case.expected, f"{case.path}:{case.line + 1}: {case.title}"
