"""The build folder is the engine's own: no link out of it, one build at a time, no leftovers.

A build writes only inside its build folder. The folder, and each entry directly in it,
must not be a symbolic link (a link committed as ``build`` could point the site at any
folder the user can write). One build holds ``.lock`` while it writes; a second one waits
for it. What a killed build left behind (a half-written ``.<exam>-new-*`` folder, the old
folder of a swap that was cut short, TeX's scratch folders, a temporary file) is removed,
or put back, by the next build before it writes anything.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shutil
import stat
from collections.abc import Callable, Iterator
from pathlib import Path

from ..errors import OutputError

__all__ = ("SCRATCH", "claimed", "refuse_foreign", "refuse_links")

SCRATCH = ".scratch"
"""The folder of the build's own scratch work (TeX), inside the build folder."""
_LOCK = ".lock"
_STAGING = re.compile(r"\.(?P<exam>[A-Za-z0-9][A-Za-z0-9_-]*)-(?P<kind>new|old)-[A-Za-z0-9_]+")
_TEMPORARY = re.compile(r"\.(?:index\.html|style\.css)-[A-Za-z0-9_]+")


def refuse_links(build: Path) -> None:
    """Raise :class:`OutputError` if ``build`` or an entry directly in it is a link."""
    if build.is_symlink():
        raise OutputError(
            f"{build} is a symbolic link: the build folder must be a folder of its own"
        )
    if build.exists() and not build.is_dir():
        raise OutputError(f"{build} is not a folder")
    for entry in build.iterdir() if build.is_dir() else ():
        if entry.is_symlink():
            raise OutputError(
                f"{entry} is a symbolic link: the build folder holds nothing but its own output"
            )


def refuse_foreign(build: Path, root: Path) -> None:
    """Raise :class:`OutputError` unless ``build`` is the project's own to serve:
    ``root/build``, or a folder that is new, empty or written by a build (it holds the lock
    each build takes), and never ``root`` or a folder holding it (``--build-dir /``)."""
    where = build.resolve()
    if not build.is_symlink() and root.resolve().is_relative_to(where):
        raise OutputError(f"{build} holds the project {root}: name a build folder of its own")
    refuse_links(build)
    if where == (root / "build").resolve():
        return
    if not where.exists():
        return
    try:
        if stat.S_ISREG(os.lstat(where / _LOCK).st_mode):
            return
    except FileNotFoundError:
        pass
    try:
        if not any(where.iterdir()):
            return
    except OSError as error:
        raise OutputError(f"cannot read the build folder {build}: {error.strerror}") from None
    raise OutputError(
        f"{build} is not a build folder: it holds files and no {_LOCK} of a build; "
        "name a new or empty folder, or one a build wrote"
    )


def _clear_leftovers(build: Path) -> list[str]:
    """Remove (or put back) what a killed build left; what was done, for the progress line."""
    done = []
    for entry in sorted(build.iterdir()):
        staging = _STAGING.fullmatch(entry.name)
        if staging is not None and entry.is_dir():
            exam = staging["exam"]
            kept = entry / exam
            if staging["kind"] == "old" and kept.is_dir() and not (build / exam).exists():
                os.replace(kept, build / exam)  # a swap cut short: the old build comes back
                done.append(f"restored {exam}/")
            shutil.rmtree(entry, ignore_errors=True)
            done.append(f"removed {entry.name}/")
        elif _TEMPORARY.fullmatch(entry.name) and entry.is_file():
            entry.unlink(missing_ok=True)
            done.append(f"removed {entry.name}")
    scratch = build / SCRATCH
    for entry in sorted(scratch.iterdir()) if scratch.is_dir() else ():
        shutil.rmtree(entry, ignore_errors=True)
        done.append(f"removed {SCRATCH}/{entry.name}/")
    return done


@contextlib.contextmanager
def claimed(build: Path, progress: Callable[[str], None]) -> Iterator[Path]:
    """Hold ``build`` for one build: checked, locked, cleared of a killed build's leftovers."""
    refuse_links(build)
    try:
        build.mkdir(parents=True, exist_ok=True)
        descriptor = os.open(build / _LOCK, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
    except OSError as error:
        raise OutputError(f"cannot write the build folder {build}: {error.strerror}") from None
    with os.fdopen(descriptor, "r+") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            progress(f"waiting for the other build of {build} to finish ...")
            fcntl.flock(lock, fcntl.LOCK_EX)
        refuse_links(build)  # again: the other build is done, nothing changes under us now
        done = _clear_leftovers(build)
        if done:
            progress(f"left by a build that was stopped: {', '.join(done)}")
        yield build
