"""The project's folders are the checkout's own: nothing is read through a link out of it.

A pull request may commit a link as well as a file. ``solutions -> /home/teacher/keys``,
or a folder ``solutions/old -> /etc``, would have a run read documents from anywhere the
job can read; a link in ``derivations/`` would import code from elsewhere, one in
``templates/`` would put another file into the page. So ``solutions/`` and every folder
in it must be folders, not links (a document that is a link is refused by the reader, as
its own file: :mod:`..document.source`), and ``derivations/`` and ``templates/``, every file
of which is read, hold no link at all. A document named inside the project is read only
through folders of the project.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Iterable
from pathlib import Path

from ..errors import ProjectError

__all__ = ("READ", "named_documents", "refuse_links_out")

READ = ("solutions", "derivations", "templates")
"""The project's folders a run reads."""
_EVERY_FILE = ("derivations", "templates")
"""Those of them every file of which is read: no file there may be a link either."""


def refuse_links_out(root: Path, documents: Iterable[Path] = ()) -> None:
    """Raise :class:`ProjectError` if a folder ``root`` reads, or a folder a named
    document lies in below ``root``, is a symbolic link (or, in derivations/ and
    templates/, any file)."""
    for name in READ:
        folder = root / name
        if folder.is_symlink():
            raise _linked(folder, name)
        if folder.is_dir():
            _walk(folder, name, files=name in _EVERY_FILE)
    for document in documents:
        path = document.absolute()
        for folder in path.parents:
            if folder == root or not folder.is_relative_to(root):
                break
            if folder.is_symlink():
                raise _linked(folder, folder.relative_to(root).parts[0])


def named_documents(args: argparse.Namespace) -> list[Path]:
    """The documents a command's arguments name: its documents, or the file its EXAM is."""
    exam = getattr(args, "exam", None)
    return [
        *getattr(args, "documents", ()),
        *([Path(exam)] if exam and exam.endswith(".md") else []),
    ]


def _walk(top: Path, name: str, files: bool) -> None:
    """Every entry under ``top``, without following a link: a link to a folder is
    refused, and with ``files`` any link."""
    folders = [top]
    while folders:
        folder = folders.pop()
        try:
            with os.scandir(folder) as scan:
                entries = list(scan)
        except OSError as error:
            raise ProjectError(f"{folder}: cannot read it: {error.strerror}") from None
        for entry in entries:
            if entry.is_symlink():
                if files or os.path.isdir(entry.path):
                    raise _linked(Path(entry.path), name)
            elif entry.is_dir(follow_symlinks=False):
                folders.append(Path(entry.path))


def _linked(path: Path, name: str) -> ProjectError:
    return ProjectError(
        f"{path} is a symbolic link: {name}/ is read from the project's own folders and "
        "files, never through a link"
    )
