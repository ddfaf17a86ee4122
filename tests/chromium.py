"""Debian's chromium for the browser tests, driven by Playwright (no ``playwright install``)."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

ARGUMENTS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]


def executable() -> str:
    """The chromium binary; skips the test, saying why, when there is none."""
    if Path("/usr/bin/chromium").is_file():
        return "/usr/bin/chromium"
    found = shutil.which("chromium")
    if found is None:
        pytest.skip("chromium is not installed (neither /usr/bin/chromium nor chromium on PATH)")
    return found


def launched() -> Iterator[Any]:
    """Debian's chromium launched through Playwright, closed afterwards: the body of each
    test module's ``browser`` fixture. Skips, saying why, without Playwright or chromium."""
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable(), args=ARGUMENTS)
        try:
            yield browser
        finally:
            browser.close()
