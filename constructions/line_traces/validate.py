"""The degenerate cases of ``line-traces``, each a one-line :class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError

#: relative size under which two coordinates count as equal
EPS = 1e-9


def validate(values: Mapping[str, Any]) -> None:
    """AB must be a line that meets both H and V, and not a profile line (its traces are carried
    between the views by recall lines)."""
    A, B = values["A"], values["B"]
    size = max(1.0, *(abs(float(v)) for v in (*A, *B)))
    dX, dY, dZ = (float(b) - float(a) for a, b in zip(A, B, strict=True))
    if max(abs(dX), abs(dY), abs(dZ)) <= EPS * size:
        raise ParamError("B", B, "coincides with A: two distinct points are needed for a line; move B")
    if abs(dZ) <= EPS * size:
        raise ParamError("B", B, "AB is parallel to H (Z_A = Z_B): it has no horizontal trace; move B in Z")
    if abs(dX) <= EPS * size:
        raise ParamError("B", B, "AB is parallel to V (X_A = X_B): it has no vertical trace; move B in X")
    if abs(dY) <= EPS * size:
        raise ParamError(
            "B",
            B,
            "AB is a profile line (Y_A = Y_B): recall lines cannot carry its traces between the views; "
            "move B in Y",
        )
