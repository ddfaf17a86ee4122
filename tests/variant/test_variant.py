"""Variants of the real exam: they verify with no erratum, by construction, for 20 seeds;
a seed gives the same bytes; a wrong number planted in a variant is still caught."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
from collections import Counter
from dataclasses import replace
from pathlib import Path

import pytest
import sympy as sp

from reentry_exams import variant as variant_module
from reentry_exams.checks.cache import CheckCache
from reentry_exams.checks.verdict import Status
from reentry_exams.defaults import DEFAULT_LIMIT, default_jobs
from reentry_exams.derive import assuming
from reentry_exams.derive.registry import Registry
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.pipeline import load, verify
from reentry_exams.variant import VariantError, make_variant
from reentry_exams.variant.rescaled import placed

from ..conftest import EXAM, ROOT

SEEDS = range(20)


@pytest.fixture(scope="module")
def exam(registry: Registry) -> Exam:
    return read_document(EXAM, registry)


@pytest.fixture(scope="module")
def cache(warm_cache) -> Path:  # type: ignore[no-untyped-def]
    """A copy of the cache the session's build of the real exam filled, shared by this
    module's checks: a variant's blocks that read no drawn input are the original's, and
    the 20 variants' verdicts are there for the one planted wrong (seed 4 is one of them).
    These tests are about the variants' verdicts, not about checking them cold; a block
    with a failed check is never stored, so it is checked again whatever the cache holds."""
    return warm_cache()  # type: ignore[no-any-return]


def _written(exam: Exam, registry: Registry, seeds: range, folder: Path) -> list[Path]:
    paths = []
    for seed in seeds:
        variant = make_variant(exam, registry, seed)
        path = folder / f"{variant.id}.md"
        path.write_text(variant.text, encoding="utf-8")
        assert exam.bibliography is not None
        shutil.copyfile(exam.bibliography, path.with_suffix(".bib"))
        paths.append(path)
    return paths


def _statuses(paths: list[Path], folder: Path) -> dict[str, Counter[Status]]:
    """The verdicts of ``paths``, with the cache in ``folder`` (the build's own limit, which
    its entries are keyed by)."""
    registry, exams = load(ROOT, paths)
    cache = CheckCache(folder, ROOT, DEFAULT_LIMIT)
    checked = verify(exams, registry, ROOT, limit=DEFAULT_LIMIT, jobs=default_jobs(), cache=cache)
    checked = checked.checked
    return {e.id: Counter(c.status for c in checked.of(e)) for e in exams}


def test_twenty_variants_verify_with_no_erratum(
    exam: Exam, registry: Registry, cache: Path, tmp_path: Path
) -> None:
    paths = _written(exam, registry, SEEDS, tmp_path)
    texts = {p.read_text(encoding="utf-8") for p in paths}
    assert len(texts) == len(SEEDS)  # each seed its own exam
    for text in texts:
        assert ":erratum" not in text and ":correct-" not in text and ":changes" not in text
    for exam_id, statuses in _statuses(paths, cache).items():
        assert statuses[Status.FAILED] == 0, exam_id
        assert statuses[Status.ERRATUM] == 0, exam_id
        assert statuses[Status.VERIFIED] > 200, exam_id


def test_a_number_planted_wrong_in_a_variant_is_caught(
    exam: Exam, registry: Registry, cache: Path, tmp_path: Path
) -> None:
    """The variant's verdicts come from the checker, not from the variant: change one of
    its recomputed numbers, in its directive and in the text, and it fails. (By 0.1: the
    variant writes 2d's V_E^2/V_c^2 at the original's two decimals, and 0.01 more L/D lies
    within what they leave open.)"""
    variant = make_variant(exam, registry, 4)
    ld = next(line for line in variant.text.splitlines() if "lift-to-drag ratio of" in line)
    value = ld.split("ratio of ")[1].split()[0]
    wrong = f"{float(value) + 0.1:.3f}"
    path = tmp_path / f"{variant.id}.md"
    path.write_text(variant.text.replace(value, wrong), encoding="utf-8")
    assert exam.bibliography is not None
    shutil.copyfile(exam.bibliography, path.with_suffix(".bib"))
    (statuses,) = _statuses([path], cache).values()
    assert statuses[Status.FAILED] > 0


def test_the_numbers_follow_the_drawn_inputs(exam: Exam, registry: Registry) -> None:
    variant = make_variant(exam, registry, 2)
    r_min = variant.inputs["R_min"].number.rational() * 1000
    ratio = r_min / (6378.137 * 1000)
    assert f"{float(ratio):.4f}" in variant.text  # 2d's R/R_e, at the original's 4 decimals
    gamma = variant.inputs["gamma_E"].number
    assert variant.inputs["gamma_F"].number.text == gamma.text.lstrip("-")
    assert variant.inputs["gamma_E_rad"].rounds == gamma
    assert 4000 <= variant.inputs["R_min"].number.rational() <= 8000
    for name in ("R_e", "K", "H"):  # no range: kept
        assert name not in variant.inputs


def test_the_original_errata_are_corrected_and_listed(exam: Exam, registry: Registry) -> None:
    variant = make_variant(exam, registry, 0)
    corrected = "\n".join(variant.corrected)
    for label in ("(2)", "(10)", "(11)", "(12)", "(26)", "(27)", "(28)", "claim 1f"):
        assert label in corrected
    assert "1.922 (ld-needed) was an erratum" in corrected
    # (11)'s second equation shares the first's missing parentheses: both are corrected.
    (line,) = [t for t in variant.text.splitlines() if t.startswith(r"\frac{L}{D} = -2 \cdot")]
    assert line.count(r"\ln\left(1 - \frac{V_E^2}{V_c^2}\right)") == 2


def test_a_seed_gives_the_same_bytes_in_another_process(exam: Exam, registry: Registry) -> None:
    here = hashlib.sha256(make_variant(exam, registry, 11).text.encode()).hexdigest()
    script = (
        "import hashlib, sys; from pathlib import Path;"
        "from reentry_exams.derive.registry import load_registry;"
        "from reentry_exams.document import read_document;"
        "from reentry_exams.variant import make_variant;"
        "r = load_registry(Path(sys.argv[1])); e = read_document(Path(sys.argv[2]), r);"
        "print(hashlib.sha256(make_variant(e, r, 11).text.encode()).hexdigest())"
    )
    there = subprocess.run(
        [sys.executable, "-c", script, str(ROOT), str(EXAM)],
        capture_output=True,
        text=True,
        check=True,
        # The code this process imports, not whatever the interpreter has installed.
        env={"PYTHONHASHSEED": "12345", "PATH": "/usr/bin:/bin", "PYTHONPATH": str(ROOT / "src")},
    ).stdout.strip()
    assert here == there


def _with_range(tmp_path: Path, old: str, new: str) -> Path:
    path = tmp_path / EXAM.name
    text = EXAM.read_text(encoding="utf-8")
    assert text.count(old) == 1
    path.write_text(text.replace(old, new), encoding="utf-8")
    shutil.copyfile(EXAM.with_suffix(".bib"), path.with_suffix(".bib"))
    return path


def test_a_draw_outside_a_formulas_domain_is_drawn_again(
    registry: Registry, tmp_path, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    # V_E/V_c of 1 or more is the orbital limit of 2e: ln(1 - V_E^2/V_c^2) is undefined.
    path = _with_range(tmp_path, ":range-ve_over_vc: 0.70..0.90", ":range-ve_over_vc: 0.1..9.9")
    exam = read_document(path, registry)
    variants = [make_variant(exam, registry, seed) for seed in range(6)]
    assert all(v.inputs["ve_over_vc"].number.value < 1 for v in variants)
    redrawn = [why for v in variants for why in v.redrawn]
    assert redrawn and all("the orbital limit of 2e" in why for why in redrawn)
    unlucky = next(seed for seed, v in enumerate(variants) if v.redrawn)
    monkeypatch.setattr(variant_module, "ATTEMPTS", 1)
    with pytest.raises(VariantError, match="none of 1 draws .* fits every formula"):
        make_variant(exam, registry, unlucky)


def test_a_draw_its_derivation_does_not_admit_is_drawn_again(
    exam: Exam, registry: Registry
) -> None:
    """Issue 21, hole 5: the checker fails a number whose values contradict what its
    derivation assumes, so a variant never writes one. With a glide that assumed x < 0.6,
    a drawn V_E/V_c above sqrt(0.6) = 0.775 gives 2d's x = V_E^2/V_c^2 too large (its
    formula's domain, 1 - x > 0, still holds)."""
    x = registry.vocabulary["x"]
    narrower = replace(registry.derivations["gliding"], positive=assuming(x < sp.Rational(3, 5)))
    stricter = replace(registry, derivations={**registry.derivations, "gliding": narrower})
    variants = [make_variant(exam, stricter, seed) for seed in range(6)]
    assert all(v.inputs["ve_over_vc"].number.value ** 2 < 0.6 for v in variants)
    redrawn = [why for v in variants for why in v.redrawn]
    assert redrawn and all(
        "would rest on values its derivation does not admit" in w for w in redrawn
    )
    assert "(12)'s 1.922 would rest on" in redrawn[0] and "x < 3/5 does not hold" in redrawn[0]


def test_a_number_its_digits_are_not_decided_for_is_written_to_the_digit_they_decide(
    exam: Exam, registry: Registry
) -> None:
    """h_p rests on a two-digit density: the variant writes it to the 10 m its values
    decide, in km (35390 m would claim the metre again), wherever the text writes it."""
    variant = make_variant(exam, registry, 0)
    lines = variant.text.splitlines()
    fence = lines[lines.index(":id: h-p") - 1]
    written = fence.removeprefix("```{number} ")
    assert written.endswith("km") and len(written.removesuffix("km").split(".")[1]) == 2
    assert f"h_p={written}" in variant.text


def test_a_rescaled_number_takes_its_unit_where_the_text_writes_one() -> None:
    assert placed("4.94 km/s", "m/s$") == ("4.94km/s", 3)
    assert placed("4.94 km/s", "\\,\\mathrm{m/s}}") == ("4.94\\,\\mathrm{km/s", 13)
    assert placed("4.94 km/s", " \\cdot 0.970") == ("4.94 km/s", 0)  # bare: the unit added
    assert placed("4.94", " m/s") == ("4.94", 0)
    # A word that starts with the unit's letters is no unit: the new unit is written.
    assert placed("35.40 km", " more than") == ("35.40 km", 0)
    assert placed("35.40 km", "meters") == ("35.40 km", 0)
