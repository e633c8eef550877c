"""The degenerate cases of ``true-length``, each a one-line :class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError

#: relative size under which two projections count as one point
EPS = 1e-9


def validate(values: Mapping[str, Any]) -> None:
    """AB must have a length, and its elevation must be a line (the auxiliary view's fold is
    drawn parallel to A″B″)."""
    A, B = values["A"], values["B"]
    size = max(1.0, *(abs(float(v)) for v in (*A, *B)))
    dX, dY, dZ = (float(b) - float(a) for a, b in zip(A, B, strict=True))
    if math.sqrt(dX * dX + dY * dY + dZ * dZ) <= EPS * size:
        raise ParamError("B", B, "coincides with A: the segment AB has no length; move B")
    if math.hypot(dY, dZ) <= EPS * size:
        raise ParamError(
            "B",
            B,
            "AB is perpendicular to V (A″ = B″): the auxiliary view needs a fold parallel to A″B″; "
            "move B in Y or Z",
        )
