"""What ``serve`` answers: the build folder's own files, to this machine's pages only.

The build folder may hold what a pull request committed, so nothing is served through a
link: each part of a request's path is opened inside the build folder with ``O_NOFOLLOW``,
and only a regular file is sent. A page of another site can make the browser ask
127.0.0.1 under that site's name (DNS rebinding): a request whose ``Host`` is not this
machine's is refused before anything is read.
"""

from __future__ import annotations

import email.utils
import http
import http.server
import os
import re
import stat
import urllib.parse
from collections.abc import Sequence
from pathlib import Path
from typing import BinaryIO

__all__ = ("LocalSite", "is_local", "open_inside")

_HOST = re.compile(r"(?:127\.0\.0\.1|localhost|\[::1\])(?::[0-9]{1,5})?", re.IGNORECASE)
_FOLDER = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC
_OPEN = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC
_INDEX = "index.html"


def is_local(host: str | None) -> bool:
    """Whether a ``Host`` header names this machine: 127.0.0.1, localhost or [::1], with
    a port or without."""
    return host is not None and _HOST.fullmatch(host.strip()) is not None


def open_inside(folder: Path, parts: Sequence[str]) -> tuple[int, os.stat_result] | None:
    """A descriptor of ``folder/part/...`` and its status, or None: every part is opened
    inside the one before it, no link is followed (not even ``folder`` itself), and what
    is opened is a regular file or a folder."""
    try:
        current = os.open(folder, _FOLDER)
    except OSError:
        return None
    try:
        for part in parts:
            # Looked at before it is opened: a device or a FIFO is not even opened.
            kind = os.stat(part, dir_fd=current, follow_symlinks=False).st_mode
            if not (stat.S_ISREG(kind) or stat.S_ISDIR(kind)):
                raise FileNotFoundError(part)
            opened = os.open(part, _OPEN, dir_fd=current)
            os.close(current)
            current = opened
        info = os.fstat(current)
    except (OSError, ValueError):  # ValueError: a NUL in the name
        os.close(current)
        return None
    if not (stat.S_ISREG(info.st_mode) or stat.S_ISDIR(info.st_mode)):
        os.close(current)
        return None
    return current, info


def _parts(target: str) -> list[str] | None:
    """The names a request's path is made of, or None for one that names nothing served:
    ``..``, or a hidden name (the lock, the caches, a build's scratch and staging)."""
    path = urllib.parse.unquote(urllib.parse.urlsplit(target).path, errors="strict")
    parts = [p for p in path.split("/") if p not in ("", ".")]
    if any(p.startswith(".") for p in parts):
        return None
    return parts


class LocalSite(http.server.SimpleHTTPRequestHandler):
    """GET and HEAD of the build folder (``directory``), for this machine's pages only."""

    def send_head(self) -> BinaryIO | None:
        if not is_local(self.headers.get("Host")):
            self.send_error(
                http.HTTPStatus.MISDIRECTED_REQUEST, "this preview answers only localhost"
            )
            return None
        try:
            parts = _parts(self.path)
        except UnicodeDecodeError:
            parts = None
        folder = Path(self.directory)
        opened = None if parts is None else open_inside(folder, parts)
        name = parts[-1] if parts else _INDEX
        if parts is not None and opened is not None and stat.S_ISDIR(opened[1].st_mode):
            os.close(opened[0])
            if not urllib.parse.urlsplit(self.path).path.endswith("/"):
                self._moved()
                return None
            opened, name = open_inside(folder, [*parts, _INDEX]), _INDEX
        if opened is not None and not stat.S_ISREG(opened[1].st_mode):
            os.close(opened[0])
            opened = None
        if opened is None:
            self.send_error(http.HTTPStatus.NOT_FOUND, "File not found")
            return None
        descriptor, info = opened
        self.send_response(http.HTTPStatus.OK)
        self.send_header("Content-type", self.guess_type(name))
        self.send_header("Content-Length", str(info.st_size))
        self.send_header("Last-Modified", email.utils.formatdate(info.st_mtime, usegmt=True))
        self.end_headers()
        return os.fdopen(descriptor, "rb")

    def _moved(self) -> None:
        """A folder asked for without its slash: where its page is, so its links resolve."""
        split = urllib.parse.urlsplit(self.path)
        self.send_response(http.HTTPStatus.MOVED_PERMANENTLY)
        self.send_header("Location", urllib.parse.urlunsplit(split._replace(path=split.path + "/")))
        self.send_header("Content-Length", "0")
        self.end_headers()

    def log_message(self, format: str, *args: object) -> None:
        """Requests are not news; rebuilds are."""
