"""What ``verify`` prints: one row per check, for a terminal."""

from __future__ import annotations

from collections.abc import Sequence

from ..checks.verdict import Check

__all__ = ("table",)


def _cut(text: str | None, width: int) -> str:
    text = (text or "").replace("\n", " ")
    return text if len(text) <= width else text[: width - 1] + "…"


def table(checks: Sequence[Check]) -> str:
    """ref | document says | parsed as | recomputed | verdict, one row per check."""
    rows = [("ref", "document says", "parsed as", "recomputed", "verdict")]
    for check in checks:
        if check.kind == "step":
            continue
        ref = (
            check.ref
            + (f" l{check.line}" if check.line else "")
            + (f".{check.pair}" if check.pair and check.pair > 1 else "")
        )
        says = check.claimed_text + f" {check.unit}" if check.claimed_text else check.latex
        recomputed = check.corrected or (
            f"{check.computed:.6g}" if check.computed is not None else ""
        )
        rows.append(
            (ref, _cut(says, 44), _cut(check.parsed, 44), _cut(recomputed, 16), str(check.status))
        )
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    return "\n".join(
        "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
        for row in rows
    )
