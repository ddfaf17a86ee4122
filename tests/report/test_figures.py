"""The figures of the 2013-04-18 solution: the values they draw are the values verified."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import sympy as sp

from reentry_exams.checks.bindings import plot_values
from reentry_exams.derive import Plot
from reentry_exams.derive.registry import Registry
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.document.location import Location
from reentry_exams.document.model import FigureBlock
from reentry_exams.latex.text import Math
from reentry_exams.report.figures import Drawn, as_record, from_record, render
from reentry_exams.report.model import Entry

from ..conftest import EXAM

#: For each figure, its data keys and the check (``answer-<id>``) each must equal.
AGREES_WITH = {
    "dual-skip": {
        "skip-1-lowest-velocity": "answer-v-low-1",
        "skip-1-exit-velocity": "answer-v-exit-1",
        "skip-2-lowest-velocity": "answer-v-low-2",
        "skip-2-exit-velocity": "answer-v-exit-2",
        "skip-1-lowest-altitude": "answer-h-p",
        "skip-2-lowest-altitude": "answer-h-p",
    },
    "parachute-radius": {
        "radius-at-8": "answer-rp-8",
        "radius-at-10": "answer-rp-10",
        "radius-at-12": "answer-rp-12",
    },
    # The recomputed L/D of the erratum 1.922, not the 1.922 itself.
    "gliding-range": {"needed-lift-to-drag": "answer-ld-needed"},
}


@pytest.fixture(scope="module")
def exam(registry: Registry) -> Exam:
    return read_document(EXAM, registry)


@pytest.fixture(scope="module")
def computed(real_build: Path) -> dict[str, float]:
    """Each check's computed value by id, as the session's build verified the exam."""
    data = json.loads((real_build / EXAM.stem / "verification.json").read_text("utf-8"))
    return {c["id"]: c["computed"] for c in data["checks"] if c["computed"] is not None}


@pytest.fixture(scope="module")
def plots(exam: Exam, registry: Registry) -> dict[str, Plot]:
    """Every plotted figure of the exam, drawn with its ``:with:`` values."""
    figures = [b for b in exam.blocks if isinstance(b, FigureBlock) and b.plot is not None]
    return {
        block.name: registry.plots[block.plot](**plot_values(exam, block.arguments))
        for block in figures
        if block.plot is not None
    }


def test_every_figure_is_plotted(plots: dict[str, Plot]) -> None:
    assert set(plots) == set(AGREES_WITH)


@pytest.mark.parametrize(
    ("figure", "key", "check"),
    [(f, k, c) for f, pairs in AGREES_WITH.items() for k, c in pairs.items()],
)
def test_data_agrees_with_the_verification(
    plots: dict[str, Plot], computed: dict[str, float], figure: str, key: str, check: str
) -> None:
    assert plots[figure].data[key] == pytest.approx(computed[check], rel=1e-9)


def test_the_erratum_is_marked_apart(plots: dict[str, Plot]) -> None:
    glide = plots["gliding-range"]
    assert glide.data["needed-lift-to-drag"] == pytest.approx(1.841, abs=5e-4)
    assert glide.data["range-at-needed"] == pytest.approx(6000e3, rel=1e-3)
    texts = [t.get_text() for axes in glide.figure.axes for t in axes.texts]
    assert "the document's 1.922 (erratum)" in texts


def test_dual_skip_caption_names_its_assumptions(plots: dict[str, Plot]) -> None:
    caption = plots["dual-skip"].caption
    for assumed in ("\\rho_0 = 1.225", "H = 7", "h_i = 120", "g_0 = 9.80665"):
        assert assumed in caption
    assert plots["dual-skip"].alt.count(".") == 1


def test_downrange_antiderivative_has_the_derived_slope() -> None:
    """The closed-form x(gamma) of the skip differentiates to cos(gamma)/(d gamma/ds)."""
    from derivations import skip_trajectory
    from derivations.symbols import SYMBOLS as S

    gamma, gamma_E, H = S["gamma"], S["gamma_E"], S["H"]
    slope = sp.lambdify(
        (H, gamma, gamma_E), sp.diff(skip_trajectory.downrange_antiderivative(), gamma)
    )
    derived = skip_trajectory.skip_laws()["downrange-slope"]
    for angle in (-0.25, -0.1, 0.0, 0.13, 0.26):
        assert slope(7e3, angle, -0.262) == pytest.approx(derived(7e3, angle, -0.262), rel=1e-12)


@pytest.fixture(scope="module")
def files(exam: Exam, registry: Registry) -> list[dict[str, bytes]]:
    """The dual-skip figure, made afresh and rendered, twice."""
    block = next(b for b in exam.blocks if isinstance(b, FigureBlock) and b.name == "dual-skip")
    assert block.plot is not None
    plot = registry.plots[block.plot]
    return [render(plot(**plot_values(exam, block.arguments))) for _ in range(2)]


def test_render_is_reproducible(files: list[dict[str, bytes]]) -> None:
    first, second = files
    assert first["svg"] == second["svg"]
    assert first["pdf"] == second["pdf"]
    assert first["svg"].startswith(b"<?xml") and first["pdf"].startswith(b"%PDF")


def test_svg_holds_no_date(files: list[dict[str, bytes]]) -> None:
    svg = files[0]["svg"].decode()
    assert "<dc:date>" not in svg
    assert not re.search(r"\d{4}-\d{2}-\d{2}", svg)


@pytest.mark.parametrize(
    ("caption", "shown"),
    [
        ("Range of an equilibrium glide.", ""),  # the plot's caption says it already
        ("The figure of the exam, redrawn.", "The figure of the exam, redrawn."),
        ("", ""),
    ],
)
def test_a_figure_caption_is_not_shown_twice(caption: str, shown: str) -> None:
    block = FigureBlock("range", None, Location(Path("x.md"), 1), caption=caption)
    plot = Drawn("range", ("Range of an  equilibrium glide, ", Math("R"), "."), "", {}, {})
    assert Entry(block, plot=plot).own_caption == shown


def test_a_drawn_figure_survives_the_cache_and_a_broken_record_is_none() -> None:
    drawn = Drawn("range", ("Range ", Math("R"), "."), "alt", {"x": 1.5}, {"svg": b"<svg/>"})
    assert from_record(json.loads(json.dumps(as_record(drawn)))) == drawn
    assert from_record({}) is None
    assert from_record({**as_record(drawn), "files": {"svg": "not base64!"}}) is None
