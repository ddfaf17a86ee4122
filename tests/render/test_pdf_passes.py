"""report.pdf is done when its cross-references have settled, whatever the clock says.

Each pass of pdflatex reads what the last one wrote (report.aux, report.toc): here the table
of contents, written by one pass, moves every section down a page in the next. Whether
another pass is needed is decided by those files' contents. A decision by their time
stamps, which have whole seconds, stops one pass short whenever two passes rewrite them
within the same second: the table of contents is then a page off, and the PDF is not the
one the same sources give on another run.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

from reentry_exams.render import pdf

#: Enough sections that the table of contents takes most of a page; fewer than ten pages,
#: so that a page number keeps its width (and report.toc its size) from one pass to the next.
_SECTIONS = "\n".join(f"\\section{{Section {n}}}\n" + "Words. " * 25 for n in range(1, 31))
_DOCUMENT = f"""\\documentclass{{article}}
\\pdftrailerid{{}}
\\begin{{document}}
\\tableofcontents
{_SECTIONS}
\\end{{document}}
"""
#: One fixed time, in seconds since the epoch.
_STAMP = 1_000_000_000
#: pdflatex as it behaves when its passes follow one another within one second: what a
#: pass writes for the next keeps the time stamp the last pass gave it.
_SAME_SECOND = """#!{python}
import os, subprocess, sys
code = subprocess.call([{real!r}, *sys.argv[1:]])
for name in os.listdir("."):
    if name.endswith((".aux", ".toc", ".out")):
        os.utime(name, ({stamp}, {stamp}))
sys.exit(code)
"""


def _compile(folder: Path, scratch: Path) -> bytes:
    (folder / "report.pdf").unlink(missing_ok=True)
    result = pdf.compile_pdf(folder, 1366243200, scratch=scratch)
    assert result.status == "built", result.message
    return (folder / "report.pdf").read_bytes()


def test_the_passes_end_when_the_files_settle_not_when_their_times_say(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = shutil.which("pdflatex")
    if real is None or not pdf.tex_available():
        pytest.skip("TeX is not installed: no report.pdf to compile")
    folder = tmp_path / "report"
    folder.mkdir()
    (folder / "report.tex").write_text(_DOCUMENT, encoding="utf-8")
    settled = _compile(folder, tmp_path / "scratch")

    tools = tmp_path / "bin"
    tools.mkdir()
    wrapper = tools / "pdflatex"
    wrapper.write_text(_SAME_SECOND.format(python=sys.executable, real=real, stamp=_STAMP))
    wrapper.chmod(0o755)
    monkeypatch.setenv("PATH", f"{tools}{os.pathsep}{os.environ.get('PATH', '')}")
    assert shutil.which("pdflatex") == str(wrapper)

    assert _compile(folder, tmp_path / "scratch") == settled, (
        "with every pass within one second, report.pdf stopped before its references settled"
    )
