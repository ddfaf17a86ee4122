"""What ``verify`` prints: one row per check, for a terminal.

Every cell and reason is made visible (:mod:`..visible`): a document's text shows its
control characters and separators spelled out, and starts no workflow command.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..checks.verdict import Check, Status
from ..latex.text import dollars
from ..report.errata import place
from ..visible import visible

__all__ = ("table",)


def _cut(text: str | None, width: int) -> str:
    text = visible((text or "").replace("\n", " "))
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
        unit = "" if check.unit in (None, "", "1") else f" {check.unit}"
        says = check.claimed_text + unit if check.claimed_text else check.latex
        recomputed = check.corrected_text or (
            f"{check.computed:.6g}" if check.computed is not None else ""
        )
        rows.append(
            (
                visible(ref),
                _cut(says, 44),
                _cut(check.parsed, 44),
                _cut(recomputed, 16),
                str(check.status),
            )
        )
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    lines = [
        "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
        for row in rows
    ]
    return "\n".join(lines + _why(checks))


def _why(checks: Sequence[Check]) -> list[str]:
    """Each erratum and failure with its reason, as the page gives it (math between $)."""
    wrong = [c for c in checks if c.status in (Status.ERRATUM, Status.FAILED)]
    if not wrong:
        return []
    out = ["", "why:"]
    for check in wrong:
        at = place(check, lines=2) if check.kind in ("equation", "relation") else ""
        noun = _NOUNS.get(check.kind, check.kind)
        where = f"{check.ref}, {at}" if at else check.ref
        # A figure has no label of the page to be found by: its name and its line.
        said = (
            f"figure {check.ref} ({check.where})" if check.kind == "figure" else f"{where}, {noun}"
        )
        out += [visible(f"{said}: {check.status}"), f"  {visible(dollars(check.detail))}"]
    return out


_NOUNS = {"answer": "number", "relation": "relation in the text", "step": "derivation step"}
