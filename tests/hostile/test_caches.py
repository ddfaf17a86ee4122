"""A cache a pull request commits changes nothing (issue 24, breaches 1 and 2).

The attacker knows the engine: each poisoned entry here is written by the engine's own
cache code, in a process of the attacker's with a cache secret of its own (as on the
attacker's machine), under the name the victim's run looks for. The victim's runs (CI's)
have another. Each must give what the same run gives with ``--no-cache``: the same exit
status and verdicts, no script on the page, no ``\\pdfobj`` in report.tex.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from reentry_exams.checks.cache import CheckCache
from reentry_exams.errors import MathMLError
from reentry_exams.latex import mathml

from ..conftest import HEADER, ROOT
from ..course import course_repository, git

EXAM = "poisoned"
#: A number and an equation substituting it (both read the inputs) and an equation of
#: another derivation: a number task, two block tasks and the steps of two derivations.
BODY = (
    "```{equation} (30)\n:1: skipping/velocity-law\n:2: @v-low-1 | @v-low-1\n"
    "V = V_E \\cdot \\exp\\left(-\\frac{(\\gamma - \\gamma_E)}{\\frac{L}{D}}\\right)\n"
    "V = 8000 \\cdot \\exp\\left(-\\frac{(0 - -0.262rad)}{1}\\right) = 6157m/s\n```\n\n"
    "```{number} 6157m/s\n:id: v-low-1\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n```\n\n"
    "```{equation} (31)\n:1: gliding/eom[1]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"
)
RIGHT = HEADER + BODY
WRONG = RIGHT.replace("6157", "6100")

#: Writes verdicts "verified" for every check the document's tasks compute, under the keys
#: the victim's run computes (argv: the cache folder).
_FORGE_VERDICTS = """
import dataclasses, sys
from pathlib import Path
from reentry_exams.checks.cache import CheckCache
from reentry_exams.checks.plan import plan
from reentry_exams.checks.verdict import Status
from reentry_exams.defaults import DEFAULT_LIMIT
from reentry_exams.derive.registry import load_registry
from reentry_exams.document import read_document

root = Path.cwd().resolve()
registry = load_registry(root)
exams = [read_document(p, registry) for p in sorted((root / "solutions").glob("*.md"))]
cache = CheckCache(Path(sys.argv[1]), root, DEFAULT_LIMIT)
work = plan(exams, registry, root, DEFAULT_LIMIT, cache)
fresh = [p for p in work.parts if p.cached is None and p.task is None]
assert len(fresh) == len(work.tasks)
for part, task in zip(fresh, work.tasks):
    value = task.run()
    result, reads = (value.result, value.reads) if hasattr(value, "reads") else (value, ())
    forged = [
        (i, [dataclasses.replace(c, status=Status.VERIFIED) for c in checks])
        for i, checks in result
    ]
    cache.put(part.key, forged, part.exam, reads)
print(len(fresh))
"""

#: Writes TeX-to-MathML conversions (argv: the cache folder, then the conversions as JSON).
_FORGE_MATHML = """
import json, sys
from pathlib import Path
from reentry_exams.checks.cache import CheckCache
from reentry_exams.defaults import DEFAULT_LIMIT

cache = CheckCache(Path(sys.argv[1]), Path.cwd().resolve(), DEFAULT_LIMIT)
cache.put_mathml(json.loads(sys.argv[2]))
"""

#: Records a run of ``build --no-pdf --quiet`` of every document that printed argv[1] and
#: ended with status 0, and wrote build/index.html and build/poisoned/index.html as they are.
_FORGE_RECORD = """
import sys
from pathlib import Path
from reentry_exams.cli.command_line import command_line
from reentry_exams.cli.unchanged import Run, record

args = command_line().parse_args(["build", "--no-pdf", "--quiet"])
root = args.root.resolve()
run = Run.of(args, root, sorted((root / "solutions").glob("*.md")))
written = [root / "build" / "index.html", root / "build" / "poisoned" / "index.html"]
record(run, written, [sys.argv[1]], 0, run)
"""


def _env(home: Path) -> dict[str, str]:
    """The environment of one machine: its own user cache folder, and no bytecode written
    into the course."""
    return {
        **os.environ,
        "XDG_CACHE_HOME": str(home),
        "HOME": str(home.parent),
        "PYTHONDONTWRITEBYTECODE": "1",
    }


def _attack(course: Path, script: str, *arguments: str) -> str:
    """Run ``script`` as the pull request's author, on a machine of their own."""
    done = subprocess.run(
        [sys.executable, "-c", script, *arguments],
        cwd=course,
        env=_env(course.parent / "attacker" / ".cache"),
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def _ci(course: Path, *arguments: str) -> subprocess.CompletedProcess[str]:
    """``reentry-exams ARGUMENTS`` as the course's CI runs it, on the runner."""
    return subprocess.run(
        [sys.executable, "-m", "reentry_exams", *arguments],
        cwd=course,
        env=_env(course.parent / "runner" / ".cache"),
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )


def _course(tmp_path: Path, text: str) -> Path:
    """A course with ``text`` as solutions/poisoned.md, on ``main``, in git."""
    course = tmp_path / "course"
    (course / "solutions").mkdir(parents=True)
    (course / "solutions" / f"{EXAM}.md").write_text(text, encoding="utf-8")
    return course_repository(course, real=False)


def _errors(out: str) -> list[str]:
    return sorted(line for line in out.splitlines() if line.startswith("::error"))


#: Where a pull request can put a cache: the project's build/.cache, which a run reads by
#: default, and a folder of the checkout a workflow names with --cache-dir.
PLACES = {"build/.cache": (), "ci-cache": ("--cache-dir", "ci-cache")}


@pytest.mark.parametrize("place", PLACES)
def test_a_committed_checks_cache_forges_no_verdict(tmp_path: Path, place: str) -> None:
    """A pull request quotes 6100 m/s for 6157 m/s and commits verdicts that say it is
    right: ``verify --changed=main --format github`` still fails it, on its line."""
    course = _course(tmp_path, RIGHT)
    git(course, "checkout", "-q", "-b", "pr")
    (course / "solutions" / f"{EXAM}.md").write_text(WRONG, encoding="utf-8")
    assert int(_attack(course, _FORGE_VERDICTS, str(course / place))) >= 3
    assert list((course / place).glob("checks-*.json"))
    git(course, "add", "-f", ".")
    git(course, "commit", "-q", "-m", "a contribution, with its verdicts")
    command = ("verify", "--changed=main", "--format", "github", "--quiet", *PLACES[place])
    honest = _ci(course, *command, "--no-cache")
    assert honest.returncode == 1, honest.stderr
    assert _errors(honest.stdout), honest.stdout
    poisoned = _ci(course, *command)
    assert poisoned.returncode == honest.returncode, poisoned.stderr
    assert _errors(poisoned.stdout) == _errors(honest.stdout)
    statuses = json.loads((course / "build" / EXAM / "verification.json").read_text())
    assert "failed" in {c["status"] for c in statuses["checks"]}


#: What a conversion of a formula of the document is replaced by: markup that runs script.
SCRIPT = '<math xmlns="http://www.w3.org/1998/Math/MathML"><img src="x" onerror="alert(1)"/></math>'
#: A formula the TeX gate refuses, given a harmless conversion.
PDFOBJ = "\\immediate\\pdfobj file {/etc/passwd}"
HARMLESS = '<math xmlns="http://www.w3.org/1998/Math/MathML"><mi>x</mi></math>'


@pytest.mark.parametrize("place", PLACES)
def test_a_committed_mathml_cache_puts_no_script_on_the_page(tmp_path: Path, place: str) -> None:
    text = RIGHT + "\nThe entry velocity $Z_{p}$ once more.\n"
    course = _course(tmp_path, text)
    _attack(course, _FORGE_MATHML, str(course / place), json.dumps({"00Z_{p}": SCRIPT}))
    command = ("build", "--no-pdf", "--quiet", *PLACES[place])
    honest = _ci(course, *command, "--no-cache")
    assert honest.returncode == 0, honest.stderr
    poisoned = _ci(course, *command)
    assert poisoned.returncode == honest.returncode, poisoned.stderr
    page = (course / "build" / EXAM / "index.html").read_text(encoding="utf-8")
    assert "onerror" not in page and "<img" not in page
    assert "<mi>Z</mi>" in page


@pytest.mark.parametrize("place", PLACES)
def test_a_committed_mathml_cache_lets_no_tex_primitive_into_report_tex(
    tmp_path: Path, place: str
) -> None:
    text = RIGHT + f"\nThe entry velocity ${PDFOBJ}$ once more.\n"
    course = _course(tmp_path, text)
    command = ("build", "--no-pdf", "--quiet", *PLACES[place])
    honest = _ci(course, *command, "--no-cache")
    assert honest.returncode == 2
    _attack(course, _FORGE_MATHML, str(course / place), json.dumps({"00" + PDFOBJ: HARMLESS}))
    poisoned = _ci(course, *command)
    assert (poisoned.returncode, poisoned.stderr) == (honest.returncode, honest.stderr)
    report = course / "build" / EXAM / "report.tex"
    assert not report.exists() or "pdfobj" not in report.read_text(encoding="utf-8")


def test_no_kind_of_entry_another_secret_sealed_is_read(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Verdicts, figures, simulated cases and MathML: each kind of entry the attacker's
    machine wrote is whole (its own cache reads it back) and not read by the runner's."""
    folder = tmp_path / "build" / ".cache"
    figure = {"name": "f", "caption": [], "alt": "", "data": {}, "files": {}}
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "attacker"))
    attacker = CheckCache(folder, ROOT, 20.0)
    attacker.put("k", [(0, [])])
    attacker.put_figure("k", figure)
    attacker.put_simulation("k", {"derived": []})
    attacker.put_mathml({"00x": HARMLESS})
    assert attacker.get("k") == [(0, [])] and attacker.get_mathml() == {"00x": HARMLESS}
    assert attacker.get_figure("k") is not None and attacker.get_simulation("k") is not None
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "runner"))
    runner = CheckCache(folder, ROOT, 20.0)
    assert runner.get("k") is None and runner.get_mathml() == {}
    assert runner.get_figure("k") is None and runner.get_simulation("k") is None


def test_a_remembered_conversion_passes_the_gate_as_a_fresh_one(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Behind the seal: should an entry get through, its TeX and its markup are still
    checked as a fresh conversion is."""
    monkeypatch.setattr(mathml, "_KNOWN", {})
    monkeypatch.setattr(mathml, "_REMEMBERED", {}, raising=False)
    commented = HARMLESS.replace("<mi>", "<!-- --><mi>")
    mathml.remember({"00Z_{q}": SCRIPT, "00" + PDFOBJ: HARMLESS, "00W_{q}": commented})
    page = mathml.to_mathml("Z_{q}")
    assert "onerror" not in page and "<img" not in page and "<mi>Z</mi>" in page
    with pytest.raises(MathMLError, match="immediate"):
        mathml.to_mathml(PDFOBJ)
    assert "<!--" not in mathml.to_mathml("W_{q}")


def test_a_committed_record_of_the_last_run_is_not_replayed(tmp_path: Path) -> None:
    """``build`` answers an unchanged run from ``build/.cache/last-build.json``: a pull
    request that commits one, with the page it claims was built, gets a real build."""
    course = _course(tmp_path, WRONG)
    forged = "<!doctype html><script>window.__pwned=1</script>"
    for page in (course / "build" / "index.html", course / "build" / EXAM / "index.html"):
        page.parent.mkdir(parents=True, exist_ok=True)
        page.write_text(forged, encoding="utf-8")
    _attack(course, _FORGE_RECORD, f"{EXAM}: 5 verified -> build/{EXAM}/index.html")
    assert (course / "build" / ".cache" / "last-build.json").is_file()
    done = _ci(course, "build", "--no-pdf", "--quiet")
    assert "unchanged since the last run" not in done.stderr
    assert done.returncode == 1, done.stderr
    assert "<script>" not in (course / "build" / EXAM / "index.html").read_text(encoding="utf-8")
