"""The seal on what a run keeps for the next: an HMAC keyed by a secret of this user's.

A cache is an optimisation, never an input. A pull request can commit any file into the
checkout, ``build/.cache/`` included, and can compute every cache key, since a key hashes
only what it reads too (the engine, ``derivations/``, the document). So every cache entry
and every record of a run is written sealed: the HMAC-SHA256 of its file name and its
bytes, keyed by 32 random bytes kept in ``$XDG_CACHE_HOME/reentry-exams/secret``
(``~/.cache/reentry-exams/secret`` without it), which the first run creates, readable by
its owner alone. A file whose seal is not this secret's is not read, wherever it lies.

Where no secret can be kept (no home folder, one inside the project, a secret file another
user could read or write), the process makes one of its own: its cache then serves that
run alone, and no file an earlier run left is read.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import hmac
import os
import secrets
import stat
import tempfile
from pathlib import Path

__all__ = ("Seal", "secret_folder")

_SIZE = 32
_NAME = "secret"


def secret_folder() -> Path | None:
    """Where this user's secret is kept (None when there is no home folder to keep it in)."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    try:
        folder = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
    except RuntimeError:  # no $HOME, and no entry in the password database
        return None
    return folder.absolute() / "reentry-exams"


class Seal:
    """Seals and opens files with one secret."""

    def __init__(self, secret: bytes) -> None:
        self._secret = secret

    @classmethod
    def of_user(cls, project: Path | None = None) -> Seal:
        """The seal of this user's secret, created if there is none; a secret of this
        process alone when it cannot be kept outside ``project``."""
        folder = secret_folder()
        if folder is None:
            return cls(_own())
        if project is not None and folder.resolve().is_relative_to(project.resolve()):
            return cls(_own())  # a pull request could write it
        return cls(_kept(folder))

    def _mac(self, name: str, body: bytes) -> bytes:
        mac = hmac.new(self._secret, name.encode() + b"\0", hashlib.sha256)
        mac.update(body)
        return mac.hexdigest().encode()

    def sealed(self, name: str, body: bytes) -> bytes:
        """``body`` as the file ``name`` holds it: its seal, a newline, then ``body``."""
        return self._mac(name, body) + b"\n" + body

    def opened(self, name: str, data: bytes) -> bytes | None:
        """The body of the file ``name`` that holds ``data``; None unless this secret sealed
        it under that name."""
        mac, newline, body = data.partition(b"\n")
        if not newline or not hmac.compare_digest(mac, self._mac(name, body)):
            return None
        return body


@functools.cache
def _own() -> bytes:
    """This process's own secret: what it seals, no other process opens."""
    return secrets.token_bytes(_SIZE)


@functools.cache
def _kept(folder: Path) -> bytes:
    """The secret in ``folder``, created whole if there is none (two runs starting at once
    both read the one that was linked first); this process's own if it cannot be trusted."""
    path = folder / _NAME
    try:
        return _read(path)
    except FileNotFoundError:
        pass
    except OSError:
        return _own()
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        descriptor, temporary = tempfile.mkstemp(prefix=f".{_NAME}-", dir=folder)  # 0600
        try:
            with os.fdopen(descriptor, "wb") as stream:
                stream.write(secrets.token_bytes(_SIZE))
            with contextlib.suppress(FileExistsError):  # another run's secret stays
                os.link(temporary, path)
        finally:
            os.unlink(temporary)
        return _read(path)
    except OSError:
        return _own()


def _read(path: Path) -> bytes:
    """The secret at ``path``: a regular file of this user's that no one else may read or
    write, not a link (OSError otherwise)."""
    descriptor = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
    with os.fdopen(descriptor, "rb") as stream:
        status = os.fstat(stream.fileno())
        if not stat.S_ISREG(status.st_mode) or status.st_mode & 0o077:
            raise PermissionError(f"{path}: not a private regular file")
        if hasattr(os, "geteuid") and status.st_uid != os.geteuid():
            raise PermissionError(f"{path}: another user's")
        secret = stream.read(_SIZE + 1)
    if len(secret) != _SIZE:
        raise PermissionError(f"{path}: not a secret of {_SIZE} bytes")
    return secret
