"""SymPy's own LaTeX parser as the oracle of ``test_parser.py``, its answers recorded.

SymPy's ANTLR parse costs 10 to 30 ms a text (sixteen nested integrals, 13 s), and the
port is compared with it on some 700 texts: asked live, the oracle would be most of the
suite's parsing time. So its answers are kept in ``fixtures/sympy-readings.json``, made
by SymPy itself: ``python -m tests.latex.oracle`` runs ``test_parser.py`` with the oracle
asked live and writes every answer it gave. The record names the SymPy and ANTLR it was
made with; a test refuses it for any other, and asks SymPy again, live, for a sample of
its answers. A text the record does not hold is asked live, so a new test case is never
compared with nothing (the record is made anew to keep it fast).
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Callable
from importlib.metadata import version
from pathlib import Path

import antlr4
import sympy as sp
from sympy.parsing.latex import parse_latex
from sympy.parsing.latex._parse_latex_antlr import LaTeXLexer, LaTeXParser, MathErrorListener
from sympy.parsing.latex.errors import LaTeXParsingError

__all__ = ("RECORD", "made_with", "recorded", "sympy_reads_whole", "sympy_reading", "twice")

RECORD = Path(__file__).with_name("fixtures") / "sympy-readings.json"
#: Set (to any value) by ``python -m tests.latex.oracle``: ask SymPy, and keep each answer.
LIVE = "REENTRY_EXAMS_ORACLE_LIVE"


def made_with() -> dict[str, str]:
    """The versions whose answers the record holds: those installed, when it is current."""
    return {"sympy": sp.__version__, "antlr4": version("antlr4-python3-runtime")}


def _load() -> dict[str, dict[str, object]]:
    if os.environ.get(LIVE) or not RECORD.is_file():
        return {}
    data = json.loads(RECORD.read_text(encoding="utf-8"))
    return data["answers"] if data.get("made_with") == made_with() else {}


_ANSWERS = _load()
_ASKED: dict[str, dict[str, object]] = {}


def recorded() -> dict[str, dict[str, object]]:
    """The record's answers, by question (empty when it was made with another SymPy)."""
    return _ANSWERS


def _ask(kind: str, text: str, live: Callable[[], object]) -> object:
    key = f"{kind}:{text}"
    answer = _ANSWERS.get(key)
    if answer is None:
        answer = {"answer": live()}
    _ASKED[key] = answer
    return answer["answer"]


def live_reading(text: str) -> str:
    """SymPy's reading (its ``srepr``), or the kind of error it raises."""
    try:
        return sp.srepr(parse_latex(text, backend="antlr"))
    except Exception as error:  # the oracle may raise anything: compare its kind
        return type(error).__name__


def live_reads_whole(text: str) -> bool:
    """Whether SymPy's ANTLR parse takes every token (it may stop early, silently)."""
    text = text.strip()

    def parser() -> LaTeXParser:
        lexer = LaTeXLexer(antlr4.InputStream(text))
        lexer.removeErrorListeners()
        lexer.addErrorListener(MathErrorListener(text))
        found = LaTeXParser(antlr4.CommonTokenStream(lexer))
        found.removeErrorListeners()
        found.addErrorListener(MathErrorListener(text))
        return found

    try:
        stream = parser().getTokenStream()
        stream.fill()
        relation = parser().math().relation()
    except LaTeXParsingError:
        return False
    return relation.stop is not None and relation.stop.tokenIndex == len(stream.tokens) - 2


def live_twice(text: str) -> list[str]:
    """SymPy's readings of ``text`` asked twice in one process, distinct and sorted: whether
    a deep text overflows its stack depends on what ANTLR has cached by then."""
    outcomes = set()
    for _ in range(2):
        try:
            outcomes.add(sp.srepr(parse_latex(text, backend="antlr")))
        except RecursionError:
            outcomes.add("RecursionError")
    return sorted(outcomes)


def sympy_reading(text: str) -> str:
    return str(_ask("reading", text, lambda: live_reading(text)))


def sympy_reads_whole(text: str) -> bool:
    return bool(_ask("whole", text, lambda: live_reads_whole(text)))


def twice(text: str) -> list[str]:
    answer = _ask("twice", text, lambda: live_twice(text))
    assert isinstance(answer, list)
    return [str(outcome) for outcome in answer]


def write_asked() -> None:
    """Write every answer given in this process as the record."""
    data = {"made_with": made_with(), "answers": dict(sorted(_ASKED.items()))}
    RECORD.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def _regenerate() -> int:
    import pytest

    os.environ[LIVE] = "1"
    from tests.latex import oracle  # the module the tests import, not this __main__

    here = Path(__file__).with_name("test_parser.py")
    arguments = ["-q", "-n", "0", "-p", "no:cacheprovider", "-k", "not record_of_sympys"]
    code = pytest.main([*arguments, str(here)])
    if code != 0:
        print("the parser's tests failed: the record is not written", file=sys.stderr)
        return int(code)
    oracle.write_asked()
    print(f"{RECORD}: {len(oracle._ASKED)} answers of SymPy {sp.__version__}")
    return 0


if __name__ == "__main__":
    raise SystemExit(_regenerate())
