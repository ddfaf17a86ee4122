"""An exam's build folder, written whole or not at all: a new folder swapped in for the old."""

from __future__ import annotations

import ctypes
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


def _exchange(new: Path, target: Path) -> bool:
    """Swap ``new`` and ``target`` in one step (Linux ``renameat2(RENAME_EXCHANGE)``);
    whether it could."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_cwd, exchange = -100, 2  # AT_FDCWD, RENAME_EXCHANGE
    done = renameat2(at_cwd, os.fsencode(new), at_cwd, os.fsencode(target), exchange)
    return bool(done == 0)


def _swap(new: Path, target: Path) -> None:
    """Put ``new`` where ``target`` is; the old one is removed only once ``new`` is in place.

    Where the kernel can exchange two names at once, there is no moment without a
    ``target``; elsewhere the old folder is moved aside first, and a build killed between
    the two renames leaves it in ``.<exam>-old-*``, where the next build finds it
    (:mod:`.guard`).
    """
    if not target.exists():
        os.replace(new, target)
        return
    if _exchange(new, target):
        shutil.rmtree(new, ignore_errors=True)  # ``new`` now holds the old build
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
