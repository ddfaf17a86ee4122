"""A plot says the SI unit of each value it takes: the reader holds a figure's values to them."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from reentry_exams.derive import Plot, plot
from reentry_exams.errors import DerivationError

from ..conftest import ROOT

_CACHES = shutil.ignore_patterns("__pycache__")


def _radius(*, K: float, V: float) -> Plot:
    return Plot(None, f"{K / V}")


def test_a_plot_declares_the_unit_of_each_value() -> None:
    declared = plot(K="m^2/s", V="m/s")(_radius)
    assert {name: unit.text for name, unit in declared.units.items()} == {"K": "m^2/s", "V": "m/s"}
    assert declared.required() == ("K", "V")
    assert declared(K=45.16, V=8.0).caption == "5.645"


@pytest.mark.parametrize(
    ("units", "message"),
    [
        (
            {"K": "m^2/s"},
            "plot _radius takes K, V: @plot must give the unit of each (no unit for V)",
        ),
        (
            {"K": "m^2/s", "V": "m/s", "LD": "1"},
            "plot _radius takes K, V: @plot must give the unit of each (LD not taken)",
        ),
        (
            {"K": "m^2/s", "V": "km/s"},
            "plot _radius, V: km/s is not an SI unit, and the values arrive in SI (m, not km; "
            "rad, not deg)",
        ),
        ({"K": "m^2/s", "V": "furlong"}, "plot _radius, V: unknown unit 'furlong'"),
    ],
    ids=["a value without its unit", "a unit for no value", "not SI", "no unit"],
)
def test_a_plot_whose_units_do_not_fit_fails_when_its_module_loads(
    units: dict[str, str], message: str
) -> None:
    with pytest.raises(DerivationError) as caught:
        plot(**units)(_radius)
    assert str(caught.value).startswith(message)


def test_a_plot_without_its_units_is_refused_when_the_derivations_load(tmp_path: Path) -> None:
    # Without them, a figure's speed bound where the plot takes an L/D would be drawn unnoticed.
    # In a process of its own: this one has imported the project's derivations already.
    shutil.copytree(ROOT / "derivations", tmp_path / "derivations", ignore=_CACHES)
    module = tmp_path / "derivations" / "figures.py"
    module.write_text(
        module.read_text(encoding="utf-8").replace(
            '@plot(K="m^2/s", V_1="m/s", V_2="m/s", V_3="m/s")\n', ""
        ),
        encoding="utf-8",
    )
    script = (
        "import sys; from pathlib import Path\n"
        "from reentry_exams.derive.registry import load_registry\n"
        "try:\n    load_registry(Path(sys.argv[1]))\n"
        "except Exception as error:\n    print(error)\n"
    )
    run = subprocess.run(
        [sys.executable, "-c", script, str(tmp_path)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    )
    assert run.stdout == (
        f"{module}: plot parachute_radius of PLOTS does not say the unit of the values it "
        'takes: decorate it with @plot(V_E="m/s", LD="1", ...) from reentry_exams.derive\n'
    )


def test_the_gliding_figure_says_of_the_quoted_ratio_what_the_numbers_say() -> None:
    """The caption is computed from the values it draws, not written for one exam: a
    variant whose quoted L/D is the right one is not called an erratum."""
    import math

    from derivations import figures

    k, x, radius = -1.8816, 0.64, 6378137.0
    needed = k / math.log(1 - x)
    right = figures.gliding_range(R_e=radius, R=6.0e6, k=k, x=x, quoted=round(needed, 3))
    assert "multiplies" not in right.caption and "not the recomputed" not in right.caption
    assert "as rounded" in right.caption
    multiplied = figures.gliding_range(
        R_e=radius, R=6.0e6, k=k, x=x, quoted=round(k * math.log(1 - x), 3)
    )
    assert "multiplies by the logarithm" in multiplied.caption
    other = figures.gliding_range(R_e=radius, R=6.0e6, k=k, x=x, quoted=2.5)
    assert "which is not the recomputed 1.8" in other.caption and "larger" in other.alt
    assert "smaller" in figures.gliding_range(R_e=radius, R=6.0e6, k=k, x=x, quoted=1.0).alt
