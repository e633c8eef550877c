"""The examples in the docstrings of the public API run and print what they say (as shapely's
and sympy's do): the API, the kernel's geometry and the Drafter."""

from __future__ import annotations

import doctest
import importlib

import pytest

DOCUMENTED = ("plates.api", "drafting.core.geometry", "drafting.tools.instruments")


@pytest.mark.parametrize("name", DOCUMENTED)
def test_docstring_examples(name: str) -> None:
    module = importlib.import_module(name)
    result = doctest.testmod(
        module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False
    )
    assert result.attempted > 0, f"{name} has no example"
    assert result.failed == 0
