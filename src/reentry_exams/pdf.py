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
from dataclasses import dataclass
from pathlib import Path

__all__ = ("INSTALL_HINT", "PdfResult", "compile_pdf", "tex_available")

INSTALL_HINT = (
    "install TeX to build it (Debian: apt-get install texlive-latex-recommended "
    "texlive-fonts-recommended latexmk)"
)
_UNDEFINED = re.compile(r"LaTeX Warning: (Reference|Citation) .* undefined|There were undefined")
_KEEP = {"report.tex", "report.pdf"}


@dataclass(frozen=True)
class PdfResult:
    status: str
    """``built``, ``skipped`` (no TeX here) or ``failed``."""
    message: str


def tex_available() -> bool:
    return shutil.which("latexmk") is not None and shutil.which("pdflatex") is not None


def compile_pdf(folder: Path, epoch: int, timeout: float = 300) -> PdfResult:
    """Compile ``folder/report.tex``; leave report.pdf, or report.log when it fails."""
    if not tex_available():
        return PdfResult("skipped", f"PDF skipped: latexmk/pdflatex not found; {INSTALL_HINT}")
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
            command,
            cwd=folder,
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout,
            check=False,
        )
    except subprocess.TimeoutExpired:
        return PdfResult("failed", f"PDF failed: latexmk ran past {timeout:g} s")
    log = folder / "report.log"
    log_text = log.read_text(encoding="latin-1") if log.is_file() else done.stdout
    if done.returncode != 0 or not (folder / "report.pdf").is_file():
        first_error = next(
            (
                line
                for line in log_text.splitlines()
                if line.startswith("./report.tex:") or line.startswith("!")
            ),
            "see report.log",
        )
        _clean(folder, keep_log=True)
        return PdfResult("failed", f"PDF failed: {first_error.strip()}")
    undefined = _UNDEFINED.search(log_text)
    if undefined:
        _clean(folder, keep_log=True)
        return PdfResult("failed", f"PDF has undefined references: {undefined.group()}")
    _clean(folder, keep_log=False)
    return PdfResult("built", "report.pdf")


def _clean(folder: Path, keep_log: bool) -> None:
    """Drop latexmk's intermediate files, which hold dates and paths."""
    for path in folder.iterdir():
        if path.is_file() and path.name.startswith("report.") and path.name not in _KEEP:
            if keep_log and path.name == "report.log":
                continue
            path.unlink()
