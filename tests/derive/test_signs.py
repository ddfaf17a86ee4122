"""Declared signs decide ``|x|`` and the branch of a ``Piecewise`` (issue 22, item 4).

A ballistic heat load written in ``\\sin|\\gamma_E|`` with ``gamma_E`` declared negative:
SymPy's integral of it is a ``Piecewise`` on the sign of ``gamma_E``, or on the sign of
``1/\\sin|\\gamma_E|`` for the integral to infinity, which the derivation's signs decide.
"""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp

from reentry_exams.checks.exam import check_exam
from reentry_exams.checks.steps import check_derivation
from reentry_exams.derive import (
    Assumption,
    Derivation,
    Given,
    Integrate,
    Step,
    assuming,
    negative,
    system,
)
from reentry_exams.derive import differential as d
from reentry_exams.derive.registry import Registry
from reentry_exams.derive.signs import under_signs
from reentry_exams.document import read_document
from reentry_exams.latex.text import dollars

from ..conftest import ROOT

Q, q_E, rho, rho_0, B, beta, V_E = sp.symbols("Q q_E rho rho_0 B beta V_E", positive=True)
gamma_E = sp.Symbol("gamma_E", real=True)  # as derivations/symbols.py declares it
DOWN = Assumption("entry from above", r"$\gamma_E < 0$, $\sin\gamma_E < 0$")


def _heat(
    angle: sp.Symbol, positive: tuple[sp.Expr, ...], load: sp.Expr, infinity: bool = True
) -> Derivation:
    """The heat load of a ballistic entry, from ``dQ`` in the density, to ``rho`` and (with
    ``infinity``) to infinity; ``load`` is what the step to ``rho`` states."""
    s = sp.sin(sp.Abs(angle))
    a = B * beta * s
    start = Step("rate", Given("heating"), system((d(Q), q_E * sp.exp(-rho / a) / a * d(rho))))
    partial = Step("partial", Integrate((Q, 0, Q), (rho, 0, rho)), system((Q, load)))
    flux = q_E * sp.sqrt(rho_0 / rho) * sp.exp(-rho / a) / a
    root = Step("heating", Given("heating"), system((d(Q), flux * d(rho))))
    total = Step(
        "total",
        Integrate((Q, 0, Q), (rho, 0, sp.oo)),
        system((Q, q_E * sp.sqrt(sp.pi * rho_0 / a))),
    )
    steps = (start, partial, root, total) if infinity else (start, partial)
    return Derivation("heat", "heat", (DOWN,), steps, positive=positive)


def _load(angle: sp.Symbol) -> sp.Expr:
    return q_E * (1 - sp.exp(-rho / (B * beta * sp.sin(sp.Abs(angle)))))


def _statuses(derivation: Derivation) -> dict[str, str]:
    return {c.id.rsplit("-", 1)[-1]: c.status.value for c in check_derivation(derivation, 20.0)}


def test_an_absolute_value_is_decided_by_the_declared_sign_and_only_then() -> None:
    (down,) = assuming(gamma_E < 0)
    assert under_signs(sp.sin(sp.Abs(gamma_E)), (down,)) == -sp.sin(gamma_E)
    assert under_signs(sp.sin(sp.Abs(gamma_E))) == sp.sin(sp.Abs(gamma_E))  # nothing declared
    x = sp.Symbol("x", positive=True)
    assert under_signs(sp.Abs(1 - x), (1 - x,)) == 1 - x
    assert under_signs(sp.Abs(x - 1), (1 - x,)) == 1 - x


def test_a_piecewise_keeps_the_branch_the_declared_signs_choose() -> None:
    (down,) = assuming(gamma_E < 0)
    branches = sp.Piecewise((gamma_E, gamma_E >= 0), (-2 * gamma_E, True))
    assert under_signs(branches, (down,)) == -2 * gamma_E
    assert under_signs(branches, ()) == branches  # undecided: left as it is
    up = sp.Piecewise((gamma_E, gamma_E > 0), (-2 * gamma_E, True))
    assert under_signs(up, (gamma_E,)) == gamma_E


@pytest.mark.parametrize(
    "positive", [assuming(gamma_E < 0, sp.sin(gamma_E) < 0), (-gamma_E, -sp.sin(gamma_E))]
)
def test_integrals_in_sin_abs_gamma_hold_under_the_derivations_signs(positive) -> None:  # type: ignore[no-untyped-def]
    """Both integrals are right; without the signs each came out as a Piecewise that no
    stated result equals, and both steps failed."""
    statuses = _statuses(_heat(gamma_E, positive, _load(gamma_E)))
    assert statuses == dict(
        rate="verified", partial="verified", heating="verified", total="verified"
    )


def test_a_wrong_integral_in_sin_abs_gamma_still_fails() -> None:
    wrong = q_E * (1 + sp.exp(-rho / (B * beta * sp.sin(sp.Abs(gamma_E)))))
    positive = assuming(gamma_E < 0, sp.sin(gamma_E) < 0)
    assert _statuses(_heat(gamma_E, positive, wrong))["partial"] == "failed"


def test_a_symbol_declared_negative_decides_its_absolute_value() -> None:
    """``negative("gamma_E")`` of derivations/symbols.py: |gamma_E| is -gamma_E by itself,
    and the integral to ``rho`` holds. (SymPy's integral to infinity of a negative symbol's
    sine is a branch it states for another branch of the argument: not decided, so that
    step is not proven, after its whole time limit; a real ``gamma_E`` with both signs
    declared is, above. The step is left out here.)"""
    down = negative("gamma_E")
    assert sp.Abs(down) == -down
    statuses = _statuses(_heat(down, assuming(sp.sin(down) < 0), _load(down), infinity=False))
    assert (statuses["rate"], statuses["partial"]) == ("verified", "verified")


def _registry(registry: Registry, derivation: Derivation) -> Registry:
    """The project's registry with ``derivation`` and its heat-load symbols added."""
    own = {s.name: s for s in (Q, q_E)}
    return dataclasses.replace(
        registry,
        vocabulary={**registry.vocabulary, **own},
        derivations={**registry.derivations, derivation.name: derivation},
        definitions={**registry.definitions, derivation.name: {}},
        modules={**registry.modules, derivation.name: "heat"},
    )


SYMBOLS = (
    "```{symbols}\n"
    "Q | Q | J/m^2 | - | heat load per unit area\n"
    "q_E | q_E | J/m^2 | - | heat load scale\n"
    "\\rho | rho | kg/m^3 | t | atmospheric density\n"
    "\\rho_0 | rho_0 | kg/m^3 | - | atmospheric density at sea level\n"
    "B | B | kg/m^2 | - | ballistic parameter\n"
    "\\beta | beta | m^-1 | - | inverse scale height of the atmosphere\n"
    "```\n\n## a. {#1a}\n\n"
)


@pytest.mark.parametrize(
    ("sine", "status"),
    [
        (r"\sin|\gamma_E|", "verified"),
        (r"\sin\left|\gamma_E\right|", "verified"),
        (r"(-\sin\gamma_E)", "verified"),
        (r"\sin\gamma_E", "failed"),  # the sign is wrong: the load would be negative
    ],
)
def test_a_document_line_in_sin_abs_gamma_follows_from_the_step(
    write_doc, registry, sine: str, status: str
) -> None:  # type: ignore[no-untyped-def]
    own = _registry(registry, _heat(gamma_E, assuming(gamma_E < 0), _load(gamma_E)))
    line = rf"Q = q_E\left(1 - \exp\left(-\frac{{\rho}}{{B\beta{sine}}}\right)\right)"
    body = f"{SYMBOLS}```{{equation}} (1)\n:1: heat/partial\n{line}\n```\n"
    exam = read_document(write_doc(body), own)
    (check,) = [c for _, block in check_exam(exam, own, ROOT) for c in block]
    assert check.status.value == status, dollars(check.detail)
