"""Input names cannot splice the calculators' script: a name that is no identifier is
refused at its row, and the names that are (``__proto__``, ``constructor``) reach the
script only as data, in its one JSON value, and work on the page."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest

from reentry_exams.report.calculators import _json

from ..conftest import HEADER
from . import harness

#: A number recomputed from two inputs given the names of Object.prototype's properties.
BODY = """## a. {#1a}

The speed at the lowest point is 6158 m/s.

```{number} 6158 m/s
:id: low
:formula: skipping.velocity
:with: V_E=__proto__, gamma=0 rad, gamma_E=gamma_E_rad, LD=constructor
```
"""
PROTOTYPE = HEADER.replace("\nV_E | 8000", "\n__proto__ | 8000").replace(
    "\nLD | 1 |", "\nconstructor | 1 |"
)


def _project(tmp_path: Path, header: str, body: str = BODY) -> Path:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / "names.md"
    document.write_text(header + body, encoding="utf-8")
    return document


def _payload(script: str) -> dict[str, Any]:
    """The script's one JSON value: the line ``const EXAM = {...};``."""
    lines = [line for line in script.splitlines() if line.startswith("const EXAM = ")]
    assert len(lines) == 1, "the script has no single EXAM value"
    value: dict[str, Any] = json.loads(lines[0].removeprefix("const EXAM = ").removesuffix(";"))
    return value


def test_an_input_name_that_is_no_identifier_is_refused_at_its_row(tmp_path: Path) -> None:
    header = HEADER.replace("\nV_E | 8000", "\nx@UNITS@y | 8000")
    body = BODY.replace("V_E=__proto__", "V_E=x@UNITS@y").replace("=constructor", "=LD")
    document = _project(tmp_path, header, body)
    run = harness.build(tmp_path, [document], "--no-pdf")
    assert run.code == 2, run.err
    error = run.error()
    row = header.splitlines().index("x@UNITS@y | 8000 m/s | exact | exam data") + 1
    assert (error["path"], int(error["line"])) == (str(document), row)
    assert error["message"] == (
        "input name 'x@UNITS@y': use letters, digits and _, starting with a letter or _ "
        "(V_E, gamma_E_rad)"
    )
    assert not (run.build / "names").exists()


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The exam whose inputs are named ``__proto__`` and ``constructor``, built."""
    project = tmp_path_factory.mktemp("prototype")
    run = harness.build(project, [_project(project, PROTOTYPE)], "--no-pdf")
    assert run.code == 0, run.err
    return run.build / "names"


def test_every_name_reaches_the_script_as_data_in_its_one_json_value(built: Path) -> None:
    script = (built / "calculators.js").read_text(encoding="utf-8")
    payload = _payload(script)
    assert [name for name, _ in payload["inputs"]] == [
        "__proto__",
        "gamma_E",
        "gamma_E_rad",
        "constructor",
        "K",
    ]
    assert payload["numbers"] == [
        {
            "id": "low",
            "unit": 1.0,
            "with": [
                ["input", "__proto__"],
                ["value", 0.0],
                ["input", "gamma_E_rad"],
                ["input", "constructor"],
            ],
            "document": 6158.0,
            # the fields a reader edits: gamma_E_rad is set from gamma_E, which it rounds
            "needs": ["__proto__", "constructor", "gamma_E"],
        }
    ]
    assert payload["ties"] == [["gamma_E_rad", {"leader": "gamma_E", "sign": 1, "decimals": 3}]]
    # Nowhere else: not a key, a property or a word of the code.
    assert script.count("__proto__") == 3 and script.count('"constructor"') == 3
    assert "@" not in script


def test_the_json_of_the_script_is_safe_in_a_script_element() -> None:
    value = {"name": "</script><script>alert(1)</script>", "line": "a\u2028b\u2029c <!--"}
    text = _json(value)
    assert "<" not in text and "\u2028" not in text and "\u2029" not in text
    assert json.loads(text) == value


def test_prototype_names_compute_on_the_page(browser: Any, built: Path) -> None:
    context = browser.new_context()
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        page.goto((built / "index.html").as_uri())
        form = page.locator('form.calculator[data-part="1a"]')
        form.locator('input[name="__proto__"]').fill("9000")
        form.locator('input[name="constructor"]').fill("2")
        output = form.locator('output[data-number="low"]')
        shown, exact = output.text_content(), output.get_attribute("data-value")
    finally:
        context.close()
    assert errors == []
    assert shown == "7895"  # to 4 digits; the value itself in data-value
    assert exact is not None
    assert float(exact) == pytest.approx(9000 * math.exp(-0.262 / 2), rel=1e-9)
