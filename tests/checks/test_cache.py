"""The content-hash cache: verdicts are reused only while nothing they depend on changed."""

from __future__ import annotations

import json
from pathlib import Path

from reentry_exams.cli import main

from ..conftest import ROOT

DOC = "```{equation} (1)\n:1: gliding/eom[0]\nm\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"


def _verify(path: Path, build: Path, *extra: str) -> int:
    return main(
        [
            "verify",
            "--quiet",
            "-j",
            "1",
            "--root",
            str(ROOT),
            "--build-dir",
            str(build),
            *extra,
            str(path),
        ]
    )


def test_a_second_run_reuses_the_verdicts_and_agrees(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    first = (build / "test-exam" / "verification.json").read_text()
    assert "from the cache" not in capsys.readouterr().err
    assert _verify(path, build) == 0
    assert "verdicts from the cache: derivations, test-exam" in capsys.readouterr().err
    assert (build / "test-exam" / "verification.json").read_text() == first


def test_an_edit_is_checked_again(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    capsys.readouterr()
    write_doc(DOC.replace("-D - mg", "-D + mg"))
    assert _verify(path, build) == 1
    err = capsys.readouterr().err
    assert "verdicts from the cache: derivations\n" in err  # the steps did not change
    data = json.loads((build / "test-exam" / "verification.json").read_text())
    assert [c["status"] for c in data["checks"] if c["kind"] == "equation"] == ["failed"]
    # A failure is not stored (it may be a time limit on a busy machine): checked again.
    assert _verify(path, build) == 1
    assert "test-exam" not in capsys.readouterr().err.split("from the cache:")[-1].split("\n")[0]


def test_a_moved_document_is_checked_again(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    moved = tmp_path / "elsewhere" / path.name
    moved.parent.mkdir()
    moved.write_bytes(path.read_bytes())
    capsys.readouterr()
    assert _verify(moved, build) == 0
    assert "test-exam" not in capsys.readouterr().err.split("from the cache:")[-1].split("\n")[0]


def test_no_cache_checks_everything(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(DOC), tmp_path / "build"
    assert _verify(path, build) == 0
    assert _verify(path, build, "--no-cache") == 0
    assert "from the cache" not in capsys.readouterr().err
