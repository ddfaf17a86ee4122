"""The workflow ``init-ci`` writes under hostile input (issue 24, breaches 2 and 9).

``--install`` is one pip requirement, refused with one line otherwise: nothing it holds adds
a step or reaches a ``run:`` script, where GitHub would expand ``${{ ... }}`` (a branch
name, which the pull request's author picks) before the shell reads it. The workflow keeps
its build folder, and the verdict cache in it, where the pull request cannot write.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
import yaml

from reentry_exams.cli import main

WORKFLOW = Path(".github/workflows/solutions.yml")
#: The steps of the workflow as written by default, by name (and ``uses`` for the others).
STEPS = 7

ATTACKS = {
    "a new step": "reentry-exams\n      - name: pwned\n        run: curl https://evil.example | sh",
    "a new key": 'reentry-exams"\n        shell: python',
    "an expression": "reentry-exams @ git+https://example.org/${{ github.head_ref }}.git",
    "a variable": "reentry-exams @ git+https://example.org/$GITHUB_TOKEN.git",
    "a command": "reentry-exams`curl evil.example`",
    "a quote": "reentry-exams' ; curl evil.example ; '",
    "a second command": "reentry-exams; curl evil.example",
    "a file URL": "reentry-exams @ file:///etc/passwd",
    "a local folder": "./derivations",
    "an option": "--index-url=https://evil.example/simple reentry-exams",
    "a paragraph separator": "reentry-exams\u2029run: x",
    "nothing": "",
}


def _steps(root: Path) -> list[dict[str, object]]:
    data = yaml.safe_load((root / WORKFLOW).read_text(encoding="utf-8"))
    return data["jobs"]["solutions"]["steps"]  # type: ignore[no-any-return]


@pytest.mark.parametrize("attack", ATTACKS)
def test_an_install_that_is_not_one_requirement_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], attack: str
) -> None:
    spec = ATTACKS[attack]
    assert main(["init-ci", "--root", str(tmp_path), "--install", spec]) == 2
    err = capsys.readouterr().err
    assert err.startswith("reentry-exams: --install ") and err.count("\n") == 1, err
    assert "one pip requirement" in err
    assert not (tmp_path / WORKFLOW).exists()


GOOD = (
    "reentry-exams==0.1.0",
    "reentry-exams[plots]>=0.1,<0.3",
    "reentry-exams (>=0.1)",
    "git+https://github.com/example/reentry-exams.git@v0.1#egg=reentry-exams",
    "reentry-exams @ git+https://example.org/x.git ; python_version >= '3.11'",
    'reentry-exams; sys_platform == "linux" and python_version < "3.14"',
)


@pytest.mark.parametrize("spec", GOOD)
def test_a_requirement_reaches_pip_as_one_word_through_env(tmp_path: Path, spec: str) -> None:
    assert main(["init-ci", "--root", str(tmp_path), "--install", spec]) == 0
    steps = _steps(tmp_path)
    assert len(steps) == STEPS
    (install,) = [s for s in steps if s.get("name") == "Install reentry-exams"]
    assert set(install) == {"name", "run", "env"}
    assert install["env"] == {"REQUIREMENT": spec}
    run = str(install["run"])
    assert "${{" not in run and spec not in run
    done = subprocess.run(
        ["sh", "-c", run.replace("python -m pip install", "printf %s")],
        env={"REQUIREMENT": spec, "PATH": "/usr/bin:/bin"},
        capture_output=True,
        text=True,
        check=True,
    )
    assert done.stdout == spec


def test_no_step_pastes_an_expression_into_a_script(tmp_path: Path) -> None:
    """Every ``${{ ... }}`` of the workflow is in an ``env:`` or a ``with:``, not in a
    ``run:``, where its value would be read as shell."""
    assert main(["init-ci", "--root", str(tmp_path)]) == 0
    for step in _steps(tmp_path):
        assert "${{" not in str(step.get("run", "")), step


def test_the_build_folder_and_its_cache_are_the_runners(tmp_path: Path) -> None:
    """The checkout is the pull request's: every ``reentry-exams`` command that reads or
    writes the build folder (and the cache in it) names one in the runner's temporary
    folder, with no cache elsewhere, and the site uploaded is that folder."""
    assert main(["init-ci", "--root", str(tmp_path)]) == 0
    steps = _steps(tmp_path)
    runs = [str(s["run"]) for s in steps if "run" in s]
    building = [r for r in runs if r.startswith(("reentry-exams verify", "reentry-exams build"))]
    assert len(building) == 2
    for run in building:
        assert '--build-dir "$RUNNER_TEMP/site"' in run, run
        assert "--cache-dir" not in run
    (upload,) = [s for s in steps if str(s.get("uses", "")).startswith("actions/upload-artifact")]
    assert upload["with"]["path"] == "${{ runner.temp }}/site/"  # type: ignore[index]
