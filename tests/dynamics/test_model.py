"""The planar equations of motion integrated: conventions first, then the skip of 4b.

Before any difference between the analytic answers and the full dynamics is blamed on
physics, the integrator must agree with the derivations where they are exact: without
weight (and so without the Earth's curvature) the skip's velocity law and its density at
the lowest point come out of the integration; without air, the energy of a Kepler arc is
conserved.
"""

from __future__ import annotations

import dataclasses
import json
import math

import pytest

from reentry_exams.checks.cache import FORMAT
from reentry_exams.document import read_document
from reentry_exams.dynamics import Earth, Terms, Vehicle, fly
from reentry_exams.seal import Seal
from reentry_exams.simulate import cases, simulate

from ..conftest import EXAM

EARTH = Earth(radius=6378137.0, g_0=9.80665, rho_0=1.225, scale_height=7000.0)
WEIGHTLESS = Terms(weight=False, curvature=False)
INTERFACE = 120e3
ENTRY = math.radians(-15)


def _skip(terms: Terms, loading: float = 7857.0, ld: float = 1.0):  # type: ignore[no-untyped-def]
    events = [("lowest", lambda t, y: y[1], 1, 0), ("exit", lambda t, y: y[2] - INTERFACE, 1, 1)]
    vehicle = Vehicle(ld * loading / EARTH.g_0, ld)
    return fly(EARTH, vehicle, [8000.0, ENTRY, INTERFACE, 0.0], events, terms)


@pytest.mark.parametrize("ld", [0.5, 1.0, 2.0])
def test_without_weight_the_velocity_law_holds_to_1e_6(ld: float) -> None:
    flight = _skip(WEIGHTLESS, ld=ld)
    for event in ("lowest", "exit"):
        speed, angle, _, _ = flight.at(event)
        law = 8000.0 * math.exp(-(angle - ENTRY) / ld)
        assert abs(speed / law - 1) < 1e-6, event
    # and the exit angle is minus the entry angle (the angle law at the same density)
    assert abs(flight.at("exit")[1] / -ENTRY - 1) < 1e-6


def test_without_weight_the_lowest_point_has_the_density_of_eq_33() -> None:
    loading = 7857.0
    flight = _skip(WEIGHTLESS, loading)
    density = EARTH.density(flight.at("lowest")[2])
    # cos(gamma) - cos(gamma_E) = g/(2 beta) (rho - rho_E)/((W/S)/C_L), beta = 1/H: with
    # the density at the interface kept, exactly; the document's eq. (33) drops it.
    beta = 1 / EARTH.scale_height
    at_interface = EARTH.density(INTERFACE)
    exact = at_interface + (1 - math.cos(ENTRY)) * 2 * beta * loading / EARTH.g_0
    assert abs(density / exact - 1) < 1e-6
    eq_33 = math.sin(ENTRY / 2) ** 2 * 4 * beta / EARTH.g_0 * loading
    assert abs(density / eq_33 - 1) < 1e-5  # rho_E / rho_p is 6e-6 at 120 km


def test_the_full_dynamics_differs_and_the_weight_is_why() -> None:
    full, weightless = _skip(Terms()), _skip(WEIGHTLESS)
    # With its weight the vehicle turns up later, lower and slower: the signs of physics.
    assert full.at("exit")[1] < weightless.at("exit")[1]
    assert full.at("exit")[0] < weightless.at("exit")[0]


def test_without_air_a_kepler_arc_keeps_its_energy() -> None:
    vacuum = Earth(EARTH.radius, EARTH.g_0, rho_0=0.0, scale_height=EARTH.scale_height)
    mu = EARTH.g_0 * EARTH.radius**2
    events = [("top", lambda t, y: y[1], -1, 1)]
    start = [7000.0, math.radians(10), 120e3, 0.0]
    flight = fly(vacuum, Vehicle(1000.0), start, events)
    energies = [
        v**2 / 2 - mu / (EARTH.radius + h)
        for v, h in zip(flight.states[0], flight.states[2], strict=True)
    ]
    assert max(abs(e / energies[0] - 1) for e in energies) < 1e-8
    # angular momentum r V cos(gamma) too: the centrifugal term has its sign right
    momenta = [
        (EARTH.radius + h) * v * math.cos(g)
        for v, g, h in zip(flight.states[0], flight.states[1], flight.states[2], strict=True)
    ]
    assert max(abs(m / momenta[0] - 1) for m in momenta) < 1e-8


def test_every_result_of_the_exam_is_explained_by_its_switched_off_rerun(registry) -> None:  # type: ignore[no-untyped-def]
    cases = {c.ref: c for c in simulate(read_document(EXAM, registry), registry)}
    assert sorted(cases) == ["1j", "2d", "3f", "4b"]
    assert len(cases["4b"].outcome.comparisons) == 6
    assert len(cases["3f"].outcome.comparisons) == 3
    assert len(cases["1j"].outcome.comparisons) == 2
    for case in (cases["1j"], cases["3f"], cases["4b"]):
        for comparison in case.outcome.comparisons:
            # what is left: the density at the interface, which the analytic laws drop
            assert abs(comparison.residual) < 3e-5, comparison.quantity
            if comparison.simulated is not None:  # a difference the rerun explains
                assert abs(comparison.relative_difference or 0) > 50 * abs(comparison.residual)
    # The glide: the terms explain most of the difference, not all of it; what is left is
    # the shallow, quasi-steady glide itself (gamma, dgamma/dt near 0), no term of the
    # equations, and it stays below a fifth of the difference.
    for comparison in cases["2d"].outcome.comparisons:
        assert comparison.simulated is not None
        assert abs(comparison.residual) < 0.2 * abs(comparison.relative_difference or 0)
    case = cases["4b"]
    missing = [c for c in case.outcome.comparisons if c.simulated is None]
    assert [c.quantity for c in missing] == ["speed at the exit of skip 2"]
    assert "does not leave after skip 2" in missing[0].note


def test_dynamics_json_is_written_beside_verification_json(real_build) -> None:  # type: ignore[no-untyped-def]
    out = real_build
    assert (out / "ae4870b-2013-04-18" / "verification.json").is_file()
    document = json.loads((out / "ae4870b-2013-04-18" / "dynamics.json").read_text("utf-8"))
    assert document["schema_version"] == 1
    skip, descent, _, _ = sorted(document["cases"], key=lambda c: c["ref"], reverse=True)
    assert {i["name"] for i in skip["inputs"]} >= {"V_E", "gamma_E", "LD", "rho_p_doc", "h_i"}
    assert descent["ref"] == "3f" and descent["error"] is None
    for result in document["results"]:
        assert set(result) == {
            "case", "quantity", "unit", "analytic", "simulated", "relative_difference",
            "cause", "without_cause", "residual", "note",
        }  # fmt: skip
        assert result["cause"].startswith(
            ("weight neglected", "density taken constant", "weight along the path")
        )


def test_the_claim_of_1j_holds_without_weight_and_not_quite_with_it(registry) -> None:  # type: ignore[no-untyped-def]
    cases = {c.ref: c for c in simulate(read_document(EXAM, registry), registry)}
    light, heavy = cases["1j"].outcome.comparisons
    # Allen-Eggers: the same peak at both coefficients, and the integration agrees.
    assert light.analytic == heavy.analytic
    assert abs(light.without / heavy.without - 1) < 3e-5
    # With the weight the peak is higher, and no longer the same at both.
    assert light.simulated is not None and heavy.simulated is not None
    assert light.simulated > light.analytic and heavy.simulated > light.simulated


def test_a_case_that_cannot_fly_with_the_documents_values_fails_without_a_crash(
    registry,  # type: ignore[no-untyped-def]
    tmp_path,
) -> None:
    copy = tmp_path / EXAM.name
    copy.write_text(EXAM.read_text("utf-8").replace("V_E | 8000 m/s |", "V_E | 0 m/s |"))
    copy.with_suffix(".bib").write_text(EXAM.with_suffix(".bib").read_text("utf-8"))
    case = next(
        c for c in simulate(read_document(copy, registry), registry) if c.name.startswith("skip")
    )
    assert case.outcome.comparisons == ()
    assert case.outcome.error is not None
    assert case.outcome.error.startswith("the case cannot be integrated with these values")


def test_a_rebuild_takes_the_cases_from_the_cache(tmp_path, capsys, warm_cache) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.cli import main

    from ..conftest import ROOT

    copy = tmp_path / EXAM.name
    copy.write_text(EXAM.read_text("utf-8"))
    copy.with_suffix(".bib").write_text(EXAM.with_suffix(".bib").read_text("utf-8"))
    out = tmp_path / "build"
    # The checks and figures the session computed; the cases not.
    cache = warm_cache(out / ".cache")
    for record in cache.glob("simulation-*.json"):
        record.unlink()
    command = ["build", "--root", str(ROOT), "--no-pdf", "--build-dir", str(out), str(copy)]
    assert main(command) == 0
    assert "integrating 4 cases" in _said(capsys)
    first = (out / "ae4870b-2013-04-18" / "dynamics.json").read_text("utf-8")
    # A word of prose changes: the page is rebuilt, the cases come from the cache.
    copy.write_text(copy.read_text("utf-8").replace("initimidating", "intimidating"))
    assert main(command) == 0
    assert "integrating" not in _said(capsys)
    assert (out / "ae4870b-2013-04-18" / "dynamics.json").read_text("utf-8") == first
    # A spoiled cache entry is integrated again, not trusted, though this user sealed it.
    for record in (out / ".cache").glob("simulation-*.json"):
        spoiled = f'{{"format": {FORMAT}, "derived": 1}}'.encode()
        record.write_bytes(Seal.of_user().sealed(record.name, spoiled))
    copy.write_text(copy.read_text("utf-8").replace("intimidating", "initimidating"))
    assert main(command) == 0
    assert "integrating 4 cases" in _said(capsys)


def _said(capsys) -> str:  # type: ignore[no-untyped-def]
    captured = capsys.readouterr()
    return str(captured.out + captured.err)


@pytest.mark.parametrize(
    "change",
    [
        {"V_E": 1e30},
        {"H": 1e-9},
        {"rho_p": 0.0},
        {"LD": -1.0},
        {"gamma_E": math.radians(30)},
        {"V_E": float("nan")},
    ],
    ids=["huge speed", "tiny scale height", "no density", "negative L/D", "climbing", "nan"],
)
def test_hostile_values_give_a_failed_case_not_a_crash(registry, change) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.simulate import run_case

    (case,) = [
        c for c in cases(read_document(EXAM, registry), registry) if c.name.startswith("skip")
    ]
    outcome = run_case(dataclasses.replace(case, values={**case.values, **change}), 5.0)
    assert outcome.error is not None and outcome.comparisons == ()


def test_a_glide_from_a_slow_entry_compares_only_the_ends_below_it(registry) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.output.dynamics import dynamics_json
    from reentry_exams.simulate import Simulated, run_case

    (case,) = [
        c for c in cases(read_document(EXAM, registry), registry) if c.name.startswith("gliding")
    ]
    slow = dataclasses.replace(case, values={**case.values, "V_E_over_V_c": 0.3})
    outcome = run_case(slow, 20.0)
    assert outcome.error is None
    assert [c.quantity for c in outcome.comparisons] == [
        "range to V = 0.2 V_c",
        "range to V = 0.1 V_c",
    ]
    json.loads(dynamics_json("x", [Simulated(case, outcome)]))


@pytest.mark.parametrize(
    ("row", "wrong", "directive", "message"),
    [
        (
            "gamma_E_1j | -20 deg |",
            "gamma_E_1j | -20 |",
            "```{simulation} peak",
            "simulation peak: gamma_E=gamma_E_1j: the input gamma_E_1j is an angle and needs "
            "its unit (deg or rad)",
        ),
        (
            "h_open | 3 km |",
            "h_open | 3 km/s |",
            "```{simulation} descent",
            "simulation descent: h_open=h_open: the input h_open is a speed (m/s), where the "
            "case needs a length (m)",
        ),
    ],
)
def test_an_input_of_another_dimension_than_a_role_needs_fails_verify(
    tmp_path, capsys, row: str, wrong: str, directive: str, message: str
) -> None:  # type: ignore[no-untyped-def]
    # Issue 21, hole 4: verify integrates nothing, and used to pass what the build then
    # failed. The binding is refused as it is read, by both, at the case's directive.
    from reentry_exams.cli import main

    from ..conftest import ROOT

    copy = tmp_path / EXAM.name
    text = EXAM.read_text("utf-8")
    copy.write_text(text.replace(row, wrong))
    copy.with_suffix(".bib").write_text(EXAM.with_suffix(".bib").read_text("utf-8"))
    line = text[: text.index(directive)].count("\n") + 1
    arguments = ["--root", str(ROOT), "--build-dir", str(tmp_path / "build"), "--no-cache"]
    assert main(["verify", "--quiet", *arguments, str(copy)]) == 2
    assert capsys.readouterr().err.startswith(f"reentry-exams: {copy}:{line}: {message}\n")


def test_an_exam_not_read_from_a_document_with_a_misfit_input_fails_its_case(registry) -> None:  # type: ignore[no-untyped-def]
    # The reader refuses such a row; an exam built otherwise still gets a failed case, not a
    # crashed integration.
    exam = read_document(EXAM, registry)
    angle = exam.input("gamma_E_1j")
    assert angle is not None
    unitless = dataclasses.replace(angle, unit=dataclasses.replace(angle.unit, text=""))
    inputs = tuple(unitless if i is angle else i for i in exam.inputs)
    found = {c.ref: c for c in simulate(dataclasses.replace(exam, inputs=inputs), registry)}
    assert (
        found["1j"].outcome.error
        == "the input gamma_E_1j is an angle and needs its unit (deg or rad)"
    )
