"""The third stage: every block of an exam with the verdicts that check it, before any format."""
