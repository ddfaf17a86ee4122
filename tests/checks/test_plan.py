"""The plan of a build's checks: the same verdicts on several processes as on one."""

from __future__ import annotations

import json
from pathlib import Path

from reentry_exams.cli import main

from ..conftest import ROOT

#: A document with checks of every kind, so that every kind of task runs on the pool.
BODY = (
    "```{equation} (1)\n:1: gliding/eom[1]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n\n"
    "The skip's lowest point: $V = 6157m/s${=@v-low}.\n\n"
    "```{number} 6157m/s\n:id: v-low\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n```\n\n"
    "```{claim} 1a\n:answer: False\n:test: ballistic.flight_path_angle_changes\n"
    "(dgamma/dt = 0)\n```\n"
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
