"""The calculators of the exam page in Debian's chromium, on a phone (390 px) and a wide
screen (1280 px): each recomputes its part's answers as `reentry-exams solve --json` does for
the same inputs, to 4 significant digits beside the document's value and the change; its
fields are named in the exam's language and tied where the document ties them; a decimal
comma is read, a bad field is said at that field and waits only the results that need it,
and a reset restores the exam's values; the page without JavaScript stays complete. Skips
only without chromium or Playwright."""

from __future__ import annotations

import json
import math
import re
from collections.abc import Iterator
from decimal import Decimal
from pathlib import Path
from typing import Any

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT
from .conftest import EXAM_ID


@pytest.fixture(scope="module", params=[390, 1280], ids=["phone", "wide"])
def loaded(browser: Any, site: Path, request: pytest.FixtureRequest) -> Iterator[Any]:
    """The exam page with JavaScript at each width, loaded once for the module (it is long:
    a load costs more than every test on it); :func:`page` puts its fields back between
    tests."""
    context = browser.new_context(viewport={"width": request.param, "height": 900})
    page = context.new_page()
    page.errors = []
    page.on("pageerror", lambda error: page.errors.append(str(error)))
    page.goto((site / EXAM_ID / "index.html").as_uri())
    try:
        yield page
    finally:
        context.close()


def four_digits(value: float) -> str:
    """``value`` to 4 significant digits, in plain decimals (35396 is 35400)."""
    return format(Decimal(f"{value:.4g}"), "f")


#: Every field back to the value the page was written with, each announced as a user's
#: edit, so that every output is computed again from the defaults.
RESET = """() => {
  for (const field of document.querySelectorAll("form.calculator input:not([readonly])")) {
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
        # gamma_E sets the three angles the document ties to it, each as it writes them
        (
            "4b",
            {"V_E": "7000", "gamma_E": "-20"},
            ["V_E=7000m/s", "gamma_E=-20deg", "gamma_E_rad=-0.349rad", "gamma_F=20deg",
             "gamma_F1_rad=0.349rad"],
        ),
    ],
)  # fmt: skip
def test_a_calculator_gives_what_solve_gives(page, capsys, part, fields, settings) -> None:  # type: ignore[no-untyped-def]
    form = page.locator(f'form.calculator[data-part="{part}"]')
    for name, value in fields.items():
        form.locator(f'input[name="{name}"]').fill(value)
    expected = _solved(capsys, part, *settings)
    outputs = form.locator("output").all()
    exact = {o.get_attribute("data-number"): o.get_attribute("data-value") for o in outputs}
    shown = {o.get_attribute("data-number"): o.text_content() for o in outputs}
    assert set(exact) == set(expected)
    for number, value in expected.items():
        assert float(exact[number]) == pytest.approx(value, rel=1e-9), number
        assert shown[number] == four_digits(value), number
    assert page.errors == []


def _output(form: Any, number: str) -> str:
    return str(form.locator(f'output[data-number="{number}"]').text_content())


def test_a_value_outside_the_domain_is_said_at_the_field_and_the_rest_keeps_working(page) -> None:  # type: ignore[no-untyped-def]
    glide = page.locator('form.calculator[data-part="2d"]')
    glide.locator('input[name="ve_over_vc"]').fill("1")
    assert "the orbital limit of 2e" in glide.locator('[data-for="ve_over_vc"]').text_content()
    assert glide.locator('[data-for="R_min"]').text_content() == ""  # unchanged: not blamed
    assert _output(glide, "ld-needed") == "\u2014"
    assert "the orbital limit of 2e" in glide.locator('[data-why="ld-needed"]').text_content()
    assert _output(glide, "range-ratio") == "0.9407"  # which needs no velocity
    glide.locator('input[name="R_min"]').fill("")
    assert glide.locator('[data-for="R_min"]').text_content() == "a value is needed"
    skip = page.locator('form.calculator[data-part="4b"]')
    skip.locator('input[name="V_E"]').fill("7000")
    assert _output(skip, "v-low-1") != "\u2014"
    assert page.errors == []


def test_one_bad_field_waits_only_the_results_that_need_it(page) -> None:  # type: ignore[no-untyped-def]
    chute = page.locator('form.calculator[data-part="3f"]')
    first = chute.locator('input[name="V_f_8"]')
    first.fill("abc")
    assert first.get_attribute("aria-invalid") == "true"
    assert chute.locator('[data-for="V_f_8"]').text_content() == "not a number"
    assert _output(chute, "rp-8") == "\u2014"
    assert chute.locator('[data-why="rp-8"]').text_content() != ""
    assert _output(chute, "rp-10") == "4.516"
    chute.locator('input[name="V_f_10"]').fill("9")  # the others keep working
    assert _output(chute, "rp-10") == four_digits(45.16 / 9)
    assert chute.locator('input[name="V_f_10"]').get_attribute("aria-invalid") is None
    assert first.get_attribute("aria-invalid") == "true"
    assert page.errors == []


def test_a_decimal_comma_is_a_decimal_point(page) -> None:  # type: ignore[no-untyped-def]
    glide = page.locator('form.calculator[data-part="2d"]')
    field = glide.locator('input[name="ve_over_vc"]')
    field.fill("0,75")
    assert field.get_attribute("aria-invalid") is None
    assert _output(glide, "ve-over-vc-squared") == "0.5625"
    field.fill("0,7,5")
    assert glide.locator('[data-for="ve_over_vc"]').text_content() == "not a number"
    assert page.errors == []


def test_the_angles_the_document_ties_follow_the_entry_angle(page) -> None:  # type: ignore[no-untyped-def]
    skip = page.locator('form.calculator[data-part="4b"]')
    skip.locator('input[name="gamma_E"]').fill("-20")
    tied = {
        n: skip.locator(f'input[name="{n}"]') for n in ("gamma_E_rad", "gamma_F", "gamma_F1_rad")
    }
    assert {n: f.input_value() for n, f in tied.items()} == {
        "gamma_E_rad": "-0.349",
        "gamma_F": "20",
        "gamma_F1_rad": "0.349",
    }
    assert all(f.get_attribute("readonly") is not None for f in tied.values())
    assert _output(skip, "cos-15") == four_digits(math.cos(math.radians(20)))
    about = skip.locator("#" + tied["gamma_F"].get_attribute("aria-describedby"))
    assert "as the document ties them" in about.text_content()
    assert page.errors == []


def test_the_labels_are_the_exams_symbols_and_meanings(page) -> None:  # type: ignore[no-untyped-def]
    skip = page.locator('form.calculator[data-part="4b"]')
    entry = skip.get_by_label("entry velocity", exact=False)
    assert entry.get_attribute("name") == "V_E"
    assert skip.get_by_label("flight-path angle at entry (the exam's -15 deg)").count() == 1
    quantities = [q.text_content() for q in skip.locator(".quantity").all()]
    assert quantities[0] == "velocity at the lowest point of the first skip"
    assert len(set(quantities)) == len(quantities)
    for form in page.locator("form.calculator").all():
        text = form.inner_text()
        for name in ("R_min", "ve_over_vc", "gamma_F1_rad", "rho_p_doc", "v-low-1"):
            assert name not in text, name
    assert page.errors == []


def test_the_reset_restores_the_exams_values(page) -> None:  # type: ignore[no-untyped-def]
    skip = page.locator('form.calculator[data-part="4b"]')
    before = {
        o.get_attribute("data-number"): o.text_content() for o in skip.locator("output").all()
    }
    skip.locator('input[name="gamma_E"]').fill("-25")
    skip.locator('input[name="V_E"]').fill("x")
    assert _output(skip, "v-low-1") == "\u2014"
    skip.get_by_role("button", name="Reset to the exam's values").click()
    after = {o.get_attribute("data-number"): o.text_content() for o in skip.locator("output").all()}
    assert after == before
    assert skip.locator('input[name="gamma_F"]').input_value() == "15"
    assert skip.locator('input[name="V_E"]').input_value() == "8000"
    assert skip.locator("[aria-invalid]").count() == 0
    assert skip.locator('[data-for="V_E"]').text_content() == ""
    assert skip.locator('[data-change="v-low-1"]').text_content() == "0.0 %"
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
    assert ratio == four_digits(6000 / 6378.137)
    assert "the document: 0.9408" in text


def test_the_script_writes_what_the_page_without_it_writes(loaded, browser, site) -> None:  # type: ignore[no-untyped-def]
    loaded.evaluate(RESET)
    scripted = {
        o.get_attribute("data-number"): o.text_content() for o in loaded.locator("output").all()
    }
    changes = [c.text_content() for c in loaded.locator("[data-change]").all()]
    context = browser.new_context(java_script_enabled=False)
    page = context.new_page()
    try:
        page.goto((site / EXAM_ID / "index.html").as_uri())
        plain = {
            o.get_attribute("data-number"): o.text_content() for o in page.locator("output").all()
        }
        plain_changes = [c.text_content() for c in page.locator("[data-change]").all()]
    finally:
        context.close()
    assert scripted == plain
    assert changes == plain_changes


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
