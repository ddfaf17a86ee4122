"""What verification writes: verification.json (documented in the README) and a plain table."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections import Counter
from collections.abc import Callable, Mapping
from pathlib import Path

from .verdicts import Check, Status

__all__ = ("SCHEMA_VERSION", "summary", "table", "verification_json", "write_build", "write_file")

SCHEMA_VERSION = 1


def verification_json(exam: str, checks: list[Check]) -> str:
    document = {
        "schema_version": SCHEMA_VERSION,
        "exam": exam,
        "checks": [c.as_json() for c in checks],
    }
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def write_build(
    build: Path,
    exam: str,
    files: Mapping[str, str | bytes],
    finish: Callable[[Path], None] | None = None,
) -> Path:
    """Write ``files`` into ``build/<exam>/`` at once: a full new folder swapped in for the old.

    Nothing is half-written: the files go to a temporary folder beside the
    target (``finish`` may then add to it, e.g. compile the PDF), which
    replaces the target only when all is done. If the swap fails, the old
    folder is put back.
    """
    build.mkdir(parents=True, exist_ok=True)
    target = build / exam
    staging = Path(tempfile.mkdtemp(prefix=f".{exam}-new-", dir=build))
    try:
        for name, content in files.items():
            path = staging / name
            if not path.resolve().is_relative_to(staging.resolve()):
                raise ValueError(f"refusing to write {name!r} outside {target}")
            path.parent.mkdir(parents=True, exist_ok=True)
            if isinstance(content, bytes):
                path.write_bytes(content)
            else:
                path.write_text(content, encoding="utf-8")
        if finish is not None:
            finish(staging)
        staging.chmod(0o755)
        _swap(staging, target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return target


def _swap(new: Path, target: Path) -> None:
    """Put ``new`` where ``target`` is; the old one is removed only once ``new`` is in place."""
    if not target.exists():
        os.replace(new, target)
        return
    # A name of this run's own: two builds at once do not share it.
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}-old-", dir=target.parent))
    os.replace(target, old / target.name)
    try:
        os.replace(new, target)
    except BaseException:
        os.replace(old / target.name, target)
        raise
    finally:
        shutil.rmtree(old, ignore_errors=True)


def write_file(path: Path, content: str) -> None:
    """Write one file whole: to a temporary name of its own first, then renamed over the old."""
    path.parent.mkdir(parents=True, exist_ok=True)
    descriptor, temporary = tempfile.mkstemp(prefix=f".{path.name}-", dir=path.parent)
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as stream:
            stream.write(content)
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def summary(checks: list[Check]) -> str:
    counts = Counter(c.status for c in checks)
    return ", ".join(s.counted(counts.get(s, 0)) for s in Status)


def _cut(text: str | None, width: int) -> str:
    text = (text or "").replace("\n", " ")
    return text if len(text) <= width else text[: width - 1] + "…"


def table(checks: list[Check]) -> str:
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
