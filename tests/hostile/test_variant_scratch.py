"""A variant killed while it checks its draw leaves nothing where documents are read: its
scratch is in the build folder, and the next run clears it."""

from __future__ import annotations

import os
import secrets
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ..conftest import ROOT
from . import harness

CASES = Path(__file__).with_name("cases")


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """A project of its own (the derivations copied in) with one exam that has a range and
    a figure: checking its variant draws the figure, which takes a while."""
    shutil.copytree(
        ROOT / "derivations", tmp_path / "derivations", ignore=shutil.ignore_patterns("__pycache__")
    )
    (tmp_path / "solutions").mkdir()
    text = (CASES / "plot-from-inputs.md").read_text(encoding="utf-8")
    text = text.replace("```{inputs}\n", "```{inputs}\n:range-K: 40..50 m^2/s\n", 1)
    (tmp_path / "solutions" / "killed.md").write_text(text, encoding="utf-8")
    return tmp_path


def _variant(project: Path, token: str) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", harness.MARKER: token}
    command = [sys.executable, "-m", "reentry_exams", "variant", "--root", str(project)]
    return subprocess.Popen(
        [*command, "--no-cache", "--seed", "1", "killed"],
        cwd=project,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _scratch(project: Path) -> list[Path]:
    """The variant scratch folders in the build folder."""
    return sorted((project / "build" / ".scratch").glob("variant-*"))


@pytest.mark.skipif(sys.platform != "linux", reason="PR_SET_PDEATHSIG is Linux's")
def test_a_killed_variant_leaves_nothing_in_solutions_and_the_next_run_clears_it(
    project: Path,
) -> None:
    solutions = project / "solutions"
    token = secrets.token_hex(8)
    run = _variant(project, token)
    deadline = time.monotonic() + 300
    try:
        # Until the draw is in its scratch folder, being checked.
        while not any((s / "killed-variant-1.md").is_file() for s in _scratch(project)):
            assert run.poll() is None, "the variant ended before its scratch was seen"
            assert time.monotonic() < deadline, "no scratch folder in build/.scratch"
            assert sorted(p.name for p in solutions.iterdir()) == ["killed.md"]
            time.sleep(0.01)
        run.send_signal(signal.SIGKILL)
    finally:
        run.kill()
        run.communicate()
    harness.assert_no_process_left(token)
    assert sorted(p.name for p in solutions.iterdir()) == ["killed.md"]
    (left,) = _scratch(project)  # where the killed run left it: not with the documents

    again = secrets.token_hex(8)
    done = _variant(project, again)
    out, err = done.communicate(timeout=300)
    harness.assert_no_process_left(again)
    assert done.returncode == 0, err
    assert f"removed .scratch/{left.name}/" in err
    assert _scratch(project) == []
    assert sorted(p.name for p in solutions.iterdir()) == ["killed-variant-1.md", "killed.md"]
