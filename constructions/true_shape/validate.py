"""The degenerate cases of ``true-shape``, each a one-line :class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.piercing_point.validate import check_triangle


def validate(values: Mapping[str, Any]) -> None:
    """A, B, C span a plane that is not a profile plane (recall lines carry its points)."""
    check_triangle(values, "ABC")
