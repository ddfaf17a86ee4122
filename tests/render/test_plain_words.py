"""No word of the engine on the exam page or in its PDF (issue 23, item 3): a student reads
"the second equality", not "line 3, second =", nor "seed", "parser", "span", "set as math"
or "as extracted". The page is scanned as it is read (its text, not its markup, scripts or
the TeX a formula carries for screen readers), report.tex as it is typeset (its comments
and labels aside)."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from .conftest import EXAM_ID

#: The engine's words, each with what it is caught by.
ENGINE_WORDS = {
    "seed": r"\bseeds?\b",
    "parser": r"\bpars(?:er|ed|ing)\b",
    "span": r"\bspan\b",
    "first =": r"\b(?:first|second|third|fourth|fifth) (?:and \w+ )?=",
    "line 3": r"\bline \d+\b",
    "set as math": r"\bset as math\b",
    "as extracted": r"\bas extracted\b",
}

#: Elements whose text no reader sees as text: a formula is read as its MathML.
_HIDDEN = frozenset(["script", "style", "annotation", "annotation-xml"])


class _Visible(HTMLParser):
    """The text of a page as a reader meets it, with the id of the block it is in."""

    def __init__(self) -> None:
        super().__init__()
        self.hidden = 0
        self.where = ["the page"]
        self.found: list[tuple[str, str]] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag in _HIDDEN:
            self.hidden += 1
        named = dict(attrs).get("id")
        self.where.append(f"#{named}" if named else self.where[-1])

    def handle_endtag(self, tag: str) -> None:
        if tag in _HIDDEN:
            self.hidden -= 1
        if len(self.where) > 1:
            self.where.pop()

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        pass  # <br/>, <img/>: no text, and no end tag to pop

    def handle_data(self, data: str) -> None:
        if not self.hidden and data.strip():
            self.found.append((self.where[-1], data))


#: Elements HTML never closes: they open no place of their own.
_VOID = re.compile(r"<(?:area|base|br|col|embed|hr|img|input|link|meta|source|track|wbr)\b[^>]*>")


def visible_text(page: str) -> list[tuple[str, str]]:
    """(the id of the nearest block, its text) of each run of text a reader sees."""
    reader = _Visible()
    reader.feed(_VOID.sub(" ", page))
    return reader.found


def typeset_text(tex: str) -> list[tuple[str, str]]:
    """(line number, text) of each line of report.tex that is typeset: no comments, and
    no label or link target (``\\label{check:equation-2-2-1}``)."""
    out = []
    for number, line in enumerate(tex.splitlines(), 1):
        line = re.sub(r"(?<!\\)%.*", "", line)
        line = re.sub(r"\\(?:label|hyperref|ref|cite|href)\s*[\[{][^\]}]*[\]}]", "", line)
        out.append((f"report.tex:{number}", line))
    return out


def engine_words(runs: list[tuple[str, str]]) -> list[str]:
    """Each engine word met, with where: ``#check-equation-2-2-1: 'line 3' in '...'``."""
    found = []
    for where, said in runs:
        for word, pattern in ENGINE_WORDS.items():
            for match in re.finditer(pattern, said, re.IGNORECASE):
                around = said[max(0, match.start() - 40) : match.end() + 40].strip()
                found.append(f"{where}: {word!r} in {' '.join(around.split())!r}")
    return found


def test_the_scan_finds_each_engine_word_and_names_where() -> None:
    """The scan itself: a page with each word is caught, with the block it is in."""
    page = (
        '<main><p id="a">Missing from the seed.</p><ul><li id="check-x">line 3, second =: '
        "<details><summary>How the parser read it</summary></details></li></ul>"
        '<p id="b">A sentence set as math; the span as extracted.<br>first and second =</p>'
        '<script>var line = "line 2";</script><math><annotation>line 4</annotation></math></main>'
    )
    found = engine_words(visible_text(page))
    assert found[0].startswith("#a: 'seed'")
    words = [f.split(": ", 1)[1].split(" in ")[0] for f in found]
    assert sorted(words) == sorted(
        ["'seed'", "'line 3'", "'first ='", "'parser'", "'set as math'", "'span'"]
        + ["'as extracted'", "'first ='"]
    )
    assert all("line 2" not in f and "line 4" not in f for f in found)
    assert any(f.startswith("#check-x: 'parser'") for f in found)
    assert engine_words(visible_text("<p>the second equality, the second line</p>")) == []


def test_report_tex_is_scanned_without_its_comments_and_labels() -> None:
    tex = "% reentry-exams line 9\n\\label{check:seed}Missing from the seed.\n"
    assert engine_words(typeset_text(tex)) == ["report.tex:2: 'seed' in 'Missing from the seed.'"]


def test_the_exam_page_says_nothing_in_the_engines_words(site: Path) -> None:
    page = (site / EXAM_ID / "index.html").read_text(encoding="utf-8")
    found = engine_words(visible_text(page))
    assert not found, "engine words on the page:\n" + "\n".join(found)


def test_the_pdfs_report_tex_says_nothing_in_the_engines_words(site: Path) -> None:
    tex = site / EXAM_ID / "report.tex"
    if not tex.is_file():
        pytest.skip("the session build wrote no report.tex")
    found = engine_words(typeset_text(tex.read_text(encoding="utf-8")))
    assert not found, "engine words in report.tex:\n" + "\n".join(found)


#: A verdict that says a statement does not hold and then that the answer is right (or
#: holds and is wrong) makes the reader undo a negation to know what is true.
DOUBLE_NEGATIVE = re.compile(
    r"does not hold\b[^.]*\.\s*The document answers [^.]*, which is (?:right|wrong)"
    r"|\bit holds\.\s*The document answers [^.]*, which is (?:right|wrong)",
    re.IGNORECASE,
)


def double_negatives(details: list[tuple[str, str]]) -> list[str]:
    return [f"{where}: {said[:120]!r}" for where, said in details if DOUBLE_NEGATIVE.search(said)]


def test_the_double_negative_scan_catches_the_old_claim_wording() -> None:
    old = "X depends on Y: it does not hold. The document answers “false”, which is right."
    assert double_negatives([("claim-1j", old)]) == [f"claim-1j: {old[:120]!r}"]
    new = "“X depends on Y” is false, as the document answers."
    assert double_negatives([("claim-1j", new)]) == []


def test_no_verdict_makes_the_reader_undo_a_negation(site: Path) -> None:
    checks = json.loads((site / EXAM_ID / "verification.json").read_text("utf-8"))["checks"]
    found = double_negatives([(c["id"], c["detail"]) for c in checks])
    assert not found, "verdicts with a double negative:\n" + "\n".join(found)


def test_a_guess_at_a_symbol_names_what_the_correction_writes(site: Path) -> None:
    """(26) writes q where g is meant: its verdict may not ask whether L or V was meant."""
    checks = json.loads((site / EXAM_ID / "verification.json").read_text("utf-8"))["checks"]
    guessed = [c for c in checks if "did you mean" in c["detail"] and c.get("changes")]
    assert any(c["ref"] == "(26)" for c in guessed), "no verdict of (26) guesses: tests nothing"
    for check in guessed:
        meant = {new.strip() for old, new in re.findall(r"(\S+) → (\S+)", check["changes"])}
        asked = re.search(r"did you mean (.*?)\?", check["detail"])
        assert asked is not None
        named = set(re.findall(r"\$([^$]+)\$", asked[1]))
        assert named and named <= meant, f"{check['id']}: asks for {named}, corrected {meant}"


#: Badges side by side in a sentence: the verdicts of one relation's ``=`` signs.
_BADGES = re.compile(r'(?:<a class="badge mark [a-z]+" href="[^"]*">[^<]*</a>){2,}')


def test_a_row_of_badges_in_a_sentence_names_the_equality_of_each(site: Path) -> None:
    page = (site / EXAM_ID / "index.html").read_text(encoding="utf-8")
    rows = [re.findall(r">([^<]*)</a>", row[0]) for row in _BADGES.finditer(page)]
    assert rows, "no relation with several = on the page: the test tests nothing"
    for said in rows:
        assert all(re.match(r"\w+ equality \w+$", one) for one in said), f"bare words: {said}"
