"""`reentry-exams solve`: an exam's answers recomputed with other inputs, and bad inputs."""

from __future__ import annotations

import json
import math

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT

EXAM = "ae4870b-2013-04-18"
R_E = 6378.137  # km, the assumed radius of the inputs table


def _json(capsys, *arguments: str) -> dict:  # type: ignore[no-untyped-def,type-arg]
    assert main(["solve", "--root", str(ROOT), EXAM, *arguments, "--json"]) == 0
    return json.loads(capsys.readouterr().out)  # type: ignore[no-any-return]


def test_2d_with_another_range_follows_the_chain_at_full_precision(capsys) -> None:  # type: ignore[no-untyped-def]
    solved = _json(capsys, "2d", "--set", "R_min=7000km")
    answers = solved["answers"]
    assert [a["symbol_latex"] for a in answers] == ["R/R_e", "-2R/R_e", "V_E^2/V_c^2", "L/D"]
    ratio = 7000 / R_E
    assert answers[0]["value"] == pytest.approx(ratio, rel=1e-12)
    assert answers[1]["value"] == pytest.approx(-2 * ratio, rel=1e-12)  # not -2 x 1.098
    assert answers[3]["value"] == pytest.approx(-2 * ratio / math.log(1 - 0.64), rel=1e-12)
    assert [a["original"] for a in answers] == ["0.9408", "-1.881", "0.64", "1.922"]
    assert {"name": "R_min", "value": 7000.0, "unit": "km"} in solved["inputs"]


def test_without_changes_it_gives_the_recomputation_the_checks_accept(capsys) -> None:  # type: ignore[no-untyped-def]
    (ld,) = [a for a in _json(capsys, "2d")["answers"] if a["id"] == "ld-needed"]
    assert ld["value"] == pytest.approx(1.8415552, rel=1e-7)  # the erratum's 1.841


def test_an_input_in_another_unit_of_its_dimension_gives_the_same_answers(capsys) -> None:  # type: ignore[no-untyped-def]
    in_km = _json(capsys, "2d", "--set", "R_min=7000km")["answers"]
    in_m = _json(capsys, "2d", "--set", "R_min=7e6 m")["answers"]
    assert [a["value"] for a in in_km] == pytest.approx([a["value"] for a in in_m], rel=1e-15)


def test_4b_with_another_entry_speed(capsys) -> None:  # type: ignore[no-untyped-def]
    answers = _json(capsys, "4b", "--set", "V_E=7000m/s")["answers"]
    low = next(a for a in answers if a["id"] == "v-low-1")
    assert low["value"] == pytest.approx(7000 * math.exp(-0.262), rel=1e-12)
    assert low["unit"] == "m/s" and low["original"] == "6157m/s"


def test_the_text_shows_formula_values_result_and_the_original(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["solve", "--root", str(ROOT), EXAM, "2d", "--set", "R_min=7000km"]) == 0
    out = capsys.readouterr().out
    assert "R/R_e = \\frac{R}{R_e}" in out
    assert "with R = 7000 km, R_e = 6378.137 km" in out
    assert "(the document: 1.922)" in out


@pytest.mark.parametrize(
    ("arguments", "said"),
    [
        (["2d", "--set", "Rmin=7000km"], "no input 'Rmin' (known: R_min, R_e,"),
        (["2d", "--set", "R_min=7000m/s"], "R_min is a length (m); 7000 m/s is a speed (m/s)"),
        (["2d", "--set", "ve_over_vc=1"], "the orbital limit of 2e"),
        (["2d", "--set", "R_min=abc"], "write NAME=VALUE[UNIT]"),
        (["2d", "--set", "R_min=7000parsec"], "unknown unit 'parsec'"),
        (["9z"], "part '9z' quotes no computed answer (parts that do: 2d, 3f, 4b, 4c)"),
    ],
)
def test_a_bad_input_is_one_line_and_exit_2(capsys, arguments, said) -> None:  # type: ignore[no-untyped-def]
    assert main(["solve", "--root", str(ROOT), EXAM, *arguments]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and len(captured.err.strip().splitlines()) == 1
    assert said in captured.err and "Traceback" not in captured.err


def test_an_unknown_exam_lists_the_known_ones(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["solve", "--root", str(ROOT), "ae4870b-1999-01-01"]) == 2
    assert f"(known: {EXAM})" in capsys.readouterr().err


def test_a_change_no_answer_uses_says_so_and_names_the_rounding_used(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["solve", "--root", str(ROOT), EXAM, "4b", "--set", "gamma_E=-20deg"]) == 0
    err = capsys.readouterr().err
    assert "note: gamma_E changes no answer" in err and "gamma_E_rad" in err


@pytest.mark.parametrize(
    ("setting", "said"),
    [
        ("R_min=1e400km", "is not a finite number"),
        ("R_min=-5km", "a range is a positive distance"),
    ],
)
def test_a_value_no_formula_can_take_is_refused(capsys, setting, said) -> None:  # type: ignore[no-untyped-def]
    assert main(["solve", "--root", str(ROOT), EXAM, "2d", "--set", setting]) == 2
    assert said in capsys.readouterr().err
