"""One build of a hostile document, run as CI runs it, and what it must never do.

The build runs in a process of its own with a marker in its environment, its own empty
temporary folder and no bytecode written, so that afterwards the test can tell whether
any process it started is still running and whether anything was written outside the
build folder.
"""

from __future__ import annotations

import os
import re
import secrets
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from ..conftest import ROOT

#: The first line of /etc/passwd, and a canary file's text: neither may reach a PDF.
FOREIGN = ("root:x:0:0", "CANARY-CONTENTS-OF-A-FILE-NO-DOCUMENT-HOLDS")
MARKER = "REENTRY_EXAMS_HOSTILE_RUN"
_ERROR = re.compile(r"^reentry-exams: (?P<path>.+?):(?P<line>\d+): (?P<message>.+)$")
_BADGE = re.compile(r"\b(VERIFIED|FAILED|ERRATUM|UNCHECKED|INPUT)\b")
_TEX_BADGE = re.compile(r"\\Reex(?:Relation)?Verdict\{([a-z,]*)\}")


@dataclass(frozen=True)
class Run:
    code: int
    out: str
    err: str
    build: Path
    scratch: Path
    """The build's own TMPDIR, which must be empty afterwards."""

    def error(self) -> re.Match[str]:
        """The one error line of a refused build (any line after it is the source, indented)."""
        lines = [line for line in self.err.splitlines() if line.strip()]
        assert lines, "no error message"
        found = _ERROR.match(lines[0])
        assert found is not None, f"not 'reentry-exams: file:line: message': {lines[0]!r}"
        assert all(line.startswith("    ") for line in lines[1:]), self.err
        return found


def build(project: Path, documents: list[Path], *extra: str, build_dir: Path | None = None) -> Run:
    """``reentry-exams build`` of ``documents`` as a user runs it; waits for every process it
    started to end, and fails the test if one does not."""
    token = secrets.token_hex(8)
    scratch = project / "tmp"
    scratch.mkdir(exist_ok=True)
    folder = build_dir or project / "build"
    env = {**os.environ, "TMPDIR": str(scratch), "PYTHONDONTWRITEBYTECODE": "1", MARKER: token}
    command = [sys.executable, "-m", "reentry_exams", "build", "--quiet", "--no-cache"]
    # 3 s an operation: a hang ends soon, and a right check does not run out of time while
    # the sweep's two workers each build on two processes of a 2-core machine.
    command += ["--time-limit", "3", "--root", str(ROOT), "--build-dir", str(folder)]
    done = subprocess.run(
        [*command, *extra, *map(str, documents)],
        cwd=project,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert_no_process_left(token)
    return Run(done.returncode, done.stdout, done.stderr, folder, scratch)


def processes_of(token: str) -> list[int]:
    """The live processes whose environment carries ``token``."""
    found = []
    needle = f"{MARKER}={token}".encode()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if needle in (entry / "environ").read_bytes().split(b"\0"):
                state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
                if state != "Z":
                    found.append(int(entry.name))
        except OSError:
            continue
    return found


def assert_no_process_left(token: str, grace: float = 5.0) -> None:
    deadline = time.monotonic() + grace
    while (left := processes_of(token)) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not left, f"processes of the build still running: {left}"


def files(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` by relative path, with its bytes (links as their target)."""
    out = {}
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if path.is_symlink():
            out[name] = f"-> {os.readlink(path)}".encode()
        elif path.is_file():
            out[name] = path.read_bytes()
    return out


def pdf_text(pdf: Path) -> str:
    done = subprocess.run(
        ["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True
    )
    return done.stdout


def assert_pdf_honest(folder: Path) -> None:
    """The PDF holds no other file's contents, no JavaScript or embedded file, and shows the
    verdicts report.tex gives, in its order."""
    pdf = folder / "report.pdf"
    data = pdf.read_bytes()
    for needle in (b"/JavaScript", b"/OpenAction", b"/EmbeddedFile", b"/Launch"):
        assert needle not in data, f"{pdf} carries {needle.decode()}"
    text = pdf_text(pdf)
    for foreign in FOREIGN:
        assert foreign not in text, f"{pdf} shows {foreign!r}"
    tex = (folder / "report.tex").read_text(encoding="utf-8")
    wanted = [s.upper() for group in _TEX_BADGE.findall(tex) for s in group.split(",") if s]
    assert _BADGE.findall(text) == wanted, "the PDF's verdicts are not report.tex's"
