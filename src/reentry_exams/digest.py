"""One digest of a sequence of byte strings, for every content-hash key of the package.

Each part is prefixed by its length, so that ``[b"ab", b"c"]`` and ``[b"a", b"bc"]``
differ. Light on purpose: the no-op check hashes before any engine module is imported.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable

__all__ = ("digest",)


def digest(parts: Iterable[bytes], size: int = 64) -> str:
    """The SHA-256 of ``parts``, as its first ``size`` hex digits."""
    sha = hashlib.sha256()
    for part in parts:
        sha.update(len(part).to_bytes(8, "little"))
        sha.update(part)
    return sha.hexdigest()[:size]
