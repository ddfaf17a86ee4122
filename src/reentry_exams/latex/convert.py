"""A parse of SymPy's LaTeX grammar as SymPy: a port of ``_parse_latex_antlr.py``'s ``convert_*``.

Each method ports the function of its name there (``add`` is ``convert_add``), with the
same SymPy constructors and the same ``evaluate=False``, so that the expression is SymPy's,
down to its quirks: ``2 x 3`` is ``2*3``, ``x^{2}_{3}`` drops its subscript, ``\\alpha'``
its prime. Where SymPy would raise (or build something odd, such as a subscript made of a
derivative operator), :class:`Unsupported` is raised instead, for the caller to ask SymPy.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import sympy as sp
from sympy.printing.str import StrPrinter

from .choice import Node
from .lexer import Token

__all__ = ("Conversion", "Unsupported", "differential_name", "node_of", "token_of")

_RELATIONS = {
    "LT": sp.StrictLessThan,
    "LTE": sp.LessThan,
    "GT": sp.StrictGreaterThan,
    "GTE": sp.GreaterThan,
    "EQUAL": sp.Eq,
    "NEQ": sp.Ne,
}


class Unsupported(ValueError):
    """SymPy raises here, or makes what this port does not: the text is for SymPy to read."""


@dataclass(frozen=True, slots=True)
class _Operator:
    """``\\frac{d}{dx}``: SymPy's ``[wrt]``, which differentiates what follows it."""

    wrt: Any


@lru_cache(maxsize=1024)
def _number(text: str) -> Any:
    """``sympy.Number(text)``, remembered: it reads the text with SymPy's expression parser,
    which takes a millisecond; the number it makes is immutable, so it may be shared."""
    return sp.Number(text)


def differential_name(text: str) -> str:
    """``get_differential_var_str``: ``d \\gamma`` is ``gamma``."""
    text = text[1:].lstrip(" \r\n\t")
    return text[1:] if text[0] == "\\" else text


class Conversion(ABC):
    """The conversion of parses of ``source`` (whose tokens are ``tokens``); ``reread``
    reads a text anew, as SymPy does for the numerator of a derivative. The functions
    are a subclass's (:class:`.functions.Converter`)."""

    def __init__(self, source: str, tokens: list[Token], reread: Callable[[str], Any]) -> None:
        self._source = source
        self._tokens = tokens
        self._reread = reread
        self._postfixes: dict[int, Any] = {}

    def _text(self, node: Node) -> str:
        """``rule2text``: the source of the node's tokens, with what was skipped between."""
        return self._source[self._tokens[node.start].start : self._tokens[node.stop - 1].stop + 1]

    def relation(self, rel: Node) -> Any:
        if len(rel.parts) == 1:
            return self.add(node_of(rel.parts[0]))
        lh, rh = self.relation(node_of(rel.parts[0])), self.relation(node_of(rel.parts[2]))
        return _RELATIONS[token_of(rel.parts[1]).type](lh, rh)

    def add(self, add: Node) -> Any:
        if len(add.parts) == 1:
            return self.mp(node_of(add.parts[0]))
        lh, rh = self.add(node_of(add.parts[0])), self.add(node_of(add.parts[2]))
        if token_of(add.parts[1]).type == "ADD":
            return sp.Add(lh, rh, evaluate=False)
        if hasattr(rh, "is_Atom") and rh.is_Atom:
            return sp.Add(lh, -1 * rh, evaluate=False)
        return sp.Add(lh, sp.Mul(-1, rh, evaluate=False), evaluate=False)

    def mp(self, mp: Node) -> Any:
        if len(mp.parts) == 1:
            return self.unary(node_of(mp.parts[0]))
        lh, rh = self.mp(node_of(mp.parts[0])), self.mp(node_of(mp.parts[2]))
        if token_of(mp.parts[1]).type in ("MUL", "CMD_TIMES", "CMD_CDOT"):
            return sp.Mul(lh, rh, evaluate=False)
        return sp.Mul(lh, sp.Pow(rh, -1, evaluate=False), evaluate=False)

    def unary(self, unary: Node) -> Any:
        sign = unary.parts[0]
        if isinstance(sign, Token):
            inner = self.unary(node_of(unary.parts[1]))
            return inner if sign.type == "ADD" else -inner
        return self.postfix_list([node_of(p) for p in unary.parts])

    def postfix_list(self, arr: list[Node], i: int = 0) -> Any:
        res = self.postfix(arr[i])
        if isinstance(res, sp.Expr):
            if i == len(arr) - 1:
                return res
            if i > 0:
                left, right = self.postfix(arr[i - 1]), self.postfix(arr[i + 1])
                # SymPy's rule: an 'x' between two factors without symbols is a times sign.
                if isinstance(left, sp.Expr) and isinstance(right, sp.Expr):
                    left_syms, right_syms = left.atoms(sp.Symbol), right.atoms(sp.Symbol)
                    if not (left_syms or right_syms) and str(res) == "x":
                        return self.postfix_list(arr, i + 1)
            return sp.Mul(res, self.postfix_list(arr, i + 1), evaluate=False)
        if not isinstance(res, _Operator) or i == len(arr) - 1:
            raise Unsupported("Expected expression for derivative")
        return sp.Derivative(self.postfix_list(arr, i + 1), res.wrt)

    def postfix(self, postfix: Node) -> Any:
        """``convert_postfix``, remembered: ``postfix_list`` asks for neighbours again."""
        known = self._postfixes.get(id(postfix))
        if known is None:
            known = self._postfixes[id(postfix)] = self._postfix(postfix)
        return known

    def _postfix(self, postfix: Node) -> Any:
        exp = self.exp(node_of(postfix.parts[0]))
        for op in postfix.parts[1:]:
            if isinstance(exp, _Operator):
                raise Unsupported("Cannot apply postfix to derivative")
            if isinstance(op, Token):  # BANG
                exp = sp.factorial(exp, evaluate=False)
                continue
            sup, sub = op.child("eval_at_sup"), op.child("eval_at_sub")
            at_b = self._subs(exp, sup) if sup is not None else None
            at_a = self._subs(exp, sub) if sub is not None else None
            if at_b is not None and at_a is not None:
                exp = sp.Add(at_b, -1 * at_a, evaluate=False)
            elif at_b is not None:
                exp = at_b
            elif at_a is not None:
                exp = at_a
        return exp

    def _subs(self, expr: Any, at: Node) -> Any:
        """``do_subs``."""
        inner = node_of(at.parts[0])
        if inner.rule != "equality":
            at_expr = self.add(inner)
            syms = at_expr.atoms(sp.Symbol)
            if len(syms) == 0:
                return expr
            return expr.subs(next(iter(syms)), at_expr)
        lh, rh = self.add(node_of(inner.parts[0])), self.add(node_of(inner.parts[1]))
        return expr.subs(lh, rh)

    def exp(self, exp: Node) -> Any:
        nested = node_of(exp.parts[0])
        if nested.rule not in ("exp", "exp_nofunc"):
            return self.comp(nested)
        base = self.exp(nested)
        if isinstance(base, _Operator):
            raise Unsupported("Cannot raise derivative to power")
        return sp.Pow(base, self.script(node_of(exp.parts[1])), evaluate=False)

    def script(self, node: Node) -> Any:
        """An exponent, subscript or bound: an ``atom``, or an ``expr`` in braces; a
        derivative operator, which SymPy would print into a name or raise to, is refused."""
        if node.rule in ("subexpr", "supexpr"):
            node = node_of(node.parts[0])
        if node.rule != "atom":
            return self.add(node)
        value = self.atom(node)
        if isinstance(value, _Operator):
            raise Unsupported("a derivative operator as a script")
        return value

    def comp(self, comp: Node) -> Any:
        inner = node_of(comp.parts[0])
        if inner.rule == "atom":
            return self.atom(inner)
        if inner.rule == "func":
            return self.func(inner)
        value = self.add(node_of(inner.parts[0]))
        made = {"abs_group": sp.Abs, "floor": sp.floor, "ceil": sp.ceiling}.get(inner.rule)
        return value if made is None else made(value, evaluate=False)  # a group is its value

    def atom(self, atom: Node) -> Any:
        first = atom.parts[0]
        if isinstance(first, Node):
            if first.rule == "number":
                return _number("".join(token_of(t).text for t in first.parts).replace(",", ""))
            if first.rule == "mathit":
                letters = [token_of(t) for t in first.parts]
                return sp.Symbol(
                    self._source[letters[0].start : letters[-1].stop + 1] if letters else ""
                )
            if first.rule == "frac":
                return self.frac(first)
            return sp.binomial(*(self.add(node_of(p)) for p in first.parts), evaluate=False)
        if first.type == "DIFFERENTIAL":
            return sp.Symbol("d" + differential_name(first.text))
        name = first.text if first.type == "LETTER" else first.text[1:]
        if first.type == "SYMBOL" and name == "infty":
            return sp.oo
        return sp.Symbol(self._name(name, atom, first.type == "LETTER"))

    def _name(self, name: str, node: Node, primed: bool) -> str:
        """A name with its subscript (``x_{a*b}``) and, where SymPy keeps them, primes."""
        sub = node.child("subexpr")
        if sub is not None:
            name += "_{" + StrPrinter().doprint(self.script(sub)) + "}"
        quotes = node.token("SINGLE_QUOTES")
        if quotes is not None and primed:
            name += quotes.text
        return name

    def frac(self, frac: Node) -> Any:
        _, upper, lower = frac.parts
        if isinstance(upper, Node) and isinstance(lower, Node):
            derivative = self._derivative(upper, lower)
            if derivative is not None:
                return derivative
        expr_top = self.add(upper) if isinstance(upper, Node) else _number(upper.text)
        expr_bot = self.add(lower) if isinstance(lower, Node) else _number(lower.text)
        inverse_denom = sp.Pow(expr_bot, -1, evaluate=False)
        if expr_top == 1:
            return inverse_denom
        return sp.Mul(expr_top, inverse_denom, evaluate=False)

    def _derivative(self, upper: Node, lower: Node) -> Any:
        """``\\frac{d}{dx}`` (an operator), ``\\frac{dy}{dx}`` or their ``\\partial``
        forms; None for a plain fraction."""
        low, high = self._tokens[lower.start], self._tokens[upper.start]
        last = self._tokens[lower.stop - 1]
        if lower.stop - lower.start == 1 and low.type == "DIFFERENTIAL":
            mark, wrt = "d", differential_name(low.text)
        elif (
            lower.stop - lower.start == 2
            and (low.type, low.text) == ("SYMBOL", "\\partial")
            and last.type in ("LETTER", "SYMBOL")
        ):
            mark, wrt = "\\partial", last.text[1:] if last.type == "SYMBOL" else last.text
        else:
            return None
        symbol = sp.Symbol(wrt)
        alone = ("LETTER", "d") if mark == "d" else ("SYMBOL", "\\partial")
        if upper.stop - upper.start == 1 and (high.type, high.text) == alone:
            return _Operator(symbol)
        upper_text = self._text(upper)
        if mark == "d" and not upper_text.startswith("d"):
            return None
        if mark == "\\partial" and high.text != "\\partial":
            return None
        expr_top = self._reread(upper_text[len(mark) :])
        if not isinstance(expr_top, sp.Expr):
            raise Unsupported("a derivative of what is not an expression")
        return sp.Derivative(expr_top, symbol) if expr_top else None

    @abstractmethod
    def func(self, func: Node) -> Any: ...


def node_of(part: Node | Token) -> Node:
    if not isinstance(part, Node):
        raise Unsupported(f"a token where a rule was expected: {part.text!r}")
    return part


def token_of(part: Node | Token) -> Token:
    if not isinstance(part, Token):
        raise Unsupported(f"a rule where a token was expected: {part.rule}")
    return part
