"""Moved to :mod:`constructions.params`; this name stays so that construction files written for it
keep working. The names are looked up on first use, so that the kernel imports nothing above it."""

from typing import Any


def __getattr__(name: str) -> Any:
    import constructions.params

    return getattr(constructions.params, name)
