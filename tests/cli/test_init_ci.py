"""`reentry-exams init-ci`: the workflow parses, passes the published workflow schema, and
its commands run in a course repository as they would on a pull request."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import jsonschema
import yaml

from reentry_exams.cli import main

from ..conftest import ROOT
from ..course import REAL, course_repository, git

SCHEMA = ROOT / "tests" / "output" / "fixtures" / "github-workflow.schema.json"
WORKFLOW = Path(".github/workflows/solutions.yml")
_EXPRESSION = "${{ github.event.pull_request.base.sha || github.event.before }}"


def _workflow(root: Path) -> dict:  # type: ignore[type-arg]
    return yaml.safe_load((root / WORKFLOW).read_text(encoding="utf-8"))  # type: ignore[no-any-return]


def test_the_workflow_passes_the_github_workflow_schema(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["init-ci", "--root", str(tmp_path)]) == 0
    assert f"wrote {tmp_path / WORKFLOW}" in capsys.readouterr().out
    data = _workflow(tmp_path)
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    jsonschema.Draft7Validator(schema).validate(data)
    runs = [step.get("run", "") for step in data["jobs"]["solutions"]["steps"]]
    assert "reentry-exams lint --strict" in runs
    site = '--build-dir "$RUNNER_TEMP/site"'
    assert f'reentry-exams verify --changed="$BASE" --format github {site}' in runs
    assert any(
        step.get("uses", "").startswith("actions/upload-artifact")
        for step in data["jobs"]["solutions"]["steps"]
    )


def test_the_schema_check_can_fail() -> None:
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    broken = {"on": "push", "jobs": {"x": {"runs-on": "ubuntu-latest", "steps": "no list"}}}
    try:
        jsonschema.Draft7Validator(schema).validate(broken)
    except jsonschema.ValidationError:
        return
    raise AssertionError("a job whose steps are no list passed the workflow schema")


def test_an_existing_workflow_is_kept_unless_forced(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    target = tmp_path / WORKFLOW
    target.parent.mkdir(parents=True)
    target.write_text("name: mine\n", encoding="utf-8")
    assert main(["init-ci", "--root", str(tmp_path)]) == 2
    assert "exists; remove it or pass --force" in capsys.readouterr().err
    assert target.read_text(encoding="utf-8") == "name: mine\n"
    assert main(["init-ci", "--root", str(tmp_path), "--force"]) == 0
    assert main(["init-ci", "--root", str(tmp_path)]) == 0  # the same workflow again
    assert "is already this workflow" in capsys.readouterr().out


def test_the_install_spec_is_one_shell_word(tmp_path: Path) -> None:
    spec = "reentry-exams @ git+https://example.org/x.git ; python_version >= '3.11'"
    assert main(["init-ci", "--root", str(tmp_path), "--install", spec]) == 0
    (install,) = [
        s
        for s in _workflow(tmp_path)["jobs"]["solutions"]["steps"]
        if s.get("name") == "Install reentry-exams"
    ]
    done = subprocess.run(
        ["sh", "-c", install["run"].replace("python -m pip install", "printf %s")],
        env={**os.environ, **install["env"]},
        capture_output=True,
        text=True,
        check=True,
    )
    assert done.stdout == spec


def test_its_commands_run_in_a_course_repository_on_a_pull_request(
    tmp_path: Path, warm_cache
) -> None:  # type: ignore[no-untyped-def]
    """Every `run:` step but the install (reentry-exams is installed here already), in a
    fresh git repository with the pull request's edit on a branch: lint, verify of what
    changed (annotations for the errata), build, into the runner's temporary folder. Its
    cache holds what the session's build of the real exam computed, as a CI job that
    restores its cache does."""
    course, runner = tmp_path / "course", tmp_path / "runner-temp"
    course.mkdir()
    assert main(["init-ci", "--root", str(course)]) == 0
    course_repository(course)
    warm_cache(runner / "site" / ".cache")
    git(course, "checkout", "-q", "-b", "pr")
    document = course / "solutions" / f"{REAL}.md"
    document.write_text(
        document.read_text(encoding="utf-8") + "\nA contributor's line.\n", encoding="utf-8"
    )
    git(course, "commit", "-q", "-am", "a contribution")
    environment = dict(
        os.environ,
        CI="true",
        PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}",
        RUNNER_TEMP=str(runner),
    )
    said = {}
    base = subprocess.run(
        ["git", "-C", str(course), "rev-parse", "main"], capture_output=True, text=True, check=True
    ).stdout.strip()
    for step in _workflow(course)["jobs"]["solutions"]["steps"]:
        if "run" not in step or step["name"] == "Install reentry-exams":
            continue
        # GitHub's expressions, as a pull request's event has them: its base is main.
        own = {k: v.replace(_EXPRESSION, base) for k, v in step.get("env", {}).items()}
        done = subprocess.run(
            ["bash", "-e", "-c", step["run"]],
            cwd=course,
            env={**environment, **own},
            capture_output=True,
            text=True,
            timeout=600,
        )
        assert done.returncode == 0, f"{step['name']}: {done.stderr}"
        said[step["name"]] = done
    verify = said["Verify what changed"]
    assert f"checking {REAL}: changed since {base}: {REAL}.md" in verify.stderr
    warnings = [
        line for line in verify.stdout.splitlines() if line.startswith("::warning file=solutions/")
    ]
    assert warnings and all(line.startswith("::warning ") for line in verify.stdout.splitlines())
    assert (runner / "site" / REAL / "index.html").is_file()
    assert not (course / "build").exists()
