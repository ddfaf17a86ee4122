"""What a pull request writes reaches no log as a command: issue 24, breaches 3 and 6.

A GitHub Actions runner reads every line of a step's stdout and stderr: a line that starts,
after white space, with ``::name ...::`` is a workflow command (``::stop-commands::TOKEN``
turns the tool's own annotations off, ``::warning ...::`` forges one), and so is ``##[name]``
anywhere in a line. A pull request chooses the documents' text and the files' names, so
each command of the course's workflow is run here on such input, as CI runs it (in a
process of its own), and its output read as the runner reads it: the only commands are
the tool's own ``::error`` lines, and no control character, separator or terminal escape
arrives raw. The JUnit XML parses, whatever a label holds.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reentry_exams.cli.new import new_exam
from reentry_exams.visible import visible, visible_json, visible_lines

from ..course import course_repository, git

EXAM = "abc-2030"
#: What a document may put before a line to make it a line of its own, to the reader.
BREAKS = {
    "newline": "\n",
    "line separator": "\u2028",
    "paragraph separator": "\u2029",
    "NEL": "\x85",
}
#: What must not reach a log raw: controls but the newline, DEL, C1, separators, surrogates.
RAW = re.compile("[\x00-\x09\x0b-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")
#: A label with a bell, an OSC 52 clipboard write, hidden text and C1's CSI.
LABEL = "(1\x01\x1b]52;c;UFdORUQ=\x07\x1b[8m\x7f\x9b)"


def commands(text: str) -> list[str]:
    """The name of each workflow command a runner would take from ``text``: a line (split
    at every line break Python knows, more than the runner splits at) that starts, after
    white space, with ``::name ...::``, or that holds ``##[name ...]``."""
    found = []
    for line in text.splitlines():
        rest = line.lstrip()
        if rest.startswith("::") and (end := rest.find("::", 2)) > 0:
            found.append(rest[2:end].split(" ", 1)[0])
        at = line.find("##[")
        if at >= 0 and (close := line.find("]", at)) > 0:
            found.append(line[at + 3 : close].split(" ", 1)[0])
    return found


def assert_safe(text: str, allowed: tuple[str, ...] = ()) -> None:
    """``text`` runs no command but ``allowed`` ones (the tool's own), holds nothing raw."""
    assert [name for name in commands(text) if name not in allowed] == [], text
    assert RAW.search(text) is None, ascii(text)


@pytest.fixture
def course(tmp_path: Path) -> Path:
    """A course repository with one exam (``new``'s skeleton, which verifies), on main."""
    project = tmp_path / "course"
    project.mkdir()
    new_exam(project, EXAM)
    return course_repository(project, real=False)


def run(project: Path, *arguments: str) -> subprocess.CompletedProcess[str]:
    """A command as the workflow runs it, in CI (no progress line rewritten in place)."""
    env = {**os.environ, "CI": "true", "GITHUB_ACTIONS": "true", "PYTHONDONTWRITEBYTECODE": "1"}
    command = [sys.executable, "-m", "reentry_exams", *arguments]
    return subprocess.run(
        command, cwd=project, env=env, capture_output=True, text=True, timeout=300, check=False
    )


def document(project: Path) -> Path:
    return project / "solutions" / f"{EXAM}.md"


@pytest.mark.parametrize("line_break", BREAKS.values(), ids=BREAKS.keys())
@pytest.mark.parametrize("command", ["lint --strict", "verify --no-cache --format github"])
def test_a_malformed_line_starts_no_command(course: Path, line_break: str, command: str) -> None:
    """A line the reader refuses is quoted in the error, but not as a command."""
    path = document(course)
    text = path.read_text(encoding="utf-8")
    row = "LD | 1 | exact | exam data\n"
    # A line of its own to the reader, not to git or GitHub (but after a newline).
    path.write_text(text.replace(row, f"{row[:-1]}{line_break}::stop-commands::PWNED\n"), "utf-8")
    done = run(course, *command.split())
    assert done.returncode == 2, done.stderr
    assert_safe(done.stdout + done.stderr, ("error",) if "github" in command else ())
    error, source = done.stderr.splitlines()  # the error, and the line it is about
    assert re.fullmatch(r"reentry-exams: \S+/solutions/abc-2030\.md:\d+: an input row .*", error)
    assert source == "    \\x3a:stop-commands::PWNED"


@pytest.mark.parametrize(
    "command", ["lint", "verify --no-cache", "verify --no-cache --format github"]
)
def test_a_file_name_is_shown_spelled_out(course: Path, command: str) -> None:
    """A document named to hold a newline and a command is named on one line."""
    name = "a\n::warning title=PWNED::x\x1b[8m.md"
    (course / "solutions" / name).write_text("hello\n", encoding="utf-8")
    done = run(course, *command.split(), f"solutions/{name}")
    assert done.returncode == 2, done.stderr
    assert_safe(done.stdout + done.stderr, ("error",) if "github" in command else ())
    (error,) = done.stderr.splitlines()  # one line, the name in it spelled out
    assert "solutions/a\\n::warning title=PWNED::x\\x1b[8m.md:1: the file name" in error


def test_a_file_name_that_is_no_text_is_shown(course: Path) -> None:
    """A name that is not UTF-8 (a lone surrogate to Python) is an error, no traceback."""
    (course / "solutions" / "\udcff.md").write_text("hello\n", encoding="utf-8")
    done = run(course, "verify", "--format", "github")
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "\\udcff.md:1: the file name" in done.stderr
    assert_safe(done.stdout + done.stderr, ("error",))


def test_a_changed_derivation_is_named_spelled_out(course: Path) -> None:
    """``--changed`` names the derivations that changed; a name is one line of the log."""
    (course / "derivations" / "notes\n::stop-commands::PWNED").write_text("x\n", "utf-8")
    done = run(course, "verify", "--no-cache", "--format", "github", "--changed=main")
    assert done.returncode == 0, done.stderr
    assert "derivations/notes\\n::stop-commands::PWNED changed since main" in done.stderr
    assert_safe(done.stdout + done.stderr)


@pytest.fixture
def labelled(course: Path) -> Path:
    """The exam with its equation (1) labelled with control characters, and failing."""
    path = document(course)
    text = path.read_text(encoding="utf-8")
    text = text.replace("```{equation} (1)\n", f"```{{equation}} {LABEL}\n")
    path.write_text(text.replace("= -D - mg", "= -D - 2mg"), encoding="utf-8")
    git(course, "commit", "-q", "-am", "a label of control characters")
    return course


def test_a_label_keeps_the_junit_xml_valid(labelled: Path) -> None:
    """XML 1.0 holds no C0 character but tab and line breaks, even as a reference."""
    done = run(labelled, "verify", "--no-cache", "--format", "junit")
    assert done.returncode == 1, done.stderr
    assert_safe(done.stdout + done.stderr)
    names = [case.get("name", "") for case in ElementTree.fromstring(done.stdout).iter("testcase")]
    assert "(1\\x01\\x1b]52;c;UFdORUQ=\\x07\\x1b[8m\\x7f\\x9b) line 1 [" in "\n".join(names)


@pytest.mark.parametrize("form", ["github", "table", "sarif", "json"])
def test_a_label_reaches_no_log_raw(labelled: Path, form: str) -> None:
    done = run(labelled, "verify", "--no-cache", "--format", form)
    assert done.returncode == 1, done.stderr
    assert_safe(done.stdout + done.stderr, ("error",) if form == "github" else ())
    if form == "github":
        assert done.stdout.startswith("::error file=solutions/abc-2030.md,line=")
    if form == "json":  # every value kept: the label is the document's, escaped as JSON
        (exam,) = json.loads(done.stdout)["exams"]
        assert LABEL in {check["ref"] for check in exam["checks"]}
    if form == "sarif":
        json.loads(done.stdout)


#: Any text, lone surrogates too (a file name that is not UTF-8), but no surrogate pair,
#: which JSON reads back as the one character it encodes.
ANY_TEXT = st.text(st.characters(exclude_categories=()), max_size=40).filter(
    lambda text: re.search("[\ud800-\udbff][\udc00-\udfff]", text) is None
)


@settings(max_examples=300, derandomize=True, deadline=None)
@given(ANY_TEXT, st.sampled_from(["", " ", "\u00a0", "\t", "\u3000"]))
def test_a_visible_value_is_one_line_and_no_command(text: str, before: str) -> None:
    shown = visible(before + text)
    assert len(shown.splitlines()) <= 1 and commands(shown) == []
    assert_safe(shown)
    assert commands(visible_lines(f"{text}\n{before}::{text}")) == []


@settings(max_examples=300, derandomize=True, deadline=None)
@given(st.recursive(ANY_TEXT, lambda inner: st.lists(inner, max_size=3), max_leaves=6))
def test_visible_json_keeps_every_value(value: object) -> None:
    text = visible_json(json.dumps({"v": value}, indent=2, ensure_ascii=False))
    assert json.loads(text) == {"v": value}
    assert_safe(text)


def test_ordinary_text_is_unchanged() -> None:
    for text in ("(28) line 2: $\\rho = \\rho_0 e^{-h/H}$ – 6157 m/s, 4.4 %", "a::b", "#[x]"):
        assert visible(text) == text
