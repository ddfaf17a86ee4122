"""`verify --changed=REF` checks REF's version of each changed document too: a line it
verified that this version leaves unchecked is a warning (issue 21, hole 9), in the
workflow commands and in the plain output, and the exit status is not changed by it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import HEADER
from ..course import course_repository, git

RIGHT = r"m\frac{dV}{dt} = -D - mg\sin(\gamma)"
WRONG = r"m\frac{dV}{dt} = -D + mg\sin(\gamma)"
SHORTHAND = "unchecked the document's own shorthand"


def _equation(first: str, binding: str, reason: str = SHORTHAND) -> str:
    """Equation (1): line 1 as given, line 2 unchecked on every commit."""
    return (
        "```{equation} (1)\n"
        f":1: {binding}\n"
        f":2: {reason}\n"
        f"{first}\n"
        r"\frac{dh}{dt} = V\sin\gamma" + "\n"
        "```\n"
    )


@pytest.fixture
def course(tmp_path: Path) -> Path:
    """A course whose main has one small document: line 1 of (1) verified, line 2
    unchecked; then a branch ``pr`` to edit on."""
    root = tmp_path / "course"
    (root / "solutions").mkdir(parents=True)
    _write(root, _equation(RIGHT, "gliding/eom[1]"))
    course_repository(root, real=False)
    git(root, "checkout", "-q", "-b", "pr")
    return root


def _write(root: Path, body: str, above: str = "") -> Path:
    path = root / "solutions" / "test-exam.md"
    path.write_text(HEADER + above + body, encoding="utf-8")
    return path


def _verify(root: Path, capsys, *arguments: str) -> tuple[int, str, str]:  # type: ignore[no-untyped-def]
    cache = ["--cache-dir", str(root.parent / "cache")]
    code = main(["verify", "--quiet", "--root", str(root), *cache, "--changed=main", *arguments])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _line_of(path: Path, text: str) -> int:
    return path.read_text(encoding="utf-8").splitlines().index(text) + 1


def test_a_wrong_line_rebound_unchecked_is_a_warning_on_its_line(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = _write(course, _equation(WRONG, "unchecked it is a rearrangement"))
    git(course, "commit", "-q", "-am", "the wrong line, unchecked")
    at = _line_of(path, WRONG)
    code, out, err = _verify(course, capsys, "--format", "github")
    assert code == 0  # a warning: the exit status is the checks' own
    assert out.splitlines() == [
        f"::warning file=solutions/test-exam.md,line={at},title=(1) line 1 no longer checked "
        "(test-exam)::(1), line 1: was verified on main, now unchecked. It is a rearrangement."
    ]
    assert f"solutions/test-exam.md:{at}: warning: (1), line 1: was verified on main, now " in err
    assert "main's version: " in err  # the base's version was checked, and said so


def test_the_plain_output_says_it_after_the_summary(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = _write(course, _equation(WRONG, "unchecked it is a rearrangement"))
    at = _line_of(path, WRONG)  # not committed: the working tree is what is checked
    code, out, _ = _verify(course, capsys)
    assert code == 0
    summary, warning = out.splitlines()
    assert summary.startswith("test-exam: equations: 2 unchecked -> ")
    assert warning == (
        f"solutions/test-exam.md:{at}: warning: (1), line 1: was verified on main, now unchecked"
    )


def test_an_edit_above_the_line_moves_the_warning_with_it(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """Checks are matched by id, not by line: two paragraphs above move the line."""
    above = "A first paragraph.\n\nAnd a second one.\n\n"
    path = _write(course, _equation(RIGHT, "unchecked obvious"), above)
    code, out, _ = _verify(course, capsys, "--format", "github")
    assert code == 0
    (command,) = out.splitlines()
    assert command.startswith(
        f"::warning file=solutions/test-exam.md,line={_line_of(path, RIGHT)},"
    )


def test_a_line_unchecked_on_main_and_still_unchecked_says_nothing(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _write(course, _equation(RIGHT, "gliding/eom[1]", "unchecked a reason reworded"))
    for arguments in ((), ("--format", "github")):
        code, out, err = _verify(course, capsys, *arguments)
        assert code == 0
        assert "was verified on main" not in out + err and "::warning" not in out
    assert "warning:" not in err


def test_a_wrong_line_left_bound_is_an_error_and_nothing_lapsed(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _write(course, _equation(WRONG, "gliding/eom[1]"))
    code, out, _ = _verify(course, capsys, "--format", "github")
    assert code == 1
    assert [line.split(" ", 1)[0] for line in out.splitlines()] == ["::error"]


def test_json_sarif_and_junit_say_it_too(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _write(course, _equation(WRONG, "unchecked it is a rearrangement"))
    _, out, _ = _verify(course, capsys, "--format", "json")
    (exam,) = json.loads(out)["exams"]
    assert exam["lapsed"] == [
        {
            "id": "equation-1-1-1",
            "was": "verified",
            "now": "unchecked",
            "base": "main",
            "message": "(1), line 1: was verified on main, now unchecked",
        }
    ]
    _, out, _ = _verify(course, capsys, "--format", "sarif")
    (result,) = json.loads(out)["runs"][0]["results"]
    assert (result["ruleId"], result["level"]) == ("no-longer-checked", "warning")
    assert result["message"]["text"].startswith("(1), line 1: was verified on main, now ")
    _, out, _ = _verify(course, capsys, "--format", "junit")
    assert 'message="(1), line 1: was verified on main, now unchecked. It is' in out


def test_the_base_run_writes_nothing_into_the_build_folder(course: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    _write(course, _equation(WRONG, "unchecked it is a rearrangement"))
    _verify(course, capsys)
    written = sorted(
        p.relative_to(course / "build").as_posix() for p in (course / "build").rglob("*")
    )
    assert written == [".lock", "test-exam", "test-exam/verification.json"]
    verdicts = json.loads((course / "build/test-exam/verification.json").read_text("utf-8"))
    assert {c["status"] for c in verdicts["checks"]} == {"unchecked"}  # this version's own


def test_a_base_version_this_engine_cannot_read_is_said_and_not_compared(
    tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    root = tmp_path / "course"
    (root / "solutions").mkdir(parents=True)
    _write(root, "```{equashun} (1)\n```\n")
    course_repository(root, real=False)
    _write(root, _equation(RIGHT, "unchecked obvious"))
    code, out, err = _verify(root, capsys)
    assert code == 0 and "warning:" not in out
    assert (
        "--changed: main's version of test-exam cannot be read (line 32: unknown directive" in err
    )
    assert "its checks are not compared" in err
