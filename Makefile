# One virtual environment of its own: SymPy 1.14's LaTeX parser needs
# antlr4-python3-runtime 4.11, which a system site-packages may shadow.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: report test verify bench clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

# Verify every exam in solutions/ and write build/<exam>/verification.json.
report: $(STAMP)
	$(BIN)/reentry-exams build

verify: $(STAMP)
	$(BIN)/reentry-exams verify

test: $(STAMP)
	$(BIN)/python -m pytest

bench: $(STAMP)
	$(BIN)/python benchmarks/verify_cold.py

clean:
	rm -rf build $(VENV)
