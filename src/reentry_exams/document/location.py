"""Where a document says something, and the one slug that turns its labels into ids."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ("Location", "slug")


def slug(text: str) -> str:
    """An id-safe form of a label: ``(10.32[1])`` -> ``10-32-1``, the one slug of the engine."""
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower() or "x"


@dataclass(frozen=True, slots=True)
class Location:
    """Where something stands in a document."""

    path: Path
    line: int
    """1-based line number."""

    def where(self, root: Path) -> str:
        try:
            shown = self.path.resolve().relative_to(root.resolve())
        except ValueError:
            shown = self.path
        return f"{shown.as_posix()}:{self.line}"
