"""The study view in Debian's chromium, as a student uses it: "Try it first" hides one part's
answers and nothing of any other, "Check this part" shows them again, printing and a page
without JavaScript show everything. The screenshots written here are for review, not compared."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from .conftest import EXAM_ID, exam_page

#: What a part shows of its answers: verdicts, numbers' verdicts, errata marks, calculators.
ANSWERS = ".verdict, .number, .badge, form.calculator output, .dynamics, .claim .answer"
#: Each element of ANSWERS on the page, with its part (or "") and whether it is seen.
SEEN = f"""() => [...document.querySelectorAll({ANSWERS!r})].map(e => ({{
    part: e.closest('.part') ? e.closest('.part').dataset.part : '',
    seen: e.checkVisibility()}}))"""


def _open(browser: Any, site: Path, width: int, **options: Any) -> Iterator[Any]:
    yield from exam_page(browser, site, viewport={"width": width, "height": 900}, **options)


@pytest.fixture(scope="module")
def pages(browser: Any, site: Path) -> Iterator[dict[int, Any]]:
    """One page a width, shared by the tests that hide a part and show it again (each leaves
    the page as it found it, and the next asserts that it did)."""
    opened: dict[int, Any] = {}
    contexts = []
    for width in (390, 1280):
        context = browser.new_context(viewport={"width": width, "height": 900})
        contexts.append(context)
        opened[width] = context.new_page()
        opened[width].goto((site / EXAM_ID / "index.html").as_uri(), wait_until="load")
    yield opened
    for context in contexts:
        context.close()


def _control(page: Any, part: str) -> Any:
    return page.locator(f".study-control:has(+ #answers-{part}) button")


def _seen(page: Any, part: str) -> tuple[list[bool], list[bool]]:
    """Whether each of the part's answers is seen, and each of every other part's."""
    found = page.evaluate(SEEN)
    return [f["seen"] for f in found if f["part"] == part], [
        f["seen"] for f in found if f["part"] != part
    ]


@pytest.mark.parametrize("width", [390, 1280])
@pytest.mark.parametrize("part", ["2d", "4b", "1f"])
def test_try_it_first_hides_that_parts_answers_and_nothing_else(
    pages: dict[int, Any], width: int, part: str
) -> None:
    page = pages[width]
    assert page.locator(".answers[hidden]").count() == 0, "a test before left a part hidden"
    own, others = _seen(page, part)
    assert len(own) >= 3 and all(own), f"part {part} before: {own}"
    button = _control(page, part)
    assert button.text_content() == f"Try it first: part {part}"
    assert button.get_attribute("aria-expanded") == "true"
    # by the keyboard, as a student who tabs to it would
    button.focus()
    page.keyboard.press("Enter")
    hidden, others_now = _seen(page, part)
    assert not any(hidden), f"part {part}: {sum(hidden)} of {len(hidden)} answers still seen"
    assert others_now == others, "hiding one part changed what another shows"
    assert button.get_attribute("aria-expanded") == "false"
    assert button.text_content() == f"Check this part: part {part}"
    # what stays: the part's heading or label, the note on its question, the control
    note = page.locator(f'.part[data-part="{part}"] > .no-question')
    assert note.text_content() == f"The text of question {part} is not in the source."
    assert note.is_visible() and button.is_visible()
    wide, shown = page.evaluate("[document.documentElement.scrollWidth, innerWidth]")
    assert wide <= shown, f"at {width} px with {part} hidden the page is {wide} px wide"
    page.keyboard.press("Space")
    assert _seen(page, part) == (own, others), "check this part did not show it all again"
    assert button.text_content() == f"Try it first: part {part}"


@pytest.mark.parametrize("width", [390, 1280])
def test_without_javascript_every_answer_shows_and_there_is_no_control(
    browser: Any, site: Path, width: int
) -> None:
    for page in _open(browser, site, width, java_script_enabled=False):
        assert page.locator(".study-control").count() == 0
        found = page.evaluate(SEEN)  # evaluated by Playwright, not by the page's scripts
        assert len(found) > 100 and all(f["seen"] for f in found if f["part"])
        assert page.locator(".answers[hidden]").count() == 0


def test_each_part_with_answers_has_one_control(pages: dict[int, Any]) -> None:
    for page in [pages[1280]]:
        parts = page.eval_on_selector_all(
            ".answers[data-study]", "els => els.map(e => e.dataset.study)"
        )
        controls = page.eval_on_selector_all(
            ".study-control button", "els => els.map(e => e.getAttribute('aria-controls'))"
        )
        assert len(parts) >= 15 and controls == [f"answers-{p}" for p in parts]
        # a part with nothing to hide (2a: no answer in the seed) has no control
        assert "2a" not in parts and page.locator("#answers-2a").count() == 1


def test_printing_and_a_link_to_a_hidden_verdict_show_the_part(browser: Any, site: Path) -> None:
    for page in _open(browser, site, 1280):
        _control(page, "2d").click()
        assert page.locator("#answers-2d").is_hidden()
        page.emulate_media(media="print")
        assert page.locator("#answers-2d").is_visible(), "print hides a part"
        assert page.locator(".study-control").first.is_hidden(), "print shows the control"
        page.emulate_media(media="screen")
        assert page.locator("#answers-2d").is_hidden()
        # an erratum of the list at the top, whose verdict is in the hidden part
        targets = page.eval_on_selector_all(
            '#errata a[href^="#check-"]',
            "els => els.map(a => a.getAttribute('href')).filter(h => "
            "document.querySelector(h).closest('#answers-2d'))",
        )
        assert targets, "no erratum of the list stands in 2d"
        page.locator(f'#errata a[href="{targets[0]}"]').first.click()
        assert page.locator("#answers-2d").is_visible(), "the link led into a hidden part"
        assert _control(page, "2d").get_attribute("aria-expanded") == "true"


SHOTS = {
    "top": "header",
    "2d": '.part[data-part="2d"]',
    "4b": '.part[data-part="4b"]',
    "calculator": 'form.calculator[data-part="2d"]',
}


@pytest.mark.parametrize("width", [390, 1280])
def test_screenshots_for_review(pages: dict[int, Any], real_build: Path, width: int) -> None:
    """The top, parts 2d and 4b, and a calculator, into ``build/screenshots/`` (not compared)."""
    folder = real_build / "screenshots"
    folder.mkdir(exist_ok=True)
    for page in [pages[width]]:
        page.evaluate("scrollTo(0, 0)")
        for name, selector in SHOTS.items():
            path = folder / f"{name}-{width}.png"
            if name == "top":
                page.screenshot(path=path)
            else:
                page.locator(selector).screenshot(path=path)
            assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
