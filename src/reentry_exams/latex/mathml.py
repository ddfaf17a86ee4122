"""TeX to MathML for the HTML site, with what latex2mathml lets through refused.

latex2mathml passes an unknown command on as text (``\\foo`` becomes
``<mi>\\foo</mi>``) and copies ``\\text{...}`` verbatim, markup included. So
every result is parsed as XML and accepted only when it is MathML elements
alone, with no attribute that runs script and no TeX command left in its text;
it is then serialised again from the parsed tree, which escapes all text.

A conversion an earlier run kept (:func:`remember`) passes the same gate, TeX and
markup, the first time it is asked for; one that does not is converted again. It was
serialised from a tree when it was made, so it is used as it is, unless it holds what
such a serialisation never writes (``<!``: a comment, a CDATA section or a DTD with its
entities; ``<?``: a processing instruction), and then not at all.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

from latex2mathml.converter import convert

from ..errors import MathMLError
from .allowed import refusal

__all__ = ("MARKS", "RULES", "MathMLError", "known", "marked_tex", "remember", "to_mathml")

_NS = "{http://www.w3.org/1998/Math/MathML}"
_ELEMENTS = frozenset(
    [
        "math",
        "mrow",
        "mi",
        "mn",
        "mo",
        "mtext",
        "mspace",
        "ms",
        "mfrac",
        "msqrt",
        "mroot",
        "mstyle",
        "merror",
        "mpadded",
        "mphantom",
        "mfenced",
        "menclose",
        "msub",
        "msup",
        "msubsup",
        "munder",
        "mover",
        "munderover",
        "mmultiscripts",
        "mprescripts",
        "none",
        "mtable",
        "mtr",
        "mtd",
        "mlabeledtr",
        "maligngroup",
        "malignmark",
        "semantics",
        "annotation",
    ]
)
_COMMAND = re.compile(r"\\[A-Za-z]+")
#: Attributes that run script, load resources, restyle or clobber the page's own anchors.
_UNSAFE_ATTRIBUTE = re.compile(r"^(on|style$|class$|id$|src$|.*href)", re.IGNORECASE)

ET.register_namespace("", _NS[1:-1])


#: What TeX reads differently from latex2mathml: ^^5c is a backslash to TeX, % starts a
#: comment, # a macro parameter. Refused, since the same text goes into report.tex.
_TEX_ONLY = re.compile(r"\^\^|(?<!\\)[%#]")


#: The colours a marked formula's changes take (the same names mean the same colour to
#: xcolor with dvipsnames and to CSS): what a document wrote, and what corrects it.
MARKS = {"written": "Red", "corrected": "teal"}


def _gate(latex: str) -> None:
    tex_only = _TEX_ONLY.search(latex)
    if tex_only:
        raise MathMLError(f"{tex_only.group()!r} means something else to TeX; write it otherwise")
    refused = refusal(latex)
    if refused is not None:
        raise MathMLError(refused)


#: How report.tex marks a change beside its colour, as the stylesheet does on the page: a
#: box around what was written, a rule under what corrects it.
RULES = {"written": "\\boxed", "corrected": "\\underline"}


def marked_tex(pieces: tuple[tuple[str, bool], ...], mark: str, ruled: bool = False) -> str:
    """TeX in ``pieces`` (see :func:`..difference.marked`), the marked ones coloured ``mark``
    (a key of :data:`MARKS`) and, ``ruled``, boxed or underlined as :data:`RULES` says; or
    :class:`MathMLError` when the pieces do not pass the gate.

    The colour is the engine's, put in after the gate, which refuses ``\\color`` in a
    document: the result is for :func:`to_mathml` with ``marked=True`` and for report.tex.
    """
    _gate("".join(piece for piece, _ in pieces))
    colour = MARKS[mark]
    shown = [f"{{\\color{{{colour}}}{p}}}" if on else p for p, on in pieces]
    if ruled:
        shown = [
            f"{RULES[mark]}{{{t}}}" if on else t for t, (_, on) in zip(shown, pieces, strict=True)
        ]
    return "".join(shown)


#: Conversions that passed the gate in this process, by ``(display, marked) + latex``.
_KNOWN: dict[str, str] = {}
#: Conversions remembered from an earlier run (:func:`remember`), not yet through the gate.
_REMEMBERED: dict[str, str] = {}


def known() -> dict[str, str]:
    """Every conversion that passed in this process, and those remembered that it did not
    need, to remember for the next run."""
    return {**_REMEMBERED, **_KNOWN}


def remember(conversions: dict[str, str]) -> None:
    """Conversions an earlier run of this same engine and latex2mathml made (its cache):
    each is used only once it passes the gate, as a fresh one does."""
    _REMEMBERED.update((k, v) for k, v in conversions.items() if k not in _KNOWN)


def to_mathml(latex: str, display: bool = False, marked: bool = False) -> str:
    """``latex`` as a MathML ``<math>`` element, or :class:`MathMLError`.

    Passing here is also what lets a document's math into report.tex verbatim. TeX that
    :func:`marked_tex` made (``marked``) passed the gate before its colours went in.
    """
    key = f"{int(display)}{int(marked)}{latex}"
    found = _KNOWN.get(key)
    if found is None:
        if not marked:
            _gate(latex)
        found = _recalled(key)
        if found is None:
            found = _converted(latex, display)
        _KNOWN[key] = found
    return found


def _recalled(key: str) -> str | None:
    """The remembered conversion under ``key``, checked as a fresh one is (its TeX passed the
    gate); None when there is none or it is not clean MathML."""
    markup = _REMEMBERED.pop(key, None)
    if markup is None or "<!" in markup or "<?" in markup:
        return None
    try:
        _tree(markup)
    except MathMLError:
        return None
    return markup


def _converted(latex: str, display: bool) -> str:
    try:
        markup = convert(latex, display="block" if display else "inline")
    except Exception as error:  # latex2mathml raises bare exceptions of many kinds
        raise MathMLError(f"latex2mathml cannot convert it: {error}") from error
    return ET.tostring(_tree(markup), encoding="unicode", short_empty_elements=True)


def _tree(markup: str) -> ET.Element:
    """The tree of ``markup``, if it is one ``<math>`` element of MathML elements alone, with
    no attribute that runs script and no TeX left in its text."""
    try:
        root = ET.fromstring(markup)
    except ET.ParseError as error:
        raise MathMLError(
            "it converts to markup that is not MathML (a '<' or '&' inside \\text{}?)"
        ) from error
    if root.tag.removeprefix(_NS) != "math":
        raise MathMLError(f"it converts to a <{root.tag.removeprefix(_NS)}>, not a <math>")
    for element in root.iter():
        name = element.tag.removeprefix(_NS)
        if name not in _ELEMENTS:
            raise MathMLError(f"it converts to a <{name}> element, which is not MathML")
        for key in element.attrib:
            if _UNSAFE_ATTRIBUTE.search(key.rsplit("}", 1)[-1]):
                raise MathMLError(f"<{name}> has a {key} attribute, which could restyle the page")
        for text in (element.text, element.tail):
            left = _COMMAND.search(text or "")
            if left:
                raise MathMLError(f"latex2mathml left the TeX command {left.group()} untranslated")
    return root
