"""An exam's build folder, written whole or not at all: a new folder swapped in for the old."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path

__all__ = ("write_build",)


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
