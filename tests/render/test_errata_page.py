"""Errata you can compare (issue 23, item 4), in Debian's chromium: the written and the
corrected forms at display size, one above the other on a phone, the change boxed as well as
coloured (at AA contrast in both schemes); an erratum's link lands on the equation's line,
in view, and the line's "back to the list" link returns to the entry."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from .conftest import exam_page
from .test_layout import _contrast, _rgb

#: An erratum of a line deep in the page, of a block of several lines: (28), its first line.
ENTRY = "(28), first line"

#: Whether an element's box is wholly inside the window.
IN_VIEW = """e => { const r = e.getBoundingClientRect();
    return r.top >= 0 && r.bottom <= innerHeight && r.height > 0; }"""


@pytest.mark.parametrize("width", [390, 1280])
def test_an_erratum_link_lands_on_its_line_and_the_back_link_returns(
    browser: Any, site: Path, width: int
) -> None:
    for page in exam_page(browser, site, viewport={"width": width, "height": 800}):
        link = page.locator("#errata > ol > li > a", has_text=ENTRY).first
        entry = link.evaluate("a => a.parentElement.id")
        target = link.get_attribute("href")
        assert target is not None and target.endswith("-line-1"), target
        link.click()
        line = page.locator(target)
        assert line.evaluate("e => e.classList.contains('eq-line')"), "not the equation's line"
        assert page.evaluate("location.hash") == target
        assert page.locator(f"{target} .eq-math").evaluate(IN_VIEW), "the line is not in view"
        back = page.locator(f"{target} a.back").first
        assert back.get_attribute("href") == f"#{entry}"
        back.click()
        assert page.evaluate("location.hash") == f"#{entry}"
        assert page.locator(f"#{entry} > a").evaluate(IN_VIEW), "the entry is not in view"


def test_the_two_forms_are_display_math_one_above_the_other_on_a_phone(
    browser: Any, site: Path
) -> None:
    for page in exam_page(browser, site, viewport={"width": 390, "height": 800}):
        pairs = page.locator("#errata .side-by-side")
        assert pairs.count() > 5
        for index in range(pairs.count()):
            pair = pairs.nth(index)
            assert pair.locator("math").evaluate_all(
                "els => els.length === 2 && els.every(m => m.getAttribute('display') === 'block')"
            )
            written = pair.locator(".written").bounding_box()
            corrected = pair.locator(".corrected").bounding_box()
            assert written and corrected
            assert corrected["y"] >= written["y"] + written["height"] - 1, "not stacked"


#: Each mark's border, and the first opaque background behind it.
BORDERS = """els => els.map(e => {
    const s = getComputedStyle(e);
    let back = e, bg = 'rgba(0, 0, 0, 0)';
    while (back) { bg = getComputedStyle(back).backgroundColor;
                   if (!bg.startsWith('rgba') || !bg.endsWith(', 0)')) break;
                   back = back.parentElement; }
    return {bottom: parseFloat(s.borderBottomWidth), style: s.borderBottomStyle,
            colour: s.borderBottomColor, back: bg, what: e.textContent.slice(0, 30)};
})"""


@pytest.mark.parametrize("scheme", ["light", "dark"])
def test_the_changed_part_is_boxed_or_underlined_at_aa_contrast(
    browser: Any, site: Path, scheme: str
) -> None:
    for page in exam_page(
        browser, site, color_scheme=scheme, viewport={"width": 1280, "height": 900}
    ):
        marks = page.eval_on_selector_all("#errata .side-by-side mstyle[mathcolor]", BORDERS)
        assert len(marks) > 10, "too few marks: the test tests nothing"
        for mark in marks:
            assert mark["style"] != "none" and mark["bottom"] >= 2, f"{scheme}: not marked {mark}"
            ratio = _contrast(_rgb(mark["colour"]), _rgb(mark["back"]))
            assert ratio >= 4.5, f"{scheme}: the mark's line at contrast {ratio:.2f}: {mark}"
