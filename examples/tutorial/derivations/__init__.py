"""The tutorial's derivations: a package, so that ``derivations.symbols`` is this one."""
