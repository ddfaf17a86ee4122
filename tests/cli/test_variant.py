"""`reentry-exams variant`: written only when it verifies, never over other work, and a
clear refusal for what cannot be varied."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pytest

from reentry_exams.cli import main
from reentry_exams.cli import variant as command

from ..conftest import ROOT

EXAM = "ae4870b-2013-04-18"


@pytest.fixture(scope="module")
def cache(warm_cache) -> Path:  # type: ignore[no-untyped-def]
    """The session's cache of the real exam, shared by this module's tests: the original is
    checked already, the variant's blocks that read no drawn input are the original's, and
    a variant one test checked is in it for the next (they use seed 5 where the seed is
    not what they test)."""
    return warm_cache()  # type: ignore[no-any-return]


def _variant(out: Path, cache: Path, *arguments: str) -> int:
    command = ["variant", "--root", str(ROOT), EXAM, "--out", str(out)]
    return main([*command, "--cache-dir", str(cache), *arguments])


def test_it_writes_the_variant_and_its_bib_and_says_what_it_drew(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    assert _variant(tmp_path, cache, "--seed", "5") == 0
    out = capsys.readouterr().out
    assert "it verifies and builds, with no erratum" in out
    assert "R_min = " in out and "(drawn from 4000..8000 km)" in out
    assert "errata of the original, corrected:" in out and "claim 1f: answered True" in out
    made = sorted(p.name for p in tmp_path.iterdir())
    assert made == [f"{EXAM}-variant-5.bib", f"{EXAM}-variant-5.md"]  # no scratch left
    first = (tmp_path / f"{EXAM}-variant-5.md").read_bytes()
    assert _variant(tmp_path, cache, "--seed", "5") == 0  # the same bytes again: nothing to refuse
    assert (tmp_path / f"{EXAM}-variant-5.md").read_bytes() == first


def test_a_file_of_that_name_that_differs_is_kept_unless_forced(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    mine = tmp_path / f"{EXAM}-variant-5.md"
    mine.write_text("my own edits\n", encoding="utf-8")
    assert _variant(tmp_path, cache, "--seed", "5") == 2
    assert "exists and differs" in capsys.readouterr().err
    assert mine.read_text(encoding="utf-8") == "my own edits\n"
    assert _variant(tmp_path, cache, "--seed", "5", "--force") == 0
    assert mine.read_text(encoding="utf-8") != "my own edits\n"


def test_a_variant_that_would_not_verify_is_not_written(
    cache: Path, tmp_path: Path, capsys, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    real = command.make_variant

    def broken(*arguments):  # type: ignore[no-untyped-def]
        made = real(*arguments)
        return dataclasses.replace(made, text=made.text.replace("Minimum range", "Min 12.5 range"))

    monkeypatch.setattr(command, "make_variant", broken)
    assert _variant(tmp_path, cache, "--seed", "1") == 1
    err = capsys.readouterr().err
    assert "does not verify, so it was not written" in err and "12.5" in err
    assert list(tmp_path.iterdir()) == []


def test_a_negative_seed_is_refused(cache: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert _variant(tmp_path, cache, "--seed", "-1") == 2
    assert "a seed is a whole number, 0 or more" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_a_seed_that_is_no_number_is_a_usage_error(cache: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exited:
        _variant(tmp_path, cache, "--seed", "x")
    assert exited.value.code == 2 and "invalid int value: 'x'" in capsys.readouterr().err


def test_a_document_without_ranges_says_how_to_add_one(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc("Some prose.\n")
    command = ["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(tmp_path)]
    code = main([*command, "--cache-dir", str(tmp_path / "cache")])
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
    command = ["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(out)]
    code = main([*command, "--cache-dir", str(tmp_path / "cache")])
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
    command = ["variant", "--root", str(ROOT), str(path), "--seed", "0", "--out", str(out)]
    code = main([*command, "--cache-dir", str(tmp_path / "cache")])
    err = capsys.readouterr().err
    assert code == 2 and said in err and f"{path}:" in err and not out.exists()
    build = tmp_path / "build"
    assert (
        main(["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build), str(path)]) == 0
    )


def _copy(tmp_path: Path, old: str = "", new: str = "") -> Path:
    """The real exam in a folder of its own, ``old`` replaced by ``new``."""
    folder = tmp_path / "doc"
    folder.mkdir()
    text = (ROOT / "solutions" / f"{EXAM}.md").read_text(encoding="utf-8")
    if old:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    (folder / f"{EXAM}.md").write_text(text, encoding="utf-8")
    shutil.copyfile(ROOT / "solutions" / f"{EXAM}.bib", folder / f"{EXAM}.bib")
    return folder / f"{EXAM}.md"


def _run(document: Path, out: Path, cache: Path, *arguments: str) -> int:
    command = ["variant", "--root", str(ROOT), str(document), "--out", str(out)]
    return main([*command, "--cache-dir", str(cache), *arguments])


def test_an_original_that_does_not_verify_is_refused(cache: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    document = _copy(tmp_path, "= 6157m/s\n", "= 6150m/s\n")  # (30), and its directive below
    text = document.read_text(encoding="utf-8").replace(
        "```{number} 6157m/s", "```{number} 6150m/s"
    )
    document.write_text(text, encoding="utf-8")
    assert _run(document, tmp_path / "out", cache, "--seed", "1") == 1
    err = capsys.readouterr().err
    assert "the original does not verify" in err and "fix the original first" in err
    assert not (tmp_path / "out").exists()


def test_a_literal_that_is_a_drawn_inputs_value_is_refused(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    document = _copy(tmp_path, ":with: gamma=gamma_F\n", ":with: gamma=15 deg\n")
    assert _run(document, tmp_path / "out", cache, "--seed", "1") == 2
    err = capsys.readouterr().err
    assert "gamma=15 deg is the value of gamma_F, which the variant changes" in err
    assert f"{document}:" in err


def test_a_draw_whose_figures_cannot_be_computed_is_drawn_again(
    cache: Path, tmp_path: Path, capsys, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    real, calls = command._checked, []

    def first_cannot(root, bibliography, variant, out, cache, budget):  # type: ignore[no-untyped-def]
        calls.append(variant.attempt)
        if len(calls) == 1:
            return [], ["figure dynamics-skip: the flight never reached exit"]
        return real(root, bibliography, variant, out, cache, budget)

    monkeypatch.setattr(command, "_checked", first_cannot)
    assert _variant(tmp_path, cache, "--seed", "2") == 0
    assert "redrawn: figure dynamics-skip: the flight never reached exit" in capsys.readouterr().err
    assert calls[1] > calls[0]  # a later draw, not the same one again


def test_what_stands_in_the_way_of_the_variant_is_not_replaced(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    (tmp_path / f"{EXAM}-variant-3.md").mkdir()
    assert _variant(tmp_path, cache, "--seed", "3") == 2
    assert "is in the way: not a regular file" in capsys.readouterr().err
    bib = tmp_path / "other" / f"{EXAM}-variant-3.bib"
    bib.parent.mkdir()
    bib.write_text("% mine\n", encoding="utf-8")
    assert _variant(bib.parent, cache, "--seed", "3") == 2
    assert "exists and differs" in capsys.readouterr().err
    assert bib.read_text(encoding="utf-8") == "% mine\n"


def test_a_seed_too_long_for_an_exam_id_is_refused(cache: Path, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert _variant(tmp_path, cache, "--seed", "9" * 80) == 2
    assert "too long for the exam id" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_a_value_written_where_no_bookkeeping_reaches_is_named(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    # The nomenclature's meanings are words, not quoted numbers: the one place left where
    # a number stands that the bookkeeping does not read (a heading's is read since).
    document = _copy(tmp_path, "R | R | m | - | range\n", "R | R | m | - | range, 6000 km in 2d\n")
    assert _run(document, tmp_path / "out", cache, "--seed", "5") == 0
    out = capsys.readouterr().out
    assert "numbers left as written (look at them):" in out
    assert "6000 is left as written; the variant writes 6000 as" in out


def test_an_indented_claim_without_a_reason_and_a_parenthesised_value(
    cache: Path, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    """What the reader accepts, the variant writes: a fence indented by two spaces, a claim
    whose erratum is its last line (no reason), and (0.8) in prose, which the bookkeeping
    reads as a label and the variant names instead of guessing."""
    claim = (
        "```{claim} 1f\n:answer: False\n"
        ":test: atmosphere.assumes_constant_temperature_and_gravity\n"
        ":statement: the exponential atmosphere rests on a constant temperature and a "
        "constant gravity\n"
        ":erratum: The exponential atmosphere assumes constant gravity as well ($H = RT/g$), "
        "not only constant temperature.\n(it only assumes constant temperature)\n```\n"
    )
    # The blank line after the fence keeps the lines below where they were: their checks
    # are the cache's.
    indented = "".join(f"  {line}\n" for line in claim.splitlines()[:-2]) + "  ```\n\n"
    document = _copy(tmp_path, claim, indented)
    text = document.read_text(encoding="utf-8").replace(
        "Now since $V_E", "With (0.8) squared, and since $V_E"
    )
    document.write_text(text, encoding="utf-8")
    assert _run(document, tmp_path / "out", cache, "--seed", "5") == 0
    out = capsys.readouterr().out
    written = (tmp_path / "out" / f"{EXAM}-variant-5.md").read_text(encoding="utf-8")
    assert "  :answer: True\n" in written and ":erratum:" not in written
    assert "(0.8) is left as written, as a label would be" in out
