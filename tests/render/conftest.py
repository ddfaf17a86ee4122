"""The render stage's tests of the real exam: its built site, as the session built it."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

EXAM_ID = "ae4870b-2013-04-18"


@pytest.fixture(scope="module")
def site(real_build: Path) -> Path:
    """The whole site, as the session built it."""
    assert (real_build / "index.html").is_file()
    return real_build


def pages(site: Path) -> list[Path]:
    return [site / "index.html", *sorted(site.glob("*/index.html"))]


def exam_page(browser: Any, site: Path, **options: Any) -> Iterator[Any]:
    """The exam page, loaded in a browser context of its own (``options``: the viewport, the
    colour scheme, JavaScript off ...), closed after the one use: ``for page in ...``."""
    context = browser.new_context(**options)
    try:
        page = context.new_page()
        page.goto((site / EXAM_ID / "index.html").as_uri(), wait_until="load")
        yield page
    finally:
        context.close()
