"""A callable standing for a function of a module not yet imported: construction objects name
their drafting and analytic code this way, so that listing them loads none of it."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any


def lazy(ref: str) -> Callable[..., Any]:
    """A callable standing for ``"package.module:function"``, imported on its first call."""
    module, _, name = ref.partition(":")
    target: list[Callable[..., Any]] = []

    def call(*args: Any, **kwargs: Any) -> Any:
        if not target:
            target.append(getattr(importlib.import_module(module), name))
        return target[0](*args, **kwargs)

    call.__name__ = name
    call.__qualname__ = name
    call.__doc__ = f"{ref} (imported on first call)"
    return call
