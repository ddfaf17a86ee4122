"""A number that ends a line, with no ``{number}`` directive: recomputed from the side before
it, with the inputs of the same name and the numbers quoted earlier for its symbols."""

from __future__ import annotations

import json
from typing import Any

import pytest

from reentry_exams.cli.main import main
from reentry_exams.document import read_document
from reentry_exams.document.ending import ending_number
from reentry_exams.latex.symbols import SymbolTable

from ..conftest import ROOT

BODY = """```{equation} (1)
:1: unchecked the projection is no step of the derivations | step
V = V_E\\cos\\gamma_E = 7727 m/s
```

The projection once more: $V\\cos\\gamma_E = 7464 m/s$, from the quoted $V$; and from the
data, $V_E\\cos\\gamma_E = 7700 m/s$. In powers of ten,
$V_E\\cos\\gamma_E = 7.727 \\times 10^{3} m/s$. Without values, $mg = 5000 N$. The equation
of motion needs no binding: $\\frac{dh}{dt} = V\\sin\\gamma$.
"""


@pytest.fixture(scope="module")
def checks(tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict[str, Any]]:
    from ..conftest import HEADER

    folder = tmp_path_factory.mktemp("ending")
    path = folder / "test-exam.md"
    path.write_text(HEADER + BODY, encoding="utf-8")
    build = folder / "build"
    arguments = ["verify", "--quiet", "--no-cache", "--root", str(ROOT), "--build-dir", str(build)]
    main([*arguments, str(path)])
    found = json.loads((build / path.stem / "verification.json").read_text("utf-8"))["checks"]
    return {c["id"]: c for c in found}


def _answer(checks: dict[str, dict[str, Any]], claimed: str) -> dict[str, Any]:
    answers = [c for c in checks.values() if c["kind"] == "answer"]
    (found,) = [c for c in answers if c["claimed_text"] == claimed]
    return found


def test_a_number_that_ends_a_line_is_recomputed_from_the_side_before(checks) -> None:  # type: ignore[no-untyped-def]
    number = checks["answer-value-1-1"]
    assert number["status"] == "verified"
    assert number["computed"] == pytest.approx(8000 * 0.9659258262890683)
    assert {i["source_ref"] for i in number["inputs"]} == {"V_E", "gamma_E"}
    # the line's '=' before the number rests on it
    assert checks["equation-1-1-2"]["status"] == "verified"


def test_a_symbol_takes_the_number_quoted_for_it_earlier(checks) -> None:  # type: ignore[no-untyped-def]
    """V is 7727 m/s, as (1) quotes it: 7727 cos 15° = 7463.7, to the interval of 7727."""
    number = _answer(checks, "7464")
    assert number["status"] == "verified"
    assert [(i["symbol"], i["kind"]) for i in number["inputs"] if i["symbol"] == "V"] == [
        ("V", "quoted")
    ]


def test_a_wrong_ending_number_fails_with_the_recomputed_value(checks) -> None:  # type: ignore[no-untyped-def]
    number = _answer(checks, "7700")
    assert number["status"] == "failed"
    assert number["corrected"] == "7727"
    relation = [c for c in checks.values() if c["kind"] == "relation" and "7700" in c["latex"]]
    assert [c["status"] for c in relation] == ["failed"]


def test_a_power_of_ten_is_one_number(checks) -> None:  # type: ignore[no-untyped-def]
    assert _answer(checks, "7.727e3")["status"] == "verified"


def test_a_symbol_without_a_value_is_named(checks) -> None:  # type: ignore[no-untyped-def]
    number = _answer(checks, "5000")
    assert number["status"] == "failed"
    assert "nothing gives $g$ and $m$ a value" in number["detail"]


def test_an_inline_relation_without_a_binding_states_its_step(checks) -> None:  # type: ignore[no-untyped-def]
    (relation,) = [c for c in checks.values() if c["kind"] == "relation" and "dh" in c["latex"]]
    assert relation["status"] == "verified"
    assert relation["step"].endswith("/eom[3]")


def test_only_a_number_ends_a_line() -> None:
    table = SymbolTable(())
    assert ending_number(" 4576 m/s", table) is not None
    assert ending_number("4737 \\cdot 0.966", table) is None
    assert ending_number("\\frac{45.16m^2/s}{V}", table) is None
    assert ending_number(" 0", table) is None  # dq/d\rho = 0: a condition, not a quote
    assert ending_number("-1", table) is None
    number, unit, written = ending_number("1.988 \\times 10^{6}\\,\\mathrm{W/m^2}", table) or (
        None,
        None,
        "",
    )
    assert written == "1.988 \\times 10^{6}\\,\\mathrm{W/m^2}"
    assert number is not None and number.text == "1.988e6"


def test_a_declared_symbol_after_a_number_is_no_unit(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    """``12 V`` with V declared is twelve times V, not twelve volt: no number ends the line."""
    exam = read_document(write_doc("$V_c = 2 V${=unchecked a multiple}\n"), registry)
    table = exam.symbols
    assert ending_number("12 V", table) is None
    assert ending_number("12 V", SymbolTable(())) is not None
