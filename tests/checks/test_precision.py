"""Digits the inputs cannot decide (:mod:`reentry_exams.checks.precision`): a number that
meets its recomputation but claims a digit far finer than its rounded inputs determine is
a finding, with the shorter form it should take."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

from reentry_exams.checks.precision import SPAN, undecided
from reentry_exams.cli import main
from reentry_exams.quantities.numbers import Number
from reentry_exams.quantities.units import parse_unit

from ..conftest import ROOT

#: 6157 m/s, the skip's lowest speed: the inputs (0.262 rad, L/D = 1) leave about 6 m/s open.
BODY = (
    "The skip's lowest point: $V = {v}{unit}${{=@v-low}}.\n\n"
    "```{{number}} {v}{unit}\n:id: v-low\n:formula: skipping.velocity\n"
    ":with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD\n{extra}```\n"
)


def answer_of(write_doc, tmp_path: Path, body: str) -> dict:  # type: ignore[no-untyped-def]
    """The verdict of the one quoted number of a small document ``body``, verified."""
    path = write_doc(body)
    build = tmp_path / "build"
    arguments = ["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build)]
    main([*arguments, "--cache-dir", str(tmp_path / "cache"), str(path)])
    checks = json.loads((build / path.stem / "verification.json").read_text("utf-8"))["checks"]
    (answer,) = [c for c in checks if c["kind"] == "answer"]
    return answer  # type: ignore[no-any-return]


def _answer(write_doc, tmp_path: Path, v: str, extra: str = "", unit: str = "m/s") -> dict:  # type: ignore[no-untyped-def]
    return answer_of(write_doc, tmp_path, BODY.format(v=v, extra=extra, unit=unit))


def test_the_digits_the_inputs_decide_verify(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    answer = _answer(write_doc, tmp_path, "6157")
    assert answer["status"] == "verified", answer["detail"]
    low, high = answer["computed_range"]
    assert 1 < high - low <= SPAN  # the rule's margin, for this number: not at its edge


def test_a_tenth_the_inputs_cannot_decide_is_a_finding(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    answer = _answer(write_doc, tmp_path, "6157.0")
    assert answer["status"] == "failed"
    assert "claims a digit its inputs cannot decide" in answer["detail"]
    assert "they decide it to 1 m/s: 6157, and no erratum is recorded" in answer["detail"]
    assert answer["changes"] == "6157.0 → 6157"


def test_an_erratum_naming_the_shorter_form_records_it(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    extra = ":erratum: The inputs do not decide the tenths.\n:changes: 6157.0 → 6157\n"
    answer = _answer(write_doc, tmp_path, "6157.0", extra)
    assert answer["status"] == "erratum", answer["detail"]
    stale = ":erratum: The inputs do not decide the tenths.\n:changes: 6157.0 → 6157.00\n"
    assert _answer(write_doc, tmp_path / "stale", "6157.0", stale)["status"] == "failed"


def _block(number: str, unit: str) -> SimpleNamespace:
    return SimpleNamespace(number=Number(number), unit=parse_unit(unit))


def test_the_shorter_form_of_an_integer_changes_unit_since_every_digit_counts() -> None:
    """35390 m would claim the metre again: the altitude decided to 10 m is 35.39 km."""
    found = undecided(_block("35392", "m"), 35347.1, 35436.8)  # type: ignore[arg-type]
    assert found is not None and found.suggestion == "35.39 km"
    assert round(found.span) == 90
    assert undecided(_block("35390", "m"), 35385.0, 35394.0) is None  # 9 units: decided
    decimals = undecided(_block("3645.00", "m/s"), 3642.8, 3647.2)  # type: ignore[arg-type]
    assert decimals is not None and decimals.suggestion == "3645"
    # Decided only to the kilometre: 35 km, not 35000 m (whose every digit would count).
    coarse = undecided(_block("35392", "m"), 34000.0, 36500.0)  # type: ignore[arg-type]
    assert coarse is not None and coarse.suggestion == "35 km"
    assert undecided(_block("35", "km"), 34.0, 36.5) is None  # type: ignore[arg-type]
