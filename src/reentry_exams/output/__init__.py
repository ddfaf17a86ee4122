"""The fifth stage: what a build writes (whole folders, verification.json) and prints."""
