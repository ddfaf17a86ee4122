"""A document's LaTeX: tokens, the symbol table, the normalised reading, dimensions, MathML."""
