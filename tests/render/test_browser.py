"""The built site in Debian's chromium, driven by Playwright, opened from disk and served over
HTTP: MathML shown, no raw TeX, figures loaded, no console errors, every link working.
Skips, with the reason, only when chromium or Playwright is not installed."""

from __future__ import annotations

import functools
import http.server
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from .conftest import EXAM_ID


@pytest.fixture(scope="module")
def server(site: Path) -> Iterator[str]:
    """The build folder served over HTTP on a free localhost port."""

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, format: str, *args: Any) -> None:  # noqa: A002
            pass

    handler = functools.partial(Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


@pytest.fixture(params=["file", "http"])
def base_url(request: pytest.FixtureRequest, site: Path) -> str:
    if request.param == "file":
        return site.as_uri() + "/"
    return str(request.getfixturevalue("server"))


class Page:
    """A fresh browser page that records console errors and uncaught exceptions."""

    def __init__(self, browser: Any) -> None:
        self.context = browser.new_context(viewport={"width": 1280, "height": 900})
        self.page = self.context.new_page()
        self.errors: list[str] = []
        self.page.on(
            "console",
            lambda msg: (
                self.errors.append(f"console.{msg.type}: {msg.text} ({msg.location})")
                if msg.type == "error"
                else None
            ),
        )
        self.page.on("pageerror", lambda error: self.errors.append(f"pageerror: {error}"))
        self.failed: list[str] = []
        self.page.on("requestfailed", lambda r: self.failed.append(f"{r.url}: {r.failure}"))


@pytest.fixture
def tab(browser: Any) -> Iterator[Page]:
    page = Page(browser)
    try:
        yield page
    finally:
        page.context.close()


def _open_exam(tab: Page, base_url: str) -> Any:
    page = tab.page
    response = page.goto(f"{base_url}{EXAM_ID}/index.html", wait_until="load")
    if base_url.startswith("http"):
        assert response is not None and response.ok, f"HTTP status {response and response.status}"
    return page


@pytest.fixture(scope="module", params=["file", "http"])
def exam_page(request: pytest.FixtureRequest, browser: Any, site: Path) -> Iterator[Page]:
    """The exam page, opened once from disk and once over HTTP, after every late request
    (such as the browser's favicon fetch) has settled. The tests below read it; the
    errata test, defined after them and so run after them, scrolls it."""
    base = site.as_uri() + "/" if request.param == "file" else request.getfixturevalue("server")
    view = Page(browser)
    try:
        _open_exam(view, str(base))
        view.page.wait_for_load_state("networkidle")
        view.page.wait_for_timeout(500)
        yield view
    finally:
        view.context.close()


def test_exam_page_shows_mathml(exam_page: Page) -> None:
    page = exam_page.page
    count = page.eval_on_selector_all("math", "els => els.length")
    assert count > 100, f"only {count} <math> elements"
    boxes = page.eval_on_selector_all(
        "math",
        "els => els.filter(e => { const r = e.getBoundingClientRect();"
        " return r.width > 0 && r.height > 0; }).length",
    )
    assert boxes > 0, "no <math> element is laid out with a nonzero box"
    # Chromium renders MathML natively: a rendered <math> is laid out as MathML, not as
    # an unknown inline element (display "block math" or "inline math").
    display = page.eval_on_selector("math", "e => getComputedStyle(e).display")
    assert "math" in display, f"<math> is not rendered as MathML (display: {display})"


def test_exam_page_shows_no_raw_tex(exam_page: Page) -> None:
    text = exam_page.page.inner_text("body")
    for raw in ("\\frac", "$$", "\\left", "\\gamma"):
        index = text.find(raw)
        assert index < 0, (
            f"raw TeX {raw!r} is visible: ...{text[max(0, index - 200) : index + 200]}..."
        )


def test_exam_page_images_load(exam_page: Page) -> None:
    page = exam_page.page
    images = page.eval_on_selector_all(
        "img",
        "els => els.map(e => ({src: e.getAttribute('src'), complete: e.complete,"
        " width: e.naturalWidth}))",
    )
    figures = page.eval_on_selector_all("figure img", "els => els.length")
    assert figures >= 3, f"only {figures} figures with an image"
    broken = [image for image in images if not image["complete"] or image["width"] <= 0]
    assert not broken, f"images that did not load: {broken}"


def test_exam_page_has_no_console_errors(exam_page: Page) -> None:
    assert not exam_page.errors, "console errors:\n" + "\n".join(exam_page.errors)
    assert not exam_page.failed, "failed requests:\n" + "\n".join(exam_page.failed)


def test_errata_links_scroll_to_their_targets(exam_page: Page) -> None:
    page = exam_page.page
    hrefs = page.eval_on_selector_all(
        '#errata a[href^="#"]', "els => els.map(e => e.getAttribute('href'))"
    )
    assert hrefs, "the errata section has no in-page links"
    missing = page.evaluate(
        "hrefs => hrefs.filter(h => !document.getElementById(decodeURIComponent(h.slice(1))))",
        hrefs,
    )
    assert not missing, f"errata links to no element: {missing}"
    for index, href in enumerate(hrefs):
        page.evaluate("window.scrollTo(0, 0)")
        link = page.locator('#errata a[href^="#"]').nth(index)
        link.click()
        page.wait_for_function("h => location.hash === h", arg=href, timeout=5000)
        state = page.evaluate(
            """id => {
                const target = document.getElementById(id);
                const box = target.getBoundingClientRect();
                return {top: box.top, bottom: box.bottom, height: box.height,
                        viewport: window.innerHeight, hash: location.hash};
            }""",
            href[1:],
        )
        assert state["hash"] == href
        assert state["height"] > 0, f"{href}: the target has no box (hidden?) {state}"
        # the browser scrolls the target's top edge to the viewport's top; layout in
        # fractional pixels leaves it a fraction of a pixel above 0, hence the 1 px slack
        assert -1 <= state["top"] < state["viewport"], f"{href}: not scrolled into view {state}"
    assert not exam_page.errors, "console errors:\n" + "\n".join(exam_page.errors)


def test_index_links_to_the_exam_page(tab: Page, base_url: str) -> None:
    page = tab.page
    response = page.goto(f"{base_url}index.html", wait_until="load")
    if base_url.startswith("http"):
        assert response is not None and response.ok
    link = page.locator(f'a[href="{EXAM_ID}/index.html"]')
    assert link.count() == 1, "the index has no single link to the exam page"
    with page.expect_navigation(wait_until="load"):
        link.click()
    assert page.url == f"{base_url}{EXAM_ID}/index.html"
    assert page.locator("h1").count() == 1 and page.inner_text("h1").strip()
    assert page.locator("#errata").count() == 1
    # the way back works as well
    back = page.locator('a[href="../index.html"]')
    assert back.count() >= 1
    with page.expect_navigation(wait_until="load"):
        back.first.click()
    assert page.url == f"{base_url}index.html"
    assert not tab.errors, "console errors:\n" + "\n".join(tab.errors)
