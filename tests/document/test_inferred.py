"""What the reader infers of a number that is an input: where it belongs."""

from __future__ import annotations

from reentry_exams.document import read_document
from reentry_exams.document.model import NumberBlock


def test_an_input_quoted_in_an_equation_belongs_to_the_equation(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    body = (
        "```{equation} (18)\n:1: unchecked a line that quotes an input\n"
        "R_p = \\frac{45.16m^2/s}{V}\n```\n\n"
        "The entry is at 8000 m/s.\n"
    )
    exam = read_document(write_doc(body), registry)
    inferred = {b.id: b.ref for b in exam.blocks if isinstance(b, NumberBlock)}
    # A verdict that uses it says "as quoted in (18)", not the part's "1".
    assert inferred == {"data-K": "(18)", "data-V_E": "1"}
