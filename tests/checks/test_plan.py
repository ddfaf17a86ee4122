"""The plan of a build's checks: the same verdicts on several processes as on one."""

from __future__ import annotations

import json
from pathlib import Path

from reentry_exams.checks.cache import CheckCache
from reentry_exams.checks.plan import plan, resting
from reentry_exams.cli import main
from reentry_exams.pipeline import load

from ..conftest import ROOT

#: A document with checks of every kind, so that every kind of task runs on the pool.
BODY = (
    "```{equation} (1)\n:1: gliding/eom[1]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n\n"
    "The skip's lowest point: $V = 6157m/s${=@v-low}.\n\n"
    "```{number} 6157m/s\n:id: v-low\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n```\n\n"
    "```{claim} 1a\n:answer: False\n:test: ballistic.flight_path_angle_changes\n"
    ":statement: in ballistic flight the flight-path angle changes along the trajectory "
    "($d\\gamma/dt \\neq 0$)\n:unchecked-reason: a note in the margin\n(dgamma/dt = 0)\n```\n"
)


def _verify(path: Path, build: Path, jobs: str) -> str:
    arguments = ["verify", "--quiet", "--no-cache", "-j", jobs, "--root", str(ROOT)]
    assert main([*arguments, "--build-dir", str(build), str(path)]) == 0
    return (build / path.stem / "verification.json").read_text(encoding="utf-8")


def test_several_processes_give_the_bytes_of_one(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(BODY)
    serial, parallel = _verify(path, tmp_path / "one", "1"), _verify(path, tmp_path / "two", "2")
    assert parallel == serial
    checks = json.loads(serial)["checks"]
    # Every kind came back, and the steps of each derivation the document uses, only those.
    assert {c["kind"] for c in checks} == {"equation", "relation", "answer", "claim", "step"}
    used = {c["ref"].split("/")[0] for c in checks if c["kind"] == "step"}
    assert used == {"gliding", "skipping", "ballistic"}


def test_only_the_steps_a_check_may_rest_on_are_planned(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """Every line bound: the steps of the derivations the document names, no others. One
    line bound to no step in particular: every derivation's (its search may find any)."""
    named = write_doc(BODY, "named.md")
    searched = write_doc(BODY + "\n```{equation} (2)\nL = L\n```\n", "searched.md")
    registry, exams = load(ROOT, [named, searched])
    assert resting(exams[:1], registry) == ["ballistic", "gliding", "skipping"]
    assert resting(exams, registry) == list(registry.derivations)
    assert len(registry.derivations) > 3
    steps = [t for t in plan(exams[:1], registry, ROOT, 10.0).parts if t.owner[0] == "steps"]
    assert [p.owner[1] for p in steps] == ["ballistic", "gliding", "skipping"]


def test_a_copy_in_the_same_run_is_computed_once(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    paths = [write_doc(BODY, "a.md"), write_doc(BODY, "b.md")]
    registry, exams = load(ROOT, paths)
    alone = plan(exams[:1], registry, ROOT, 10.0, CheckCache(tmp_path / "one", ROOT, 10.0))
    both = plan(exams, registry, ROOT, 10.0, CheckCache(tmp_path / "two", ROOT, 10.0))
    assert len(both.tasks) == len(alone.tasks)
    assert both.names == ["derivations", "a", "b"]


def test_a_copy_that_reads_other_values_gets_its_own_verdicts(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """Three documents in one run: two alike, and one whose input differs, which a sentence
    reads (the sentence itself is the same, so is its key). Each gets the verdicts it gets
    verified alone, with no cache: the third's sentence fails."""
    equation = BODY.split("\n\n")[0]
    body = equation + "\n\nThe vehicle enters at $V_E = 8000\\,m/s${=input V_E}.\n"
    paths = [write_doc(body, "a.md"), write_doc(body, "b.md"), write_doc(body, "c.md")]
    third = paths[2].read_text(encoding="utf-8")
    assert third.count("V_E | 8000 m/s |") == 1
    paths[2].write_text(third.replace("V_E | 8000 m/s |", "V_E | 8100 m/s |"), encoding="utf-8")
    arguments = ["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(tmp_path / "all")]
    assert main([*arguments, "--cache-dir", str(tmp_path / "cache"), *map(str, paths)]) == 1
    together = {
        p.stem: (tmp_path / "all" / p.stem / "verification.json").read_text("utf-8") for p in paths
    }
    for path in (paths[0], paths[2]):
        lone = ["verify", "--quiet", "--no-cache", "--root", str(ROOT)]
        main([*lone, "--build-dir", str(tmp_path / path.stem), str(path)])
        alone = (tmp_path / path.stem / path.stem / "verification.json").read_text("utf-8")
        assert together[path.stem] == alone, path.name
    verdicts = {
        name: [c["status"] for c in json.loads(text)["checks"] if c["latex"].startswith("V_E =")]
        for name, text in together.items()
    }
    assert verdicts == {"a": ["input"], "b": ["input"], "c": ["failed"]}
