"""What the calculators call their fields and results, and the inputs they tie: computed
from each document's nomenclature, inputs table and ``:about:``, never an internal name."""

from __future__ import annotations

import re

import pytest

from reentry_exams.pipeline import load
from reentry_exams.report.calculators import Calculator, calculators, change, four_digits
from reentry_exams.report.ties import Tie, ties

from ..conftest import EXAM, ROOT


@pytest.fixture(scope="module")
def real() -> tuple[object, tuple[Calculator, ...]]:
    registry, (exam,) = load(ROOT, [EXAM])
    return exam, calculators(exam, registry)[0]


def _internal(exam: object) -> set[str]:
    """The names a reader must not see: the inputs' names and the numbers' ids."""
    names = {i.name for i in exam.inputs}  # type: ignore[attr-defined]
    ids = {b.id for b in exam.blocks if getattr(b, "kind", "") == "number"}  # type: ignore[attr-defined]
    return {n for n in names | ids if re.search(r"[_-]", n)}


def test_no_label_is_an_internal_name_and_none_reads_like_another(real) -> None:  # type: ignore[no-untyped-def]
    exam, found = real
    assert found
    internal = _internal(exam)
    for calculator in found:
        for kind in ("fields", "results"):
            labels = [(x.label.symbol, x.label.meaning) for x in getattr(calculator, kind)]
            assert len(set(labels)) == len(labels), (calculator.part, kind, labels)
            for _, meaning in labels:
                assert meaning
                prose = "".join(meaning.split("$")[::2])  # the math aside: $V_E$ is a symbol
                assert not {w for w in re.findall(r"[\w-]+", prose) if w in internal}, meaning


def test_a_field_is_named_by_the_nomenclature_and_a_result_by_its_about(real) -> None:  # type: ignore[no-untyped-def]
    _, found = real
    by_part = {c.part: c for c in found}
    fields = {f.name: f.label for f in by_part["4b"].fields}
    assert (fields["V_E"].symbol, fields["V_E"].meaning) == ("V_E", "entry velocity")
    assert fields["gamma_E"].meaning.startswith("flight-path angle at entry")
    density = {f.name: f.label.meaning for f in by_part["4c"].fields}
    assert density["rho_p_doc"] == "atmospheric density at the lowest point of a skip"
    assert density["rho_0"] == "atmospheric density at sea level"
    results = {r.id: r.label for r in by_part["4b"].results}
    assert results["v-low-1"].meaning == "velocity at the lowest point of the first skip"
    assert (results["v-exit-1"].symbol, results["v-exit-1"].meaning) == (
        "V_{F,1}",
        "exit velocity of the first skip",
    )  # its :symbol:, and the nomenclature's meaning of it
    parachute = [r.label.meaning for r in by_part["3f"].results]
    expected = [f"radius of the parachute (from $V$, the exam's {v} m/s)" for v in (8, 10, 12)]
    assert parachute == expected


def test_the_heating_example_is_named_by_its_own_nomenclature(example_builds) -> None:  # type: ignore[no-untyped-def]
    # read from its page: the example's derivations are imported only in a process of its own
    build = example_builds["examples/heating"]
    page = (build.folder / "heating-2030-02-01" / "index.html").read_text("utf-8")
    forms = re.findall(r'<form class="calculator".*?</form>', page, re.S)
    assert forms
    text = re.sub(r"<math.*?</math>|<[^>]+>", " ", "".join(forms), flags=re.S)
    labels = [
        re.sub(r"<math.*?</math>|<[^>]+>", "", m, flags=re.S).strip(" ,")
        for m in re.findall(r"<label [^>]*>(.*?)</label>", "".join(forms), re.S)
    ]
    assert {"ballistic coefficient", "nose radius", "entry velocity"} <= set(labels), labels
    assert "stagnation-point heat flux" in text
    for name in ("gamma_E", "R_N", "rho_0", "g_0", "q-peak"):
        assert name not in text


def test_the_inputs_are_tied_as_the_document_ties_them(real) -> None:  # type: ignore[no-untyped-def]
    exam, found = real
    tied = ties(exam)  # type: ignore[arg-type]
    assert tied == {
        "gamma_E_rad": Tie("gamma_E_rad", "gamma_E", 1, 3),
        "gamma_F": Tie("gamma_F", "gamma_E", -1, None),
        "gamma_F1_rad": Tie("gamma_F1_rad", "gamma_F", 1, 3),
    }
    assert list(tied).index("gamma_F") < list(tied).index("gamma_F1_rad")
    skip = next(c for c in found if c.part == "4b")
    names = [f.name for f in skip.fields]
    assert names.index("gamma_E") < names.index("gamma_E_rad")  # the one a reader sets first
    assert {f.name for f in skip.fields if f.tie} == set(tied)
    assert next(f for f in skip.fields if f.name == "gamma_F").tie == (
        r"$= -\gamma_E$, as the document ties them"
    )


def test_a_result_has_four_digits_and_its_change_from_the_document() -> None:
    assert [four_digits(v) for v in (35396.0067, 0.64, -1.8814271, 6156.088)] == [
        "35400",
        "0.64",
        "-1.881",
        "6156",
    ]
    assert change(1.8415, 1.922) == "\u22124.2 %"
    assert change(5.645, 5.64) == "+0.1 %"
    assert change(6156.09, 6157) == "0.0 %"
    assert change(1.0, 0) == ""


def test_the_page_without_javascript_writes_four_digits(real) -> None:  # type: ignore[no-untyped-def]
    _, found = real
    ratio = next(r for c in found for r in c.results if r.id == "range-ratio")
    assert (ratio.value, ratio.change) == ("0.9407", "0.0 %")
