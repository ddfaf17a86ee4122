"""report.tex to report.pdf with pdflatex, locked down and reproducible.

pdflatex runs pass after pass until its cross-references have settled, which is decided by
what the passes write, never by the clock (:func:`_passes`). TeX runs without shell escape
and, with ``openin_any``/``openout_any`` set to ``p`` (paranoid), reads and writes nothing
outside its scratch folder, which holds only report.tex and the figures. Each pass runs
under :mod:`.texguard`, in a process group that a time limit or the build's own death kills
whole. With SOURCE_DATE_EPOCH, FORCE_SOURCE_DATE and ``\\pdftrailerid{}`` in the template,
two builds of the same sources give the same bytes.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ("INSTALL_HINT", "PdfResult", "compile_pdf", "tex_available")

INSTALL_HINT = (
    "install TeX to build it (Debian: apt-get install texlive-latex-recommended "
    "texlive-fonts-recommended)"
)
_UNDEFINED = re.compile(r"LaTeX Warning: (Reference|Citation) .* undefined|There were undefined")


@dataclass(frozen=True)
class PdfResult:
    status: str
    """``built``, ``skipped`` (no TeX here) or ``failed``."""
    message: str
    source_line: int | None = None
    """For a TeX error: the line of the document whose rendering TeX stopped at (report.tex
    marks each block's and equation line's origin with a ``% reentry-exams line N``)."""
    tex_line: int | None = None
    """For a TeX error: the line of report.tex, a secondary hint."""


_TEX_LINE = re.compile(r"^\./report\.tex:(?P<line>\d+): (?P<message>.*)$")
_ORIGIN = re.compile(r"^% reentry-exams line (\d+)$")


def _origin(tex: str, line: int) -> int | None:
    """The document line whose rendering report.tex line ``line`` belongs to: the last mark
    at or before it."""
    for text in reversed(tex.splitlines()[:line]):
        found = _ORIGIN.match(text)
        if found:
            return int(found[1])
    return None


def tex_available() -> bool:
    return shutil.which("pdflatex") is not None


def compile_pdf(
    folder: Path, epoch: int, timeout: float = 300, scratch: Path | None = None
) -> PdfResult:
    """Compile ``folder/report.tex`` into ``folder/report.pdf`` (or ``report.log`` on failure).

    TeX runs in a folder of its own under ``scratch`` (the build's, so that a killed build's
    leftovers are found and removed by the next) holding only report.tex and the figures'
    PDFs: what it may write (``openout_any=p`` still allows the current folder) can never
    reach the site's own files, and only report.pdf comes back.
    """
    if not tex_available():
        return PdfResult("skipped", f"PDF skipped: pdflatex not found; {INSTALL_HINT}")
    if scratch is not None:
        scratch.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="tex-", dir=scratch) as own:
        work = Path(own)
        shutil.copyfile(folder / "report.tex", work / "report.tex")
        if (folder / "figures").is_dir():
            (work / "figures").mkdir()
            for figure in sorted((folder / "figures").glob("*.pdf")):
                shutil.copyfile(figure, work / "figures" / figure.name)
        result = _passes(work, epoch, timeout)
        if result.status == "built":
            shutil.copyfile(work / "report.pdf", folder / "report.pdf")
        elif (work / "report.log").is_file():
            shutil.copyfile(work / "report.log", folder / "report.log")
        return result


#: The passes of pdflatex one compilation may take (latexmk's limit too): a report whose
#: cross-references still change after so many never settles.
MAX_PASSES = 5
#: What a pass writes that no later pass reads: the compilation's products.
_PRODUCTS = frozenset({"report.pdf", "report.log"})
_PDFLATEX = (
    "pdflatex",
    "-interaction=nonstopmode",
    "-halt-on-error",
    "-file-line-error",
    "-no-shell-escape",
    "report.tex",
)


def _read_back(work: Path) -> dict[str, bytes]:
    """What a pass of pdflatex leaves for the next one to read (report.aux, report.toc,
    report.out): every file of ``work`` but the PDF and the log, with its bytes."""
    return {
        path.name: path.read_bytes()
        for path in sorted(work.iterdir())
        if path.is_file() and path.name not in _PRODUCTS
    }


def _passes(work: Path, epoch: int, timeout: float) -> PdfResult:
    """pdflatex on report.tex, pass after pass, until a pass writes back exactly the
    cross-references, table of contents and outlines it read.

    Whether another pass is needed is decided by the files' contents alone. latexmk,
    which decided it before, takes a file whose size and time stamp (in whole seconds)
    have not changed for unchanged: when a pass rewrote report.toc at the same size within
    the second the pass before had written it, latexmk stopped a pass short, and the table
    of contents was a page off.
    """
    env = {
        **os.environ,
        "openin_any": "p",
        "openout_any": "p",
        "shell_escape": "f",
        "SOURCE_DATE_EPOCH": str(epoch),
        "FORCE_SOURCE_DATE": "1",
    }
    command = [sys.executable, "-m", "reentry_exams.render.texguard", *_PDFLATEX]
    deadline = time.monotonic() + timeout
    read = _read_back(work)
    for _ in range(MAX_PASSES):
        guard = subprocess.Popen(
            command, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
        )
        try:
            stdout, _ = guard.communicate(timeout=max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            guard.terminate()  # the guard kills pdflatex's whole process group
            guard.communicate()
            return PdfResult("failed", f"PDF failed: pdflatex ran past {timeout:g} s")
        if guard.returncode != 0 or not (work / "report.pdf").is_file():
            return _outcome(work, stdout, failed=True)
        written = _read_back(work)
        if written == read:
            return _outcome(work, stdout, failed=False)
        read = written
    return PdfResult(
        "failed",
        f"PDF failed: its cross-references still changed after {MAX_PASSES} passes of pdflatex",
    )


def _outcome(work: Path, stdout: str, *, failed: bool) -> PdfResult:
    """What the last pass's log says: TeX's first error, an undefined reference, or a PDF."""
    log = work / "report.log"
    log_text = log.read_text(encoding="latin-1") if log.is_file() else stdout
    if failed:
        errors = (
            line
            for line in log_text.splitlines()
            if line.startswith("./report.tex:") or line.startswith("!")
        )
        first = next(errors, "see report.log").strip()
        at = _TEX_LINE.match(first)
        if at is None:
            return PdfResult("failed", f"PDF failed: {first}")
        tex_line = int(at["line"])
        source = _origin((work / "report.tex").read_text(encoding="utf-8"), tex_line)
        return PdfResult("failed", f"PDF failed: {at['message']}", source, tex_line)
    undefined = _UNDEFINED.search(log_text)
    if undefined:
        return PdfResult("failed", f"PDF has undefined references: {undefined.group()}")
    return PdfResult("built", "report.pdf")
