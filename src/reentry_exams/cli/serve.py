"""``reentry-exams serve``: build, serve build/ on localhost, rebuild on every change.

A rebuild re-imports ``derivations/`` so edits to a derivation count. When an
edit breaks a document the error is printed and the last good build stays
served (a failed build writes nothing). The server runs in a process of its own that
dies with the preview, and answers only this machine (:mod:`.local_site`).
"""

from __future__ import annotations

import argparse
import functools
import http.server
import multiprocessing
import os
import signal
import sys
import threading
from collections.abc import Sequence
from pathlib import Path

import watchfiles

from ..checks.pool import die_with_parent
from ..errors import DocumentError, ProjectError
from ..output.guard import refuse_foreign
from .commands import run_build
from .local_site import LocalSite
from .project_folders import refuse_links_out

__all__ = ("Preview", "serve")

WATCHED = ("solutions", "derivations", "templates")
_LAST_PORT = 65535


class Preview:
    """The site of one project: its server and its rebuilds."""

    def __init__(self, args: argparse.Namespace, root: Path, documents: Sequence[Path]) -> None:
        self.args, self.root, self.documents = args, root, list(documents)
        self.build_dir: Path = args.build_dir or root / "build"

    def rebuild(self) -> int | None:
        """Build once; the exit status, or None when a document is malformed."""
        for name in [n for n in sys.modules if n == "derivations" or n.startswith("derivations.")]:
            del sys.modules[name]
        documents = self.documents or sorted((self.root / "solutions").glob("*.md"))
        try:
            refuse_links_out(self.root, self.documents)  # a link may have come since
            return run_build(self.args, self.root, documents)
        except (DocumentError, ProjectError, FileNotFoundError) as error:
            message = str(error)
        except Exception as error:  # noqa: BLE001 - a half-edited derivation may raise anything
            message = f"{type(error).__name__} while building: {error}"
        print(f"reentry-exams: {message}", file=sys.stderr)
        print("reentry-exams: still serving the last good build", file=sys.stderr, flush=True)
        return None

    def server(self, port: int) -> http.server.ThreadingHTTPServer:
        self.build_dir.mkdir(parents=True, exist_ok=True)
        handler = functools.partial(LocalSite, directory=str(self.build_dir.absolute()))
        return http.server.ThreadingHTTPServer(("127.0.0.1", port), handler)

    def watch(self, stop: threading.Event | None = None) -> None:
        """Rebuild after every change, until ``stop`` is set or Ctrl-C (KeyboardInterrupt,
        which :func:`..main` says in one line)."""
        # The project's folders, and the folder of each document named outside them.
        folders = {self.root / name for name in WATCHED if (self.root / name).is_dir()}
        folders |= {d.absolute().parent for d in self.documents}
        paths = [
            f for f in sorted(folders) if not any(f.is_relative_to(o) and f != o for o in folders)
        ]
        for changes in watchfiles.watch(
            *paths, stop_event=stop, raise_interrupt=True, watch_filter=_Changes(self.build_dir)
        ):
            changed = sorted({_shown(Path(p), self.root) for _, p in changes})
            print(f"changed: {', '.join(changed)}; rebuilding ...", file=sys.stderr, flush=True)
            self.rebuild()


class _Changes(watchfiles.DefaultFilter):
    """The default filter, and nothing in the build folder (a document's folder may hold it)."""

    def __init__(self, build_dir: Path) -> None:
        super().__init__()
        self.build_dir = build_dir.absolute()

    def __call__(self, change: watchfiles.Change, path: str) -> bool:
        return bool(super().__call__(change, path)) and not Path(path).is_relative_to(
            self.build_dir
        )


def _served(httpd: http.server.ThreadingHTTPServer, parent: int) -> None:
    """The server's process: it dies with the preview, even one killed outright, and
    leaves Ctrl-C (sent to the whole process group) to the preview, which stops it, and so
    prints no traceback of its own."""
    die_with_parent()
    if os.getppid() != parent:  # the preview died before the kernel was asked to tell
        os._exit(0)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    httpd.serve_forever()


def _stop(signum: int, frame: object) -> None:
    raise SystemExit(0)


def _shown(path: Path, root: Path) -> str:
    return path.relative_to(root).as_posix() if path.is_relative_to(root) else str(path)


def serve(args: argparse.Namespace, root: Path, documents: Sequence[Path]) -> int:
    # Derivations are re-imported on every rebuild; a .pyc written in the same second as
    # an edit of the same size would be taken for current.
    sys.dont_write_bytecode = True
    if not 0 <= args.port <= _LAST_PORT:
        print(
            f"reentry-exams: --port {args.port} is not a port: 0 to {_LAST_PORT} (0: any free one)",
            file=sys.stderr,
        )
        return 2
    preview = Preview(args, root, documents)
    refuse_foreign(preview.build_dir, root)  # an OutputError, said by main
    try:
        httpd = preview.server(args.port)
    except OSError as error:
        print(
            f"reentry-exams: cannot serve on 127.0.0.1:{args.port}: {error.strerror} "
            "(choose another with --port)",
            file=sys.stderr,
        )
        return 2
    preview.rebuild()
    # The server runs in a process of its own: rebuilds fork workers, and forking a
    # process with a server thread could copy a lock that thread holds.
    server = multiprocessing.get_context("fork").Process(
        target=_served, args=(httpd, os.getpid()), daemon=True
    )
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:  # Ctrl-C is the preview's to answer; the server is stopped by it
        server.start()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
    # A terminated preview (a benchmark, an editor's task runner) stops its server too: the
    # default SIGTERM would leave the forked server running, holding the port.
    signal.signal(signal.SIGTERM, _stop)
    print(f"serving http://127.0.0.1:{httpd.server_address[1]}/ (Ctrl-C stops)", flush=True)
    try:
        preview.watch()
    finally:
        server.terminate()
        server.join(5)
    return 0
