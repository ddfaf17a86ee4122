"""Issue 21, hole 4: ``verify`` checks every value ``build`` draws a figure with.

``verify`` draws nothing, so a figure's ``:with:`` may bind only values it checks anyway:
an input of the inputs table or a checked number (``@id``), of the kind the plot takes.
A literal, an undeclared name or a value of another kind is a malformed document (exit 2,
at the figure's line, naming the figure).
"""

from __future__ import annotations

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


def _document(write_doc, body: str) -> Path:  # type: ignore[no-untyped-def]
    path: Path = write_doc(body)
    text = path.read_text(encoding="utf-8")
    row = "K | 45.16 m^2/s | exact | from the document\n"
    path.write_text(text.replace(row, row + ROWS), encoding="utf-8")
    return path


def _figure_line(path: Path) -> int:
    lines = path.read_text(encoding="utf-8").splitlines()
    return lines.index("```{figure} gliding-range") + 1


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
