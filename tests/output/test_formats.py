"""`verify --format json|github|junit|sarif`, for the real exam and a failing document,
each read back as its platform reads it: JSON, workflow commands, a JUnit reader, and the
published SARIF schema."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import jsonschema
import pytest
from junitparser import Failure, JUnitXml, Skipped

from reentry_exams.cli import main

from ..conftest import EXAM, ROOT, inserted_above

FIXTURES = Path(__file__).with_name("fixtures")
FAILING = """
Here the document is wrong: $V = 2 V${=identity}, and so is

```{equation} (1)
:1: identity
D = D + L
```
"""
_COMMAND = re.compile(
    r"^::(?P<level>error|warning) file=(?P<file>[^,]+)(?:,line=(?P<line>\d+))?,"
    r"title=(?P<title>[^:]+)::(?P<message>.+)$"
)


@pytest.fixture(scope="module")
def cache(warm_cache) -> Path:  # type: ignore[no-untyped-def]
    """The session's cache of the real exam: these tests are about the formats."""
    return warm_cache()  # type: ignore[no-any-return]


def _verify(capsys, cache: Path, build: Path, document: Path, *arguments: str) -> tuple[int, str]:  # type: ignore[no-untyped-def]
    code = main(
        [
            "verify",
            "--root",
            str(ROOT),
            "--build-dir",
            str(build),
            "--cache-dir",
            str(cache),
            str(document),
            *arguments,
        ]
    )
    return code, capsys.readouterr().out


def _statuses(build: Path, exam: str) -> Counter[str]:
    data = json.loads((build / exam / "verification.json").read_text(encoding="utf-8"))
    return Counter(c["status"] for c in data["checks"])


@pytest.fixture
def failing(write_doc) -> Path:  # type: ignore[no-untyped-def]
    return write_doc(FAILING)  # type: ignore[no-any-return]


@pytest.mark.parametrize("which", ["real", "failing"])
def test_github_gives_one_command_per_failure_and_erratum_on_its_line(
    which, failing, cache, tmp_path, capsys
) -> None:  # type: ignore[no-untyped-def]
    document = EXAM if which == "real" else failing
    code, out = _verify(capsys, cache, tmp_path, document, "--format", "github")
    statuses = _statuses(tmp_path, document.stem)
    assert code == (1 if statuses["failed"] else 0)
    commands = [_COMMAND.match(line) for line in out.splitlines()]
    assert all(commands), out
    levels = Counter(m["level"] for m in commands if m)
    assert levels == Counter(error=statuses["failed"], warning=statuses["erratum"])
    lines = document.read_text(encoding="utf-8").splitlines()
    for match in commands:
        assert match is not None and match["line"] is not None
        assert (ROOT / match["file"]).resolve() == document.resolve() or which == "failing"
        assert lines[int(match["line"]) - 1].strip()  # a line of the document, not a blank
    if which == "failing":
        titles = {m["title"] for m in commands if m}
        assert titles == {"1 line 1 failed (test-exam)", "(1) line 1 failed (test-exam)"}


@pytest.mark.parametrize("which", ["real", "failing"])
def test_junit_is_read_by_a_junit_reader_one_case_per_check(
    which, failing, cache, tmp_path, capsys
) -> None:  # type: ignore[no-untyped-def]
    document = EXAM if which == "real" else failing
    output = tmp_path / "verdicts.xml"
    code, out = _verify(
        capsys, cache, tmp_path, document, "--format", "junit", "--output", str(output)
    )
    assert out == ""  # the file is the output; the summary went to stderr
    statuses = _statuses(tmp_path, document.stem)
    suites = list(JUnitXml.fromfile(str(output)))
    cases = [case for suite in suites for case in suite]
    assert len(cases) == sum(statuses.values())
    outcome = Counter(
        type(result).__name__ for case in cases for result in case.result
    )  # Failure / Skipped; a passed case has none
    assert outcome["Failure"] == statuses["failed"] and outcome["Skipped"] == statuses["unchecked"]
    failed = [c for c in cases if any(isinstance(r, Failure) for r in c.result)]
    assert all(c.classname.startswith(document.stem) for c in failed)
    assert not any(isinstance(r, Skipped) for c in failed for r in c.result)
    assert code == (1 if statuses["failed"] else 0)


@pytest.mark.parametrize("which", ["real", "failing"])
def test_sarif_validates_against_the_published_schema(
    which, failing, cache, tmp_path, capsys
) -> None:  # type: ignore[no-untyped-def]
    document = EXAM if which == "real" else failing
    _, out = _verify(capsys, cache, tmp_path, document, "--format", "sarif")
    log = json.loads(out)
    schema = json.loads((FIXTURES / "sarif-schema-2.1.0.json").read_text(encoding="utf-8"))
    jsonschema.Draft4Validator(schema).validate(log)
    statuses = _statuses(tmp_path, document.stem)
    levels = Counter(r["level"] for r in log["runs"][0]["results"])
    assert levels == Counter(error=statuses["failed"], warning=statuses["erratum"])
    for result in log["runs"][0]["results"]:
        (location,) = result["locations"]
        assert location["physicalLocation"]["region"]["startLine"] >= 1


#: Failures and an erratum in each kind of block, and a relation written twice in one
#: paragraph and once more in the next.
REPEATED = """
Wrong here: $V = 2 V${=identity}, and again $V = 2 V${=identity}.

Wrong once more, $V = 2 V${=identity}, and so is

```{equation} (1)
:1: identity
D = D + L
```

```{claim} 1a
:answer: False
:unchecked: a claim whose reason writes a wrong relation
since $L = 2 L${=identity}
```

The lowest point of the skip: $V = 6257m/s${=@v-low}.

```{number} 6257m/s
:id: v-low
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
:erratum: A slip of the pen.
:changes: 6257 → 6156
```
"""


def test_a_paragraph_inserted_above_keeps_every_check_id_and_fingerprint(
    write_doc, tmp_path, capsys
) -> None:  # type: ignore[no-untyped-def]
    """A check's id, and so the fingerprint a code-scanning view follows a finding by, holds
    no line of the file: a paragraph inserted above moves every finding, renaming none."""
    document = write_doc(REPEATED)
    original = document.read_text(encoding="utf-8")
    runs = []
    for text in (original, inserted_above(original)):
        document.write_text(text, encoding="utf-8")
        _, out = _verify(capsys, tmp_path / "cache", tmp_path, document, "--format", "sarif")
        written = (tmp_path / document.stem / "verification.json").read_text(encoding="utf-8")
        results = json.loads(out)["runs"][0]["results"]
        runs.append(
            (
                {c["id"] for c in json.loads(written)["checks"]},
                sorted(r["partialFingerprints"]["checkId/v1"] for r in results),
                sorted(
                    r["locations"][0]["physicalLocation"]["region"]["startLine"] for r in results
                ),
            )
        )
    (ids, fingerprints, lines), (moved_ids, moved_fingerprints, moved_lines) = runs
    assert moved_ids == ids
    assert moved_fingerprints == fingerprints
    assert len(fingerprints) == len(set(fingerprints)) == 7  # 4 relations, (1), 2 for v-low
    assert moved_lines == [line + 3 for line in lines]


def test_a_broken_sarif_log_fails_the_schema() -> None:
    """The schema check can fail: a result without its message is refused."""
    schema = json.loads((FIXTURES / "sarif-schema-2.1.0.json").read_text(encoding="utf-8"))
    log = {"version": "2.1.0", "runs": [{"tool": {"driver": {"name": "x"}}, "results": [{}]}]}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.Draft4Validator(schema).validate(log)


def test_json_holds_every_verdict_of_verification_json(cache, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    code, out = _verify(capsys, cache, tmp_path, EXAM, "--format", "json")
    (exam,) = json.loads(out)["exams"]
    written = json.loads((tmp_path / EXAM.stem / "verification.json").read_text(encoding="utf-8"))
    assert code == 0 and exam["checks"] == written["checks"] and exam["exam"] == EXAM.stem


def test_a_workflow_command_escapes_what_the_runner_reads() -> None:
    from reentry_exams.checks.verdict import Check, Status
    from reentry_exams.output.findings import findings
    from reentry_exams.output.github import workflow_commands

    check = Check("c", "equation", "(1)", "solutions/a,b.md:3", Status.FAILED, ("50% off\nnext",))
    (line,) = workflow_commands(findings([("x", [check])], {})).splitlines()
    assert line == "::error file=solutions/a%2Cb.md,line=3,title=(1) failed (x)::50%25 off next"


def test_output_without_a_machine_format_is_a_usage_error(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exited:
        main(["verify", "--root", str(ROOT), "--output", str(tmp_path / "x.xml")])
    assert exited.value.code == 2 and "--output writes a --format" in capsys.readouterr().err
    assert not (tmp_path / "x.xml").exists()


def test_control_characters_in_a_note_keep_junit_readable(
    write_doc, cache, tmp_path, capsys
) -> None:  # type: ignore[no-untyped-def]
    """An ESC in an author's note reaches no XML and no log raw."""
    document = write_doc(
        "```{equation} (1)\n:1: identity\n:correct-1-1: D = D\n"
        ":erratum-1-1: A \x1b[31mred\x1b[0m slip.\n:changes-1-1: - + L\nD = D + L\n```\n"
    )
    output = tmp_path / "verdicts.xml"
    _verify(capsys, cache, tmp_path, document, "--format", "junit", "--output", str(output))
    JUnitXml.fromfile(str(output))  # parses
    _, out = _verify(capsys, cache, tmp_path, document, "--format", "github")
    assert "\x1b" not in out and "\\x1b[31mred" in out


def test_paths_are_the_repositorys_when_the_project_is_in_a_subfolder(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from ..conftest import HEADER
    from ..course import course_repository

    project = tmp_path / "repo" / "course"
    (project / "solutions").mkdir(parents=True)
    (project / "solutions" / "test-exam.md").write_text(HEADER + FAILING, encoding="utf-8")
    course_repository(project, tmp_path / "repo", real=False)
    code = main(["verify", "--root", str(project), "--format", "github"])
    out = capsys.readouterr().out
    assert code == 1 and out.count("::error file=course/solutions/test-exam.md,line=") == 2


def test_a_malformed_document_is_an_annotation_on_its_line(write_doc, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    document = write_doc("```{equashun} (1)\n```\n")
    code = main(
        [
            "verify",
            "--root",
            str(ROOT),
            "--build-dir",
            str(tmp_path),
            str(document),
            "--format",
            "github",
        ]
    )
    captured = capsys.readouterr()
    assert code == 2 and "unknown directive {equashun}" in captured.err
    (line,) = captured.out.splitlines()
    assert (
        line.startswith(f"::error file={document},line=") and "title=malformed document::" in line
    )


def test_an_output_that_is_a_folder_is_a_usage_error(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exited:
        main(["verify", "--root", str(ROOT), "--format", "junit", "--output", str(tmp_path)])
    assert exited.value.code == 2 and "is a folder; name the file" in capsys.readouterr().err


def test_a_step_two_exams_share_is_one_finding() -> None:
    from reentry_exams.checks.verdict import Check, Status
    from reentry_exams.output.findings import findings

    step = Check("step-g-s", "step", "g/s", "derivations/g", Status.FAILED, ("broken",))
    found = list(findings([("a", [step]), ("b", [step])], {"g": "gliding"}))
    assert [(f.exam, f.file, f.line) for f in found] == [
        ("derivations", "derivations/gliding.py", None)
    ]


def test_a_document_outside_the_project_is_a_file_uri_in_sarif(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.checks.verdict import Check, Status
    from reentry_exams.output.findings import findings
    from reentry_exams.output.sarif import sarif_json

    check = Check("c", "equation", "(1)", "/tmp/a b/x.md:3", Status.FAILED, ("no",))
    log = json.loads(sarif_json(findings([("x", [check])], {})))
    (result,) = log["runs"][0]["results"]
    assert (
        result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
        == "file:///tmp/a%20b/x.md"
    )
    schema = json.loads((FIXTURES / "sarif-schema-2.1.0.json").read_text(encoding="utf-8"))
    jsonschema.Draft4Validator(schema).validate(log)


def test_a_failed_step_is_annotated_on_the_line_of_its_step(registry) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.checks.verdict import Check, Status
    from reentry_exams.cli.step_lines import step_lines
    from reentry_exams.output.findings import findings

    lines = step_lines(ROOT)
    checks = [
        Check(f"s{i}", "step", f"{name}/{step.name}", f"derivations/{name}", Status.FAILED, ("x",))
        for i, (name, derivation) in enumerate(registry.derivations.items())
        for step in derivation.steps
    ]
    found = list(findings([("x", checks)], registry.modules, "", lines))
    placed = [f for f in found if f.line is not None]
    for finding in placed:  # the line that names the step: Step("glide", ...) and the next
        text = (ROOT / finding.file).read_text(encoding="utf-8").splitlines()
        step = finding.check.ref.partition("/")[2]
        assert f'"{step}"' in " ".join(text[finding.line - 1 : finding.line + 1])
    # Only the equations of motion, made by eom.start() under a computed name, have none.
    assert {f.check.ref.partition("/")[2] for f in found if f.line is None} == {"eom"}
