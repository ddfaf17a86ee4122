"""The calculators of the exam page in Debian's chromium: each recomputes its part's answers
as `reentry-exams solve --json` does for the same inputs, says what is wrong at the field,
and the page without JavaScript stays complete. Skips only without chromium or Playwright."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT
from .conftest import EXAM_ID


@pytest.fixture(scope="module")
def loaded(browser: Any, site: Path) -> Iterator[Any]:
    """The exam page with JavaScript, loaded once for the module (it is long: a load costs
    more than every test on it); :func:`page` puts its fields back between tests."""
    context = browser.new_context()
    page = context.new_page()
    page.errors = []
    page.on("pageerror", lambda error: page.errors.append(str(error)))
    page.goto((site / EXAM_ID / "index.html").as_uri())
    try:
        yield page
    finally:
        context.close()


#: Every field back to the value the page was written with, each announced as a user's
#: edit, so that every output is computed again from the defaults.
RESET = """() => {
  for (const field of document.querySelectorAll("form.calculator input")) {
    field.value = field.defaultValue;
    field.dispatchEvent(new Event("input", {bubbles: true}));
  }
}"""


@pytest.fixture
def page(loaded: Any) -> Any:
    loaded.evaluate(RESET)
    loaded.errors.clear()
    return loaded


def _solved(capsys, part: str, *settings: str) -> dict[str, float]:  # type: ignore[no-untyped-def]
    arguments = [a for s in settings for a in ("--set", s)]
    assert main(["solve", "--root", str(ROOT), EXAM_ID, part, *arguments, "--json"]) == 0
    return {a["id"]: a["value"] for a in json.loads(capsys.readouterr().out)["answers"]}


@pytest.mark.parametrize(
    ("part", "fields", "settings"),
    [
        ("2d", {"R_min": "7000"}, ["R_min=7000km"]),
        ("3f", {"V_f_8": "9", "K": "50"}, ["V_f_8=9m/s", "K=50m^2/s"]),
        ("4b", {"V_E": "7000", "gamma_E_rad": "-0.3"}, ["V_E=7000m/s", "gamma_E_rad=-0.3rad"]),
    ],
)
def test_a_calculator_gives_what_solve_gives(page, capsys, part, fields, settings) -> None:  # type: ignore[no-untyped-def]
    form = page.locator(f'form.calculator[data-part="{part}"]')
    for name, value in fields.items():
        form.locator(f'input[name="{name}"]').fill(value)
    expected = _solved(capsys, part, *settings)
    shown = {o.get_attribute("data-number"): o.text_content() for o in form.locator("output").all()}
    assert set(shown) == set(expected)
    for number, value in expected.items():
        assert float(shown[number]) == pytest.approx(value, rel=1e-9), number
    assert page.errors == []


def test_a_value_outside_the_domain_is_said_at_the_field_and_the_rest_keeps_working(page) -> None:  # type: ignore[no-untyped-def]
    glide = page.locator('form.calculator[data-part="2d"]')
    glide.locator('input[name="ve_over_vc"]').fill("1")
    assert "the orbital limit of 2e" in glide.locator('[data-for="ve_over_vc"]').text_content()
    assert glide.locator("output").first.text_content() == "\u2014"
    glide.locator('input[name="R_min"]').fill("")
    assert glide.locator('[data-for="R_min"]').text_content() == "a value is needed"
    skip = page.locator('form.calculator[data-part="4b"]')
    skip.locator('input[name="V_E"]').fill("7000")
    assert skip.locator("output").first.text_content() != "\u2014"
    assert page.errors == []


def test_without_javascript_each_calculator_shows_the_exams_answers(browser, site) -> None:  # type: ignore[no-untyped-def]
    context = browser.new_context(java_script_enabled=False)
    page = context.new_page()
    try:
        page.goto((site / EXAM_ID / "index.html").as_uri())
        form = page.locator('form.calculator[data-part="2d"]')
        ratio = form.locator('output[data-number="range-ratio"]').text_content()
        text = form.text_content()
    finally:
        context.close()
    assert float(ratio) == pytest.approx(6000 / 6378.137, rel=1e-9)
    assert "the document: 0.9408" in text


def test_a_page_without_calculators_loads_no_script(site: Path) -> None:
    page = (site / EXAM_ID / "index.html").read_text("utf-8")
    # besides the engine's print.js, which opens every detail for printing, and study.js
    scripts = re.findall(r"<script\b[^>]*>", page)
    assert scripts == [
        '<script src="calculators.js" defer>',
        '<script src="print.js" defer>',
        '<script src="study.js" defer>',
    ]
    assert (site / EXAM_ID / "calculators.js").stat().st_size < 20_000
    index = (site / "index.html").read_text("utf-8")
    assert "<script" not in index
