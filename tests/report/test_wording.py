"""Every verdict a student reads is written for a student: no engine names, no Python, no
markup leaking into the text, wherever the verdict is shown.

The real exam's verdicts are scanned in verification.json, on the page, in report.tex and
in the ``verify`` table. Math is left out of the scan (it is TeX, and ``_`` belongs there);
what remains is the plain text a student reads as sentences.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

from ..conftest import EXAM, ROOT

#: What engine output looks like, and a sentence for a student never holds.
LEAKS = {
    "an @name": re.compile(r"@"),
    "a step id (a / between lowercase words)": re.compile(r"\b[a-z]{2,}(?:-[a-z]+)*/[a-z]{2,}"),
    "a module.name": re.compile(r"\b[a-z][a-z0-9_]*\.[a-z_][a-z0-9_]+\b"),
    "an identifier's _": re.compile(r"_"),
    "a doubled full stop": re.compile(r"\.\."),
    "a Python literal": re.compile(r"\b(True|False|None)\b"),
    "TeX in plain text": re.compile(r"\\text\{|\^\\circ|\\frac|\\mathrm"),
    "markup in plain text": re.compile(r"</?em>|\\emph"),
}


def _leaks(where: str, plain: str) -> list[str]:
    return [f"{where}: {name}: {plain!r}" for name, found in LEAKS.items() if found.search(plain)]


def _without_math(written: str) -> str:
    """The text of a verdict with each ``$...$`` left out."""
    return re.sub(r"\$[^$]*\$", " ", written)


#: Checks whose text quotes what a derivation module writes in Python (a claim's statement
#: and assumptions, a step's reason): those texts do not yet write their math as $...$.
AUTHORED_IN_PYTHON = ("claim-", "step-")


class _Details(HTMLParser):
    """(check id, plain text) of each verdict's detail on a page, MathML left out."""

    def __init__(self) -> None:
        super().__init__()
        self.found: list[tuple[str, str]] = []
        self._check = ""
        self._depth = 0  # inside a detail: how deep
        self._math = 0

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        attributes = dict(attrs)
        classes = (attributes.get("class") or "").split()
        for anchor in (attributes.get("id") or "", (attributes.get("href") or "")[1:]):
            if anchor.startswith("check-"):  # a verdict, or an errata entry linking to one
                self._check = anchor.removeprefix("check-")
        if self._depth:
            self._depth += 1
            self._math += tag == "math"
            if tag in ("em", "strong", "i"):
                self.found[-1] = (self.found[-1][0], self.found[-1][1] + f"<{tag}>")
        elif tag == "span" and ("detail" in classes or "pair" in classes):
            self._depth = 1
            self.found.append((self._check, ""))

    def handle_endtag(self, tag: str) -> None:
        if self._depth:
            self._depth -= 1
            self._math -= tag == "math"

    def handle_data(self, data: str) -> None:
        if self._depth and not self._math:
            self.found[-1] = (self.found[-1][0], self.found[-1][1] + data)


def _tex_verdicts(tex: str) -> list[tuple[str, str]]:
    """(check id, text after the verdict badge) of each verdict of report.tex, math left out."""
    found = []
    for line in tex.splitlines():
        _, badge, after = line.partition("\\ReexVerdict{")
        if badge:
            check = re.search(r"check:([\w-]+)", line)
            plain = _without_math(after.split("}", 1)[1]).replace("\\%", "%").replace("\\_", "_")
            found.append((check[1] if check else "", plain))
    return found


def _json_verdicts(build: Path) -> list[tuple[str, str]]:
    data = json.loads((build / EXAM.stem / "verification.json").read_text())
    return [(c["id"], _without_math(c["detail"])) for c in data["checks"]]


def _page_verdicts(build: Path) -> list[tuple[str, str]]:
    parser = _Details()
    parser.feed((build / EXAM.stem / "index.html").read_text(encoding="utf-8"))
    return parser.found


def _report_verdicts(build: Path) -> list[tuple[str, str]]:
    tex = build / EXAM.stem / "report.tex"
    if not tex.is_file():
        pytest.skip("no report.tex: TeX is not installed")
    return _tex_verdicts(tex.read_text(encoding="utf-8"))


SOURCES = {
    "verification.json": _json_verdicts,
    "page": _page_verdicts,
    "report.tex": _report_verdicts,
}


@pytest.mark.parametrize("where", sorted(SOURCES))
def test_verdicts_read_as_sentences(real_build: Path, where: str) -> None:
    found = SOURCES[where](real_build)
    assert len(found) > 100, f"the scan found almost no verdicts in {where}"
    leaks = [
        leak
        for check, plain in found
        if not check.startswith(AUTHORED_IN_PYTHON)
        for leak in _leaks(f"{where} {check}", plain)
    ]
    assert not leaks, "\n".join(leaks)


def test_derivation_texts_read_as_sentences(real_build: Path) -> None:
    found = _json_verdicts(real_build) + _page_verdicts(real_build)
    leaks = [
        leak
        for check, plain in found
        if check.startswith(AUTHORED_IN_PYTHON)
        for leak in _leaks(check, plain)
    ]
    assert not leaks, "\n".join(leaks)


def test_the_verify_table_reads_as_sentences(tmp_path: Path, warm_cache) -> None:  # type: ignore[no-untyped-def]
    command = [sys.executable, "-m", "reentry_exams", "verify", "--root", str(ROOT)]
    done = subprocess.run(
        [*command, "--build-dir", str(tmp_path), "--cache-dir", str(warm_cache()), str(EXAM)],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    table, _, why = done.stdout.partition("\nwhy:\n")
    literals = [line for line in table.splitlines() if re.search(r"\b(True|False|None)\b", line)]
    assert not literals, "a Python literal in the table:\n" + "\n".join(literals)
    lines = why.splitlines()
    reasons = [
        reason
        for head, reason in zip(lines, lines[1:], strict=False)
        if reason.startswith("  ") and ", claim:" not in head  # claims: see AUTHORED_IN_PYTHON
    ]
    assert len(reasons) >= 10, "the table names no reason for the errata"
    leaks = [leak for line in reasons for leak in _leaks("verify", _without_math(line))]
    assert not leaks, "\n".join(leaks)
