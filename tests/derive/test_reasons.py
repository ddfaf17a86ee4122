"""What a substitution rests on: a step it uses, or an assumption, a definition or an
identity with its math. Prose alone proves nothing; a false identity or a definition that
claims is refused; every verdict resting on an assumption names it."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest
import sympy as sp

from reentry_exams.checks.steps import check_derivation
from reentry_exams.cli import main
from reentry_exams.derive import (
    Assumption,
    Definition,
    Derivation,
    Given,
    Identity,
    Step,
    Substitute,
    system,
)
from reentry_exams.errors import DerivationError
from reentry_exams.latex.text import dollars

from ..conftest import HEADER, ROOT
from .test_derivations import _load

m, g, H, D, V, LD, L = sp.symbols("m g H D V LD L", positive=True)
gamma = sp.Symbol("gamma", real=True)


def _one_substitution(
    operation: Substitute, result: tuple[sp.Eq, ...], *assumed: Assumption
) -> Derivation:
    start = Step("start", Given("a balance"), system((D, m * g), (L, m * g * sp.cos(gamma))))
    return Derivation("d", "d", assumed, (start, Step("sub", operation, result)))


def test_a_substitution_justified_only_by_prose_is_refused() -> None:
    with pytest.raises(DerivationError, match="a text proves nothing"):
        Substitute({H: 2 * H}, "nonsense")


def test_a_prose_substitution_is_refused_at_load_with_its_file_and_line(tmp_path) -> None:  # type: ignore[no-untyped-def]
    done = _load(
        tmp_path,
        "import sympy as sp\n"
        "from reentry_exams.derive import Derivation, Given, Step, Substitute, system\n"
        "H, h = sp.symbols('H h', positive=True)\n"
        "start = Step('start', Given('a height'), system((h, H)))\n"
        "twice = Step('twice', Substitute({H: 2 * H}, 'nonsense'))\n",
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    added = tmp_path / "course" / "derivations" / "added.py"
    assert done.stderr.startswith(f"reentry-exams: {added}:5: Substitute({{H: 2*H}}, 'nonsense')")
    assert "a text proves nothing" in done.stderr


def test_a_false_identity_fails_its_step_and_a_true_one_holds() -> None:
    false = Identity(r"$\cos\gamma = 1 - \sin^2(\gamma/2)$")
    wrong = {sp.cos(gamma): 1 - sp.sin(gamma / 2) ** 2}
    bad = _one_substitution(
        Substitute(wrong, false), system((D, m * g), (L, m * g * (1 - sp.sin(gamma / 2) ** 2)))
    )
    (_, step) = check_derivation(bad, 10.0)
    assert step.status.value == "failed"
    assert "an identity, which this replacement is not" in dollars(step.detail)
    true = Identity(r"$\cos\gamma = 1 - 2\sin^2(\gamma/2)$")
    right = {sp.cos(gamma): 1 - 2 * sp.sin(gamma / 2) ** 2}
    good = _one_substitution(
        Substitute(right, true), system((D, m * g), (L, m * g * (1 - 2 * sp.sin(gamma / 2) ** 2)))
    )
    (_, step) = check_derivation(good, 10.0)
    assert step.status.value == "verified"
    assert "by the identity" in dollars(step.detail)


def test_a_false_identity_cannot_be_given_as_a_definition() -> None:
    with pytest.raises(DerivationError, match="a definition names one symbol"):
        Definition(sp.cos(gamma), 1 - sp.sin(gamma / 2) ** 2, "nonsense")  # type: ignore[arg-type]


def test_a_definition_of_a_symbol_the_equations_already_hold_is_refused() -> None:
    """g stands in the given balance: 'defining' it would claim g = 2 D/m."""
    claim = Definition(g, 2 * D / m, "$g = 2D/m$")
    with pytest.raises(DerivationError, match="already stands in the equations"):
        _one_substitution(Substitute({D: m * g / 2}, claim), system((m * g / 2, m * g)))


def test_a_definition_names_a_new_symbol_and_says_so() -> None:
    ratio = Definition(LD, L / D, "the lift-to-drag ratio")
    named = _one_substitution(
        Substitute({D: L / LD}, ratio), system((L / LD, m * g), (L, m * g * sp.cos(gamma)))
    )
    (_, step) = check_derivation(named, 10.0)
    assert step.status.value == "verified"
    assert "by the definition $LD = \\frac{L}{D}$)" in dollars(step.detail)


def test_a_replacement_the_reason_does_not_give_fails() -> None:
    ratio = Definition(LD, L / D, "the lift-to-drag ratio")
    wrong = _one_substitution(
        Substitute({D: 2 * L / LD}, ratio), system((2 * L / LD, m * g), (L, m * g * sp.cos(gamma)))
    )
    (_, step) = check_derivation(wrong, 10.0)
    assert step.status.value == "failed"
    assert "follows from none of what the substitution rests on" in dollars(step.detail)


def test_an_assumption_must_be_listed_and_state_its_math() -> None:
    level = Assumption("level flight", r"$\gamma = 0$", math=system((gamma, 0)))
    operation = Substitute({gamma: 0}, level)
    result = system((D, m * g), (L, m * g))
    with pytest.raises(DerivationError, match="not among the derivation's assumptions"):
        _one_substitution(operation, result)
    mute = Assumption("level flight", r"$\gamma = 0$")
    with pytest.raises(DerivationError, match="states no math"):
        _one_substitution(Substitute({gamma: 0}, mute), result, mute)
    listed = _one_substitution(operation, result, level)
    (_, step) = check_derivation(listed, 10.0)
    assert step.status.value == "verified"
    assert "given the assumption $\\gamma = 0$ (level flight)" in dollars(step.detail)
    assert listed.rests_on(listed.steps[1]) == (level,)


def test_a_line_bound_to_a_step_says_which_assumptions_it_rests_on(write_doc, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """(9) of the real exam rests on V_c^2 = g R_e: its verdict names it, with its math."""
    body = (
        "```{symbols}\nR | R | m | - | range\nR_e | R_e | m | - | Earth radius\n"
        "L/D | LD | 1 | - | lift-to-drag ratio\n```\n\n"
        "```{equation} (9)\n:1: gliding/range-ratio-divided\n"
        "\\frac{R}{R_e} = -\\frac{1}{2}\\frac{L}{D}"
        "\\ln\\left(1 - \\frac{V_E^2}{V_c^2}\\right)\n```\n"
    )
    path = write_doc(body)
    build = tmp_path / "build"
    arguments = ["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build)]
    main([*arguments, "--cache-dir", str(tmp_path / "cache"), str(path)])
    checks = json.loads((build / path.stem / "verification.json").read_text("utf-8"))["checks"]
    (line,) = [c for c in checks if c["kind"] == "equation"]
    assert line["status"] == "verified", line["detail"]
    assert "given the assumptions: " in line["detail"]
    assert "(circular velocity at the surface)" in line["detail"]
    assert "$V_c^{2} = R_e g$" in line["detail"]


def test_a_line_failing_against_a_broken_derivation_names_the_derivations_file_and_line(
    tmp_path,  # type: ignore[no-untyped-def]
) -> None:
    """A changed given of skipping.py: the line bound to it fails, and says the derivation
    does not hold at skipping.py's line, where the mistake is."""
    project = tmp_path / "course"
    shutil.copytree(ROOT / "derivations", project / "derivations")
    module = project / "derivations" / "skipping.py"
    source = module.read_text(encoding="utf-8")
    given = "system((d(p) / d(h), -rho * g))"
    assert source.count(given) == 1
    module.write_text(source.replace(given, "system((d(p) / d(h), -2 * rho * g))"), "utf-8")
    line = 1 + source[: source.index(given)].count("\n")
    document = project / "solutions" / "test-exam.md"
    document.parent.mkdir()
    document.write_text(
        HEADER
        + "```{symbols}\np | p | Pa | h | pressure\n\\rho | rho | kg/m^3 | h | density\n```\n\n"
        "```{equation} (26)\n:1: skipping/hydrostatic\n\\frac{dp}{dh} = -\\rho g\n```\n",
        encoding="utf-8",
    )
    command = [sys.executable, "-m", "reentry_exams", "verify", "--root", str(project)]
    done = subprocess.run([*command, str(document)], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    report = json.loads((project / "build" / "test-exam" / "verification.json").read_text())
    (checked,) = [c for c in report["checks"] if c["kind"] == "equation"]
    assert checked["status"] == "failed"
    assert "the derivation does not hold there itself" in checked["detail"]
    assert f"rests on the one at derivations/skipping.py:{line - 1}" in checked["detail"]


def test_a_symbol_defined_twice_otherwise_is_refused() -> None:
    """Two branches defining LD as L/D and as 2L/D would let a step rest on both."""
    start = Step("start", Given("a balance"), system((D, m * g)))
    once = Step("once", Substitute({L: LD * D}, Definition(LD, L / D, "L/D")), source=start)
    twice = Definition(LD, 2 * L / D, "2 L/D")
    other = Step("twice", Substitute({L: LD * D / 2}, twice), source=start)
    with pytest.raises(DerivationError, match="defined twice"):
        Derivation("d", "d", (), (start, once, other))
