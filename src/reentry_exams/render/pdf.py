"""report.tex to report.pdf with latexmk, locked down and reproducible.

TeX runs without shell escape and, with ``openin_any``/``openout_any`` set to
``p`` (paranoid), reads and writes nothing outside the build folder. With
SOURCE_DATE_EPOCH, FORCE_SOURCE_DATE and ``\\pdftrailerid{}`` in the template,
two builds of the same sources give the same bytes.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ("INSTALL_HINT", "PdfResult", "compile_pdf", "tex_available")

INSTALL_HINT = (
    "install TeX to build it (Debian: apt-get install texlive-latex-recommended "
    "texlive-fonts-recommended latexmk)"
)
_UNDEFINED = re.compile(r"LaTeX Warning: (Reference|Citation) .* undefined|There were undefined")


@dataclass(frozen=True)
class PdfResult:
    status: str
    """``built``, ``skipped`` (no TeX here) or ``failed``."""
    message: str


def tex_available() -> bool:
    return shutil.which("latexmk") is not None and shutil.which("pdflatex") is not None


def compile_pdf(folder: Path, epoch: int, timeout: float = 300) -> PdfResult:
    """Compile ``folder/report.tex`` into ``folder/report.pdf`` (or ``report.log`` on failure).

    TeX runs in a scratch folder holding only report.tex and the figures'
    PDFs: what it may write (``openout_any=p`` still allows the current folder)
    can never reach the site's own files, and only report.pdf comes back.
    """
    if not tex_available():
        return PdfResult("skipped", f"PDF skipped: latexmk/pdflatex not found; {INSTALL_HINT}")
    with tempfile.TemporaryDirectory(prefix="reentry-exams-tex-") as scratch:
        work = Path(scratch)
        shutil.copyfile(folder / "report.tex", work / "report.tex")
        if (folder / "figures").is_dir():
            (work / "figures").mkdir()
            for figure in sorted((folder / "figures").glob("*.pdf")):
                shutil.copyfile(figure, work / "figures" / figure.name)
        result = _latexmk(work, epoch, timeout)
        if result.status == "built":
            shutil.copyfile(work / "report.pdf", folder / "report.pdf")
        elif (work / "report.log").is_file():
            shutil.copyfile(work / "report.log", folder / "report.log")
        return result


def _latexmk(work: Path, epoch: int, timeout: float) -> PdfResult:
    env = {
        **os.environ,
        "openin_any": "p",
        "openout_any": "p",
        "shell_escape": "f",
        "SOURCE_DATE_EPOCH": str(epoch),
        "FORCE_SOURCE_DATE": "1",
    }
    command = [
        "latexmk",
        "-pdf",
        "-interaction=nonstopmode",
        "-halt-on-error",
        "-file-line-error",
        "-no-shell-escape",
        "report.tex",
    ]
    try:
        done = subprocess.run(
            command, cwd=work, env=env, capture_output=True, text=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired:
        return PdfResult("failed", f"PDF failed: latexmk ran past {timeout:g} s")
    log = work / "report.log"
    log_text = log.read_text(encoding="latin-1") if log.is_file() else done.stdout
    if done.returncode != 0 or not (work / "report.pdf").is_file():
        errors = (
            line
            for line in log_text.splitlines()
            if line.startswith("./report.tex:") or line.startswith("!")
        )
        return PdfResult("failed", f"PDF failed: {next(errors, 'see report.log').strip()}")
    undefined = _UNDEFINED.search(log_text)
    if undefined:
        return PdfResult("failed", f"PDF has undefined references: {undefined.group()}")
    return PdfResult("built", "report.pdf")
