"""Progress of a long run: a rewritten line on a terminal, plain lines in a log."""

from __future__ import annotations

import io

from reentry_exams.cli import progress
from reentry_exams.cli.progress import Progress


def test_in_a_log_it_prints_plain_lines_at_each_tenth() -> None:
    stream = io.StringIO()
    ticks = Progress(stream, live=False)
    for done in range(1, 74):
        ticks(done, 73, "ae4870b-2013-04-18")
    ticks.close()
    lines = stream.getvalue().splitlines()
    assert 10 <= len(lines) <= 11
    assert lines[-1].startswith("73 of 73 tasks done (ae4870b-2013-04-18), ")
    assert "\r" not in stream.getvalue() and "\x1b" not in stream.getvalue()


def test_on_a_terminal_one_line_is_rewritten_and_cleared() -> None:
    stream = io.StringIO()
    ticks = Progress(stream, live=True)
    ticks(1, 2, "derivations")
    ticks(2, 2, "figures")
    ticks.close()
    text = stream.getvalue()
    assert "\n" not in text and text.count("\r") == 4  # two lines, then one cleared
    assert "[1/2] derivations, " in text and "[2/2] figures, " in text
    assert text.endswith("\r") and text.split("\r")[-2].strip() == ""


def test_under_ci_or_into_a_file_it_is_never_live(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.delenv("CI", raising=False)
    monkeypatch.setenv("TERM", "xterm")
    assert progress._live(Terminal())
    assert not progress._live(io.StringIO())
    monkeypatch.setenv("CI", "true")
    assert not progress._live(Terminal())
