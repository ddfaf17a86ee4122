"""report.tex through the real TeX: its passes of pdflatex compile it cleanly and
reproducibly, and the PDF holds the exam. Skips, with the reason, only when TeX or poppler
is not installed."""

from __future__ import annotations

import calendar
import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from reentry_exams.render import pdf

from ..conftest import EXAM
from .conftest import EXAM_ID


def _exam_titles() -> list[str]:
    """The titles of the exam's four numbered questions, read from the solution's headings."""
    titles = re.findall(r"^# ([1-9]\d* .+?) \{#[^}]*\}\s*$", EXAM.read_text("utf-8"), re.M)
    assert len(titles) == 4, f"expected the exam's four question headings, found {titles}"
    return titles


def _exam_date() -> str:
    found = re.search(r"^:date: (\S+)$", EXAM.read_text("utf-8"), re.M)
    assert found is not None
    return found[1]


def _squash(text: str) -> str:
    return re.sub(r"\s+", " ", text.replace("\u00ad", "")).strip()


def test_report_tex_compiles_cleanly(
    site: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    if not pdf.tex_available():
        pytest.skip("pdflatex is not installed: cannot compile report.tex")
    built = site / EXAM_ID
    assert (built / "report.pdf").is_file(), (
        "the build wrote no report.pdf although TeX is installed"
    )
    assert (built / "report.pdf").stat().st_size > 0

    folder = tmp_path / EXAM_ID
    shutil.copytree(built, folder)
    for stale in ("report.pdf", "report.aux", "report.log", "report.toc", "report.out"):
        (folder / stale).unlink(missing_ok=True)
    # max_print_line: keep each log message on one line, so the searches below see it whole
    monkeypatch.setenv("max_print_line", "10000")
    # The build's own passes, in this folder, so that their log stays to be read; with the
    # build's SOURCE_DATE_EPOCH the PDF must come out the same, byte for byte.
    epoch = calendar.timegm(time.strptime(_exam_date(), "%Y-%m-%d"))
    result = pdf._passes(folder, epoch, 600)
    log_path = folder / "report.log"
    log = log_path.read_text("latin-1") if log_path.is_file() else ""
    assert result.status == "built", f"{result.message}\n{log[-3000:]}"
    assert (folder / "report.pdf").is_file()
    errors = [line for line in log.splitlines() if line.startswith("! ")]
    assert not errors, "TeX errors:\n" + "\n".join(errors)
    undefined = [
        line
        for line in log.splitlines()
        if re.search(r"undefined", line, re.I)
        and re.search(r"reference|citation|label|cite", line, re.I)
    ]
    assert not undefined, "undefined references or citations:\n" + "\n".join(undefined)
    dangling = [
        line for line in log.splitlines() if "has been referenced but does not exist" in line
    ]
    assert not dangling, "PDF links to missing destinations:\n" + "\n".join(dangling)
    rerun = [line for line in log.splitlines() if "Rerun to get" in line]
    assert not rerun, "labels still changing after the last pass:\n" + "\n".join(rerun)
    assert (folder / "report.pdf").read_bytes() == (built / "report.pdf").read_bytes(), (
        "a second compilation of report.tex gives another PDF"
    )


def _poppler(site: Path, tool: str, *arguments: str) -> str:
    """What poppler's ``tool`` (pdftotext, pdfinfo) prints of the session build's report.pdf
    (skips without TeX or the tool)."""
    if not pdf.tex_available():
        pytest.skip("pdflatex is not installed: the build writes no report.pdf")
    found = shutil.which(tool)
    if found is None:
        pytest.skip(f"{tool} is not installed: cannot read the PDF")
    report = site / EXAM_ID / "report.pdf"
    assert report.is_file(), "the build wrote no report.pdf although TeX is installed"
    return subprocess.run(
        [found, "-enc", "UTF-8", str(report), *arguments],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    ).stdout


def _pdf_text(site: Path) -> str:
    """The text of the session build's report.pdf, as pdftotext reads it."""
    return _poppler(site, "pdftotext", "-")


def test_report_pdf_has_the_exam_sections(site: Path) -> None:
    flat = _squash(_pdf_text(site))
    for title in [*_exam_titles(), "Errata"]:
        assert _squash(title) in flat, f"the PDF text lacks the heading {title!r}"


def test_the_pdfs_paragraphs_keep_their_breaks(site: Path) -> None:
    """No sentence runs into the next paragraph's first word ("relative).Impact speed")."""
    joined = re.findall(r"\S*[a-z)]\.[A-Z][a-z]+", _pdf_text(site))
    assert not joined, f"paragraphs run together in the PDF: {joined}"


def test_the_pdf_shows_report_tex_verdicts_and_nothing_foreign(site: Path) -> None:
    # Every verdict badge of the PDF's text, in order, is one report.tex asks for: nothing
    # in the document redefined them; and the PDF embeds no file and no JavaScript.
    if shutil.which("pdftotext") is None:
        pytest.skip("pdftotext is not installed: cannot read the PDF's text")
    from ..hostile.harness import assert_pdf_honest

    assert_pdf_honest(site / EXAM_ID)


def test_report_pdf_metadata_has_the_exams_title_and_authors(site: Path) -> None:
    info = _poppler(site, "pdfinfo")
    fields = dict(re.findall(r"^(\w+):\s*(.*?)\s*$", info, re.M))
    source = EXAM.read_text("utf-8")
    course = re.search(r"^:course: (.+)$", source, re.M)
    authors = re.search(r"^:authors: (.+)$", source, re.M)
    assert course is not None and authors is not None
    assert fields.get("Title") == f"{course[1]}: exam of {_exam_date()}", info
    assert fields.get("Author") == authors[1], info
