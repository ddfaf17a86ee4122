"""The heating example's derivations: a package, so that ``derivations.symbols`` is this one."""
