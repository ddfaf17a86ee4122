"""Functions of SymPy's LaTeX grammar as SymPy: the ``convert_func`` half of the port.

``convert_func``, ``handle_integral``, ``handle_sum_or_prod`` and ``handle_limit`` of
``_parse_latex_antlr.py``, with the same constructors and the same ``evaluate=False``;
the rest is :class:`.convert.Conversion`.
"""

from __future__ import annotations

from typing import Any

import sympy as sp
from sympy.printing.str import StrPrinter

from .choice import Node
from .convert import Conversion, Unsupported, differential_name, node_of, token_of
from .operands import NORMAL

__all__ = ("Converter",)

_ARC = ("arcsin", "arccos", "arctan", "arccsc", "arcsec", "arccot")
_AR = ("arsinh", "arcosh", "artanh")
_TRIG = ("sin", "cos", "tan", "csc", "sec", "cot", "sinh", "cosh", "tanh")


class Converter(Conversion):
    """A parse as SymPy, functions and all."""

    def func(self, func: Node) -> Any:
        kind = token_of(func.parts[0]).type
        if kind in NORMAL:
            return self._normal(func)
        if kind in ("LETTER", "SYMBOL"):
            return self._called(func)
        if kind == "FUNC_INT":
            return self._integral(func)
        if kind == "FUNC_SQRT":
            expr = self.add(node_of(func.parts[1]))
            root = func.child("root")
            if root is not None:
                return sp.root(expr, self.add(node_of(root.parts[0])), evaluate=False)
            return sp.sqrt(expr, evaluate=False)
        if kind == "FUNC_OVERLINE":
            return sp.conjugate(self.add(node_of(func.parts[1])), evaluate=False)
        if kind == "FUNC_LIM":
            return self._limit(func)
        return self._sum_or_product(func, kind)

    def _normal(self, func: Node) -> Any:
        """``\\sin^2 x``, ``\\log_2(x)``, ``\\arccos x``: a ``func_normal`` and its argument."""
        argument = node_of(func.parts[-1])
        if argument.rule == "func_arg":  # with parentheses: the first expr of the list only
            arg = self.add(node_of(argument.parts[0]))
        else:
            arg = self.mp(node_of(argument.parts[0]))
        name = token_of(func.parts[0]).text[1:]
        expr: Any = None
        if name in _ARC:
            name = "a" + name[3:]
            expr = getattr(sp.functions, name)(arg, evaluate=False)
        if name in _AR:
            name = "a" + name[2:]
            expr = getattr(sp.functions, name)(arg, evaluate=False)
        if name == "exp":
            expr = sp.exp(arg, evaluate=False)
        if name in ("log", "lg", "ln"):
            sub = func.child("subexpr")
            if sub is not None:
                base = self.script(sub)
            elif name == "lg":  # ISO 80000-2:2019
                base = 10
            else:
                base = sp.E
            expr = sp.log(arg, base, evaluate=False)
        func_pow = None
        should_pow = True
        sup = func.child("supexpr")
        if sup is not None:
            func_pow = self.script(sup)
        if name in _TRIG:
            if func_pow == -1:
                name = "a" + name
                should_pow = False
            expr = getattr(sp.functions, name)(arg, evaluate=False)
        if func_pow and should_pow:
            expr = sp.Pow(expr, func_pow, evaluate=False)
        return expr

    def _called(self, func: Node) -> Any:
        """``f(x, y)``, ``f_1'(x)``: an undefined function of its arguments."""
        token = token_of(func.parts[0])
        fname = token.text if token.type == "LETTER" else token.text[1:]
        sub = func.child("subexpr")
        if sub is not None:
            fname += "_{" + StrPrinter().doprint(self.script(sub)) + "}"
        quotes = func.token("SINGLE_QUOTES")
        if quotes is not None:
            fname += quotes.text
        args = node_of(func.parts[-1])
        output_args = []
        while len(args.parts) == 2:
            output_args.append(self.add(node_of(args.parts[0])))
            args = node_of(args.parts[1])
        output_args.append(self.add(node_of(args.parts[0])))
        return sp.Function(fname)(*output_args)

    def _integral(self, func: Node) -> Any:
        """``handle_integral``: without a differential, a ``d``-symbol of the integrand is it."""
        additive, frac = func.child("additive"), func.child("frac")
        if additive is not None:
            integrand = self.add(additive)
        elif frac is not None:
            integrand = self.frac(frac)
            if not isinstance(integrand, sp.Basic):
                raise Unsupported("an integral of a derivative operator")
        else:
            integrand = 1
        int_var = None
        differential = func.token("DIFFERENTIAL")
        if differential is not None:
            int_var = sp.Symbol(differential_name(differential.text))
        else:
            for sym in integrand.atoms(sp.Symbol):
                s = str(sym)
                if len(s) > 1 and s[0] == "d":
                    int_var = sp.Symbol(s[2:]) if s[1] == "\\" else sp.Symbol(s[1:])
                    int_sym = sym
            if int_var:
                integrand = integrand.subs(int_sym, 1)
            else:  # SymPy assumes dx
                int_var = sp.Symbol("x")
        sub, sup = func.child("subexpr"), func.child("supexpr")
        if sub is not None and sup is not None:
            lower, upper = self.script(sub), self.script(sup)
            return sp.Integral(integrand, (int_var, lower, upper))
        return sp.Integral(integrand, int_var)

    def _sum_or_product(self, func: Node, kind: str) -> Any:
        """``\\sum_{i=1}^{n} x_i`` (or ``\\prod``)."""
        subeq, sup = func.child("subeq"), func.child("supexpr")
        if subeq is None or sup is None:
            raise Unsupported("a sum without its bounds")
        val = self.mp(node_of(func.parts[-1]))
        equality = node_of(subeq.parts[0])
        iter_var = self.add(node_of(equality.parts[0]))
        start = self.add(node_of(equality.parts[1]))
        end = self.script(sup)
        made = sp.Sum if kind == "FUNC_SUM" else sp.Product
        return made(val, (iter_var, start, end))

    def _limit(self, func: Node) -> Any:
        """``\\lim_{x \\to 0^+} f``."""
        sub = node_of(func.parts[1])
        var = token_of(sub.parts[0])
        symbol = sp.Symbol(var.text if var.type == "LETTER" else var.text[1:])
        if sub.token("SUB") is not None:
            direction = "-"
        elif sub.token("ADD") is not None:
            direction = "+"
        else:
            direction = "+-"
        approaching = self.add(node_of(sub.parts[1]))
        content = self.mp(node_of(func.parts[2]))
        return sp.Limit(content, symbol, approaching, direction)
