"""A variant of a document in the light form: the number that ends a line, which no
``{number}`` directive names, is recomputed from the side before it at the drawn values,
and so is a later one that rests on it through its symbol."""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

from ..conftest import ROOT


def test_a_light_number_is_recomputed_at_the_drawn_values(tmp_path: Path) -> None:
    project = tmp_path / "tutorial"
    shutil.copytree(ROOT / "examples" / "tutorial", project, ignore=shutil.ignore_patterns("build"))
    document = project / "solutions" / "tutorial-2030-01-01.md"
    text = document.read_text(encoding="utf-8")
    text = text.replace("```{inputs}\n", "```{inputs}\n:range-m: 400..600 kg\n")
    text += (
        "\nThe drag at that speed is $D = \\frac{1}{2}\\rho V^2 C_d S = 4.89 kN$"
        "{=unchecked the drag law, as stated | step}, the weight again.\n"
    )
    document.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    # In a process of its own: this one may hold the course's derivations package already.
    command = [sys.executable, "-m", "reentry_exams", "variant", "tutorial-2030-01-01"]
    arguments = ["--seed", "2", "--root", str(project), "--no-cache", "--out", str(out)]
    done = subprocess.run([*command, *arguments], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    written = (out / "tutorial-2030-01-01-variant-2.md").read_text(encoding="utf-8")
    mass = float(re.search(r"^m \| (\d+) kg", written, re.MULTILINE)[1])  # type: ignore[index]
    assert mass != 500
    speed = math.sqrt(2 * mass * 9.81 / (1.225 * 1.2 * 4))
    assert f"= {speed:.1f}m/s" in written
    # the drag rests on V as (2) quotes it, rounded to its tenth
    drag = 0.5 * 1.225 * round(speed, 1) ** 2 * 1.2 * 4 / 1000
    assert f"= {drag:.2f} kN$" in written
