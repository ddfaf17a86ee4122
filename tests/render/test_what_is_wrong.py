"""The real exam's "What's wrong, in one minute" box, and the index's counts of its list."""

from __future__ import annotations

import html
import re
from pathlib import Path

from .conftest import EXAM_ID


def _section(page: str, id: str) -> str:
    start = page.index(f'<section id="{id}"')
    return page[start : page.index("</section>", start)]


def _words(fragment: str) -> str:
    """The fragment as a student reads it: MathML as its TeX, no tags."""
    fragment = re.sub(r"<math[^>]*alttext=\"([^\"]*)\".*?</math>", r"\1", fragment, flags=re.S)
    return html.unescape(re.sub(r"<[^>]+>", "", fragment))


def _items(fragment: str, tag: str) -> list[str]:
    match = re.search(rf"<{tag}[^>]*>(.*?)</{tag}>", fragment, re.S)
    assert match is not None, f"no <{tag}> in the fragment"
    return [_words(li) for li in re.findall(r"<li[^>]*>(.*?)</li>", match[1], re.S)]


def _page(site: Path) -> str:
    return (site / EXAM_ID / "index.html").read_text(encoding="utf-8")


def test_the_box_lists_the_answers_that_change_before_the_slips(site: Path) -> None:
    page = _page(site)
    box = _section(page, "what-is-wrong")
    assert page.index('id="what-is-wrong"') < page.index('id="errata"')
    wrong = _items(box, "ol")
    number = next(i for i, said in enumerate(wrong) if "1.922 should be 1.841" in said)
    claim = next(i for i, said in enumerate(wrong) if said.startswith("1f:"))
    assert "True" in wrong[claim] and "not \u201cFalse\u201d" in wrong[claim]
    rho = [said for said in wrong if said.startswith(("(27)", "(28)"))]
    assert rho and all("4b" in said for said in rho), wrong  # the exit angle rests on them
    slips = _items(box, "ul")
    assert any("(10)" in s and "(12)" in s and "missing" in s for s in slips), slips
    # Slips come after the mistakes, and no slip is also listed as one.
    assert box.index("<ol") < box.index('class="slips"')
    assert not any(said.startswith(("(10)", "(12),")) for said in wrong)
    assert {number, claim} <= set(range(len(wrong)))
    links = re.findall(r'href="#(check-[^"]+)"', box)
    assert links and all(f'id="{anchor}"' in page for anchor in links)


def test_the_indexs_count_of_errata_is_the_pages_list(site: Path) -> None:
    index = (site / "index.html").read_text(encoding="utf-8")
    said = re.search(rf'href="{EXAM_ID}/index.html".*?(\d+) errata', index, re.S)
    assert said is not None
    page = _page(site)
    listed = re.findall(r'<li class="(erratum|failed)"', _section(page, "errata"))
    assert int(said[1]) == listed.count("erratum")
    box = _words(_section(page, "what-is-wrong"))
    assert f"{said[1]} errata:" in box
    counted = re.search(r"(\d+) change an answer, (\d+) slips", box)
    assert counted is not None
    fragment = _section(page, "what-is-wrong")
    slips = re.search(r'<ul class="slips">(.*?)</ul>', fragment, re.S)
    assert slips is not None
    assert int(counted[1]) == len(_items(fragment, "ol"))
    assert int(counted[2]) == slips[1].count("href=")
    assert int(counted[1]) + int(counted[2]) == int(said[1]) + listed.count("failed")
