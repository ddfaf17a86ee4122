"""Debian's chromium for the browser tests, driven by Playwright (no ``playwright install``)."""

from __future__ import annotations

import shutil
from pathlib import Path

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
