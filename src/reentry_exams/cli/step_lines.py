"""Where each derivation step is written: the line of its ``Step("name", ...)`` in
``derivations/``, found by reading the modules' syntax trees (nothing is run), so that a
CI annotation of a failed step lands on that line."""

from __future__ import annotations

import ast
from pathlib import Path

__all__ = ("step_lines",)


def step_lines(root: Path) -> dict[str, list[tuple[str, int]]]:
    """Per step name, each ``(module, line)`` that defines a step of that name."""
    found: dict[str, list[tuple[str, int]]] = {}
    for path in sorted((root / "derivations").glob("*.py")):
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"))
        except (OSError, SyntaxError, ValueError):
            continue
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Call)
                and getattr(node.func, "id", getattr(node.func, "attr", None)) == "Step"
                and node.args
                and isinstance(node.args[0], ast.Constant)
                and isinstance(node.args[0].value, str)
            ):
                found.setdefault(node.args[0].value, []).append((path.stem, node.lineno))
    return found
