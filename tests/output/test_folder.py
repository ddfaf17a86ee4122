"""Writing a build: whole or not at all."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from reentry_exams.atomic import write_file
from reentry_exams.output import folder
from reentry_exams.output.folder import write_build


def test_a_build_replaces_the_old_one_whole(tmp_path: Path) -> None:
    write_build(tmp_path, "exam", {"a.txt": "old", "gone.txt": "x"})
    write_build(tmp_path, "exam", {"a.txt": "new", "figures/f.svg": b"<svg/>"})
    assert sorted(
        p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.is_file()
    ) == ["exam/a.txt", "exam/figures/f.svg"]


def test_a_failure_while_writing_keeps_the_old_build(tmp_path: Path) -> None:
    write_build(tmp_path, "exam", {"a.txt": "old"})

    def fail(folder: Path) -> None:
        raise RuntimeError("TeX crashed")

    with pytest.raises(RuntimeError):
        write_build(tmp_path, "exam", {"a.txt": "new"}, finish=fail)
    assert (tmp_path / "exam" / "a.txt").read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["exam"]  # no staging left behind


def test_a_failed_swap_puts_the_old_build_back(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    write_build(tmp_path, "exam", {"a.txt": "old"})
    calls = []

    def replace(source: Path, target: Path) -> None:
        calls.append(target)
        if len(calls) == 2:  # the new folder into place
            raise OSError("disk full")
        os.rename(source, target)

    monkeypatch.setattr(folder, "_exchange", lambda new, target: False)  # no renameat2
    monkeypatch.setattr(folder.os, "replace", replace)
    with pytest.raises(OSError):
        write_build(tmp_path, "exam", {"a.txt": "new"})
    assert (tmp_path / "exam" / "a.txt").read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["exam"]


def test_nothing_is_written_outside_the_exam_folder(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="outside"):
        write_build(tmp_path / "build", "exam", {"../escape.txt": "x"})
    assert not (tmp_path / "build" / "escape.txt").exists()


def test_write_file_leaves_no_temporary_file(tmp_path: Path) -> None:
    write_file(tmp_path / "v.json", "{}")
    write_file(tmp_path / "v.json", "[]")
    assert [p.name for p in tmp_path.iterdir()] == ["v.json"]
    assert (tmp_path / "v.json").read_text() == "[]"


def test_the_swap_is_one_exchange_where_the_kernel_has_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    write_build(tmp_path, "exam", {"a.txt": "old"})
    exchanged = []
    real = folder._exchange

    def exchange(new: Path, target: Path) -> bool:
        done = real(new, target)
        exchanged.append(done)
        return done

    monkeypatch.setattr(folder, "_exchange", exchange)
    # No moment without the folder: os.replace of the old folder aside is never called.
    monkeypatch.setattr(folder.os, "replace", lambda *a: pytest.fail("moved the old folder aside"))
    write_build(tmp_path, "exam", {"a.txt": "new"})
    assert exchanged == [True]
    assert (tmp_path / "exam" / "a.txt").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["exam"]
