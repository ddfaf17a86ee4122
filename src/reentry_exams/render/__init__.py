"""The fourth stage: the report laid out as the HTML page, the LaTeX report and its PDF."""
