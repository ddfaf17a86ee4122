"""Mistakes in the derivation modules: a sign, an exponent, a symbol or a constant edited in
a step's stated result or a formula's expression.

Only what the document's checks rest on is edited: the steps of the derivations it uses
(found by the line each ``Step(...)`` was made at) and the formulas its numbers name. A
result written as a module-level name (``EQUATIONS``, ``_SKIP``) is edited where that name
is assigned. A symbol is swapped for another the module imports (of the same dimension in
the document's nomenclature where there is one), so that the module still loads.
"""

from __future__ import annotations

import ast
import io
import tokenize
from collections.abc import Iterator
from pathlib import Path

from reentry_exams.derive.registry import Registry
from reentry_exams.document.exam import Exam
from reentry_exams.document.model import NumberBlock

from .kinds import Mutant

__all__ = ("module_edits",)

Position = tuple[int, int]
"""(line, column) in characters, as :mod:`tokenize` counts them."""


def _called(node: ast.Call) -> str:
    return node.func.id if isinstance(node.func, ast.Name) else ""


def _argument(node: ast.Call, index: int, name: str) -> ast.expr | None:
    if len(node.args) > index:
        return node.args[index]
    return next((k.value for k in node.keywords if k.arg == name), None)


def _name(node: ast.Call) -> str:
    first = node.args[0] if node.args else None
    return first.value if isinstance(first, ast.Constant) and isinstance(first.value, str) else ""


def _span(node: ast.expr, lines: list[str]) -> tuple[Position, Position]:
    """Where ``node`` is written, in characters (the tree counts UTF-8 bytes)."""

    def column(line: int, offset: int) -> int:
        return len(lines[line - 1].encode()[:offset].decode(errors="replace"))

    end_line = node.end_lineno or node.lineno
    end = column(end_line, node.end_col_offset or 0)
    return (node.lineno, column(node.lineno, node.col_offset)), (end_line, end)


def _results(
    tree: ast.Module, stem: str, steps: set[str], formulas: set[str]
) -> Iterator[tuple[str, ast.expr]]:
    """(what, expression) of each used step's stated result and used formula's expression."""
    assigned = {
        target.id: statement.value
        for statement in tree.body
        if isinstance(statement, ast.Assign)
        for target in statement.targets
        if isinstance(target, ast.Name)
    }
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        if _called(node) == "Step" and f"derivations/{stem}.py:{node.lineno}" in steps:
            result = _argument(node, 2, "result")
            what = f"step {_name(node)!r}" if _name(node) else "a step"
            if isinstance(result, ast.Name):
                what = f"{what} (its result {result.id})"
                result = assigned.get(result.id)
            if result is not None:
                yield what, result
        elif _called(node) == "Formula" and f"{stem}.{_name(node)}" in formulas:
            expression = _argument(node, 2, "expression")
            if expression is not None:
                yield f"formula {stem}.{_name(node)}", expression


def _imported_symbols(tree: ast.Module) -> dict[str, str]:
    """The names a module imports from ``derivations.symbols``: as written, to the symbol."""
    return {
        alias.asname or alias.name: alias.name
        for statement in tree.body
        if isinstance(statement, ast.ImportFrom) and statement.module == "derivations.symbols"
        for alias in statement.names
    }


def _edits(
    tokens: list[tokenize.TokenInfo], symbols: dict[str, str], alike: dict[str, str]
) -> Iterator[tuple[str, tokenize.TokenInfo, str]]:
    """(kind, token, replacement) of each edit of one expression's tokens."""
    names = sorted(symbols)
    for index, token in enumerate(tokens):
        before = tokens[index - 1].string if index else ""
        after = tokens[index + 1].string if index + 1 < len(tokens) else ""
        if token.type == tokenize.OP and token.string in ("+", "-"):
            yield "sign", token, "-" if token.string == "+" else "+"
        elif token.type == tokenize.NUMBER and before == "**" and token.string.isdigit():
            yield "exponent", token, str(int(token.string) + 1)
        elif token.type == tokenize.NUMBER and before not in ("[", "**", "="):
            yield "constant", token, _another(token.string)
        elif token.type == tokenize.NAME and token.string in symbols and before != ".":
            if after == "=":
                continue  # a keyword argument's name
            own = alike.get(symbols[token.string])
            same = [n for n in names if n != token.string and alike.get(symbols[n]) == own]
            others = same or [n for n in names if n != token.string]
            if others:
                yield "symbol", token, others[(names.index(token.string)) % len(others)]


def _another(number: str) -> str:
    """Another constant: ``2`` -> ``3``, ``0.5`` -> ``0.6``."""
    if number.isdigit():
        return str(int(number) + 1)
    last = max(i for i, c in enumerate(number) if c.isdigit())
    return number[:last] + str((int(number[last]) + 1) % 10) + number[last + 1 :]


def _replaced(lines: list[str], token: tokenize.TokenInfo, new: str) -> str:
    (row, start), (_, end) = token.start, token.end
    edited = list(lines)
    edited[row - 1] = lines[row - 1][:start] + new + lines[row - 1][end:]
    return "".join(edited)


def module_edits(root: Path, registry: Registry, exam: Exam) -> Iterator[tuple[str, Mutant]]:
    """Each edit of the results the exam's checks rest on, module by module, with its kind
    (``sign``, ``exponent``, ``symbol``, ``constant``)."""
    steps = {s.defined for name in exam.derivations for s in registry.derivations[name].steps}
    formulas = {
        b.formula for b in exam.blocks if isinstance(b, NumberBlock) and b.formula is not None
    }
    alike = {str(e.symbol): repr(e.unit.dimension) for e in exam.symbols.entries}
    for path in sorted((root / "derivations").glob("*.py")):
        source = path.read_text(encoding="utf-8")
        lines = source.splitlines(keepends=True)
        tree = ast.parse(source)
        symbols = _imported_symbols(tree)
        every = list(tokenize.generate_tokens(io.StringIO(source).readline))
        for what, node in _results(tree, path.stem, steps, formulas):
            start, end = _span(node, lines)
            inside = [t for t in every if t.start >= start and t.end <= end]
            for kind, token, new in _edits(inside, symbols, alike):
                row = token.start[0]
                shown = lines[row - 1].strip()
                edited = _replaced(lines, token, new).splitlines()[row - 1].strip()
                description = (
                    f"{path.name}:{row} {what}, {kind}: {token.string!r} -> {new!r} "
                    f"({shown!r} -> {edited!r})"
                )
                yield (
                    kind,
                    Mutant(
                        "derivation",
                        description,
                        _replaced(lines, token, new),
                        (row,),
                        module=f"derivations/{path.name}",
                    ),
                )
