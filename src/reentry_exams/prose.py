"""A document's Markdown prose, rendered for the HTML site and for LaTeX.

Both renderers read the same token stream (markdown-it-py with its dollarmath
plugin). Raw HTML in a document is not passed on: it is shown as text. Math
becomes MathML in HTML (:mod:`.mathml`) and stays TeX in LaTeX; text outside
math is escaped for each format.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from markdown_it import MarkdownIt
from markdown_it.token import Token
from mdit_py_plugins.dollarmath import dollarmath_plugin

from .errors import DocumentError
from .mathml import MathMLError, to_mathml
from .model import Location

__all__ = ("latex_escape", "prose_html", "prose_latex")

_MD = MarkdownIt("commonmark", {"html": False}).use(
    dollarmath_plugin, allow_space=True, allow_digits=True
)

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


def _math_rule(display: bool) -> Any:
    def render(self: Any, tokens: Sequence[Token], idx: int, options: Any, env: Any) -> str:
        token = tokens[idx]
        location: Location = env["location"]
        line = location.line + int(token.meta.get("line", 0))
        try:
            return to_mathml(token.content, display=display) + ("\n" if display else "")
        except MathMLError as error:
            raise DocumentError(location.path, line, f"${token.content}$: {error}") from None

    return render


_HTML = MarkdownIt("commonmark", {"html": False}).use(
    dollarmath_plugin, allow_space=True, allow_digits=True
)
for _name, _display in (("math_inline", False), ("math_single", False), ("math_block", True)):
    _HTML.add_render_rule(_name, _math_rule(_display))


def prose_html(text: str, location: Location, inline: bool = False) -> str:
    """Markdown ``text`` (written at ``location``) as HTML, its math as MathML."""
    tokens = _HTML.parseInline(text) if inline else _HTML.parse(text)
    for token in tokens:
        line = token.map[0] if token.map else 0
        token.meta["line"] = line
        # Within a paragraph, each line break moves the math that follows one line down.
        for child in token.children or []:
            child.meta["line"] = line
            line += child.type in ("softbreak", "hardbreak")
    return str(_HTML.renderer.render(tokens, _HTML.options, {"location": location}))


# -- LaTeX -------------------------------------------------------------------------------

_BLOCK_TEX = {
    "paragraph_open": "",
    "paragraph_close": "\n\n",
    "bullet_list_open": "\\begin{itemize}\n",
    "bullet_list_close": "\\end{itemize}\n\n",
    "ordered_list_open": "\\begin{enumerate}\n",
    "ordered_list_close": "\\end{enumerate}\n\n",
    "list_item_open": "\\item ",
    "list_item_close": "\n",
    "blockquote_open": "\\begin{quote}\n",
    "blockquote_close": "\\end{quote}\n\n",
    "hr": "\\medskip\\hrule\\medskip\n\n",
}
_INLINE_TEX = {
    "softbreak": "\n",
    "hardbreak": "\\\\\n",
    "em_open": "\\emph{",
    "em_close": "}",
    "strong_open": "\\textbf{",
    "strong_close": "}",
    "link_close": "}",
}


def prose_latex(text: str, inline: bool = False) -> str:
    """Markdown ``text`` as LaTeX: text escaped, math verbatim."""
    tokens = _MD.parseInline(text) if inline else _MD.parse(text)
    out = []
    for token in tokens:
        if token.type == "inline":
            out.append(_inline_latex(token.children or []))
        elif token.type in _BLOCK_TEX:
            out.append(_BLOCK_TEX[token.type])
        elif token.type == "math_block":
            out.append(_math_latex(token.content.strip(), display=True) + "\n\n")
        elif token.type in ("fence", "code_block"):
            # Escaped line by line: a verbatim block would end at a "\end{verbatim}" inside it.
            lines = (latex_escape(line) or "~" for line in token.content.rstrip("\n").split("\n"))
            out.append("{\\ttfamily\\raggedright " + "\\\\\n".join(lines) + "\\par}\n\n")
        elif token.type == "heading_open":
            out.append("\\paragraph{")
        elif token.type == "heading_close":
            out.append("}\n")
    return "".join(out).strip() + ("" if inline else "\n")


def _math_latex(latex: str, display: bool = False) -> str:
    """Math that passes the MathML gate goes to TeX as written; other math as plain text.

    Document math that fails the gate has already stopped the build (the HTML
    is rendered first); this keeps engine-written details from carrying TeX
    the gate would refuse.
    """
    try:
        to_mathml(latex)
    except MathMLError:
        return "\\texttt{" + latex_escape(f"${latex}$") + "}"
    return f"\\[\n{latex}\n\\]" if display else f"${latex}$"


def _inline_latex(children: Sequence[Token]) -> str:
    out = []
    for child in children:
        if child.type == "text":
            out.append(latex_escape(child.content))
        elif child.type == "code_inline":
            out.append("\\texttt{" + latex_escape(child.content) + "}")
        elif child.type in ("math_inline", "math_single"):
            out.append(_math_latex(child.content))
        elif child.type == "link_open":
            href = str(child.attrs.get("href", ""))
            out.append("\\href{" + latex_escape(href) + "}{")
        elif child.type in _INLINE_TEX:
            out.append(_INLINE_TEX[child.type])
        else:
            out.append(latex_escape(child.content))
    return "".join(out)
