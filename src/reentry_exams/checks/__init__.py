"""The second stage: a verdict for every equation, derivation step, quoted number and claim."""
