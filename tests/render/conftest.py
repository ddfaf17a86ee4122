"""The render stage's tests of the real exam: its built site, as the session built it."""

from __future__ import annotations

from pathlib import Path

import pytest

EXAM_ID = "ae4870b-2013-04-18"


@pytest.fixture(scope="module")
def site(real_build: Path) -> Path:
    """The whole site, as the session built it."""
    assert (real_build / "index.html").is_file()
    return real_build


def pages(site: Path) -> list[Path]:
    return [site / "index.html", *sorted(site.glob("*/index.html"))]
