"""The pieces of a variant's text: corrected chains, and numbers renumbered where they are
the exam's numbers only."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.document.exam import Exam
from reentry_exams.document.location import Location
from reentry_exams.document.model import EquationBlock, EquationLine
from reentry_exams.errors import DocumentError
from reentry_exams.latex.symbols import SymbolTable
from reentry_exams.variant.corrected import corrected_line
from reentry_exams.variant.renumber import renumbered

EXAM = Exam("x", Path("x.md"), {}, SymbolTable(()), (), ())


def _line(latex: str, corrections: dict[int, str]) -> tuple[EquationBlock, EquationLine]:
    line = EquationLine(latex, Location(Path("x.md"), 7), ("a",) * latex.count("="), corrections)
    return EquationBlock("(11)", (line,), None, Location(Path("x.md"), 5)), line


def test_a_side_that_shares_its_neighbours_error_gets_the_correction_too() -> None:
    block, line = _line(
        r"y = -2 \frac{R}{R_e} \frac{1}{\ln 1 - x} = -2 \cdot 0.9408 \frac{1}{\ln 1 - x}",
        {0: r"y = -2 \frac{R}{R_e} \frac{1}{\ln\left(1 - x\right)}"},
    )
    written = corrected_line(EXAM, block, line)
    assert written == (
        r"y = -2 \frac{R}{R_e} \frac{1}{\ln\left(1 - x\right)}"
        r" = -2 \cdot 0.9408 \frac{1}{\ln\left(1 - x\right)}"
    )


def test_both_equations_corrected_make_one_chain() -> None:
    block, line = _line(
        r"y = -1.881 \frac{1}{\ln 1 - 0.64} = 1.922",
        {0: r"y = -1.881 \frac{1}{\ln(1 - 0.64)}", 1: r"-1.881 \frac{1}{\ln(1 - 0.64)} = 1.841"},
    )
    assert corrected_line(EXAM, block, line) == r"y = -1.881 \frac{1}{\ln(1 - 0.64)} = 1.841"


def test_two_corrections_that_write_their_shared_side_apart_are_refused() -> None:
    block, line = _line("a = b = c", {0: "a = d", 1: "e = c"})
    with pytest.raises(DocumentError, match=r"x.md:7: .*line 1 of \(11\): two corrections"):
        corrected_line(EXAM, block, line)


def test_a_correction_that_cannot_be_carried_over_is_refused_naming_the_line() -> None:
    # Side 3 adds "+ d" to side 2: an insertion has no text of side 2 to stand at.
    block, line = _line("y = a + c = a + c + d", {0: "y = a - c"})
    with pytest.raises(DocumentError, match="give that equation a correction too"):
        corrected_line(EXAM, block, line)


def test_labels_list_markers_addresses_and_exponents_are_not_the_exams_numbers() -> None:
    text = "1. By (15) at https://x.org/15 we get $15 V^2$ and 15 m/s, see 15.2"
    assert renumbered(text, {"15": "12", "2": "3"}) == (
        "1. By (15) at https://x.org/15 we get $12 V^2$ and 12 m/s, see 15.2"
    )


def test_in_a_binding_only_an_unchecked_reason_is_renumbered() -> None:
    text = "$a = 4737${=step[2] | unchecked the quoted 4737 | @v-2}"
    assert renumbered(text, {"4737": "4494", "2": "3"}) == (
        "$a = 4494${=step[2] | unchecked the quoted 4494 | @v-2}"
    )


def test_the_written_sign_is_kept() -> None:
    assert renumbered(r"(0.262 - -0.262rad)", {"0.262": "0.209"}) == r"(0.209 - -0.209rad)"


def test_subscripts_and_powers_of_ten_are_not_the_exams_numbers() -> None:
    text = r"V_{f,10} = 10 m/s and R_{p,10} = 4.52 \cdot 10^{3} m, at 10^\circ"
    # 4.52 \cdot 10^{3} is the number 4.52e3: its mantissa is rewritten, its power kept.
    assert renumbered(text, {"10": "9", "4.52e3": "5.02e3", "4.52": "7"}) == (
        r"V_{f,10} = 9 m/s and R_{p,10} = 5.02 \cdot 10^{3} m, at 9^\circ"
    )


def test_a_label_in_an_unchecked_reason_is_kept() -> None:
    text = "$a = 12${=unchecked as in eq. (12), with 12 | @v}"
    assert renumbered(text, {"12": "14"}) == "$a = 14${=unchecked as in eq. (12), with 14 | @v}"


def test_a_carried_change_replaces_whole_symbols_only() -> None:
    # Side 3 substitutes 5 for R; the corrected side 2 writes R_e, not R: nothing to carry.
    block, line = _line("y = R a = 5 a", {0: "y = R_e a"})
    with pytest.raises(DocumentError, match="cannot be carried over"):
        corrected_line(EXAM, block, line)
