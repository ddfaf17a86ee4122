"""Values the derivations admit (:mod:`reentry_exams.checks.admissible`): a value bound to a
symbol of another sign than the symbol is declared with, or values that make an expression
the derivation declares positive zero or less, fail the number that uses them.

Issue 21, hole 5: the engine proves a derivation on the domain its symbols' signs and its
``positive=`` describe; a number recomputed outside it rests on a proof about other values.
"""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import mpmath
import sympy as sp
from mpmath import iv

from reentry_exams.checks import number_wording
from reentry_exams.checks.admissible import Assumed, Declared, contradictions
from reentry_exams.checks.bindings import Value, value_of
from reentry_exams.cli import main
from reentry_exams.derive import assuming
from reentry_exams.latex.text import dollars

from ..conftest import ROOT

#: The checks read only literals here: no input, no quoted number.
_NOTHING = SimpleNamespace(input=lambda name: None, number=lambda id: None)


def _literal(written: str) -> Value:
    return value_of(_NOTHING, written)  # type: ignore[arg-type]


def _rounded(number: str, low: str, high: str, unit: str = "") -> Value:
    """A rounded input: its point as written, its interval the rounding's."""
    interval = iv.mpf([low, high])
    return Value(interval, mpmath.mpf(number), "rounded", "x_rounded", number, unit)


def test_a_value_of_another_sign_than_its_symbol_is_declared_with_is_found() -> None:
    gamma_E = sp.Symbol("gamma_E", positive=True)  # what a wrong symbols.py would declare
    value = _literal("-0.262 rad")
    (found,) = contradictions([(gamma_E, value)], ())
    assert found == Declared(gamma_E, "positive", value)
    k = sp.Symbol("k", negative=True)
    (zero,) = contradictions([(k, _literal("0"))], ())
    assert isinstance(zero, Declared) and zero.sign == "negative"
    # real asks nothing of a value a document can write; nonnegative admits 0
    angle, count = sp.Symbol("gamma_E", real=True), sp.Symbol("n", nonnegative=True)
    assert contradictions([(angle, value), (count, _literal("0"))], ()) == ()


def test_the_sentence_names_the_declaration_in_the_documents_notation() -> None:
    value = Value(iv.mpf(["-0.2625", "-0.2615"]), mpmath.mpf("-0.262"), "rounded",
                  "gamma_E_rad", "-0.262", "rad")  # fmt: skip
    said = number_wording.declared(r"\gamma_E", "positive", "derivations/symbols.py", value)
    assert dollars(said) == (
        r"$\gamma_E$ is declared positive (derivations/symbols.py), but the value bound to it "
        r"is $-0.262\ \mathrm{rad}$ (the solution's rounding)"
    )


def test_a_positive_expression_is_checked_only_where_the_binding_gives_all_its_symbols() -> None:
    x, V, V_c = (sp.Symbol(n, positive=True) for n in ("x", "V", "V_c"))
    positive = assuming(x < 1, V_c**2 > V**2)
    (found,) = contradictions([(x, _literal("1.2")), (V, _literal("9000 m/s"))], positive)
    assert isinstance(found, Assumed) and found.expression == 1 - x
    assert found.relation == (x, 1) and found.point < 0
    assert contradictions([(x, _literal("0.64"))], positive) == ()


def test_an_interval_across_the_boundary_is_decided_by_the_point_as_written() -> None:
    """x = 1.00 stands for [0.995, 1.005]: the document writes x = 1, which x < 1 excludes;
    x = 0.999 stands for [0.9985, 0.9995] and is admitted, as is 0.996 of [0.995, 1.005]."""
    x = sp.Symbol("x", positive=True)
    positive = assuming(x < 1)
    (found,) = contradictions([(x, _rounded("1.00", "0.995", "1.005"))], positive)
    assert isinstance(found, Assumed) and found.point == 0
    assert contradictions([(x, _rounded("0.996", "0.995", "1.005"))], positive) == ()


#: -5.645 m is what K/V gives with V = -8 m/s: before hole 5 was closed it verified. The
#: glide's 1.21 comes from V_E/V_c = 1.1, which its own formula admits; the lift-to-drag
#: ratio then takes it for x, where the glide assumes x < 1 (below circular velocity).
BODY = """The radius: $R_p = -5.645m${=@rp}.

```{number} -5.645m
:id: rp
:formula: parachute.radius
:with: K=K, V=-8 m/s
```

Above circular velocity the ratio squared is 1.21.

```{number} 1.21
:id: xsq
:unit: 1
:formula: gliding.velocity_ratio_squared
:with: v=1.1
```

The lift-to-drag ratio needed would be 1.9.

```{number} 1.9
:id: ld
:unit: 1
:formula: gliding.lift_to_drag_needed
:with: k=-1.881, x=@xsq
```

The doubled range ratio of a range behind the start is 1.9.

```{number} 1.9
:id: twice
:unit: 1
:formula: gliding.minus_two_range_ratio
:with: R_over_R_e=-0.95
```
"""


def test_a_number_whose_values_contradict_the_derivations_fails(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(BODY)
    build = tmp_path / "build"
    arguments = ["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build)]
    assert main([*arguments, "--cache-dir", str(tmp_path / "cache"), str(path)]) == 1
    checks = json.loads((build / path.stem / "verification.json").read_text("utf-8"))["checks"]
    by_id = {c["id"]: c for c in checks}
    declared = (
        "$V$ is declared positive (derivations/symbols.py), but the value bound to it is "
        r"$-8\ \mathrm{m/s}$ (exact)."
    )
    assert by_id["answer-rp"]["status"] == "failed"
    assert by_id["answer-rp"]["detail"] == declared
    assert by_id["answer-rp"]["inputs"][1]["value"] == "-8"  # the record keeps what was used
    (relation,) = [c for c in checks if c["kind"] == "relation"]
    assert relation["status"] == "failed"
    assert relation["detail"] == (
        "The relation substitutes values the derivations do not admit: " + declared
    )
    assert by_id["answer-xsq"]["status"] == "verified"
    assert by_id["answer-ld"]["status"] == "failed"
    assert by_id["answer-ld"]["detail"] == (
        "The derivation “Range of an equilibrium glide” (derivations/gliding.py) assumes "
        "$x < 1$, but with the exam's values it does not hold: $x = 1.21$ (as quoted in 1)."
    )
    assert by_id["answer-twice"]["detail"] == (
        "$R/R_e$ is declared positive (derivations/gliding.py), but the value bound to it is "
        "$-0.95$ (exact)."
    )
