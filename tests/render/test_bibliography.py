"""A .bib is as hostile as the document: its fields become text, its links only safe ones."""

from __future__ import annotations

import pytest

from reentry_exams.document import read_document
from reentry_exams.render.bibliography import references
from reentry_exams.render.escape import html_escape, latex_escape

CITED = """
```{equation} (9)
:cite: %s
:1: unchecked a citation
x = y
```
"""

HOSTILE = r"""@misc{bad,
  author={Mallory <script>alert(1)</script>},
  title={\write18{rm -rf ~} \input{/etc/passwd} {\"o}ver},
  url={javascript:alert(1)},
  note={</li><img src=x onerror=alert(1)>}
}
@misc{uncited, title={Not cited}}
@misc{doi, title={By DOI}, doi={10.1000/xyz-123}}
@misc{web, title={By address}, url={https://example.org/a?b=1#c}}
"""


def _references(write_doc, registry, key: str):  # type: ignore[no-untyped-def]
    path = write_doc(CITED % key)
    path.with_suffix(".bib").write_text(HOSTILE, encoding="utf-8")
    return references(read_document(path, registry))


def test_fields_are_text_and_an_unsafe_address_is_no_link(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    (reference,) = _references(write_doc, registry, "bad")
    assert reference.link is None
    assert "javascript:alert(1)" in reference.text  # shown as text, not linked
    assert "över" in reference.text  # a TeX accent is decoded
    page, tex = html_escape(reference.text), latex_escape(reference.text)
    assert "<script" not in page and "<img" not in page and "</li>" not in page
    assert "\\write18" not in tex and "\\input" not in tex


@pytest.mark.parametrize(
    ("key", "link"),
    [("doi", "https://doi.org/10.1000/xyz-123"), ("web", "https://example.org/a?b=1#c")],
)
def test_a_doi_or_an_http_address_is_a_link(write_doc, registry, key: str, link: str) -> None:  # type: ignore[no-untyped-def]
    (reference,) = _references(write_doc, registry, key)
    assert reference.link == link


def test_only_cited_entries_are_listed(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    assert [r.key for r in _references(write_doc, registry, "web")] == ["web"]
