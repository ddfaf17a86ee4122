"""Values past what a number can hold end in a clear failure or one line, never a traceback:
a recomputation that underflows or overflows, a 5000-digit ``solve --set``, a simulated
case whose flight leaves the range of a float."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import mpmath
import pytest

from reentry_exams.cli import main
from reentry_exams.derive.registry import Registry
from reentry_exams.document.exam import CaseUse
from reentry_exams.document.location import Location
from reentry_exams.dynamics.simulation import Simulation
from reentry_exams.errors import NumberError
from reentry_exams.quantities.numbers import Number
from reentry_exams.simulate import Case, run_case

from ..conftest import HEADER, ROOT
from . import harness

#: L/D of 1e-36: the skip's speed V_E exp((gamma_E - gamma)/(L/D)) is 10^(-10^35) m/s at
#: gamma = 0, and 10^(3 10^35) at gamma = -1 rad.
TINY = HEADER.replace("\nLD | 1 |", "\nLD | 0." + "0" * 35 + "1 |")
NUMBER = """## a. {{#1a}}

The speed is 5 m/s.

```{{number}} 5 m/s
:id: speed
:formula: skipping.velocity
:with: V_E=V_E, gamma={gamma}, gamma_E=gamma_E_rad, LD={ld}
```
"""


@pytest.mark.parametrize(
    ("header", "gamma", "ld", "said"),
    [
        (TINY, "0 rad", "LD", "should be 0 (the recomputation is 0)"),
        (TINY, "-1 rad", "LD", "is too large to write out as 5 is written"),
        (HEADER, f"-{'9' * 39} rad", "LD", "is too large to write out as 5 is written"),
    ],
    ids=["underflow", "overflow", "overflow-from-a-literal"],
)
def test_a_recomputation_past_what_can_be_quoted_fails_its_check(
    tmp_path: Path, header: str, gamma: str, ld: str, said: str
) -> None:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / "extreme.md"
    document.write_text(header + NUMBER.format(gamma=gamma, ld=ld), encoding="utf-8")
    run = harness.build(tmp_path, [document], "--no-pdf")
    assert "Traceback" not in run.err, run.err
    assert run.code == 1, run.err
    checks = json.loads((run.build / "extreme" / "verification.json").read_text("utf-8"))
    (answer,) = [c for c in checks["checks"] if c["id"] == "answer-speed"]
    assert answer["status"] == "failed" and said in answer["detail"], answer["detail"]


def test_round_like_says_what_it_cannot_write() -> None:
    assert Number("0.262").round_like(mpmath.mpf("-1e-400")) == "-0.000"
    assert Number("5").round_like(-mpmath.exp(-(mpmath.mpf(10) ** 40))) == "-0"
    with pytest.raises(NumberError, match="too large to write out as 5 is written"):
        Number("5").round_like(mpmath.exp(mpmath.mpf(10) ** 40))
    with pytest.raises(NumberError, match="not a finite number"):
        Number("5").round_like(mpmath.inf)


@pytest.mark.parametrize(
    ("setting", "said"),
    [
        ("V_E=" + "7" * 5000, "a value is written with at most 40 digits"),
        ("V_E=0." + "7" * 5000, "a value is written with at most 40 digits"),
        ("V_E=1e" + "7" * 5000, "a power of ten of at most 4 digits"),
    ],
    ids=["digits", "decimals", "power"],
)
def test_solve_refuses_a_value_of_too_many_digits_in_one_line(
    setting: str, said: str, capsys
) -> None:  # type: ignore[no-untyped-def]
    command = ["solve", "--root", str(ROOT), "ae4870b-2013-04-18", "4b", "--set", setting]
    assert main(command) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("reentry-exams: --set V_E=") and said in err
    assert len(err) < 300


#: Where the test's case stands: no document, this file.
HERE = Location(Path(__file__), 1)


def _skip(registry: Registry, **changed: float) -> Case:
    """The dual skip with the real exam's values, some changed."""
    values = dict(V_E=7500.0, gamma_E=-0.1, LD=1.0, rho_p=1e-4, h_i=120_000.0)
    values |= dict(H=7000.0, rho_0=1.225, R_e=6_378_137.0, g_0=9.81)
    values |= changed
    name = "skip_dynamics.dual_skip"
    use = CaseUse("skip", name, tuple((role, role) for role in values), "4b", HERE)
    return Case(use, registry.simulations[name], (), values)


def test_a_stiff_case_says_when_and_what_went_out_of_range(registry: Registry) -> None:
    # A scale height of 10 m: below the surface the density grows past 1e308 within metres.
    error = run_case(_skip(registry, H=10.0), limit=60).error
    assert error is not None
    assert error.startswith("the case cannot be integrated with these values: at t = ")
    assert "an altitude of -" in error and "below the surface" in error
    assert "the air density rho_0 exp(-h/H), with H = 10 m, is too large to compute" in error


def _overflowing(values: object) -> object:
    return math.exp(1000)


def test_an_overflow_in_a_cases_own_code_names_its_line(registry: Registry) -> None:
    case = _skip(registry)
    broken = Case(case.use, _with_run(case, _overflowing), (), case.values)
    error = run_case(broken, limit=60).error
    assert error is not None and "a number grew past the largest a float holds" in error
    assert "in test_tracebacks.py, line " in error and "(_overflowing)" in error


def _with_run(case: Case, run: object) -> Simulation:
    return dataclasses.replace(case.simulation, run=run)  # type: ignore[arg-type]
