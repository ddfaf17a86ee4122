"""A build killed at any moment loses nothing: the last build stays whole, the next one
cleans up, and no process outlives the build.

The build is killed outright (SIGKILL, as the out-of-memory killer or a cancelled CI job
would), at moments spread over one build's duration: during the checks, the figures and
the PDF. Each time, build/<exam>/ must be exactly the last whole build, of the document
before the change or after it, never a mixture nor missing.
"""

from __future__ import annotations

import os
import random
import secrets
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ..conftest import ROOT
from . import harness

EXAM = "killed"
#: An exam with checks, a figure and a PDF: enough to be killed in each stage.
DOCUMENT = (Path(__file__).with_name("cases") / "plot-from-inputs.md").read_text(encoding="utf-8")
CHANGED = DOCUMENT.replace("The velocity law:", "The velocity law, reworded:")
KILLS = 5


def _start(project: Path, token: str) -> subprocess.Popen[bytes]:
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", harness.MARKER: token}
    command = [sys.executable, "-m", "reentry_exams", "build", "--quiet", "--no-cache"]
    command += ["--root", str(ROOT), "--build-dir", str(project / "build")]
    return subprocess.Popen(
        [*command, str(project / "solutions" / f"{EXAM}.md")],
        cwd=project,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


def _build(project: Path) -> float:
    """One whole build; its duration."""
    token = secrets.token_hex(8)
    started = time.monotonic()
    assert _start(project, token).wait(120) in (0, 1)
    harness.assert_no_process_left(token)
    return time.monotonic() - started


def _state(project: Path) -> dict[str, bytes]:
    return harness.files(project / "build" / EXAM)


@pytest.mark.skipif(sys.platform != "linux", reason="PR_SET_PDEATHSIG is Linux's")
def test_a_killed_build_loses_nothing(tmp_path: Path) -> None:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / f"{EXAM}.md"
    document.write_text(DOCUMENT)
    duration = _build(tmp_path)
    before = _state(tmp_path)
    assert "report.pdf" in before or "report.tex" in before
    document.write_text(CHANGED)
    seen = []
    rng = random.Random(int(os.environ.get("REENTRY_EXAMS_KILL_SEED", "0")) or None)
    for kill in range(KILLS):
        # One moment in each fifth of a build: the checks first, the PDF last.
        moment = duration * (kill + rng.random()) / KILLS
        token = secrets.token_hex(8)
        build = _start(tmp_path, token)
        time.sleep(moment)
        build.send_signal(signal.SIGKILL)
        build.wait()
        harness.assert_no_process_left(token)
        seen.append((round(moment, 2), _state(tmp_path)))
    _build(tmp_path)
    after = _state(tmp_path)
    assert after != before, "the changed document did not change the build"
    for moment, state in seen:
        assert state in (before, after), f"killed at {moment} s: build/{EXAM}/ is neither build"
    leftovers = [p.name for p in (tmp_path / "build").iterdir() if p.name.startswith(".")]
    assert sorted(leftovers) in ([".lock"], [".lock", ".scratch"]), leftovers
    scratch = tmp_path / "build" / ".scratch"
    assert not scratch.exists() or not list(scratch.iterdir())
