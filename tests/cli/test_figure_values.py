"""Issue 21, hole 4: ``verify`` checks every value ``build`` draws a figure with.

``verify`` draws nothing, so a figure's ``:with:`` may bind only values it checks anyway:
an input of the inputs table or a checked number (``@id``), of the kind the plot takes.
A literal, an undeclared name or a value of another kind is a malformed document (exit 2,
at the figure's line, naming the figure); a figure drawn with a number whose check fails
fails its own check (exit 1), which names the figure and its line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reentry_exams.cli import main

from ..conftest import ROOT

#: What the gliding-range figure of 2d needs, as inputs: the rows the test documents add.
ROWS = (
    "R_e | 6378.137 km | assumed | the Earth's equatorial radius\n"
    "R_min | 6000 km | exact | exam data: the minimum range\n"
    "k_doc | -1.881 | exact | the document's -2R/R_e\n"
    "x_doc | 0.64 | exact | the document's V_E^2/V_c^2\n"
)

FIGURE = "```{{figure}} gliding-range\n:plot: figures.gliding_range\n:with: {values}\n```\n"

NEEDED = (
    "## d. {{#1d}}\n\nA minimum lift-to-drag ratio of {ld} is required.\n\n"
    "```{{number}} {ld}\n:id: ld-needed\n:unit: 1\n:formula: gliding.lift_to_drag_needed\n"
    ":with: k=k_doc, x=x_doc\n{erratum}```\n\n"
)


def _document(write_doc, body: str) -> Path:  # type: ignore[no-untyped-def]
    path: Path = write_doc(body)
    text = path.read_text(encoding="utf-8")
    row = "K | 45.16 m^2/s | exact | from the document\n"
    path.write_text(text.replace(row, row + ROWS), encoding="utf-8")
    return path


def _figure_line(path: Path) -> int:
    lines = path.read_text(encoding="utf-8").splitlines()
    return lines.index("```{figure} gliding-range") + 1


def _verify(path: Path, build: Path) -> int:
    arguments = ["verify", "--root", str(ROOT), "--build-dir", str(build), "--no-cache"]
    return main([*arguments, "-j", "1", str(path)])


def _figure_check(build: Path) -> dict[str, object]:
    data = json.loads((build / "test-exam" / "verification.json").read_text(encoding="utf-8"))
    (check,) = [c for c in data["checks"] if c["kind"] == "figure"]
    return check  # type: ignore[no-any-return]


@pytest.mark.parametrize(
    ("quoted", "message"),
    [
        (
            "0.64",
            "figure gliding-range: quoted=0.64 is a literal, which verify checks against "
            "nothing: bind quoted to an input of the inputs table (a row with its "
            "provenance) or to a checked number (@id)",
        ),
        (
            "LD_doc",
            "figure gliding-range: quoted=LD_doc: undeclared input 'LD_doc' (declare it in "
            "{inputs}, with its provenance, or bind a checked number with @id)",
        ),
        (
            "V_E",
            "figure gliding-range: quoted=V_E is a speed (m/s), but quoted of plot "
            "figures.gliding_range is dimensionless: bind a value of that kind",
        ),
        (
            "@v-exit",
            "figure gliding-range: quoted=@v-exit: no earlier number has id 'v-exit'",
        ),
    ],
    ids=["a literal", "an undeclared input", "a speed for the L/D", "an unknown number"],
)
def test_verify_refuses_a_figure_value_it_would_not_check(
    write_doc, tmp_path: Path, capsys, quoted: str, message: str
) -> None:  # type: ignore[no-untyped-def]
    values = f"R_e=R_e, R=R_min, k=k_doc, x=x_doc, quoted={quoted}"
    path = _document(write_doc, "## d. {#1d}\n\n" + FIGURE.format(values=values))
    for command in ("verify", "build"):
        build = tmp_path / command
        arguments = [command, "--quiet", "--root", str(ROOT), "--build-dir", str(build)]
        assert main([*arguments, "--no-cache", str(path)]) == 2, command
        error = capsys.readouterr().err
        assert error == (
            f"reentry-exams: {path}:{_figure_line(path)}: {message}\n"
            "    ```{figure} gliding-range\n"
        )
        assert not build.exists(), f"{command} wrote a figure drawn with {quoted}"


def test_a_figure_drawn_with_a_number_whose_check_fails_fails_verify(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    values = "R_e=R_e, R=R_min, k=k_doc, x=x_doc, quoted=@ld-needed"
    body = NEEDED.format(ld="1.922", erratum="") + FIGURE.format(values=values)
    path = _document(write_doc, body)
    assert _verify(path, tmp_path / "build") == 1
    check = _figure_check(tmp_path / "build")
    assert check["status"] == "failed"
    assert check["where"] == f"{path}:{_figure_line(path)}"
    assert check["detail"] == (
        "The figure is drawn with $1.922$ of 1d, which fails its check: the page would show "
        "a value no check holds. Its values: $6378.137\\ \\mathrm{km}$ from the inputs table "
        "(assumed), $6000\\ \\mathrm{km}$ from the inputs table (exam data), $-1.881$ from "
        "the inputs table (exam data), $0.64$ from the inputs table (exam data) and $1.922$ "
        "of 1d (failed)."
    )
    out = capsys.readouterr().out
    assert f"figure gliding-range ({path}:{_figure_line(path)}): failed\n" in out
    assert "figures (the values drawn): 1 failed" in out


def test_a_figure_drawn_with_checked_values_passes_verify(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    values = "R_e=R_e, R=R_min, k=k_doc, x=x_doc, quoted=@ld-needed"
    path = _document(
        write_doc, NEEDED.format(ld="1.841", erratum="") + FIGURE.format(values=values)
    )
    assert _verify(path, tmp_path / "build") == 0
    check = _figure_check(tmp_path / "build")
    assert check["status"] == "verified" and check["ref"] == "gliding-range"
    assert check["detail"] == (
        "Drawn only with values the checks hold: $6378.137\\ \\mathrm{km}$ from the inputs "
        "table (assumed), $6000\\ \\mathrm{km}$ from the inputs table (exam data), $-1.881$ "
        "from the inputs table (exam data), $0.64$ from the inputs table (exam data) and "
        "$1.841$ of 1d (verified)."
    )
    assert [(i["symbol"], i["kind"], i["source_ref"]) for i in check["inputs"]] == [  # type: ignore[attr-defined]
        ("R_e", "assumed", "R_e"),
        ("R", "exact", "R_min"),
        ("k", "exact", "k_doc"),
        ("x", "exact", "x_doc"),
        ("quoted", "quoted", "1d"),
    ]
    assert "figures (the values drawn): 1 verified" in capsys.readouterr().out


def test_a_figure_drawn_with_a_recorded_erratum_says_it_draws_the_document_value(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    values = "R_e=R_e, R=R_min, k=k_doc, x=x_doc, quoted=@ld-needed"
    erratum = ":erratum: it multiplies where it should divide\n:changes: 1.922 → 1.841\n"
    path = _document(
        write_doc, NEEDED.format(ld="1.922", erratum=erratum) + FIGURE.format(values=values)
    )
    assert _verify(path, tmp_path / "build") == 0
    check = _figure_check(tmp_path / "build")
    assert check["status"] == "verified"
    assert str(check["detail"]).endswith(
        "$1.922$ of 1d (an erratum: drawn as the document writes it, not its correction 1.841)."
    )
