"""The cases an exam runs are the ones its ``{simulation}`` directives name, with their bindings."""

from __future__ import annotations

import math
import re

from reentry_exams.document import read_document
from reentry_exams.simulate import cases, run_case, simulate

from ..conftest import EXAM

_ENTRIES = """```{inputs}
v_in | 7000 m/s | assumed | an entry speed
a_in | -30 deg | assumed | an entry angle
b_lo | 300 kg/m^2 | assumed | a ballistic coefficient
b_hi | 3000 kg/m^2 | assumed | another, ten times it
top | 100 km | assumed | the interface
scale | 7 km | assumed | the scale height
rho_sl | 1.225 kg/m^3 | assumed | the density at sea level
r_e | 6378 km | assumed | the Earth's radius
g_sl | 9.81 m/s^2 | assumed | gravity at sea level
```

```{simulation} entries
:case: ballistic_dynamics.peak_deceleration
:with: V_E=v_in, gamma_E=a_in, B_1=b_lo, B_2=b_hi, h_i=top, H=scale, rho_0=rho_sl, R_e=r_e, g_0=g_sl
```
"""


def test_a_named_case_runs_with_the_documents_bindings(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    exam = read_document(write_doc(_ENTRIES), registry)
    (case,) = cases(exam, registry)
    assert (case.id, case.ref, case.name) == (
        "entries",
        "1",
        "ballistic_dynamics.peak_deceleration",
    )
    assert case.title == "Two ballistic entries"  # no :title:, the case's own
    assert case.values["V_E"] == 7000.0 and case.values["B_2"] == 3000.0
    assert math.isclose(case.values["gamma_E"], math.radians(-30))
    assert [(symbol, inp.name) for symbol, inp in case.inputs][:2] == [
        ("V_E", "v_in"),
        (r"\gamma_E", "a_in"),
    ]
    outcome = run_case(case, 60.0)
    assert outcome.error is None
    light, heavy = outcome.comparisons
    assert light.quantity == "maximum deceleration D/m, B = 300 kg/m^2"
    assert heavy.quantity == "maximum deceleration D/m, B = 3000 kg/m^2"
    # Allen-Eggers from the document's own values: V_E^2 |sin gamma_E| / (2 e H g_0)
    expected = 7000.0**2 * math.sin(math.radians(30)) / (2 * math.e * 7000.0 * 9.81)
    assert math.isclose(light.analytic, expected, rel_tol=1e-12)


def test_a_document_that_names_no_case_runs_none_though_its_inputs_fit(
    registry,  # type: ignore[no-untyped-def]
    tmp_path,
) -> None:
    # The real exam's inputs table, which has every input of its four cases by name: without
    # its {simulation} directives, nothing is integrated.
    text = EXAM.read_text("utf-8")
    stripped = re.sub(r"```\{simulation\}.*?```\n", "", text, flags=re.S)
    assert stripped.count("{simulation}") == 0 and text.count("{simulation}") == 4
    copy = tmp_path / EXAM.name
    copy.write_text(stripped)
    copy.with_suffix(".bib").write_text(EXAM.with_suffix(".bib").read_text("utf-8"))
    exam = read_document(copy, registry)
    assert exam.input("V_E") is not None and exam.input("rho_p_doc") is not None
    assert cases(exam, registry) == []
    assert simulate(exam, registry) == []


def test_a_case_after_a_claim_tests_the_claims_part(registry) -> None:  # type: ignore[no-untyped-def]
    exam = read_document(EXAM, registry)
    refs = {use.name: use.ref for use in exam.cases}
    # 1j is a claim under the heading of part 1; the others stand under their headings.
    assert refs == {"peak": "1j", "glide": "2d", "descent": "3f", "skip": "4b"}


def test_one_case_run_twice_is_two_runs_each_cached_by_its_values(
    write_doc,  # type: ignore[no-untyped-def]
    registry,
    tmp_path,
) -> None:
    from reentry_exams.checks.cache import CheckCache

    from ..conftest import ROOT

    twice = _ENTRIES.replace("entries", "heavier").replace(
        "B_1=b_lo, B_2=b_hi", "B_1=b_hi, B_2=b_lo"
    )
    exam = read_document(write_doc(_ENTRIES + "\n" + twice.split("```\n\n", 1)[1]), registry)
    first, second = cases(exam, registry)
    assert (first.id, second.id) == ("entries", "heavier")
    assert first.values["B_1"] == second.values["B_2"] == 300.0
    cache = CheckCache(tmp_path / "cache", ROOT, 20.0)
    keys = {cache.simulation_key(c.name, c.values) for c in (first, second)}
    assert len(keys) == 2


def test_a_role_the_directive_leaves_out_takes_the_input_of_its_name(registry) -> None:  # type: ignore[no-untyped-def]
    """The real exam's dual skip binds only rho_p (to rho_p_doc): V_E, gamma_E, LD, H, rho_0,
    R_e, g_0 and h_i are inputs of those names, and the case takes them."""
    (skip,) = [use for use in read_document(EXAM, registry).cases if use.name == "skip"]
    bound = dict(skip.bindings)
    assert bound["rho_p"] == "rho_p_doc"
    assert all(bound[role] == role for role in ("V_E", "gamma_E", "LD", "h_i", "H", "g_0"))
