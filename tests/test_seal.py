"""The seal on the cache: only what this user's secret sealed, under its own name, opens."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from reentry_exams.seal import Seal, secret_folder


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A user cache folder of its own (``$XDG_CACHE_HOME``), empty."""
    folder = tmp_path / "user-cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(folder))
    return folder


def test_the_first_run_creates_a_secret_only_its_user_reads(home: Path) -> None:
    seal = Seal.of_user()
    secret = home / "reentry-exams" / "secret"
    assert secret_folder() == home / "reentry-exams"
    assert stat.S_IMODE(secret.stat().st_mode) == 0o600
    assert stat.S_IMODE(secret.parent.stat().st_mode) == 0o700
    assert len(secret.read_bytes()) == 32
    assert Seal(secret.read_bytes()).opened("a", seal.sealed("a", b"body")) == b"body"
    assert [p.name for p in secret.parent.iterdir()] == ["secret"]  # no temporary left


def test_what_another_secret_sealed_or_what_was_changed_does_not_open(home: Path) -> None:
    seal, other = Seal.of_user(), Seal(b"x" * 32)
    sealed = seal.sealed("checks-1.json", b'{"status": "failed"}')
    assert seal.opened("checks-1.json", sealed) == b'{"status": "failed"}'
    assert seal.opened("checks-1.json", other.sealed("checks-1.json", b"{}")) is None
    assert seal.opened("checks-2.json", sealed) is None  # another key's entry, renamed
    assert seal.opened("checks-1.json", sealed.replace(b"failed", b"verified")) is None
    assert seal.opened("checks-1.json", b'{"status": "verified"}') is None  # no seal at all
    assert seal.opened("checks-1.json", b"") is None


def test_a_secret_others_could_read_or_write_is_not_used(home: Path) -> None:
    folder = home / "reentry-exams"
    folder.mkdir(parents=True)
    (folder / "secret").write_bytes(b"k" * 32)
    os.chmod(folder / "secret", 0o644)
    sealed = Seal.of_user().sealed("a", b"body")
    assert Seal(b"k" * 32).opened("a", sealed) is None


def test_a_secret_that_is_a_link_is_not_followed(home: Path, tmp_path: Path) -> None:
    folder = home / "reentry-exams"
    folder.mkdir(parents=True)
    planted = tmp_path / "planted"
    planted.write_bytes(b"p" * 32)
    os.chmod(planted, 0o600)
    (folder / "secret").symlink_to(planted)
    sealed = Seal.of_user().sealed("a", b"body")
    assert Seal(b"p" * 32).opened("a", sealed) is None


def test_a_secret_inside_the_project_is_not_used(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A project whose checkout holds the user cache folder (``XDG_CACHE_HOME=.cache`` in
    it): a pull request could commit the secret, so the run keeps its own."""
    project = tmp_path / "course"
    folder = project / ".cache" / "reentry-exams"
    folder.mkdir(parents=True)
    (folder / "secret").write_bytes(b"c" * 32)
    os.chmod(folder / "secret", 0o600)
    monkeypatch.setenv("XDG_CACHE_HOME", str(project / ".cache"))
    sealed = Seal.of_user(project).sealed("a", b"body")
    assert Seal(b"c" * 32).opened("a", sealed) is None
    assert Seal.of_user(project).opened("a", sealed) == b"body"  # the run's own, kept
