"""Text from a document or a file name, made safe to print: nothing in it acts.

A terminal acts on escape sequences (``ESC[8m`` hides text, OSC 52 writes the clipboard),
and a GitHub Actions runner on any line of stdout or stderr that starts, after leading
white space, with ``::`` (``::stop-commands::``, ``::warning ...::``), or that holds
``##[`` (the older form, anywhere in a line). A pull request writes the documents and
names the files, so each such text is made visible before it is printed: a control
character (C0, DEL, C1 with NEL), a line or paragraph separator, a bidirectional control,
a noncharacter or a lone surrogate is spelled out (``\\n``, ``\\x1b``, ``\\u2028``), a
leading ``::`` becomes ``\\x3a:`` and ``##[`` becomes ``#\\x23[``.
"""

from __future__ import annotations

import re

__all__ = ("visible", "visible_json", "visible_lines")

#: Beyond C0 (which ``json.dumps`` escapes itself): DEL and C1, zero-width and
#: bidirectional marks, line and paragraph separators, bidirectional embeddings and
#: isolates, the Mongolian vowel separator and BOM (white space to some readers),
#: noncharacters and lone surrogates.
_BEYOND_C0 = (
    "\x7f-\x9f\u061c\u180e\u200b\u200e\u200f\u2028-\u202e\u2060-\u2069"
    "\ufeff\ufffe\uffff\ud800-\udfff"
)
_ACTING = re.compile(f"[\x00-\x1f{_BEYOND_C0}]")
_ACTING_IN_JSON = re.compile(f"[{_BEYOND_C0}]")
_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}
_OLD_COMMAND = "##["


def _spelled(found: re.Match[str]) -> str:
    char = found.group()
    code = ord(char)
    return _NAMED.get(char) or (f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")


def visible(text: str) -> str:
    """``text`` (one value: a name, a line, a message) on one line, with nothing a
    terminal or a CI runner would act on; ordinary text is unchanged."""
    text = _ACTING.sub(_spelled, text).replace(_OLD_COMMAND, "#\\x23[")
    rest = text.lstrip()
    if rest.startswith("::"):  # would be a workflow command at the start of a line
        at = len(text) - len(rest)
        text = f"{text[:at]}\\x3a{text[at + 1 :]}"
    return text


def visible_lines(text: str) -> str:
    """``text`` whose line breaks are the program's own, each line made :func:`visible`."""
    return "\n".join(visible(line) for line in text.split("\n"))


def _json_escape(found: re.Match[str]) -> str:
    return f"\\u{ord(found.group()):04x}"


def visible_json(text: str) -> str:
    """JSON text (from ``json.dumps``) with the same value and nothing that acts: each
    character :func:`visible` spells out becomes a ``\\uXXXX`` escape (``json.dumps``
    leaves DEL, C1 and the separators raw) and ``##[`` becomes ``#\\u0023[``. No line of
    JSON can start with ``::``: a string starts with ``"``."""
    return _ACTING_IN_JSON.sub(_json_escape, text).replace(_OLD_COMMAND, "#\\u0023[")
