"""What ``--output`` names is written as meant, never renamed over: issue 24, breach 5.

As root, ``verify --output /dev/null`` used to rename a regular file over the device. A
device or a FIFO is written through, a link is refused (it may be a pull request's), a
regular file is still replaced whole.
"""

from __future__ import annotations

import atexit
import json
import os
import shutil
import stat
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

from reentry_exams.cli.main import main
from reentry_exams.errors import OutputError
from reentry_exams.output.named import write_named

from ..conftest import ROOT

DOCUMENT = (
    "## a. {#1a}\n\nThe velocity law:\n\n"
    "```{equation} (1)\n:1: gliding/eom[1]\n"
    "m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"
)
#: One cache of verdicts for the runs of this module, which test where the output goes.
CACHE = Path(tempfile.mkdtemp(prefix="reentry-exams-test-cache-"))
atexit.register(shutil.rmtree, CACHE, ignore_errors=True)
_NULL = os.makedev(1, 3)


def _verify(document: Path, build: Path, output: Path | str) -> int:
    arguments = ["verify", "--root", str(ROOT), "--build-dir", str(build), "-j", "1", "--quiet"]
    arguments += ["--cache-dir", str(CACHE), "--format", "json", "--output", str(output)]
    return main([*arguments, str(document)])


def _device(path: Path) -> Path:
    """A null device of the test's own (as root; a test that breaks it breaks nothing)."""
    try:
        os.mknod(path, stat.S_IFCHR | 0o666, _NULL)
    except PermissionError:
        pytest.skip("making a device needs root")
    return path


def _is_null(path: Path) -> bool:
    info = os.lstat(path)
    return stat.S_ISCHR(info.st_mode) and info.st_rdev == _NULL


class _Reader(threading.Thread):
    """Reads a FIFO whole, as a program the output is piped to would."""

    def __init__(self, fifo: Path) -> None:
        super().__init__(daemon=True)
        self.fifo, self.data = fifo, b""

    def run(self) -> None:
        with open(self.fifo, "rb") as stream:
            self.data = stream.read()


@pytest.fixture
def document(write_doc) -> Path:  # type: ignore[no-untyped-def]
    return write_doc(DOCUMENT)  # type: ignore[no-any-return]


def test_a_device_is_written_through(document: Path, tmp_path: Path) -> None:
    null = _device(tmp_path / "null")
    assert _verify(document, tmp_path / "build", null) == 0
    assert _is_null(null), "the device was replaced"


@pytest.fixture
def dev_null() -> Iterator[Path]:
    """/dev/null, put back as it was if a test replaced it (the machine's other work
    writes there too)."""
    path = Path("/dev/null")
    assert _is_null(path)
    yield path
    if not _is_null(path):
        path.unlink()
        os.mknod(path, stat.S_IFCHR | 0o666, _NULL)
        os.chmod(path, 0o666)
        pytest.fail("/dev/null was replaced by a regular file (put back)")


def test_dev_null_stays_a_device(document: Path, tmp_path: Path, dev_null: Path) -> None:
    assert _verify(document, tmp_path / "build", dev_null) == 0
    assert _is_null(dev_null)


def test_a_fifo_is_written_through(document: Path, tmp_path: Path) -> None:
    fifo = tmp_path / "verdicts"
    os.mkfifo(fifo)
    reader = _Reader(fifo)
    reader.start()
    assert _verify(document, tmp_path / "build", fifo) == 0
    reader.join(60)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert json.loads(reader.data)  # the verdicts, whole


def test_a_link_is_refused_and_what_it_names_is_untouched(
    document: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "workflow.yml"
    target.write_text("kept\n")
    link = tmp_path / "verdicts.json"
    link.symlink_to(target)
    capsys.readouterr()
    assert _verify(document, tmp_path / "build", link) == 2
    assert capsys.readouterr().err.splitlines()[-1] == (
        f"reentry-exams: --output {link}: is a symbolic link: --output writes a file of its "
        "own (leave it out to print to stdout)"
    )
    assert link.is_symlink() and target.read_text() == "kept\n"


def test_a_link_to_a_device_is_refused(tmp_path: Path) -> None:
    link = tmp_path / "stdout"
    link.symlink_to("/dev/null")
    with pytest.raises(OutputError, match="is a symbolic link"):
        write_named(link, "text\n")
    assert link.is_symlink()


def test_a_regular_file_is_replaced_whole(tmp_path: Path) -> None:
    path = tmp_path / "verdicts.json"
    path.write_text("an older and longer text than the new one\n")
    other = tmp_path / "hard-link"
    os.link(path, other)  # the old file's other name keeps the old text: a new file came in
    write_named(path, "new\n")
    assert path.read_text() == "new\n"
    assert other.read_text() == "an older and longer text than the new one\n"
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


def test_a_new_file_is_written(tmp_path: Path) -> None:
    write_named(tmp_path / "new.json", "{}\n")
    assert (tmp_path / "new.json").read_text() == "{}\n"
