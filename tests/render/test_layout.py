"""The exam page on every screen, in Debian's chromium: no page-wide sideways scroll on a
phone, figure text a phone can read, dark mode at WCAG AA contrast, a skip link, print that
shows every detail, contents that name each part. Skips, with the reason, only when chromium
or Playwright is not installed."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from ..conftest import EXAM
from .conftest import EXAM_ID, exam_page

#: Opens every <details> of the page, as a student reading all of it would.
OPEN_ALL = "document.querySelectorAll('details').forEach(d => { d.open = true; })"


@pytest.fixture
def phone(browser: Any, site: Path) -> Iterator[Any]:
    yield from exam_page(browser, site, viewport={"width": 390, "height": 844})


def _luminance(rgb: tuple[float, ...]) -> float:
    channels = [c / 255 for c in rgb[:3]]
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def _contrast(one: tuple[float, ...], other: tuple[float, ...]) -> float:
    light, dark = sorted((_luminance(one), _luminance(other)), reverse=True)
    return (light + 0.05) / (dark + 0.05)


#: The colour of an element's text and the first opaque background behind it.
COLOURS = """els => els.map(e => {
    let back = e, bg = 'rgba(0, 0, 0, 0)';
    while (back) { bg = getComputedStyle(back).backgroundColor;
                   if (!bg.startsWith('rgba') || !bg.endsWith(', 0)')) break;
                   back = back.parentElement; }
    if (!back) bg = getComputedStyle(document.documentElement).backgroundColor;
    return {text: getComputedStyle(e).color, back: bg, what: e.textContent.slice(0, 40)};
})"""


def _rgb(css: str) -> tuple[float, ...]:
    found = re.findall(r"[\d.]+", css)
    assert len(found) >= 3, f"not a colour: {css}"
    return tuple(float(n) for n in found[:3])


@pytest.mark.parametrize("width", [320, 390, 1280])
@pytest.mark.parametrize("opened", [False, True], ids=["closed", "opened"])
def test_the_page_never_scrolls_sideways(
    browser: Any, site: Path, width: int, opened: bool
) -> None:
    for page in exam_page(browser, site, viewport={"width": width, "height": 800}):
        if opened:
            page.evaluate(OPEN_ALL)
        wide = page.evaluate("document.documentElement.scrollWidth")
        shown = page.evaluate("innerWidth")
        assert wide <= shown, f"at {width} px the page is {wide} px wide"
        # and what is wider than the screen is there, in a box of its own that scrolls
        if width < 400:
            boxes = page.eval_on_selector_all(
                ".scroll, figure", "els => els.filter(e => e.scrollWidth > e.clientWidth).length"
            )
            assert boxes > 0, "nothing wider than a phone: the test tests nothing"


def test_figure_text_is_at_least_9_px_on_a_phone(phone: Any, site: Path) -> None:
    figures = phone.eval_on_selector_all(
        "figure img",
        "els => els.map(e => ({src: e.getAttribute('src'),"
        " width: e.getBoundingClientRect().width}))",
    )
    assert figures, "the page has no figure"
    for figure in figures:
        svg = (site / EXAM_ID / figure["src"]).read_text("utf-8")
        box = re.search(r'viewBox="[\d.]+ [\d.]+ ([\d.]+) [\d.]+"', svg)
        assert box is not None, f"{figure['src']}: no viewBox"
        sizes = [float(s) for s in re.findall(r"font-size:\s*([\d.]+)px", svg)]
        sizes += [float(s) for s in re.findall(r"font: [^;\"]*?([\d.]+)px", svg)]
        assert sizes, f"{figure['src']}: no text"
        # matplotlib sets a sub- or superscript at 0.7 of its line's size: the text is the rest
        lines = [s for s in set(sizes) if not any(abs(s - 0.7 * t) < 0.01 for t in sizes)]
        text = min(lines)
        scale = figure["width"] / float(box[1])
        assert text * scale >= 9, (
            f"{figure['src']}: its smallest text shows at {text * scale:.1f} px"
        )


@pytest.mark.parametrize("scheme", ["light", "dark"])
def test_text_and_the_written_and_corrected_marks_meet_aa_contrast(
    browser: Any, site: Path, scheme: str
) -> None:
    for page in exam_page(
        browser, site, color_scheme=scheme, viewport={"width": 1280, "height": 900}
    ):
        body = page.eval_on_selector_all("body", COLOURS)[0]
        if scheme == "dark":
            assert _luminance(_rgb(body["back"])) < 0.05, f"not dark: {body}"
        written = page.eval_on_selector_all('mstyle[mathcolor="Red"]', COLOURS)
        corrected = page.eval_on_selector_all('mstyle[mathcolor="teal"]', COLOURS)
        assert written and corrected, "no written or corrected mark on the page"
        others = page.eval_on_selector_all(
            "p, li, dd, figcaption, .label, .pair, a, summary, td, th", COLOURS
        )
        for found in [body, *written, *corrected, *others]:
            ratio = _contrast(_rgb(found["text"]), _rgb(found["back"]))
            assert ratio >= 4.5, f"{scheme}: contrast {ratio:.2f} for {found}"


def test_the_skip_link_is_the_first_tab_stop_and_lands_on_the_solution(phone: Any) -> None:
    phone.keyboard.press("Tab")
    focused = phone.evaluate(
        "({text: document.activeElement.textContent, href: document.activeElement.getAttribute"
        "('href'), top: document.activeElement.getBoundingClientRect().top})"
    )
    assert focused["text"].strip() == "Skip to the solution", focused
    assert focused["top"] >= 0, f"the focused skip link is off the screen: {focused}"
    target = phone.evaluate(f"document.getElementById('{focused['href'][1:]}').tagName")
    assert target == "MAIN"
    phone.keyboard.press("Enter")
    phone.wait_for_function("location.hash === '#solution'")
    assert phone.evaluate("document.activeElement.tagName") == "MAIN"
    # the next tab stop is inside the solution, not in the header or the contents
    phone.keyboard.press("Tab")
    assert phone.evaluate("document.querySelector('main').contains(document.activeElement)")


_HIDDEN_DETAILS = """() => [...document.querySelectorAll('details')].filter(d => {
    const inside = [...d.children].filter(c => c.tagName !== 'SUMMARY');
    return inside.length && !inside.some(c => c.checkVisibility() && c.getClientRects().length);
}).map(d => d.id || d.parentElement.id || d.textContent.slice(0, 40))"""


def test_printing_shows_every_detail(browser: Any, site: Path) -> None:
    for page in exam_page(browser, site):
        count = page.evaluate("document.querySelectorAll('details').length")
        assert count > 50, f"only {count} details"
        assert page.evaluate(_HIDDEN_DETAILS), "on screen every detail is open already"
        # in chromium's print media emulation, as a print starts: nothing left hidden
        page.emulate_media(media="print")
        page.evaluate("dispatchEvent(new Event('beforeprint'))")
        assert page.evaluate(_HIDDEN_DETAILS) == [], "print hides the content of details"
        page.evaluate("dispatchEvent(new Event('afterprint'))")
        assert page.evaluate("document.querySelectorAll('details[open]').length") == 0
        # and a real print: the steps' verdicts, each inside a closed derivation, are in it
        page.emulate_media(media="screen")
        page.evaluate(
            "window.printed = []; addEventListener('beforeprint', () => window.printed.push("
            "document.querySelectorAll('details:not([open])').length))"
        )
        printed = page.pdf()
        assert page.evaluate("window.printed") == [0], "a detail was closed when printed"
        assert page.evaluate("document.querySelectorAll('details[open]').length") == 0
        steps = page.evaluate("document.querySelectorAll('.step-check').length")
        verdict = page.evaluate("document.querySelector('.step-check .detail').textContent")
    pdftotext = shutil.which("pdftotext")
    if pdftotext is None:
        pytest.skip("pdftotext is not installed: cannot read the printed page")
    text = subprocess.run(
        [pdftotext, "-enc", "UTF-8", "-", "-"], input=printed, capture_output=True, check=True
    ).stdout.decode("utf-8")
    shown = " ".join(text.split()).count(" ".join(verdict.split()))
    assert steps > 10 and shown == steps, f"{shown} of the {steps} steps' verdicts printed"


def _parts() -> list[str]:
    """Each part the solution heads with its letter alone, as its number and letter (2a)."""
    found, number = [], ""
    for line in EXAM.read_text("utf-8").splitlines():
        section = re.match(r"# (\d+) ", line)
        if section:
            number = section[1]
        part = re.match(r"## \(?([A-Za-z])[.)]? \{#", line)
        if part:
            found.append(number + part[1].lower())
    assert len(found) >= 5, f"the solution's parts: {found}"
    return found


def test_the_contents_name_each_part_by_its_title(phone: Any) -> None:
    entries = phone.eval_on_selector_all(".toc a", "els => els.map(e => e.textContent.trim())")
    bare = [e for e in entries if re.fullmatch(r"\(?[A-Za-z][.)]?", e)]
    assert not bare, f"contents entries that are a bare letter: {bare}"
    for part in _parts():
        named = [e for e in entries if e.split(" ", 1)[0] == part]
        assert len(named) == 1, f"part {part}: {named} in {entries}"
        assert len(named[0].split()) >= 3, f"part {part} is not named by its topic: {named}"


def test_headings_go_down_one_level_at_a_time_and_every_aside_is_labelled(site: Path) -> None:
    page = (site / EXAM_ID / "index.html").read_text("utf-8")
    levels = [int(n) for n in re.findall(r"<h([1-6])\b", page)]
    assert levels[0] == 1 and 4 in levels, f"headings: {levels}"
    jumps = [(a, b) for a, b in zip(levels, levels[1:], strict=False) if b > a + 1]
    assert not jumps, f"headings that skip a level: {jumps}"
    asides = re.findall(r"<aside\b[^>]*>", page)
    assert asides, "no aside on the page"
    unlabelled = [a for a in asides if "aria-label" not in a]
    assert not unlabelled, f"unlabelled asides: {unlabelled}"
    named = re.findall(r'<(?:aside|nav)\b[^>]*aria-label="([^"]*)"', page)
    for text in re.findall(r'<(?:aside|nav)\b[^>]*aria-labelledby="([^"]*)"', page):
        label = re.search(f'id="{re.escape(text)}">(.*?)</', page)
        assert label is not None, f"aria-labelledby names no element: {text}"
        named.append(label[1])
    assert len(named) == len(set(named)), f"landmarks of the same name: {named}"


@pytest.mark.parametrize("width", [390, 1280])
def test_an_equations_verdicts_are_beside_it_when_wide_and_below_it_when_narrow(
    browser: Any, site: Path, width: int
) -> None:
    for page in exam_page(browser, site, viewport={"width": width, "height": 800}):
        boxes = page.eval_on_selector_all(
            ".eq-line",
            """els => els.filter(e => e.querySelector('.verdicts > li')).map(e => {
                const math = e.querySelector('.eq-math').getBoundingClientRect();
                const said = e.querySelector('.verdicts').getBoundingClientRect();
                return {beside: said.left >= math.right - 1 && said.top < math.bottom,
                        below: said.top >= math.bottom - 1};
            })""",
        )
        assert len(boxes) > 20, f"only {len(boxes)} equation lines with a verdict"
        where = "beside" if width > 1200 else "below"
        wrong = [b for b in boxes if not b[where]]
        assert not wrong, f"at {width} px {len(wrong)} of {len(boxes)} verdicts are not {where}"


def _axe() -> str:
    """axe-core's ``axe.min.js`` (npm's axe-core), named by REENTRY_EXAMS_AXE; skips without."""
    named = os.environ.get("REENTRY_EXAMS_AXE", "")
    if not named or not Path(named).is_file():
        pytest.skip("REENTRY_EXAMS_AXE does not name axe-core's axe.min.js")
    return Path(named).read_text("utf-8")


# Each run of axe on the whole page with every detail open costs about 20 s: the narrowest
# layout in dark mode and the widest in light cover both layouts and both schemes.
@pytest.mark.parametrize(("width", "scheme"), [(320, "dark"), (1280, "light")])
def test_axe_finds_nothing_with_every_detail_opened(
    browser: Any, site: Path, width: int, scheme: str
) -> None:
    axe = _axe()
    for page in exam_page(
        browser, site, viewport={"width": width, "height": 900}, color_scheme=scheme
    ):
        page.evaluate(OPEN_ALL)
        page.add_script_tag(content=axe)
        found = page.evaluate(
            "async () => (await axe.run(document, {resultTypes: ['violations']})).violations"
            ".map(v => `${v.id} (${v.impact}): ${v.nodes.map(n => n.target.join(' '))}`)"
        )
        assert not found, f"axe at {width} px, {scheme}:\n" + "\n".join(found)
