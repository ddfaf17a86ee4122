"""What differs between a line as written and its correction: the changes, and the marks."""

from __future__ import annotations

import pytest

from reentry_exams.errors import MathMLError
from reentry_exams.latex.difference import changes, marked, shown
from reentry_exams.latex.mathml import marked_tex, to_mathml


@pytest.mark.parametrize(
    ("written", "corrected", "said"),
    [
        (r"0 = L - mg(1 - \frac{V^2}{V_e^2})", r"0 = L - mg(1 - \frac{V^2}{V_c^2})", "V_e → V_c"),
        (
            r"k = \frac{1}{\ln 1 - x}",
            r"k = \frac{1}{\ln\left(1 - x\right)}",
            r"+ \left(; + \right)",
        ),
        (r"a = \rho b", "a = b", r"- \rho"),
    ],
)
def test_the_changes_are_whole_symbols(written: str, corrected: str, said: str) -> None:
    assert shown(changes(written, corrected)) == said


def test_the_marks_are_the_changed_symbols_and_the_pieces_still_the_formula() -> None:
    written, corrected = marked(r"\frac{-L}{\rho qmV} = 1", r"\frac{-L}{\rho gmV} = 1")
    assert [p for p, on in written if on] == ["q"]
    assert [p for p, on in corrected if on] == ["g"]
    # A command before a marked letter keeps its space: \rho q, not the unknown \rhoq.
    assert "".join(p for p, _ in written) == r"\frac{-L}{\rho qmV}=1"


def test_sized_delimiters_lose_left_and_right_so_a_mark_never_splits_a_pair() -> None:
    _, corrected = marked(r"k = \ln 1 - x", r"k = \ln\left(1 - x\right)")
    assert [p for p, on in corrected if on] == ["(", ")"]
    tex = marked_tex(corrected, "corrected")
    assert tex == r"k=\ln{\color{teal}(}1-x{\color{teal})}"
    assert 'mathcolor="teal"' in to_mathml(tex, marked=True)


def test_report_tex_boxes_what_was_written_and_underlines_what_corrects_it() -> None:
    # The PDF has no stylesheet to box a change: the rule is in the TeX, beside the colour.
    written, corrected = marked(r"\frac{-L}{\rho q m V} = 1", r"\frac{-L}{\rho g m V} = 1")
    assert r"\boxed{{\color{Red}q}}" in marked_tex(written, "written", ruled=True)
    assert r"\underline{{\color{teal}g}}" in marked_tex(corrected, "corrected", ruled=True)
    assert r"\boxed" not in marked_tex(written, "written")  # the page's MathML: CSS boxes it


def test_a_colour_in_a_document_is_still_refused() -> None:
    # The marks are the engine's: the gate refuses the same \color written in a document,
    # and in the pieces to be marked.
    with pytest.raises(MathMLError):
        to_mathml(r"{\color{red}x}")
    with pytest.raises(MathMLError):
        marked_tex(((r"{\color{red}x}", False),), "written")


@pytest.mark.parametrize(
    ("written", "corrected", "marks"),
    [
        ("x^2 = y", "x_2 = y", ("{\\color{Red}x^2}=y", "{\\color{teal}x_2}=y")),  # the script
        ("V_{e} = 1", "V_{c} = 1", ("{\\color{Red}V_{e}}=1", "{\\color{teal}V_{c}}=1")),
        # A command and its arguments are not split: left unmarked rather than broken.
        (r"\frac{a}{b}", r"\dfrac{a}{b}", (r"\frac{a}{b}", r"\dfrac{a}{b}")),
        (r"\mathrm{d}x", r"\text{d}x", (r"\mathrm{d}x", r"\text{d}x")),
        (r"\sqrt{x}", r"\sqrt[3]{x}", (r"\sqrt{x}", r"\sqrt[3]{x}")),
    ],
)
def test_a_mark_never_splits_a_command_from_its_arguments(
    written: str, corrected: str, marks: tuple[str, str]
) -> None:
    pieces = marked(written, corrected)
    shown = tuple(marked_tex(p, m) for p, m in zip(pieces, ("written", "corrected"), strict=True))
    assert shown == marks
    for tex in shown:
        to_mathml(tex, marked=True)
