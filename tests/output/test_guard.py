"""The build folder: no link out of it, one build at a time, a killed build's leftovers gone."""

from __future__ import annotations

import fcntl
import threading
import time
from pathlib import Path

import pytest

from reentry_exams.errors import OutputError
from reentry_exams.output.guard import claimed, refuse_links


def test_a_linked_build_folder_is_refused(tmp_path: Path) -> None:
    elsewhere = tmp_path / "home"
    elsewhere.mkdir()
    (tmp_path / "build").symlink_to(elsewhere)
    with pytest.raises(OutputError, match="symbolic link"):
        refuse_links(tmp_path / "build")


@pytest.mark.parametrize("entry", ["exam", ".cache", ".scratch", "index.html"])
def test_a_link_in_the_build_folder_is_refused(tmp_path: Path, entry: str) -> None:
    build = tmp_path / "build"
    build.mkdir()
    (build / entry).symlink_to(tmp_path)
    with pytest.raises(OutputError, match=f"{entry} is a symbolic link"), claimed(build, print):
        pass


def test_a_killed_builds_leftovers_are_removed(tmp_path: Path) -> None:
    build = tmp_path / "build"
    (build / "exam").mkdir(parents=True)
    (build / ".exam-new-abc123" / "figures").mkdir(parents=True)
    (build / ".index.html-x1y2").write_text("half")
    (build / ".scratch" / "tex-q9").mkdir(parents=True)
    (build / ".cache").mkdir()
    said: list[str] = []
    with claimed(build, said.append):
        pass
    assert sorted(p.name for p in build.iterdir()) == [".cache", ".lock", ".scratch", "exam"]
    assert not list((build / ".scratch").iterdir())
    assert said and "removed .exam-new-abc123/" in said[0]


def test_a_swap_cut_short_gets_the_old_build_back(tmp_path: Path) -> None:
    # Killed between moving the old folder aside and moving the new one in.
    build = tmp_path / "build"
    (build / ".exam-old-abc123" / "exam").mkdir(parents=True)
    (build / ".exam-old-abc123" / "exam" / "index.html").write_text("the last good build")
    with claimed(build, lambda message: None):
        pass
    assert (build / "exam" / "index.html").read_text() == "the last good build"
    assert not (build / ".exam-old-abc123").exists()


def test_a_second_build_waits_for_the_first(tmp_path: Path) -> None:
    build = tmp_path / "build"
    build.mkdir()
    said: list[str] = []
    inside = threading.Event()
    with open(build / ".lock", "a") as other:  # another build holds the folder
        fcntl.flock(other, fcntl.LOCK_EX)

        def second() -> None:
            with claimed(build, said.append):
                inside.set()

        thread = threading.Thread(target=second)
        thread.start()
        time.sleep(0.3)
        assert not inside.is_set()
        assert said and said[0].startswith("waiting for the other build")
        fcntl.flock(other, fcntl.LOCK_UN)
    thread.join(10)
    assert inside.is_set()
