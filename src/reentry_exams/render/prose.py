"""A document's Markdown prose, and the engine's sentences, for the HTML site and for LaTeX.

Prose is read as the document stage read it (markdown-it-py with dollarmath):
raw HTML is shown as text, math becomes MathML in HTML and stays TeX in LaTeX,
text outside math is escaped for each format. The engine's sentences are
:data:`~..latex.text.Text` segments and are never read as Markdown.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from markdown_it.token import Token

from ..checks.verdict import Check
from ..document.prose import BINDING, markdown
from ..errors import MathMLError
from ..latex.difference import Marked
from ..latex.mathml import marked_tex, to_mathml
from ..latex.text import Text
from ..latex.tokens import split_chain
from ..report.equalities import equalities_said
from .escape import html_escape, latex_escape

__all__ = (
    "marked_html",
    "marked_latex",
    "math_html",
    "math_latex",
    "prose_html",
    "prose_latex",
    "text_html",
    "text_latex",
)


def math_html(latex: str, display: bool = False) -> str:
    """TeX as MathML; TeX the gate refuses (never a document's: the reader refused it) as code."""
    try:
        return to_mathml(latex, display=display)
    except MathMLError:
        return "<code>" + html_escape(latex) + "</code>"


def marked_html(pieces: Marked, mark: str) -> str:
    """A marked formula (see :func:`..latex.difference.marked`) as display MathML, its
    changes in colour (the stylesheet boxes them too)."""
    try:
        return to_mathml(marked_tex(pieces, mark), display=True, marked=True)
    except MathMLError:
        return "<code>" + html_escape("".join(p for p, _ in pieces)) + "</code>"


def marked_latex(pieces: Marked, mark: str) -> str:
    """A marked formula as LaTeX math, its changes in colour and boxed or underlined."""
    try:
        return f"$\\displaystyle {marked_tex(pieces, mark, ruled=True)}$"
    except MathMLError:
        return "\\texttt{" + latex_escape("".join(p for p, _ in pieces)) + "}"


def math_latex(latex: str, display: bool = False) -> str:
    """TeX that passes the MathML gate as math, other TeX as plain text."""
    try:
        to_mathml(latex)
    except MathMLError:
        return "\\texttt{" + latex_escape(f"${latex}$") + "}"
    return f"\\[\n{latex}\n\\]" if display else f"${latex}$"


#: Inline math longer than this (in TeX characters) may be wider than a phone's line: it
#: scrolls in a box of its own, which the keyboard can reach.
WIDE_INLINE = 40


def _is_relation(tokens: Sequence[Token], idx: int) -> bool:
    """Whether math token ``idx`` is an inline relation, as the reader counts them
    (:func:`..document.prose.relations`): an ``=`` outside braces, or a binding after it."""
    bound = idx + 1 < len(tokens) and tokens[idx + 1].type == BINDING
    return bound or len(split_chain(tokens[idx].content)) > 1


def _unbound(tokens: Sequence[Token], idx: int) -> bool:
    return not (idx + 1 < len(tokens) and tokens[idx + 1].type == BINDING)


def _badges(env: Any) -> str:
    """The badges of the relation counted last: one per ``=``, linked, each named by its
    equality when the relation has several (``first equality verified``)."""
    return "".join(
        f'<a class="badge mark {c.status}" href="#check-{c.id}">{_named(c)}{c.status}</a>'
        for c in env.get("relations", {}).get(env.get("relation", 0), ())
    )


def _named(check: Check) -> str:
    """``second equality `` before a badge's status, or nothing for a single ``=``."""
    said = equalities_said(check)
    return html_escape(said + " ") if said else ""


def _math_rule(display: bool) -> Any:
    def render(self: Any, tokens: Sequence[Token], idx: int, options: Any, env: Any) -> str:
        latex = tokens[idx].content
        # Every relation counts, bound or not: the checks are numbered so. One with no
        # binding (its steps searched) has its verdict right after its math.
        relation = _is_relation(tokens, idx)
        if relation:
            env["relation"] = env.get("relation", 0) + 1
        badges = _badges(env) if relation and _unbound(tokens, idx) else ""
        if display:
            return math_html(latex, display=True) + badges + "\n"
        if len(latex) > WIDE_INLINE:
            return f'<span class="wide-math" tabindex="0">{math_html(latex)}</span>' + badges
        return math_html(latex) + badges

    return render


def _relation_checks(checks: Sequence[Check]) -> dict[int, list[Check]]:
    """The checks of a block's inline relations, by the relation's place in the block."""
    found: dict[int, list[Check]] = {}
    for check in checks:
        if check.kind == "relation" and check.line is not None:
            found.setdefault(check.line, []).append(check)
    return found


def _binding_html(self: Any, tokens: Sequence[Token], idx: int, options: Any, env: Any) -> str:
    """Where a relation's binding was written, its verdict: a badge per ``=``, linked (the
    relation was counted at its math)."""
    return _badges(env)


_HTML = markdown()
for _name, _display in (("math_inline", False), ("math_single", False), ("math_block", True)):
    _HTML.add_render_rule(_name, _math_rule(_display))
_HTML.add_render_rule(BINDING, _binding_html)
_LATEX = markdown()


def prose_html(text: str, inline: bool = False, checks: Sequence[Check] = ()) -> str:
    """Markdown ``text`` as HTML, its math as MathML, its relations' verdicts beside them."""
    tokens = _HTML.parseInline(text) if inline else _HTML.parse(text)
    env = {"relations": _relation_checks(checks)}
    return str(_HTML.renderer.render(tokens, _HTML.options, env))


def text_html(value: Text) -> str:
    """An engine sentence as HTML: its text escaped, its math as MathML."""
    return "".join(html_escape(s) if isinstance(s, str) else math_html(s.latex) for s in value)


def text_latex(value: Text) -> str:
    """An engine sentence as LaTeX: its text escaped, its math as math."""
    out = (latex_escape(s) if isinstance(s, str) else math_latex(s.latex) for s in value)
    return "".join(out).strip()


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


def prose_latex(text: str, inline: bool = False, checks: Sequence[Check] = ()) -> str:
    """Markdown ``text`` as LaTeX: text escaped, math verbatim, relations' verdicts beside."""
    tokens = _LATEX.parseInline(text) if inline else _LATEX.parse(text)
    relations = _relation_checks(checks)
    seen = [0]
    out = []
    for token in tokens:
        if token.type == "inline":
            out.append(_inline_latex(token.children or [], relations, seen))
        elif token.type in _BLOCK_TEX:
            out.append(_BLOCK_TEX[token.type])
        elif token.type == "math_block":
            seen[0] += len(split_chain(token.content)) > 1  # a relation, as the reader counts
            out.append(math_latex(token.content.strip(), display=True) + "\n\n")
        elif token.type in ("fence", "code_block"):
            # Escaped line by line: a verbatim block would end at a "\end{verbatim}" inside it.
            lines = (latex_escape(line) or "~" for line in token.content.rstrip("\n").split("\n"))
            out.append("{\\ttfamily\\raggedright " + "\\\\\n".join(lines) + "\\par}\n\n")
        elif token.type == "heading_open":
            out.append("\\paragraph{")
        elif token.type == "heading_close":
            out.append("}\n")
    return "".join(out).strip() + ("" if inline else "\n")


def _inline_latex(
    children: Sequence[Token], relations: dict[int, list[Check]], seen: list[int]
) -> str:
    """The inline tokens of one paragraph; ``seen`` counts the relations met so far."""
    out = []
    for index, child in enumerate(children):
        if child.type == BINDING:
            out.append(_verdicts_latex(relations, seen[0]))
        elif child.type == "text":
            out.append(latex_escape(child.content))
        elif child.type == "code_inline":
            out.append("\\texttt{" + latex_escape(child.content) + "}")
        elif child.type in ("math_inline", "math_single"):
            out.append(math_latex(child.content))
            if _is_relation(children, index):
                seen[0] += 1
                if _unbound(children, index):
                    out.append(_verdicts_latex(relations, seen[0]))
        elif child.type == "link_open":
            href = str(child.attrs.get("href", ""))
            out.append("\\href{" + latex_escape(href) + "}{")
        elif child.type in _INLINE_TEX:
            out.append(_INLINE_TEX[child.type])
        else:
            out.append(latex_escape(child.content))
    return "".join(out)


def _verdicts_latex(relations: dict[int, list[Check]], relation: int) -> str:
    """The verdicts of one relation, each named by its equality when it has several."""
    out = []
    for check in relations.get(relation, ()):
        said = equalities_said(check)
        if said:  # which = of the relation, as the page's badge names it
            out.append("\\,{\\footnotesize " + latex_escape(said) + "}")
        out.append("\\ReexRelationVerdict{" + str(check.status) + "}")
    return "".join(out)
