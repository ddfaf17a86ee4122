"""The engine's templates render a project without its own; a project's file overrides one."""

from __future__ import annotations

from pathlib import Path

from reentry_exams.render.environment import DEFAULT_TEMPLATES, environment, stylesheet
from reentry_exams.render.escape import pdf_string_escape


def test_a_project_without_templates_renders_with_the_engines(tmp_path: Path) -> None:
    html = environment(tmp_path / "templates", "html")
    assert Path(html.get_template("index.html.j2").filename or "").is_relative_to(DEFAULT_TEMPLATES)
    assert environment(tmp_path / "templates", "tex").get_template("report.tex.j2")
    engine_css = (DEFAULT_TEMPLATES / "html" / "style.css").read_text(encoding="utf-8")
    assert stylesheet(tmp_path / "templates") == engine_css


def test_a_projects_template_of_the_same_name_is_used_first(tmp_path: Path) -> None:
    own = tmp_path / "templates" / "html"
    own.mkdir(parents=True)
    (own / "index.html.j2").write_text("our index of {{ reports | length }}\n", encoding="utf-8")
    (own / "style.css").write_text("body { color: teal }\n", encoding="utf-8")
    html = environment(tmp_path / "templates", "html")
    assert html.get_template("index.html.j2").render(reports=[]) == "our index of 0\n"
    # The templates it does not override are still the engine's.
    assert Path(html.get_template("exam.html.j2").filename or "").is_relative_to(DEFAULT_TEMPLATES)
    assert stylesheet(tmp_path / "templates") == "body { color: teal }\n"


def test_a_pdf_metadata_string_escapes_tex_and_keeps_unicode() -> None:
    written = "γ ≈ 100% of a_b & {c} \\input#"
    assert pdf_string_escape(written) == r"γ ≈ 100\% of a\_b \& \{c\} \textbackslash{}input\#"
