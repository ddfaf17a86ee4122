"""`reentry-exams variant`: written only when it verifies, never over other work, and a
clear refusal for what cannot be varied."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from reentry_exams.cli import main
from reentry_exams.cli import variant as command

from ..conftest import ROOT

EXAM = "ae4870b-2013-04-18"


def _variant(out: Path, *arguments: str) -> int:
    return main(["variant", "--root", str(ROOT), EXAM, "--out", str(out), *arguments])


def test_it_writes_the_variant_and_its_bib_and_says_what_it_drew(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert _variant(tmp_path, "--seed", "5") == 0
    out = capsys.readouterr().out
    assert "it verifies, with no erratum" in out
    assert "R_min = " in out and "(drawn from 4000..8000 km)" in out
    assert "errata of the original, corrected:" in out and "claim 1f: answered True" in out
    made = sorted(p.name for p in tmp_path.iterdir())
    assert made == [f"{EXAM}-variant-5.bib", f"{EXAM}-variant-5.md"]  # no scratch left
    first = (tmp_path / f"{EXAM}-variant-5.md").read_bytes()
    assert _variant(tmp_path, "--seed", "5") == 0  # the same bytes again: nothing to refuse
    assert (tmp_path / f"{EXAM}-variant-5.md").read_bytes() == first


def test_a_file_of_that_name_that_differs_is_kept_unless_forced(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    mine = tmp_path / f"{EXAM}-variant-6.md"
    mine.write_text("my own edits\n", encoding="utf-8")
    assert _variant(tmp_path, "--seed", "6") == 2
    assert "exists and differs" in capsys.readouterr().err
    assert mine.read_text(encoding="utf-8") == "my own edits\n"
    assert _variant(tmp_path, "--seed", "6", "--force") == 0
    assert mine.read_text(encoding="utf-8") != "my own edits\n"


def test_a_variant_that_would_not_verify_is_not_written(
    tmp_path: Path, capsys, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    real = command.make_variant

    def broken(*arguments):  # type: ignore[no-untyped-def]
        made = real(*arguments)
        return dataclasses.replace(made, text=made.text.replace("Minimum range", "Min 12.5 range"))

    monkeypatch.setattr(command, "make_variant", broken)
    assert _variant(tmp_path, "--seed", "1") == 1
    err = capsys.readouterr().err
    assert "does not verify, so it was not written" in err and "12.5" in err
    assert list(tmp_path.iterdir()) == []


def test_a_negative_seed_is_refused(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert _variant(tmp_path, "--seed", "-1") == 2
    assert "a seed is a whole number, 0 or more" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_a_seed_that_is_no_number_is_a_usage_error(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exited:
        _variant(tmp_path, "--seed", "x")
    assert exited.value.code == 2 and "invalid int value: 'x'" in capsys.readouterr().err


def test_a_document_without_ranges_says_how_to_add_one(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc("Some prose.\n")
    code = main(["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(tmp_path)])
    assert code == 2
    err = capsys.readouterr().err
    assert "no input has a range" in err and ":range-R_min: 4000..8000 km" in err


def test_a_one_digit_input_written_twice_in_its_block_is_refused_at_its_line(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(
        "```{inputs}\n:range-V_1: 8..9.9 m/s\nV_1 | 8 m/s | exact | exam data\n```\n\n"
        "At 8 m/s, for 8 vehicles.\n\n```{number} 8 m/s\n:id: v-1\n:input: V_1\n```\n"
    )
    out = tmp_path / "out"
    code = main(["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(out)])
    assert code == 2
    err = capsys.readouterr().err
    assert f"{path}:" in err and "8 (v-1) is written 2 times here" in err
    assert "Traceback" not in err and not out.exists()


def test_an_unknown_exam_lists_the_known_ones(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["variant", "--root", str(ROOT), "nope", "--seed", "1"]) == 2
    assert f"(known: {EXAM})" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("inputs", "said"),
    [
        (
            ":range-gamma_E: -20..-5 deg\n:range-gamma_F: follows -gamma_E\n"
            "gamma_F | 14 deg | exact | the exit angle\n",
            "gamma_F is 14 deg, not -gamma_E (-(-15 deg)), which its range says it follows",
        ),
        (
            ":range-gamma_E: -20..-5 deg\n:range-gamma_2: -20..-5 deg\n"
            "gamma_2 | -15 deg | exact | another angle\n",
            "gamma_E_rad rounds the value of both gamma_E and gamma_2",
        ),
    ],
)
def test_values_a_variant_cannot_follow_are_refused_at_their_row(
    write_doc, tmp_path: Path, capsys, inputs: str, said: str
) -> None:  # type: ignore[no-untyped-def]
    """These are the variant's to refuse: verify and build of the same document are as
    they were (a range changes nothing they find)."""
    path = write_doc(f"```{{inputs}}\n{inputs}```\n\nSome prose.\n")
    out = tmp_path / "out"
    code = main(["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and said in err and f"{path}:" in err and not out.exists()
    build = tmp_path / "build"
    assert (
        main(["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build), str(path)]) == 0
    )
