"""Ctrl-C stops any command with one line and writes nothing half; ``new`` takes no id with
a line break (issue 24, tracebacks and unclear errors).

Ctrl-C is SIGINT to the terminal's whole process group: the command and every worker it
started. Each run here starts in a group of its own, waits until the command says it has
started the stage, and signals the group, as a terminal does.
"""

from __future__ import annotations

import os
import secrets
import selectors
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT
from . import harness

EXAM = "interrupted"
#: An exam with checks, a figure and a PDF (the document of the kill test).
DOCUMENT = (Path(__file__).with_name("cases") / "plot-from-inputs.md").read_text(encoding="utf-8")
CHANGED = DOCUMENT.replace("The velocity law:", "The velocity law, reworded:")
REAL = "ae4870b-2013-04-18"


def _interrupted(command: list[str], cwd: Path, started: str) -> tuple[int, str]:
    """Run ``command`` until it says ``started``, then Ctrl-C it; its exit status and what
    it said (stdout and stderr). Fails if a process it started outlives it."""
    token = secrets.token_hex(8)
    env = {**os.environ, "CI": "true", "PYTHONDONTWRITEBYTECODE": "1", harness.MARKER: token}
    run = subprocess.Popen(
        [sys.executable, "-m", "reentry_exams", *command],
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,  # a group of its own, which the terminal would signal
    )
    assert run.stdout is not None
    said = ""
    with selectors.DefaultSelector() as waiting:
        waiting.register(run.stdout, selectors.EVENT_READ)
        deadline = time.monotonic() + 240
        while started not in said and time.monotonic() < deadline and run.poll() is None:
            if waiting.select(timeout=1):
                said += run.stdout.readline()
    assert started in said, f"never said {started!r}: {said}"
    os.killpg(run.pid, signal.SIGINT)
    rest = run.stdout.read()
    code = run.wait(timeout=120)
    harness.assert_no_process_left(token, grace=30)
    return code, said + rest


def _assert_one_line(code: int, err: str) -> None:
    assert code == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.splitlines()[-1] == "reentry-exams: interrupted", err


@pytest.mark.skipif(sys.platform != "linux", reason="the workers' signals are Linux's")
def test_ctrl_c_stops_a_build_in_each_stage_and_keeps_the_last(tmp_path: Path) -> None:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / f"{EXAM}.md"
    document.write_text(DOCUMENT, encoding="utf-8")
    build = ["build", "--no-cache", "--root", str(ROOT), "--build-dir", str(tmp_path / "build")]
    subprocess.run([sys.executable, "-m", "reentry_exams", *build, str(document)], check=True,
                   capture_output=True, cwd=tmp_path, timeout=240)  # fmt: skip
    before = harness.files(tmp_path / "build")
    document.write_text(CHANGED, encoding="utf-8")
    stages = ["checking derivations", "compiling report.pdf"]
    if not any((Path(p) / "pdflatex").exists() for p in os.environ["PATH"].split(":")):
        stages.pop()
    for stage in stages:  # the checks on their workers, then TeX
        _assert_one_line(*_interrupted([*build, str(document)], tmp_path, stage))
        assert harness.files(tmp_path / "build") == before, f"stopped at {stage!r}"


@pytest.mark.skipif(sys.platform != "linux", reason="the workers' signals are Linux's")
def test_ctrl_c_stops_a_variant_and_writes_none(tmp_path: Path) -> None:
    out = tmp_path / "variants"
    out.mkdir()
    command = ["variant", REAL, "--seed", "3", "--no-cache", "--root", str(ROOT)]
    _assert_one_line(*_interrupted([*command, "--out", str(out)], tmp_path, "checking"))
    assert list(out.iterdir()) == []


@pytest.mark.skipif(sys.platform != "linux", reason="the workers' signals are Linux's")
def test_ctrl_c_stops_serve_and_its_server(tmp_path: Path) -> None:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / f"{EXAM}.md"
    document.write_text(DOCUMENT, encoding="utf-8")
    command = ["serve", "--no-pdf", "--port", "0", "--root", str(ROOT), str(document)]
    command += ["--build-dir", str(tmp_path / "build")]
    _assert_one_line(*_interrupted(command, tmp_path, "serving http://127.0.0.1:"))


@pytest.mark.parametrize("exam_id", ["abc-2030\n", "abc-2030\n\n", "abc-2030\r", "\nabc-2030"])
def test_an_exam_id_with_a_line_break_is_refused(tmp_path: Path, capsys, exam_id: str) -> None:  # type: ignore[no-untyped-def]
    assert main(["new", exam_id, "--root", str(tmp_path)]) == 2
    (error,) = capsys.readouterr().err.splitlines()
    assert error == (
        f"reentry-exams: {exam_id!r} is not an exam id: lower-case letters and digits, words "
        "joined by hyphens (it names the document and its folder of the site), e.g. "
        "ae4870b-2014-01-30"
    )
    assert not (tmp_path / "solutions").exists() or not list((tmp_path / "solutions").iterdir())
