"""The readers fuzzed: whatever a document holds, the reader says DocumentError or reads it,
and the LaTeX reader says ReadingError or reads the line; neither crashes nor hangs.

300 examples each, derandomized: the same examples on every run, so that CI is repeatable;
set REENTRY_EXAMS_FUZZ_SEED to try others (Hypothesis prints the seed of a failure).
"""

from __future__ import annotations

import contextlib
import os
import re
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from reentry_exams.derive.registry import load_registry
from reentry_exams.derive.timelimit import within
from reentry_exams.document import read_document
from reentry_exams.errors import CheckTimeout, DocumentError, ReadingError
from reentry_exams.latex.reading import read_equation

from ..conftest import EXAM, HEADER, ROOT

SEED = int(os.environ.get("REENTRY_EXAMS_FUZZ_SEED", "20130418"))
FUZZ = settings(
    max_examples=300,
    deadline=None,  # timed below, against the reader's own bound
    derandomize="REENTRY_EXAMS_FUZZ_SEED" not in os.environ,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
REGISTRY = load_registry(ROOT)
#: A reader that takes longer than this on one small document has a pathological case.
READ_SECONDS = 5.0

DIRECTIVES = ["exam", "symbols", "inputs", "equation", "number", "claim", "figure", "missing"]
DIRECTIVES += ["equashun", "", "{", "number}"]
OPTIONS = ["1", "2", "id", "formula", "with", "input", "same-as", "unchecked", "erratum"]
OPTIONS += ["changes", "symbol", "unit", "cite", "plot", "caption", "answer", "test", "correct-1-1"]
OPTIONS += ["erratum-1-1", "changes-1-1", "course", "date", "1-0", "", ":"]
MATH = [r"\frac{dV}{dt}", "V", "=", "m", "g", r"\sin(\gamma)", "6157m/s", "{", "}", "^", "_"]
MATH += [r"\left(", r"\right)", r"\def\x{y}", r"\input{x}", "%", "$", "@v", "{=", "|", "-", "0.262"]
MATH += [r"\int_0^1", "dt", r"\sqrt{", "e^{", "9^{9^9}", r"\\", "\n", "#", "~", "<script>"]
#: Any text but NUL, which the reader refuses first (the bytes fuzzer tries it).
TEXT = st.text(
    alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"], exclude_characters="\0"),
    max_size=40,
)
HEADING_ID = st.one_of(st.from_regex(r"[a-z0-9]{1,4}", fullmatch=True), TEXT)
PIECE = st.one_of(st.sampled_from(MATH), TEXT)


@st.composite
def directive(draw: st.DrawFn) -> str:
    name = draw(st.sampled_from(DIRECTIVES))
    argument = draw(st.one_of(st.just(""), PIECE, st.sampled_from(["(1)", "1a", "f", "6157m/s"])))
    options = draw(
        st.lists(st.tuples(st.sampled_from(OPTIONS), st.lists(PIECE, max_size=6)), max_size=5)
    )
    body = draw(st.lists(st.lists(PIECE, max_size=8), max_size=4))
    lines = [f"```{{{name}}} {argument}"]
    lines += [f":{key}: {' '.join(value)}" for key, value in options]
    lines += [" ".join(line) for line in body]
    if draw(st.booleans()):
        lines.append("```")
    return "\n".join(lines)


@st.composite
def markdown(draw: st.DrawFn) -> str:
    parts = draw(
        st.lists(
            st.one_of(
                directive(),
                st.builds(lambda t, i: f"## {t} {{#{i}}}", TEXT, HEADING_ID),
                st.builds(lambda ps: " ".join(ps), st.lists(PIECE, max_size=10)),
                st.builds(lambda m, b: f"${m}${{={b}}}", PIECE, PIECE),
            ),
            max_size=8,
        )
    )
    return "\n\n".join(parts)


def _read(path: Path) -> None:
    started = time.monotonic()
    try:
        read_document(path, REGISTRY)
    except DocumentError as error:
        assert error.path in (path, path.with_suffix(".bib"))
        assert str(error).startswith(f"{error.path}:{error.line}: ")
    assert time.monotonic() - started < READ_SECONDS


@seed(SEED)
@FUZZ
@given(body=markdown(), keep_header=st.booleans())
def test_the_reader_on_random_markdown(tmp_path: Path, body: str, keep_header: bool) -> None:
    path = tmp_path / "fuzzed.md"
    path.write_text((HEADER if keep_header else "") + body, encoding="utf-8")
    _read(path)


@seed(SEED)
@FUZZ
@given(data=st.binary(max_size=2000), at=st.integers(min_value=0, max_value=4000))
def test_the_reader_on_random_bytes(tmp_path: Path, data: bytes, at: int) -> None:
    # Bytes spliced into a real document's start: after the header, or breaking it.
    path = tmp_path / "fuzzed.md"
    source = HEADER.encode()
    path.write_bytes(source[:at] + data + source[at:])
    _read(path)


def _equation_lines() -> list[str]:
    text = EXAM.read_text(encoding="utf-8")
    blocks = re.findall(r"```\{equation\}[^\n]*\n(.*?)```", text, re.S)
    lines = [line for block in blocks for line in block.splitlines() if line and line[0] != ":"]
    return [line for line in lines if "=" in line]


LINES = _equation_lines()
TOKENS = ["{", "}", "(", ")", "^", "_", "=", "-", "+", r"\frac", r"\left(", r"\right)", "2", "."]
TOKENS += [r"\sin", "d", "V", "0", r"\cdot", " ", r"\\", r"\sqrt", "e", r"\int", "!", "|"]


@st.composite
def mutated(draw: st.DrawFn) -> str:
    line = draw(st.sampled_from(LINES))
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(line)))
        kind = draw(st.sampled_from(["insert", "delete", "replace"]))
        token = draw(st.sampled_from(TOKENS))
        if kind == "insert":
            line = line[:at] + token + line[at:]
        elif kind == "delete":
            line = line[:at] + line[at + draw(st.integers(1, 5)) :]
        else:
            line = line[:at] + token + line[at + 1 :]
    return line


@pytest.fixture(scope="module")
def symbols():  # type: ignore[no-untyped-def]
    return read_document(EXAM, REGISTRY).symbols


@seed(SEED)
@FUZZ
@given(latex=mutated())
def test_the_latex_reader_on_mutated_lines(symbols, latex: str) -> None:  # type: ignore[no-untyped-def]
    # What a check does with a line: a reading, or a ReadingError the verdict shows; a line
    # that takes past the limit is a CheckTimeout, also a verdict. Anything else is a crash.
    with contextlib.suppress(ReadingError, CheckTimeout):
        within(5.0, lambda: read_equation(latex, symbols))
