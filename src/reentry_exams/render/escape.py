"""Text escaped for each format: HTML as markdown-it-py escapes it, TeX outside math."""

from __future__ import annotations

__all__ = ("html_escape", "latex_escape", "pdf_string_escape")

_TEX_SPECIALS = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}

#: Characters pdfTeX's utf8 input cannot typeset in text mode, as math.
_UNICODE_MATH = {
    "α": r"\alpha",
    "β": r"\beta",
    "γ": r"\gamma",
    "δ": r"\delta",
    "ρ": r"\rho",
    "π": r"\pi",
    "θ": r"\theta",
    "Δ": r"\Delta",
    "≈": r"\approx",
    "≤": r"\leq",
    "≥": r"\geq",
    "×": r"\times",
    "−": "-",
    "→": r"\to",
    "·": r"\cdot",
    "∞": r"\infty",
    "±": r"\pm",
    "≪": r"\ll",
    "≫": r"\gg",
    "²": "^2",
    "³": "^3",
    "°": r"^\circ",
}
_HTML = {"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;"}


def html_escape(text: str) -> str:
    """``& < > "`` as entities: what markdown-it-py does to the text of prose."""
    return "".join(_HTML.get(char, char) for char in text)


def latex_escape(text: str) -> str:
    """``text`` with TeX's special characters escaped, for use outside math."""
    out = []
    for char in text:
        if char in _TEX_SPECIALS:
            out.append(_TEX_SPECIALS[char])
        elif char in _UNICODE_MATH:
            out.append("\\ensuremath{" + _UNICODE_MATH[char] + "}")
        elif char == "…":
            out.append(r"\ldots{}")
        else:
            out.append(char)
    return "".join(out)


def pdf_string_escape(text: str) -> str:
    """``text`` for a field of the PDF's metadata (``\\hypersetup{pdftitle=...}``): TeX's
    special characters escaped as outside math, every other character kept as it is, for
    hyperref turns it into the metadata's Unicode (a command such as ``\\ensuremath`` it
    would drop)."""
    return "".join(_TEX_SPECIALS.get(char, char) for char in text)
