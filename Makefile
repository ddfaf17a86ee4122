# One virtual environment of its own: SymPy 1.14's LaTeX parser needs
# antlr4-python3-runtime 4.11, which a system site-packages may shadow.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: report test hostile verify lint serve bench golden mutants clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test,dev]'
	touch $(STAMP)

# Verify and render every exam in solutions/: build/index.html and build/<exam>/
# (HTML page, figures, report.tex, report.pdf when TeX is installed, verification.json).
report: $(STAMP)
	$(BIN)/reentry-exams build --quiet

verify: $(STAMP)
	$(BIN)/reentry-exams verify

# axe-core, from npm, for the accessibility test of the page (tests/render/test_layout.py);
# without npm the test says so and skips.
AXE_VERSION := 4.10.3
AXE := $(VENV)/axe/node_modules/axe-core/axe.min.js
$(AXE):
	npm install --prefix $(VENV)/axe --no-audit --no-fund --silent axe-core@$(AXE_VERSION)

# The whole suite on every core, quiet, with the 15 slowest tests listed.
test: $(STAMP) $(if $(shell command -v npm),$(AXE))
	REENTRY_EXAMS_AXE=$(abspath $(AXE)) $(BIN)/python -m pytest -q --durations=15

# Hostile documents built whole, builds killed at random, the readers fuzzed (tests/hostile/).
hostile: $(STAMP)
	$(BIN)/python -m pytest tests/hostile -m hostile --dist=load

lint: $(STAMP)
	$(BIN)/ruff check src tests derivations benchmarks examples
	$(BIN)/ruff format --check src tests derivations benchmarks examples
	$(BIN)/mypy
	$(BIN)/lint-imports

serve: $(STAMP)
	$(BIN)/reentry-exams serve

bench: $(STAMP)
	$(BIN)/python benchmarks/bookkeeping.py
	$(BIN)/python benchmarks/dynamics.py
	$(BIN)/python benchmarks/feedback.py --baseline c8350a9

clean:
	rm -rf build $(VENV)

# Rewrite tests/golden/ from the current engine; review the diff before committing it.
golden: $(STAMP)
	REENTRY_EXAMS_UPDATE_GOLDEN=1 $(BIN)/python -m pytest -q tests/test_golden.py

# The mutation benchmark: planted mistakes, the detection rate per class, every mutant not
# caught. Exits 1 while a survivor (a hole) remains; CI does not run it.
mutants: $(STAMP)
	$(BIN)/python benchmarks/mutants.py
