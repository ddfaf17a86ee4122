"""``reentry-exams init-ci``: a GitHub Actions workflow for the course repository.

On every pull request (and push to main) it installs reentry-exams, runs ``lint --strict``
and ``verify --changed=BASE --format github`` (BASE: the pull request's base, or the commit
before the push; each failed check an annotation on its line), builds the site and
uploads it as an artifact. The file is written
whole, and an existing one is not replaced without ``--force``.

The pull request is the attacker, and its checkout is its own: so the build folder, and
with it the cache (BUILD_DIR/.cache), is the runner's temporary folder, which no file of the
checkout reaches, and a ``build/`` the pull request commits is neither read nor uploaded.
What ``--install`` names is checked to be one pip requirement (:mod:`.requirement`) and
reaches the shell through ``env:``, never pasted into a script.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .. import __version__
from ..atomic import write_file
from ..errors import RequirementError
from .requirement import requirement

__all__ = ("WORKFLOW", "init_ci", "workflow")

WORKFLOW = Path(".github/workflows/solutions.yml")

_TEMPLATE = """\
# Written by `reentry-exams init-ci` (reentry-exams {version}).
# Checks the solutions a pull request changes, annotating each failed check on its line,
# and builds the site as an artifact. See the README of reentry-exams, "CI".
name: solutions

"on":
  pull_request:
  push:
    branches: [main]

permissions:
  contents: read

jobs:
  solutions:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0  # verify --changed asks git for the merge base with main
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install reentry-exams
        run: python -m pip install "$REQUIREMENT"
        env:
          REQUIREMENT: {install}
      - name: Lint the solutions
        run: reentry-exams lint --strict
      # The build folder, and the verdict cache in it, is the runner's: a pull request can
      # commit a build/ folder, but not write here.
      - name: Verify what changed
        run: reentry-exams verify --changed="$BASE" --format github --build-dir "$RUNNER_TEMP/site"
        env:
          # The pull request's base, or the commit before a push. A new branch's "before"
          # is all zeros, which git does not know: then every exam is checked.
          BASE: ${{{{ github.event.pull_request.base.sha || github.event.before }}}}
      - name: Build the site
        run: reentry-exams build --no-pdf --quiet --build-dir "$RUNNER_TEMP/site"
      - name: Upload the site
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: solutions-site
          path: ${{{{ runner.temp }}}}/site/
          if-no-files-found: ignore
"""


def workflow(install: str) -> str:
    """The workflow's text; ``install`` is what pip installs (one requirement, which
    :func:`.requirement` checks: :class:`RequirementError` if it is not one)."""
    # A JSON string of printable ASCII is a YAML double-quoted scalar.
    return _TEMPLATE.format(version=__version__, install=json.dumps(requirement(install)))


def init_ci(args: argparse.Namespace, root: Path) -> int:
    """Exit 0 with the workflow written; 2 when one is there and --force is not given, or
    when ``--install`` is not one pip requirement."""
    target = root / WORKFLOW
    try:
        text = workflow(f"reentry-exams=={__version__}" if args.install is None else args.install)
    except RequirementError as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    if target.exists() and not args.force:
        same = target.is_file() and target.read_text(encoding="utf-8", errors="replace") == text
        if same:
            print(f"{target} is already this workflow")
            return 0
        print(
            f"reentry-exams: {target} exists; remove it or pass --force to replace it",
            file=sys.stderr,
        )
        return 2
    write_file(target, text)
    print(f"wrote {target}")
    print("next: commit it; every pull request then gets its failed checks on their lines")
    return 0
