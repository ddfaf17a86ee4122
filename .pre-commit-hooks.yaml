# The hooks reentry-exams offers a course repository (see the README, "CI").
- id: reentry-exams-lint
  name: reentry-exams lint (the course's citation rules)
  description: Each equation taken from a source cites it; a rounded input is quoted.
  entry: reentry-exams lint --strict
  language: python
  files: ^(solutions/.+\.(md|bib)|derivations/.+\.py)$
  pass_filenames: false
- id: reentry-exams-verify
  name: reentry-exams verify (every equation, number and claim)
  description: Check the solutions before they are pushed; a failed check stops the commit.
  entry: reentry-exams verify --quiet
  language: python
  files: ^(solutions/.+\.(md|bib)|derivations/.+\.py|templates/.+)$
  pass_filenames: false
  require_serial: true
